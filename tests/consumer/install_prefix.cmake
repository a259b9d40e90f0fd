# Script mode: installs the build tree QSHAPE_BINARY_DIR into a fresh PREFIX (the fixture the
# consumer and examples tests build against).
file(REMOVE_RECURSE ${PREFIX})
execute_process(COMMAND ${CMAKE_COMMAND} --install ${QSHAPE_BINARY_DIR} --prefix ${PREFIX}
                RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(NOT rc EQUAL 0)
  message(FATAL_ERROR "cmake --install into ${PREFIX} failed (${rc}):\n${out}\n${err}")
endif()
