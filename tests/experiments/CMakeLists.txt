qshape_add_test_suite(experiments_tests LIBS qshape_experiments)
# bad_input_cli_test.cpp runs the built `qshape` binary (exit codes through main()).
add_dependencies(experiments_tests qshape)
target_compile_definitions(experiments_tests PRIVATE QSHAPE_CLI_PATH="$<TARGET_FILE:qshape>")
