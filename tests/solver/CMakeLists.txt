qshape_add_test_suite(solver_tests LIBS qshape_solver)
# The structured-backend tests inspect engine internals (solver/src).
target_include_directories(solver_tests PRIVATE ${PROJECT_SOURCE_DIR}/solver/src)
