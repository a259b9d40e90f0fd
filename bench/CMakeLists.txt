# Google Benchmark binaries: one per .cpp file directly in this directory, JSON output via
# --benchmark_out. Shared helpers live in support/ (a static library, never a benchmark binary).
find_package(CLI11 CONFIG REQUIRED)  # also found by QshapeDependencies when experiments are built

add_library(qshape_bench_support STATIC support/process_timer.cpp support/external_sdp_solver.cpp
                                       support/sdplib_table.cpp
                                       support/blas_context.cpp support/allocator_context.cpp
                                       support/benchmark_start.cpp)
target_include_directories(qshape_bench_support PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(qshape_bench_support PRIVATE qshape_solver benchmark::benchmark
                                                   nlohmann_json::nlohmann_json)
qshape_set_warnings(qshape_bench_support)
# Children are timed through this launcher, so that their peak memory does not include the
# benchmark's own (support/rusage_launcher.cpp).
add_executable(qshape_rusage_launcher support/rusage_launcher.cpp)
qshape_set_warnings(qshape_rusage_launcher)
add_dependencies(qshape_bench_support qshape_rusage_launcher)
target_compile_definitions(qshape_bench_support
  PRIVATE QSHAPE_RUSAGE_LAUNCHER="$<TARGET_FILE:qshape_rusage_launcher>")

file(GLOB _bench_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp)
# The sweep throughput bench drives the sweep runner of the command line's library.
if(NOT TARGET qshape_experiments)
  list(REMOVE_ITEM _bench_sources ${CMAKE_CURRENT_SOURCE_DIR}/sweep_throughput_bench.cpp)
endif()
foreach(_src ${_bench_sources})
  get_filename_component(_name ${_src} NAME_WE)
  add_executable(${_name} ${_src})
  target_link_libraries(${_name} PRIVATE qshape_bench_support qshape_filters qshape_solver
                                         benchmark::benchmark CLI11::CLI11 fmt::fmt
                                         nlohmann_json::nlohmann_json)
  target_compile_definitions(${_name} PRIVATE QSHAPE_SHARED_DIR="${QSHAPE_SHARED_DIR}")
  qshape_set_warnings(${_name})
endforeach()
if(TARGET sweep_throughput_bench)
  target_link_libraries(sweep_throughput_bench PRIVATE qshape_experiments)
endif()
# The iteration-floor bench times the engine's own kernels (solver/src), as the solver tests do.
if(TARGET iteration_floor_bench)
  target_include_directories(iteration_floor_bench PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
endif()
# The fit bench reads the random model set of the plants tests with their reader.
if(TARGET fit_bench)
  target_include_directories(fit_bench PRIVATE ${PROJECT_SOURCE_DIR}/tests/plants)
  target_compile_definitions(fit_bench PRIVATE
    QSHAPE_FIT_MODELS="${PROJECT_SOURCE_DIR}/tests/reference/plants/fit_models/fit_models.txt")
endif()
