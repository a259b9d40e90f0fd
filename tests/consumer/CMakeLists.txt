# Installs qshape into a scratch prefix (the fixture qshape_prefix) and builds against it with
# find_package(qshape), as a user would: a small consumer project, and every program of examples/.
set(_consumer_flags "")
if(QSHAPE_SANITIZE)
  set(_consumer_flags "-fsanitize=address,undefined")
endif()
set(_prefix ${CMAKE_CURRENT_BINARY_DIR}/prefix)
add_test(NAME consumer:install_prefix
         COMMAND ${CMAKE_COMMAND} -DQSHAPE_BINARY_DIR=${PROJECT_BINARY_DIR} -DPREFIX=${_prefix}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/install_prefix.cmake)
set_tests_properties(consumer:install_prefix PROPERTIES TIMEOUT 300 FIXTURES_SETUP qshape_prefix)
add_test(NAME consumer:find_package_qshape
         COMMAND ${CMAKE_COMMAND}
                 -DPREFIX=${_prefix}
                 -DCONSUMER_SOURCE_DIR=${CMAKE_CURRENT_SOURCE_DIR}/project
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/work
                 -DCONSUMER_FLAGS=${_consumer_flags}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_consumer.cmake)
set_tests_properties(consumer:find_package_qshape PROPERTIES TIMEOUT 600
                     FIXTURES_REQUIRED qshape_prefix)

# The examples: one sub-build with -j2, then each program is run and its output checked
# (run_examples.cmake). Label `examples`: left out of the sanitizer run.
add_executable(close_to close_to.cpp)
add_test(NAME examples:build_and_run
         COMMAND ${CMAKE_COMMAND}
                 -DPREFIX=${_prefix}
                 -DEXAMPLES_DIR=${PROJECT_SOURCE_DIR}/examples
                 -DWORK_DIR=${CMAKE_CURRENT_BINARY_DIR}/examples
                 -DSHARED_DIR=${QSHAPE_SHARED_DIR}
                 -DCLOSE_TO=$<TARGET_FILE:close_to>
                 -DCXX_COMPILER=${CMAKE_CXX_COMPILER}
                 "-DCOMPILER_LAUNCHER=${CMAKE_CXX_COMPILER_LAUNCHER}"
                 -DCONSUMER_FLAGS=${_consumer_flags}
                 -P ${CMAKE_CURRENT_SOURCE_DIR}/run_examples.cmake)
set_tests_properties(examples:build_and_run PROPERTIES TIMEOUT 900 LABELS examples
                     FIXTURES_REQUIRED qshape_prefix
                     ENVIRONMENT "QSHAPE_SKIP_LOG=${QSHAPE_SKIP_LOG_FILE}")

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
