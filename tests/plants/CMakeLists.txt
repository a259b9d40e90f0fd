qshape_add_test_suite(plants_tests LIBS qshape_filters EXCLUDE fit_global_test.cpp)
# The 200-model multi-start fit test takes about a minute in Release: out of the sanitizer run.
qshape_add_test_suite(plants_fit_global_tests LIBS qshape_filters
                      SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/fit_global_test.cpp LABELS slow)
