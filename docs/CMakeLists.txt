# API reference: `cmake --build <build> --target docs` runs Doxygen over the PUBLIC headers
# (solver/include, filters/include) with the examples, into <build>/docs/html. Any Doxygen warning
# fails the target (WARN_AS_ERROR), and the ctest docs:api_reference runs it (label `docs`).
find_package(Doxygen)
find_program(QSHAPE_AWK awk)
if(NOT DOXYGEN_FOUND OR NOT QSHAPE_AWK)
  message(STATUS "Doxygen or awk not found: no `docs` target")
  return()
endif()

set(DOXYGEN_PROJECT_NAME qshape)
set(DOXYGEN_PROJECT_NUMBER ${PROJECT_VERSION})
set(DOXYGEN_PROJECT_BRIEF "${PROJECT_DESCRIPTION}")
set(DOXYGEN_OUTPUT_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR})
set(DOXYGEN_GENERATE_HTML YES)
set(DOXYGEN_GENERATE_LATEX NO)
set(DOXYGEN_FILE_PATTERNS *.hpp)
set(DOXYGEN_RECURSIVE YES)
# The headers are commented with plain // (read line by line in the code): the filter turns them
# into Doxygen comments on the fly (doxygen_filter.awk), and every declaration is listed, with a
# comment or without.
set(DOXYGEN_INPUT_FILTER "${QSHAPE_AWK} -f ${CMAKE_CURRENT_SOURCE_DIR}/doxygen_filter.awk")
set(DOXYGEN_EXTRACT_ALL YES)
set(DOXYGEN_SOURCE_BROWSER YES)
set(DOXYGEN_STRIP_FROM_PATH ${PROJECT_SOURCE_DIR}/solver/include ${PROJECT_SOURCE_DIR}/filters/include)
set(DOXYGEN_STRIP_FROM_INC_PATH ${DOXYGEN_STRIP_FROM_PATH})
set(DOXYGEN_EXAMPLE_PATH ${PROJECT_SOURCE_DIR}/examples)
set(DOXYGEN_EXAMPLE_RECURSIVE YES)
set(DOXYGEN_USE_MDFILE_AS_MAINPAGE ${CMAKE_CURRENT_SOURCE_DIR}/mainpage.md)
set(DOXYGEN_WARN_AS_ERROR FAIL_ON_WARNINGS)
set(DOXYGEN_QUIET YES)
doxygen_add_docs(docs ${CMAKE_CURRENT_SOURCE_DIR}/mainpage.md ${PROJECT_SOURCE_DIR}/solver/include
                 ${PROJECT_SOURCE_DIR}/filters/include
                 COMMENT "API reference (HTML) in ${CMAKE_CURRENT_BINARY_DIR}/html")

if(QSHAPE_BUILD_TESTS)
  # Builds the reference; fails on a Doxygen warning (WARN_AS_ERROR above makes Doxygen print
  # each as "error:" and fail; the regular expression catches either word all the same).
  add_test(NAME docs:api_reference
           COMMAND ${CMAKE_COMMAND} --build ${PROJECT_BINARY_DIR} --target docs)
  set_tests_properties(docs:api_reference PROPERTIES LABELS docs TIMEOUT 300
                       FAIL_REGULAR_EXPRESSION "warning:|error:")
endif()
