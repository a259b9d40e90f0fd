# Installs qshape into a scratch prefix and builds a small consumer project against it with
# find_package(qshape), as a user would.
set(_consumer_flags "")
if(QSHAPE_SANITIZE)
  set(_consumer_flags "-fsanitize=address,undefined")
endif()
add_test(NAME consumer:find_package_qshape
         COMMAND ${CMAKE_COMMAND}
                 -DQSHAPE_BINARY_DIR=${PROJECT_BINARY_DIR}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER_FLAGS=${_consumer_flags}
                 -DBUILD_TYPE=$<CONFIG>
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer:find_package_qshape PROPERTIES TIMEOUT 600)

# Loading qshape changes no process-wide state: a program that links qshape::solver and calls
# nothing sees the OpenBLAS thread count it would see without qshape.
add_executable(blas_threads_probe_plain blas_threads_probe.cpp)
target_link_libraries(blas_threads_probe_plain PRIVATE BLAS::BLAS ${CMAKE_DL_LIBS})
add_executable(blas_threads_probe_qshape blas_threads_probe.cpp)
target_compile_definitions(blas_threads_probe_qshape PRIVATE QSHAPE_PROBE_LINKS_SOLVER)
target_link_libraries(blas_threads_probe_qshape PRIVATE qshape_solver BLAS::BLAS ${CMAKE_DL_LIBS})
add_test(NAME consumer:loading_qshape_keeps_blas_threads
         COMMAND ${CMAKE_COMMAND} -DPLAIN_PROBE=$<TARGET_FILE:blas_threads_probe_plain>
                 -DQSHAPE_PROBE=$<TARGET_FILE:blas_threads_probe_qshape> -DTHREADS=2
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/compare_blas_threads.cmake)
set_tests_properties(consumer:loading_qshape_keeps_blas_threads PROPERTIES TIMEOUT 60
                     SKIP_REGULAR_EXPRESSION "skipped: ")
