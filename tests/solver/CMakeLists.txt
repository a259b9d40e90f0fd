qshape_add_test_suite(solver_tests LIBS qshape_solver)
# The Solver object's sweep test re-solves reduced Q-filter problems from the filters builders.
target_link_libraries(solver_tests PRIVATE qshape_filters)
# The structured-backend tests inspect engine internals (solver/src).
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
# The builder tests run CSDP on the SDPA export through the design tests' helper (it depends on
# qshape_solver only).
target_sources(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/design/qfilter_csdp_support.cpp)
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/tests/design)
