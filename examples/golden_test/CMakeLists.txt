# A project of a user's own that takes verletbox from its installed package and keeps a golden
# image of one of its scenes under GoogleTest. CI builds it against a fresh install:
#     cmake --install build/release --prefix /tmp/vbx
#     cmake -S examples/golden_test -B /tmp/golden_build -DCMAKE_PREFIX_PATH=/tmp/vbx
#     cmake --build /tmp/golden_build && ctest --test-dir /tmp/golden_build
cmake_minimum_required(VERSION 3.25)
project(verletbox_golden_example LANGUAGES CXX)

find_package(verletbox 0.2 REQUIRED)
find_package(GTest REQUIRED)
include(GoogleTest)

add_executable(golden_test golden_test.cpp)
target_compile_features(golden_test PRIVATE cxx_std_20)
target_link_libraries(golden_test PRIVATE verletbox::scene verletbox::render verletbox::diff verletbox::io
                                          GTest::gtest_main)
target_compile_definitions(golden_test PRIVATE GOLDEN_DIR="${CMAKE_CURRENT_SOURCE_DIR}"
                                               ACTUAL_DIR="${CMAKE_CURRENT_BINARY_DIR}/actual")
enable_testing()
gtest_discover_tests(golden_test)
