cmake_minimum_required(VERSION 3.25)
project(verletbox VERSION 0.2.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VERLETBOX_WERROR "Treat warnings as errors" OFF)
option(VERLETBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
# Tests, benchmarks and examples only when verletbox is the project being built, not when a
# project adds it with add_subdirectory or FetchContent.
option(VERLETBOX_TESTS "Build the test suite" ${PROJECT_IS_TOP_LEVEL})
option(VERLETBOX_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ${PROJECT_IS_TOP_LEVEL})
option(VERLETBOX_EXAMPLES "Build the examples" ${PROJECT_IS_TOP_LEVEL})
option(VERLETBOX_PYTHON "Build the Python module when pybind11 and NumPy are found (not under sanitizers)" ON)
option(VERLETBOX_FUZZ "Build the libFuzzer harnesses (clang; ASan + UBSan; toml++ from its headers)" OFF)

find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
include(GNUInstallDirs)
# The GL back ends are loaded at run time (dlopen), so only their headers are needed to build.
option(VERLETBOX_OSMESA "Build the OSMesa back end (--gl osmesa) when OSMesa's header is found" ON)
option(VERLETBOX_EGL "Build the EGL surfaceless back end (--gl egl) when libEGL's headers are found" ON)
if(VERLETBOX_OSMESA)
  pkg_check_modules(OSMESA osmesa)
  if(OSMESA_FOUND)
    set(VERLETBOX_HAVE_OSMESA ON)
  endif()
endif()
if(VERLETBOX_EGL)
  find_path(VERLETBOX_EGL_INCLUDE_DIR EGL/egl.h)
  if(VERLETBOX_EGL_INCLUDE_DIR)
    set(VERLETBOX_HAVE_EGL ON)
  endif()
endif()
if(NOT VERLETBOX_HAVE_OSMESA AND NOT VERLETBOX_HAVE_EGL)
  message(FATAL_ERROR "no GL back end: install libosmesa6-dev or libegl-dev")
endif()
find_path(VERLETBOX_GL_INCLUDE_DIR GL/glext.h REQUIRED)
# stb is used as headers only (each implementation compiled once in png_io.cpp or
# png_stb_default.cpp), so only its include directory is taken.
pkg_check_modules(STB REQUIRED stb)
add_library(stb_headers INTERFACE)
target_include_directories(stb_headers SYSTEM INTERFACE ${STB_INCLUDE_DIRS})

# Warnings and floating-point rules for our own targets only (never for dependencies).
# -ffp-contract=off: no fused multiply-add, so results do not depend on what the
# compiler chose to fuse; part of the determinism contract.
add_library(verletbox_flags INTERFACE)
target_compile_options(verletbox_flags INTERFACE
  -Wall -Wextra -Wpedantic -Wshadow -Wconversion -Wno-sign-conversion
  -ffp-contract=off
  $<$<BOOL:${VERLETBOX_WERROR}>:-Werror>)
if(VERLETBOX_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VERLETBOX_FUZZ needs clang (the fuzz preset sets it)")
  endif()
  # Every source instrumented for coverage and checked by ASan and UBSan; toml++ compiled from
  # its headers into our code, so the parser is instrumented too (the shared library is not).
  target_compile_options(verletbox_flags INTERFACE -fsanitize=fuzzer-no-link,address,undefined
                                                   -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(verletbox_flags INTERFACE -fsanitize=address,undefined)
  add_library(verletbox_toml INTERFACE)
  target_include_directories(verletbox_toml INTERFACE $<TARGET_PROPERTY:tomlplusplus::tomlplusplus,INTERFACE_INCLUDE_DIRECTORIES>)
  target_compile_definitions(verletbox_toml INTERFACE TOML_HEADER_ONLY=1)
  set(VERLETBOX_TOML $<BUILD_INTERFACE:verletbox_toml>)
else()
  set(VERLETBOX_TOML tomlplusplus::tomlplusplus)
endif()
if(VERLETBOX_SANITIZE)
  target_compile_options(verletbox_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(verletbox_flags INTERFACE -fsanitize=address,undefined)
endif()

# One library per layer (docs/architecture.md). A layer sees the headers of what it links and
# nothing else: its own folder is on its include path, and so on the path of every layer that
# links it. The public headers (include/verletbox/) are the only ones installed.
add_library(verletbox_api INTERFACE)
target_include_directories(verletbox_api INTERFACE $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/include>
                                                   $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_compile_features(verletbox_api INTERFACE cxx_std_20)

# verletbox_layer(NAME FOLDER SOURCES... [PUBLIC deps...] [PRIVATE deps...])
function(verletbox_layer name)
  cmake_parse_arguments(L "" "" "SOURCES;PUBLIC;PRIVATE" ${ARGN})
  add_library(verletbox_${name} STATIC ${L_SOURCES})
  add_library(verletbox::${name} ALIAS verletbox_${name})
  set_target_properties(verletbox_${name} PROPERTIES EXPORT_NAME ${name} POSITION_INDEPENDENT_CODE ON)
  target_include_directories(verletbox_${name} PUBLIC $<BUILD_INTERFACE:${PROJECT_SOURCE_DIR}/src/${name}>)
  target_link_libraries(verletbox_${name} PUBLIC verletbox_api ${L_PUBLIC} PRIVATE $<BUILD_INTERFACE:verletbox_flags> ${L_PRIVATE})
endfunction()

verletbox_layer(core
  SOURCES src/core/contact.cpp src/core/forces.cpp src/core/grid.cpp src/core/integrators.cpp src/core/kernels.cpp
          src/core/impulse.cpp src/core/pendulum.cpp src/core/relax.cpp src/core/solver.cpp src/core/thread_pool.cpp
          src/core/world.cpp
  PUBLIC Threads::Threads
  PRIVATE fmt::fmt)
# The closed forms and the order fit: the independent truths of the integrator tests, and the
# analysis's reference. Apart from analysis so that core's tests need nothing else.
verletbox_layer(exact SOURCES src/exact/exact.cpp PUBLIC verletbox_core)
verletbox_layer(scene
  SOURCES src/scene/advisories.cpp src/scene/golden_manifest.cpp src/scene/scene_fields.cpp src/scene/scene_load.cpp
          src/scene/scene_text.cpp
  PUBLIC verletbox_core
  PRIVATE ${VERLETBOX_TOML} fmt::fmt)
verletbox_layer(io
  SOURCES src/io/atomic_file.cpp src/io/frame_output.cpp src/io/output_paths.cpp src/io/png_io.cpp
          src/io/png_stb_default.cpp src/io/process.cpp
  PUBLIC Threads::Threads
  PRIVATE fmt::fmt ZLIB::ZLIB $<BUILD_INTERFACE:stb_headers>)
verletbox_layer(diff SOURCES src/diff/image_diff.cpp)
verletbox_layer(render
  SOURCES src/render/frame_draw.cpp src/render/frame_renderer.cpp src/render/gl_context.cpp src/render/label.cpp
          src/render/render_gl.cpp $<$<BOOL:${VERLETBOX_HAVE_OSMESA}>:src/render/gl_osmesa.cpp>
          $<$<BOOL:${VERLETBOX_HAVE_EGL}>:src/render/gl_egl.cpp>
  PUBLIC verletbox_core verletbox_scene
  PRIVATE ${CMAKE_DL_LIBS} $<BUILD_INTERFACE:stb_headers>)
target_include_directories(verletbox_render SYSTEM PRIVATE ${VERLETBOX_GL_INCLUDE_DIR})
if(VERLETBOX_HAVE_OSMESA)
  target_include_directories(verletbox_render SYSTEM PRIVATE ${OSMESA_INCLUDE_DIRS})
  target_compile_definitions(verletbox_render PRIVATE VERLETBOX_HAVE_OSMESA=1)
endif()
if(VERLETBOX_HAVE_EGL)
  target_include_directories(verletbox_render SYSTEM PRIVATE ${VERLETBOX_EGL_INCLUDE_DIR})
  target_compile_definitions(verletbox_render PRIVATE VERLETBOX_HAVE_EGL=1)
endif()
verletbox_layer(box2d
  SOURCES src/box2d/box2d_reference.cpp
  PUBLIC verletbox_core verletbox_scene
  PRIVATE box2d::box2d)
verletbox_layer(run
  SOURCES src/run/simulation.cpp
  PUBLIC verletbox_core verletbox_scene verletbox_io verletbox_render
  PRIVATE fmt::fmt)
verletbox_layer(analysis
  SOURCES src/analysis/reference_problems.cpp src/analysis/stability.cpp src/analysis/work_precision.cpp
  PUBLIC verletbox_exact verletbox_scene
  PRIVATE fmt::fmt)
verletbox_layer(report
  SOURCES src/report/bench.cpp src/report/collision_sweep.cpp src/report/compare.cpp src/report/golden_run.cpp
          src/report/report.cpp
          src/report/report_files.cpp src/report/report_stamp.cpp
          src/report/section_collisions.cpp src/report/section_energy.cpp src/report/section_stability.cpp
          src/report/section_verlet_start.cpp src/report/section_work_precision.cpp
  PUBLIC verletbox_run verletbox_analysis verletbox_box2d verletbox_io verletbox_diff
  PRIVATE fmt::fmt)

# The report stamps the flags it was built with and the commit of this source tree.
string(TOUPPER "${CMAKE_BUILD_TYPE}" VERLETBOX_BUILD_TYPE_UPPER)
set(VERLETBOX_STAMP_FLAGS "${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${VERLETBOX_BUILD_TYPE_UPPER}} -ffp-contract=off")
if(VERLETBOX_SANITIZE)
  string(APPEND VERLETBOX_STAMP_FLAGS " -fsanitize=address,undefined")
endif()
set_source_files_properties(src/report/report_stamp.cpp PROPERTIES COMPILE_DEFINITIONS
  "VERLETBOX_CXX_FLAGS=\"${VERLETBOX_STAMP_FLAGS}\";VERLETBOX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

# `verletbox --version`: the project version, and the commit from a header rewritten at every build.
add_custom_target(verletbox_commit
  COMMAND ${CMAKE_COMMAND} -DSOURCE_DIR=${PROJECT_SOURCE_DIR} -DOUT=${PROJECT_BINARY_DIR}/generated/verletbox_commit.h
          -P ${PROJECT_SOURCE_DIR}/cmake/version.cmake
  BYPRODUCTS ${PROJECT_BINARY_DIR}/generated/verletbox_commit.h)
add_executable(verletbox src/app/main.cpp)
add_dependencies(verletbox verletbox_commit)
target_include_directories(verletbox PRIVATE ${PROJECT_BINARY_DIR}/generated)
target_compile_definitions(verletbox PRIVATE VERLETBOX_VERSION="${PROJECT_VERSION}")
target_link_libraries(verletbox PRIVATE verletbox_report verletbox_diff CLI11::CLI11 fmt::fmt verletbox_flags)

if(VERLETBOX_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(micro_benchmarks bench/micro_benchmarks.cpp)
  target_link_libraries(micro_benchmarks PRIVATE verletbox_run verletbox_diff verletbox_flags benchmark::benchmark)
  target_compile_definitions(micro_benchmarks PRIVATE VERLETBOX_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()

if(VERLETBOX_FUZZ)
  foreach(name fuzz_scene fuzz_step fuzz_png)
    add_executable(${name} fuzz/${name}.cpp)
    target_link_libraries(${name} PRIVATE verletbox_scene verletbox_io verletbox_diff verletbox_flags)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

# The Python module: the package python/verletbox/ with the extension _core beside it, in
# build/<preset>/python (PYTHONPATH=build/release/python makes it importable). Debian's Python
# (python3-dev, python3-numpy, pybind11-dev) unless Python_EXECUTABLE says otherwise.
if(VERLETBOX_PYTHON AND NOT VERLETBOX_SANITIZE AND NOT VERLETBOX_FUZZ)
  if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
    set(Python_EXECUTABLE /usr/bin/python3)
  endif()
  set(PYBIND11_FINDPYTHON ON)
  find_package(Python 3.9 COMPONENTS Interpreter Development.Module)
  find_package(pybind11 2.10 CONFIG QUIET)
  if(Python_FOUND AND pybind11_FOUND)
    set(VERLETBOX_HAVE_PYTHON ON)
    set(VERLETBOX_PYTHON_DIR ${PROJECT_BINARY_DIR}/python)
    pybind11_add_module(verletbox_python MODULE NO_EXTRAS src/python/module.cpp) # no LTO: our flags stay ours
    target_link_libraries(verletbox_python PRIVATE verletbox_report verletbox_render verletbox_diff verletbox_io
                                                   verletbox_flags)
    set_target_properties(verletbox_python PROPERTIES OUTPUT_NAME _core
                          LIBRARY_OUTPUT_DIRECTORY ${VERLETBOX_PYTHON_DIR}/verletbox)
    foreach(f __init__.py golden.py)
      configure_file(python/verletbox/${f} ${VERLETBOX_PYTHON_DIR}/verletbox/${f} COPYONLY)
    endforeach()
    # Installed where the prefix's Python finds packages: with --prefix /usr, Debian's
    # /usr/lib/python3/dist-packages.
    set(VERLETBOX_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING "Where cmake --install puts the module")
    install(TARGETS verletbox_python LIBRARY DESTINATION ${VERLETBOX_PYTHON_INSTALL_DIR}/verletbox)
    install(FILES python/verletbox/__init__.py python/verletbox/golden.py
            DESTINATION ${VERLETBOX_PYTHON_INSTALL_DIR}/verletbox)
  else()
    message(STATUS "verletbox: no Python module (needs python3-dev, python3-numpy and pybind11-dev)")
  endif()
endif()

if(VERLETBOX_EXAMPLES)
  add_executable(world_in_code examples/world_in_code.cpp)
  target_link_libraries(world_in_code PRIVATE verletbox::render verletbox::io verletbox_flags)
endif()

if(VERLETBOX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()

# The installed package: the public headers, the layers they need, the binary, and a CMake
# package so that find_package(verletbox 0.2 REQUIRED) gives verletbox::core, ::scene, ::io,
# ::diff and ::render (README "Using verletbox from C++").
include(CMakePackageConfigHelpers)
set(VERLETBOX_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/verletbox)
install(TARGETS verletbox_api verletbox_core verletbox_scene verletbox_io verletbox_diff verletbox_render
        EXPORT verletboxTargets
        ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        INCLUDES DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
set_target_properties(verletbox_api PROPERTIES EXPORT_NAME api)
install(DIRECTORY include/verletbox DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
install(TARGETS verletbox RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY scenes/ DESTINATION ${CMAKE_INSTALL_DATADIR}/verletbox/scenes) # what `report` reads
install(EXPORT verletboxTargets NAMESPACE verletbox:: DESTINATION ${VERLETBOX_CMAKE_DIR})
configure_package_config_file(cmake/verletboxConfig.cmake.in ${PROJECT_BINARY_DIR}/verletboxConfig.cmake
                              INSTALL_DESTINATION ${VERLETBOX_CMAKE_DIR})
write_basic_package_version_file(${PROJECT_BINARY_DIR}/verletboxConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${PROJECT_BINARY_DIR}/verletboxConfig.cmake ${PROJECT_BINARY_DIR}/verletboxConfigVersion.cmake
        DESTINATION ${VERLETBOX_CMAKE_DIR})
