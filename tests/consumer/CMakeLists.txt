# A tiny project that uses an installed bioloco as a plugin through find_package.
cmake_minimum_required(VERSION 3.20)
project(bioloco_consumer LANGUAGES C CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(bioloco REQUIRED)
add_executable(bioloco_consumer main.cpp)
target_link_libraries(bioloco_consumer PRIVATE bioloco::bioloco)
