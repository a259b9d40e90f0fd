# libFuzzer targets for every reader of user input, each run for a bounded time by a ctest
# (label "fuzz"; bench/run_fuzzers.sh runs them longer). They are built with clang, which the main
# build does not use: each source is compiled once into an object with coverage instrumentation
# and ASan/UBSan, and each fuzzer links the objects it needs. Code outside the readers comes from
# the project's own shared libraries (built by the main compiler, not instrumented).
#
# Not built when clang++ or libFuzzer (Debian libfuzzer-14-dev) is missing, nor in a sanitizer
# build (the fuzzers are sanitizer builds themselves; the asan-ubsan test preset leaves label
# "fuzz" out): the ctests then exit 77 (skipped).
find_program(QSHAPE_FUZZ_CXX NAMES clang++-14 clang++)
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
set(_fuzz_build OFF)
if(QSHAPE_FUZZ_CXX AND QSHAPE_LIBFUZZER_WORKS AND NOT QSHAPE_SANITIZE)
  set(_fuzz_build ON)
endif()

# One set of flags for every fuzz object, so that a source shared by two fuzzers compiles once.
# toml++ is compiled in (TOML_HEADER_ONLY) so that its parser is instrumented too, without its
# internal assertions, as in Debian's libtomlplusplus (built with NDEBUG; one of them fires on
# input the library then reports as a syntax error). Eigen's assertions stay on.
# sanitizer_ignorelist.txt leaves out a known undefined behaviour of toml++ 3.3 itself. Line tables
# are all the crash reports need (full debug info would cost a fifth more compile time).
set(_fuzz_sanitizers -fsanitize=address,undefined -fno-sanitize-recover=undefined)
set(_fuzz_flags -std=c++20 -O1 -gline-tables-only -fno-omit-frame-pointer ${_fuzz_sanitizers} -DTOML_HEADER_ONLY=1
    "-DTOML_ASSERT(expr)=static_assert(true)"
    -fsanitize-ignorelist=${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_ignorelist.txt
    -I${PROJECT_SOURCE_DIR}/solver/include -I${PROJECT_SOURCE_DIR}/solver/src
    -I${PROJECT_SOURCE_DIR}/filters/include -I${PROJECT_SOURCE_DIR}/experiments/src
    -I${PROJECT_BINARY_DIR}/experiments/generated)
get_target_property(_eigen_includes Eigen3::Eigen INTERFACE_INCLUDE_DIRECTORIES)
foreach(_dir ${_eigen_includes})
  list(APPEND _fuzz_flags -I${_dir})
endforeach()

file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/objects)

# The object of one source (relative to the project root), built once; its path in `out_var`.
function(qshape_fuzz_object source out_var)
  string(MAKE_C_IDENTIFIER ${source} _id)
  set(_object ${CMAKE_CURRENT_BINARY_DIR}/objects/${_id}.o)
  get_property(_known GLOBAL PROPERTY QSHAPE_FUZZ_OBJECTS)
  if(NOT _object IN_LIST _known)
    set_property(GLOBAL APPEND PROPERTY QSHAPE_FUZZ_OBJECTS ${_object})
    add_custom_command(
      OUTPUT ${_object}
      COMMAND ${QSHAPE_FUZZ_CXX} ${_fuzz_flags} -fsanitize=fuzzer-no-link -MD -MF ${_object}.d -c
              ${PROJECT_SOURCE_DIR}/${source} -o ${_object}
      DEPENDS ${PROJECT_SOURCE_DIR}/${source} ${CMAKE_CURRENT_SOURCE_DIR}/sanitizer_ignorelist.txt
      DEPFILE ${_object}.d
      COMMENT "Compiling ${source} for the fuzzers"
      COMMAND_EXPAND_LISTS VERBATIM)
  endif()
  set(${out_var} ${_object} PARENT_SCOPE)
endfunction()

