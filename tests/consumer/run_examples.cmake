# Script mode: builds examples/ against the installed PREFIX (install_prefix.cmake) in one
# sub-build (-j2), runs every example (each subdirectory with a main.cpp) and checks its output:
#   - every example exits 0 and prints a line "status: optimal";
#   - qfilter_custom_bounds: its gamma equals that of the installed `qshape qfilter --json` with
#     the same arguments, to 1e-12 relative;
#   - loop_shaping: the figure it writes exists and is not empty;
#   - sdpa_file: SDPLIB truss1 (SHARED_DIR/sdplib) reaches the published optimum (optimal.csv)
#     to 1e-6 relative; without the data the example is not run (a skipped check, failed in CI).
# Inputs: PREFIX, EXAMPLES_DIR, WORK_DIR, SHARED_DIR, CLOSE_TO (tests/consumer/close_to.cpp),
# CXX_COMPILER, COMPILER_LAUNCHER (may be empty), CONSUMER_FLAGS (sanitizer flags or empty).
file(REMOVE_RECURSE ${WORK_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)
function(require_close what value reference tolerance)
  execute_process(COMMAND ${CLOSE_TO} ${value} ${reference} ${tolerance} RESULT_VARIABLE rc
                  OUTPUT_VARIABLE out ERROR_VARIABLE err)
  if(NOT rc EQUAL 0)
    message(FATAL_ERROR "${what}: ${out}${err}")
  endif()
  message(STATUS "${what}: ${out}")
endfunction()

set(_launcher "")
if(COMPILER_LAUNCHER)
  set(_launcher "-DCMAKE_CXX_COMPILER_LAUNCHER=${COMPILER_LAUNCHER}")
endif()
run_step(${CMAKE_COMMAND} -S ${EXAMPLES_DIR} -B ${WORK_DIR}/build -DCMAKE_PREFIX_PATH=${PREFIX}
         -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_COMPILER=${CXX_COMPILER} ${_launcher}
         "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}")
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build --parallel 2)

# The SDPLIB problem and its published optimum.
set(_sdplib ${SHARED_DIR}/sdplib)
set(_sdpa_args "")
if(EXISTS ${_sdplib}/truss1.dat-s AND EXISTS ${_sdplib}/optimal.csv)
  file(STRINGS ${_sdplib}/optimal.csv _row REGEX "^truss1,")
  string(REGEX REPLACE "^truss1,[^,]*,[^,]*,([^,]*),.*$" "\\1" _truss1_optimum "${_row}")
  set(_sdpa_args ${_sdplib}/truss1.dat-s)
else()
  set(_reason "SDPLIB truss1 and optimal.csv not found under ${_sdplib}")
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "missing reference: ${_reason} (CI=true: a check that cannot run fails)")
  endif()
  message(WARNING "skipped check: sdpa_file example, ${_reason}")
  if(DEFINED ENV{QSHAPE_SKIP_LOG} AND NOT "$ENV{QSHAPE_SKIP_LOG}" STREQUAL "")
    file(APPEND "$ENV{QSHAPE_SKIP_LOG}" "examples:build_and_run\t${_reason}\n")
  endif()
endif()

# Every example runs without LD_LIBRARY_PATH (the installed RUNPATHs find the libraries), in a
# directory of its own.
file(GLOB _mains ${EXAMPLES_DIR}/*/main.cpp)
list(LENGTH _mains _count)
if(_count LESS 4)
  message(FATAL_ERROR "expected at least 4 examples under ${EXAMPLES_DIR}, found ${_count}")
endif()
foreach(_main IN LISTS _mains)
  get_filename_component(_dir ${_main} DIRECTORY)
  get_filename_component(_name ${_dir} NAME)
  set(_args "")
  if(_name STREQUAL "loop_shaping")
    set(_figure ${WORK_DIR}/run/${_name}/loop_shaping.svg)
    set(_args ${_dir}/plant_frf.csv ${_figure})
  elseif(_name STREQUAL "sdpa_file")
    if(NOT _sdpa_args)
      continue()
    endif()
    set(_args ${_sdpa_args})
  endif()
  file(MAKE_DIRECTORY ${WORK_DIR}/run/${_name})
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH
                          ${WORK_DIR}/build/${_name} ${_args}
                  WORKING_DIRECTORY ${WORK_DIR}/run/${_name} TIMEOUT 300
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err)
  message(STATUS "${_name} ${_args}:\n${_out}")
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "example ${_name} failed (${_rc}):\n${_out}\n${_err}")
  endif()
  if(NOT _out MATCHES "(^|\n)status: optimal[ \n(]")
    message(FATAL_ERROR "example ${_name} did not print 'status: optimal':\n${_out}")
  endif()

  if(_name STREQUAL "qfilter_custom_bounds")
    string(REGEX MATCH "(^|\n)gamma: ([^\n]+)" _ "${_out}")
    set(_gamma "${CMAKE_MATCH_2}")
    execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH ${PREFIX}/bin/qshape
                            qfilter --fs 26400 --f0 1000 --bw 400 --m 2 --nk 16
                            --constraint 0:-50 --constraint 13200:-50 --constraint 3000:-60
                            --constraint 11000:-50 --constraint 12000:-50 --constraint 12700:-50
                            --json
                    TIMEOUT 300 RESULT_VARIABLE _rc OUTPUT_VARIABLE _json ERROR_VARIABLE _err)
    if(NOT _rc EQUAL 0)
      message(FATAL_ERROR "qshape qfilter failed (${_rc}):\n${_json}\n${_err}")
    endif()
    string(JSON _cli_status GET "${_json}" status)
    string(JSON _cli_gamma GET "${_json}" gamma)
    if(NOT _cli_status STREQUAL "optimal")
      message(FATAL_ERROR "qshape qfilter: status ${_cli_status}:\n${_json}")
    endif()
    require_close("qfilter_custom_bounds gamma vs qshape qfilter --json" "${_gamma}"
                  "${_cli_gamma}" 1e-12)
  elseif(_name STREQUAL "loop_shaping")
    file(SIZE ${_figure} _size)  # fails when the file does not exist
    if(_size EQUAL 0)
      message(FATAL_ERROR "loop_shaping wrote an empty figure ${_figure}")
    endif()
  elseif(_name STREQUAL "sdpa_file")
    string(REGEX MATCH "(^|\n)objective: ([^\n]+)" _ "${_out}")
    require_close("sdpa_file truss1 objective vs SDPLIB" "${CMAKE_MATCH_2}" "${_truss1_optimum}"
                  1e-6)
  endif()
endforeach()
