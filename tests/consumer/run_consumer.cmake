# Script mode: configure the consumer against the installed PREFIX (install_prefix.cmake), build
# it, run it and the installed `qshape`; any failure is fatal.
file(REMOVE_RECURSE ${WORK_DIR})
include(${CMAKE_CURRENT_LIST_DIR}/run_step.cmake)
run_step(${CMAKE_COMMAND} -S ${CONSUMER_SOURCE_DIR} -B ${WORK_DIR}/build
         -DCMAKE_PREFIX_PATH=${PREFIX} -DCMAKE_BUILD_TYPE=Release
         "-DCMAKE_CXX_FLAGS=${CONSUMER_FLAGS}" "-DCMAKE_EXE_LINKER_FLAGS=${CONSUMER_FLAGS}")
run_step(${CMAKE_COMMAND} --build ${WORK_DIR}/build)
# Everything runs without LD_LIBRARY_PATH: the installed RUNPATHs ($ORIGIN) must find the libraries.
set(_no_library_path ${CMAKE_COMMAND} -E env --unset=LD_LIBRARY_PATH)
if(EXISTS ${PREFIX}/bin/qshape)
  run_step(${_no_library_path} ${PREFIX}/bin/qshape version)
endif()
run_step(${_no_library_path} ${WORK_DIR}/build/consumer)
run_step(${_no_library_path} ${WORK_DIR}/build/filters_only_consumer)
