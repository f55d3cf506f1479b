find_package(GTest REQUIRED)
include(GoogleTest)

# Each test and the smallest set of layers it needs (test_support.h's closed forms are `exact`).
set(VERLETBOX_TESTS
  "test_integrators:core,exact"
  "test_exact:exact"
  "test_relax:core"
  "test_thread_pool:core"
  "test_forces:scene,exact"
  "test_scene_load:scene,exact"
  "test_world_api:scene,exact"
  "test_pendulum:run,exact"
  "test_world:run,exact"
  "test_determinism:run,exact"
  "test_collisions:run,exact"
  "test_contact:run,box2d,exact"
  "test_render:render,io"
  "test_image_diff:diff,render"
  "test_golden:run,diff,render"
  "test_box2d:report,exact"
  "test_stability:analysis"
  "test_report:report,exact"
  "test_cli:io,exact"
  "test_safety:io,exact"
)

foreach(entry IN LISTS VERLETBOX_TESTS)
  string(REPLACE ":" ";" parts "${entry}")
  list(GET parts 0 name)
  list(GET parts 1 layers)
  string(REPLACE "," ";" layers "${layers}")
  list(TRANSFORM layers PREPEND verletbox::)
  add_executable(${name} ${name}.cpp)
  target_link_libraries(${name} PRIVATE ${layers} verletbox_flags GTest::gtest_main fmt::fmt)
  target_compile_definitions(${name} PRIVATE
    VERLETBOX_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes"
    VERLETBOX_EXE="$<TARGET_FILE:verletbox>"
    VERLETBOX_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    VERLETBOX_GOLDEN_OUT="${CMAKE_CURRENT_BINARY_DIR}/golden_out")
  if(name STREQUAL "test_report")
    # Each case reads the one quick report made by the `report_quick` fixture below.
    target_compile_definitions(${name} PRIVATE VERLETBOX_REPORT_QUICK_DIR="${CMAKE_CURRENT_BINARY_DIR}/report_quick")
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300 FIXTURES_REQUIRED report_quick)
  else()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 300)
  endif()
endforeach()

# `verletbox report --quick` as a user runs it, into a fresh folder, once per test run.
add_test(NAME report_quick
         COMMAND bash -c "rm -rf \"$1\" && \"$0\" report --quick --scenes \"$2\" --out \"$1\""
                 $<TARGET_FILE:verletbox> ${CMAKE_CURRENT_BINARY_DIR}/report_quick ${PROJECT_SOURCE_DIR}/scenes)
set_tests_properties(report_quick PROPERTIES FIXTURES_SETUP report_quick TIMEOUT 300)
add_dependencies(test_cli verletbox)
add_dependencies(test_safety verletbox)
target_link_libraries(test_safety PRIVATE ZLIB::ZLIB)
add_dependencies(test_report verletbox)

# Every verletbox command shown in the README runs as shown.
add_test(NAME readme_commands
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/readme_commands.sh ${PROJECT_SOURCE_DIR}/README.md $<TARGET_FILE:verletbox>)

# The example that builds a world in code runs and writes its frame, with either back end.
if(TARGET world_in_code)
  add_test(NAME example_world_in_code
           COMMAND world_in_code ${CMAKE_CURRENT_BINARY_DIR}/world_in_code.png)
  if(VERLETBOX_HAVE_EGL)
    add_test(NAME example_world_in_code_egl
             COMMAND world_in_code ${CMAKE_CURRENT_BINARY_DIR}/world_in_code_egl.png --gl egl)
  endif()
endif()

# The Python module's tests (pytest), with the build's module and binary.
if(VERLETBOX_HAVE_PYTHON)
  add_test(NAME pytest
           COMMAND ${Python_EXECUTABLE} -m pytest -q -p no:cacheprovider ${PROJECT_SOURCE_DIR}/python/tests)
  set_tests_properties(pytest PROPERTIES TIMEOUT 600
                       ENVIRONMENT "PYTHONPATH=${VERLETBOX_PYTHON_DIR};VERLETBOX_EXE=$<TARGET_FILE:verletbox>;VERLETBOX_SOURCE_DIR=${PROJECT_SOURCE_DIR}")
endif()

# The project's golden frames through the command a user runs on theirs.
add_test(NAME golden_check
         COMMAND verletbox golden check ${PROJECT_SOURCE_DIR}/tests/golden/golden.toml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/golden_out --junit ${CMAKE_CURRENT_BINARY_DIR}/golden.xml)

# The example project's golden frame, here too: the installed-package stage of tools/test.sh
# checks it through the library, and a physics change that moves it should fail the first
# `ctest`, not only that later stage.
add_test(NAME example_golden_check
         COMMAND verletbox golden check ${PROJECT_SOURCE_DIR}/examples/golden_test/golden.toml
                 --out ${CMAKE_CURRENT_BINARY_DIR}/example_golden_out)
