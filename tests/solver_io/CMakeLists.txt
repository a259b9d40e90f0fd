qshape_add_test_suite(solver_io_tests LIBS qshape_solver qshape_experiments)
# The command-line tests also run the built `qshape` binary (exit codes through main()).
add_dependencies(solver_io_tests qshape)
target_compile_definitions(solver_io_tests PRIVATE QSHAPE_CLI_BINARY="$<TARGET_FILE:qshape>")

# SDPLIB acceptance: one ctest per row of optimal.csv, label "sdplib" (slow; select with
# `ctest -L sdplib`, leave out with `-LE sdplib`). Each runs the hidden Catch test [.sdplib] for
# one problem. Without ../shared the visible test "SDPLIB data" skips with a message.
set(_sdplib_csv ${QSHAPE_SHARED_DIR}/sdplib/optimal.csv)
if(EXISTS ${_sdplib_csv})
  file(STRINGS ${_sdplib_csv} _sdplib_rows)
  list(REMOVE_AT _sdplib_rows 0)
  foreach(_row IN LISTS _sdplib_rows)
    string(REPLACE "," ";" _fields "${_row}")
    list(GET _fields 0 _problem)
    add_test(NAME sdplib:${_problem} COMMAND solver_io_tests "[.sdplib]")
    set_tests_properties(sdplib:${_problem} PROPERTIES LABELS "sdplib;slow" TIMEOUT 900
                         ENVIRONMENT "QSHAPE_SDPLIB_PROBLEM=${_problem}" SKIP_RETURN_CODE 77)
  endforeach()
endif()

# The readers' fuzzer (fuzz:problem_files) is built and registered by fuzz/CMakeLists.txt.

# Every test added above with add_test (the SDPLIB rows) writes its skipped checks
# to the summary as well (the discovered ones get this from qshape_add_test_suite).
get_directory_property(_solver_io_tests TESTS)
set_property(TEST ${_solver_io_tests} APPEND PROPERTY ENVIRONMENT
             "QSHAPE_SKIP_LOG=${QSHAPE_SKIP_LOG_FILE}")