# qshape_add_fuzzer(NAME SOURCES file... [LIBRARIES target...])
# builds fuzz/NAME_fuzzer.cpp with SOURCES (paths from the project root) into NAME_fuzzer, linked
# with the files of LIBRARIES (shared libraries of this project, or imported ones such as fmt),
# and registers the ctest fuzz:NAME: 20 s on a copy of fuzz/corpus/NAME (fuzz/run_fuzzer.sh).
function(qshape_add_fuzzer name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBRARIES" ${ARGN})
  set(_binary ${CMAKE_CURRENT_BINARY_DIR}/${name}_fuzzer)
  if(_fuzz_build)
    set(_objects)
    foreach(_source fuzz/${name}_fuzzer.cpp ${ARG_SOURCES})
      qshape_fuzz_object(${_source} _object)
      list(APPEND _objects ${_object})
    endforeach()
    set(_libraries)
    foreach(_library ${ARG_LIBRARIES})
      list(APPEND _libraries $<TARGET_FILE:${_library}> -Wl,-rpath,$<TARGET_FILE_DIR:${_library}>)
    endforeach()
    add_custom_command(
      OUTPUT ${_binary}
      COMMAND ${QSHAPE_FUZZ_CXX} -fsanitize=fuzzer ${_fuzz_sanitizers} ${_objects} ${_libraries}
              -o ${_binary}
      DEPENDS ${_objects} ${ARG_LIBRARIES}
      COMMENT "Linking the ${name} fuzzer"
      COMMAND_EXPAND_LISTS VERBATIM)
    add_custom_target(${name}_fuzzer ALL DEPENDS ${_binary})
  endif()
  add_test(NAME fuzz:${name}
           COMMAND ${CMAKE_CURRENT_SOURCE_DIR}/run_fuzzer.sh ${_binary}
                   ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name} ${CMAKE_CURRENT_BINARY_DIR}/${name}_run 20)
  # A fuzzer that was not built is a skipped check, in the summary of scripts/run-tests.sh (and
  # a failure with CI=true); the log is the one tests/CMakeLists.txt names.
  set_tests_properties(fuzz:${name} PROPERTIES SKIP_RETURN_CODE 77 LABELS fuzz TIMEOUT 120
                       ENVIRONMENT "QSHAPE_SKIP_LOG=${PROJECT_BINARY_DIR}/skipped_checks.log")
endfunction()

# The SDPA and CBF problem files (`qshape solve`).
file(GLOB _solver_io_sources CONFIGURE_DEPENDS RELATIVE ${PROJECT_SOURCE_DIR}
     ${PROJECT_SOURCE_DIR}/solver/src/io/*.cpp)
qshape_add_fuzzer(problem_files SOURCES ${_solver_io_sources} solver/src/problem.cpp)

# The FRF CSV of `qshape fit` (the rest of qshape_filters from its library).
qshape_add_fuzzer(frf_csv SOURCES filters/src/fit/frequency_data.cpp LIBRARIES qshape_filters)

if(QSHAPE_BUILD_EXPERIMENTS)
  # The run configs of `qshape run` (constraints.extra: the bounds' parser and validate_bound
  # from qshape_filters; the constraints fuzzer below instruments the parser).
  qshape_add_fuzzer(run_config SOURCES experiments/src/config/case_study_config.cpp
                    experiments/src/config/bound_table.cpp LIBRARIES qshape_filters)
  # The sweep files of `qshape sweep`, with the real base experiments' descriptors.
  qshape_add_fuzzer(
    sweep_file
    SOURCES experiments/src/sweep/sweep_spec.cpp experiments/src/sweep/sweep_points.cpp
            experiments/src/sweep/experiment_descriptors.cpp
            experiments/src/sweep/run_parameters.cpp experiments/src/sweep/bound_parameter.cpp
            experiments/src/config/case_study_config.cpp experiments/src/config/bound_table.cpp
    LIBRARIES fmt::fmt qshape_filters)
  # The frequency bounds of `qshape qfilter`: --constraint [KIND:]HZ:DB and the CSV of
  # --constraints, with the kinds' parser (filters/src/qdesign/frequency_bound_text.cpp).
  qshape_add_fuzzer(constraints SOURCES experiments/src/commands/constraint_input.cpp
            filters/src/qdesign/frequency_bound_text.cpp)
endif()
