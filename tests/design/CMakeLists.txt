qshape_add_test_suite(design_tests LIBS qshape_filters)
# The bound-restoration test calls a filters internal (filters/src/qdesign/magnitude_touchup.hpp).
target_include_directories(design_tests PRIVATE ${PROJECT_SOURCE_DIR}/filters/src)
# The memory test measures the peak memory of the built `qshape` binary run as a child process.
add_dependencies(design_tests qshape)
target_compile_definitions(design_tests PRIVATE QSHAPE_CLI_BINARY="$<TARGET_FILE:qshape>")
