# The examples, built against an installed qshape as a user would build them:
#   cmake -S examples -B build-examples -DCMAKE_PREFIX_PATH=/path/to/prefix
#   cmake --build build-examples -j2
# Every subdirectory with a main.cpp becomes one program named after the directory.
cmake_minimum_required(VERSION 3.22)
project(qshape_examples LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

find_package(qshape 0.1 REQUIRED)

file(GLOB _example_mains CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*/main.cpp)
foreach(_main IN LISTS _example_mains)
  get_filename_component(_dir ${_main} DIRECTORY)
  get_filename_component(_name ${_dir} NAME)
  add_executable(${_name} ${_main})
  target_link_libraries(${_name} PRIVATE qshape::filters qshape::solver)
endforeach()
