# Catch2 v2 suites, one executable per area, each test case registered with ctest.
include(Catch)

add_library(qshape_catch_main STATIC support/catch_main.cpp support/skip.cpp)
target_link_libraries(qshape_catch_main PUBLIC Catch2::Catch2 PRIVATE qshape_solver)
target_include_directories(qshape_catch_main PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/support)
target_compile_definitions(qshape_catch_main PUBLIC
  QSHAPE_SHARED_DIR="${QSHAPE_SHARED_DIR}"
  QSHAPE_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
  QSHAPE_REFERENCE_DIR="${CMAKE_CURRENT_SOURCE_DIR}/reference")

# Checks that could not run (tests/support/skip.hpp) are listed in this file, one line each;
# scripts/run-tests.sh empties it before ctest and prints the summary after. A test process whose
# test cases were all skipped exits with 77, which ctest reports as "Skipped".
set(QSHAPE_SKIP_LOG_FILE ${PROJECT_BINARY_DIR}/skipped_checks.log)
set(QSHAPE_SKIP_PROPERTIES SKIP_RETURN_CODE 77 ENVIRONMENT "QSHAPE_SKIP_LOG=${QSHAPE_SKIP_LOG_FILE}")

# qshape_add_test_suite(NAME LIBS lib... [SOURCES file...] [EXCLUDE file...] [LABELS label...])
# builds SOURCES, or every .cpp in the calling directory but EXCLUDE, into one Catch2 executable
# and registers each test case with ctest. LABELS "slow" keeps a suite out of the sanitizer run.
function(qshape_add_test_suite name)
  cmake_parse_arguments(ARG "" "" "LIBS;SOURCES;EXCLUDE;LABELS" ${ARGN})
  if(ARG_SOURCES)
    set(_sources ${ARG_SOURCES})
  else()
    file(GLOB _sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
    foreach(_excluded ${ARG_EXCLUDE})
      list(REMOVE_ITEM _sources ${CMAKE_CURRENT_SOURCE_DIR}/${_excluded})
    endforeach()
  endif()
  add_executable(${name} ${_sources})
  target_link_libraries(${name} PRIVATE qshape_catch_main ${ARG_LIBS})
  qshape_set_warnings(${name})
  qshape_precompile_headers(${name} <catch2/catch.hpp>)
  set(_properties PROPERTIES ${QSHAPE_SKIP_PROPERTIES})
  if(ARG_LABELS)
    list(APPEND _properties LABELS "${ARG_LABELS}")
  endif()
  catch_discover_tests(${name} TEST_PREFIX "${name}:" DISCOVERY_TIMEOUT 120 ${_properties})
endfunction()

foreach(area solver solver_io filters design plants experiments sweep consumer)
  if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/${area}/CMakeLists.txt)
    add_subdirectory(${area})
  endif()
endforeach()
