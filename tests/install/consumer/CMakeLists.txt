# SPDX-License-Identifier: MIT
# A project outside Relief's tree that uses an installed Relief (tests/install/run_install_test.sh).
cmake_minimum_required(VERSION 3.25)
project(relief_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(Relief 0.1 REQUIRED)
add_executable(make_normal_map make_normal_map.cpp)
target_link_libraries(make_normal_map PRIVATE Relief::maps)
