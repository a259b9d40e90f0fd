cmake_minimum_required(VERSION 3.22)
project(qshape VERSION 0.1.0 DESCRIPTION "Optimal Q-filter and disturbance-observer design" LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(BUILD_SHARED_LIBS "Build qshape libraries as shared objects" ON)
option(QSHAPE_BUILD_EXPERIMENTS "Build the qshape command line" ON)
option(QSHAPE_BUILD_TESTS "Build the Catch2 test suite" ON)
option(QSHAPE_BUILD_BENCH "Build the Google Benchmark binaries" ON)
option(QSHAPE_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(QSHAPE_BUILD_PYTHON "Build the Python module (pybind11) when Python 3 and pybind11 are found" ON)

list(APPEND CMAKE_MODULE_PATH ${CMAKE_CURRENT_SOURCE_DIR}/cmake)
include(GNUInstallDirs)
include(QshapeDependencies)
include(QshapeWarnings)
include(QshapePrecompiledHeaders)

if(QSHAPE_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Installed programs and libraries find qshape's libraries relative to themselves, so an installed
# prefix runs without LD_LIBRARY_PATH: $ORIGIN/<bin-to-lib> for bin/qshape, and $ORIGIN for the
# libraries, because a RUNPATH is not transitive (libqshape_filters must find libqshape_solver
# itself, whatever program loads it).
file(RELATIVE_PATH _qshape_bin_to_lib /${CMAKE_INSTALL_BINDIR} /${CMAKE_INSTALL_LIBDIR})
set(CMAKE_INSTALL_RPATH "$ORIGIN/${_qshape_bin_to_lib};$ORIGIN")

# Root of the shared test data (../shared beside the checkout); tests skip when it is absent.
set(QSHAPE_SHARED_DIR "${CMAKE_CURRENT_SOURCE_DIR}/../shared" CACHE PATH "Shared test data directory")

add_subdirectory(solver)
add_subdirectory(filters)
if(QSHAPE_BUILD_EXPERIMENTS)
  add_subdirectory(experiments)
endif()
if(QSHAPE_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
  add_subdirectory(fuzz)
endif()
if(QSHAPE_BUILD_BENCH)
  add_subdirectory(bench)
endif()
add_subdirectory(docs)
if(QSHAPE_BUILD_PYTHON)
  add_subdirectory(python)
endif()

# Exported package: find_package(qshape) gives qshape::solver and qshape::filters.
include(CMakePackageConfigHelpers)
set(QSHAPE_CMAKE_DIR ${CMAKE_INSTALL_LIBDIR}/cmake/qshape)
install(EXPORT qshapeTargets NAMESPACE qshape:: DESTINATION ${QSHAPE_CMAKE_DIR})
configure_package_config_file(cmake/qshapeConfig.cmake.in ${CMAKE_CURRENT_BINARY_DIR}/qshapeConfig.cmake
                              INSTALL_DESTINATION ${QSHAPE_CMAKE_DIR})
write_basic_package_version_file(${CMAKE_CURRENT_BINARY_DIR}/qshapeConfigVersion.cmake
                                 COMPATIBILITY SameMinorVersion)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/qshapeConfig.cmake ${CMAKE_CURRENT_BINARY_DIR}/qshapeConfigVersion.cmake
        DESTINATION ${QSHAPE_CMAKE_DIR})
