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

# Fuzzing the readers: a libFuzzer binary built with clang (the readers' sources compiled into
# it with coverage instrumentation and ASan/UBSan), run for a bounded time by a ctest. Skipped
# (exit 77) when clang++ or libFuzzer (Debian libfuzzer-14-dev) is missing.
find_program(QSHAPE_FUZZ_CXX NAMES clang++-14 clang++)
set(_fuzzer ${CMAKE_CURRENT_BINARY_DIR}/problem_file_fuzzer)
if(QSHAPE_FUZZ_CXX AND NOT DEFINED QSHAPE_LIBFUZZER_WORKS)
  set(_probe ${CMAKE_CURRENT_BINARY_DIR}/libfuzzer_probe.cpp)
  file(WRITE ${_probe} "#include <cstddef>\n#include <cstdint>\nextern \"C\" int LLVMFuzzerTestOneInput(const std::uint8_t*, std::size_t) { return 0; }\n")
  execute_process(COMMAND ${QSHAPE_FUZZ_CXX} -fsanitize=fuzzer ${_probe} -o ${_probe}.bin
                  RESULT_VARIABLE _probe_result OUTPUT_QUIET ERROR_QUIET)
  if(_probe_result EQUAL 0)
    set(QSHAPE_LIBFUZZER_WORKS ON CACHE INTERNAL "clang++ can link libFuzzer")
  else()
    set(QSHAPE_LIBFUZZER_WORKS OFF CACHE INTERNAL "clang++ can link libFuzzer")
  endif()
endif()
if(QSHAPE_FUZZ_CXX AND QSHAPE_LIBFUZZER_WORKS)
  file(GLOB _fuzz_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/solver/src/io/*.cpp
       ${PROJECT_SOURCE_DIR}/solver/src/io/*.hpp)
  set(_fuzz_cpp ${PROJECT_SOURCE_DIR}/fuzz/problem_file_fuzzer.cpp)
  list(FILTER _fuzz_sources INCLUDE REGEX "\\.cpp$")
  add_custom_command(
    OUTPUT ${_fuzzer}
    COMMAND ${QSHAPE_FUZZ_CXX} -std=c++20 -O1 -g -fsanitize=fuzzer,address,undefined
            -fno-sanitize-recover=undefined -I${PROJECT_SOURCE_DIR}/solver/include
            -I${PROJECT_SOURCE_DIR}/solver/src
            "-I$<JOIN:$<TARGET_PROPERTY:Eigen3::Eigen,INTERFACE_INCLUDE_DIRECTORIES>,;-I>"
            ${_fuzz_cpp} ${_fuzz_sources} ${PROJECT_SOURCE_DIR}/solver/src/problem.cpp -o ${_fuzzer}
    DEPENDS ${_fuzz_cpp} ${_fuzz_sources} ${PROJECT_SOURCE_DIR}/solver/src/problem.cpp
    COMMENT "Building the problem-file fuzzer with ${QSHAPE_FUZZ_CXX}"
    COMMAND_EXPAND_LISTS VERBATIM)
  add_custom_target(solver_io_fuzzer ALL DEPENDS ${_fuzzer})
  add_dependencies(solver_io_tests solver_io_fuzzer)
endif()
add_test(NAME solver_io_fuzz:problem_file_readers
         COMMAND ${PROJECT_SOURCE_DIR}/fuzz/run_fuzzer.sh ${_fuzzer} ${PROJECT_SOURCE_DIR}/fuzz/corpus
                 ${CMAKE_CURRENT_BINARY_DIR}/fuzz_run 20)
set_tests_properties(solver_io_fuzz:problem_file_readers PROPERTIES SKIP_RETURN_CODE 77
                     LABELS fuzz TIMEOUT 120)

# Every test added above with add_test (the SDPLIB rows, the fuzzer run) writes its skipped checks
# to the summary as well (the discovered ones get this from qshape_add_test_suite).
get_directory_property(_solver_io_tests TESTS)
set_property(TEST ${_solver_io_tests} APPEND PROPERTY ENVIRONMENT
             "QSHAPE_SKIP_LOG=${QSHAPE_SKIP_LOG_FILE}")
