# verletbox against Box2D v3, side by side (docs/performance.md "Against Box2D v3"). Not part of
# the default build: it needs a Box2D 3 build and the installed verletbox package, e.g.
#   cmake -S bench/box2d_v3 -B build/box2d_v3 -DCMAKE_BUILD_TYPE=Release \
#         -DCMAKE_PREFIX_PATH="/tmp/box2d-v3/prefix;/tmp/verletbox-prefix"
cmake_minimum_required(VERSION 3.25)
project(verletbox_box2d_v3_bench LANGUAGES C CXX)

find_package(box2d 3 REQUIRED CONFIG)
find_package(verletbox 0.2 REQUIRED CONFIG)

add_executable(box2d_v3_bench box2d_v3_bench.cpp)
target_compile_features(box2d_v3_bench PRIVATE cxx_std_20)
target_link_libraries(box2d_v3_bench PRIVATE verletbox::scene verletbox::core box2d::box2d)
