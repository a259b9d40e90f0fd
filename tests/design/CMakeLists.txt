qshape_add_test_suite(design_tests LIBS qshape_filters)
# The bound-restoration test calls a filters internal (filters/src/qdesign/magnitude_touchup.hpp).
target_include_directories(design_tests PRIVATE ${PROJECT_SOURCE_DIR}/filters/src)
