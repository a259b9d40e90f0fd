# Script mode: runs the two BLAS probes (with and without libqshape_solver) under the same
# OPENBLAS_NUM_THREADS and requires the same thread count; skipped without OpenBLAS (failed in CI).
foreach(_probe PLAIN QSHAPE)
  execute_process(COMMAND ${CMAKE_COMMAND} -E env --unset=QSHAPE_BLAS_THREADS
                          OPENBLAS_NUM_THREADS=${THREADS} ${${_probe}_PROBE}
                  RESULT_VARIABLE _rc OUTPUT_VARIABLE _out ERROR_VARIABLE _err
                  OUTPUT_STRIP_TRAILING_WHITESPACE)
  if(NOT _rc EQUAL 0)
    message(FATAL_ERROR "${${_probe}_PROBE} failed (${_rc}): ${_err}")
  endif()
  set(_${_probe} "${_out}")
endforeach()
message(STATUS "OpenBLAS threads per call: ${_PLAIN} without qshape, ${_QSHAPE} with libqshape_solver loaded")
if(_PLAIN STREQUAL "not-openblas")
  if("$ENV{CI}" STREQUAL "true")
    message(FATAL_ERROR "the BLAS is not OpenBLAS: CI installs libopenblas-pthread-dev")
  endif()
  # CTest marks the test skipped on this line (SKIP_REGULAR_EXPRESSION in CMakeLists.txt).
  message(STATUS "skipped: the BLAS is not OpenBLAS (no thread setting to compare)")
  return()
endif()
if(NOT _PLAIN STREQUAL _QSHAPE)
  message(FATAL_ERROR "loading libqshape_solver changed OpenBLAS's threads per call from "
                      "${_PLAIN} to ${_QSHAPE}")
endif()
