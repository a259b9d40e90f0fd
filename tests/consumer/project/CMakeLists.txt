cmake_minimum_required(VERSION 3.22)
project(qshape_consumer LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
find_package(qshape 0.1 REQUIRED)
add_executable(consumer main.cpp)
target_link_libraries(consumer PRIVATE qshape::solver qshape::filters)
# A program that names only the filters library: qshape::solver comes in through it, and its
# shared object must be found at run time by libqshape_filters itself.
add_executable(filters_only_consumer filters_only.cpp)
target_link_libraries(filters_only_consumer PRIVATE qshape::filters)
