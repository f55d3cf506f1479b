cmake_minimum_required(VERSION 3.25)
project(verletbox VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

option(VERLETBOX_WERROR "Treat warnings as errors" OFF)
option(VERLETBOX_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(VERLETBOX_TESTS "Build the test suite" ON)
option(VERLETBOX_BENCHMARKS "Build the Google Benchmark micro-benchmarks" ON)
option(VERLETBOX_FUZZ "Build the libFuzzer harnesses (clang; ASan + UBSan; toml++ from its headers)" OFF)

find_package(tomlplusplus 3 REQUIRED)
find_package(CLI11 2 REQUIRED)
find_package(fmt 9 REQUIRED)
find_package(ZLIB REQUIRED)
find_package(box2d 2.4 REQUIRED)
find_package(PkgConfig REQUIRED)
find_package(Threads REQUIRED)
pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)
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
else()
  add_library(verletbox_toml INTERFACE)
  target_link_libraries(verletbox_toml INTERFACE tomlplusplus::tomlplusplus)
endif()
if(VERLETBOX_SANITIZE)
  target_compile_options(verletbox_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(verletbox_flags INTERFACE -fsanitize=address,undefined)
endif()

add_library(verletbox_lib STATIC
  src/scene/advisories.cpp
  src/io/atomic_file.cpp
  src/report/bench.cpp
  src/box2d/box2d_reference.cpp
  src/report/collision_sweep.cpp
  src/report/compare.cpp
  src/core/contact.cpp
  src/exact/exact.cpp
  src/core/forces.cpp
  src/render/frame_draw.cpp
  src/io/frame_output.cpp
  src/render/gl_osmesa.cpp
  src/core/grid.cpp
  src/diff/image_diff.cpp
  src/core/integrators.cpp
  src/io/output_paths.cpp
  src/core/pendulum.cpp
  src/io/png_io.cpp
  src/io/png_stb_default.cpp
  src/io/process.cpp
  src/analysis/reference_problems.cpp
  src/core/relax.cpp
  src/report/report.cpp
  src/report/report_files.cpp
  src/report/report_stamp.cpp
  src/render/render_gl.cpp
  src/scene/scene_fields.cpp
  src/scene/scene_load.cpp
  src/scene/scene_text.cpp
  src/run/simulation.cpp
  src/analysis/stability.cpp
  src/core/thread_pool.cpp
  src/analysis/work_precision.cpp
  src/core/solver.cpp
  src/core/world.cpp
)
target_include_directories(verletbox_lib PUBLIC include src/core src/scene src/io src/diff src/render src/box2d src/run src/analysis src/exact src/report)
target_link_libraries(verletbox_lib PUBLIC verletbox_toml fmt::fmt
                                     PRIVATE verletbox_flags PkgConfig::OSMESA ZLIB::ZLIB stb_headers Threads::Threads box2d::box2d)

# The report stamps the flags it was built with and the commit of this source tree.
string(TOUPPER "${CMAKE_BUILD_TYPE}" VERLETBOX_BUILD_TYPE_UPPER)
set(VERLETBOX_STAMP_FLAGS "${CMAKE_BUILD_TYPE}: ${CMAKE_CXX_FLAGS} ${CMAKE_CXX_FLAGS_${VERLETBOX_BUILD_TYPE_UPPER}} -ffp-contract=off")
if(VERLETBOX_SANITIZE)
  string(APPEND VERLETBOX_STAMP_FLAGS " -fsanitize=address,undefined")
endif()
set_source_files_properties(src/report/report_stamp.cpp PROPERTIES COMPILE_DEFINITIONS
  "VERLETBOX_CXX_FLAGS=\"${VERLETBOX_STAMP_FLAGS}\";VERLETBOX_SOURCE_DIR=\"${PROJECT_SOURCE_DIR}\"")

add_executable(verletbox src/app/main.cpp)
target_link_libraries(verletbox PRIVATE verletbox_lib CLI11::CLI11 verletbox_flags)

if(VERLETBOX_BENCHMARKS)
  find_package(benchmark REQUIRED)
  add_executable(micro_benchmarks bench/micro_benchmarks.cpp)
  target_link_libraries(micro_benchmarks PRIVATE verletbox_lib verletbox_flags benchmark::benchmark)
  target_compile_definitions(micro_benchmarks PRIVATE VERLETBOX_SCENES_DIR="${PROJECT_SOURCE_DIR}/scenes")
endif()

if(VERLETBOX_FUZZ)
  foreach(name fuzz_scene fuzz_png)
    add_executable(${name} fuzz/${name}.cpp)
    target_link_libraries(${name} PRIVATE verletbox_lib verletbox_flags)
    target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  endforeach()
endif()

if(VERLETBOX_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
