# A motion plugin of your own, built against an installed doodle (docs/plugins.md shows this file;
# tests/vocabulary/install_test.cpp builds it): cmake -S . -B build -DCMAKE_PREFIX_PATH=P
cmake_minimum_required(VERSION 3.16)
project(mymoves LANGUAGES CXX)

find_package(doodle 0.1 REQUIRED)  # P/lib/cmake/doodle: the target doodle::plugin

add_library(mymoves MODULE mymoves.cpp)
target_link_libraries(mymoves PRIVATE doodle::plugin)
# doodle looks for mymoves.so (no "lib"), and only doodle_plugin_entry needs to be seen.
set_target_properties(mymoves PROPERTIES PREFIX "" CXX_VISIBILITY_PRESET hidden)
