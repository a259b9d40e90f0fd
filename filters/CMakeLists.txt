# qshape_filters: the discrete-time systems, filters, DOB/DDOB, Q design, model fitting. Uses the solver.
file(GLOB_RECURSE QSHAPE_FILTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(qshape_filters ${QSHAPE_FILTERS_SOURCES})
add_library(qshape::filters ALIAS qshape_filters)
set_target_properties(qshape_filters PROPERTIES EXPORT_NAME filters OUTPUT_NAME qshape_filters
                                               VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(qshape_filters
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${QSHAPE_LAPACK_C_HEADER_DIR})
# LAPACK: the QZ of the H-infinity level-set pencil (src/systems/generalized_eigen.cpp).
target_link_libraries(qshape_filters PUBLIC qshape_solver Eigen3::Eigen PRIVATE Ceres::ceres fmt::fmt nlohmann_json::nlohmann_json PkgConfig::FFTW3 LAPACK::LAPACK)
qshape_set_warnings(qshape_filters)
qshape_precompile_headers(qshape_filters)
install(TARGETS qshape_filters EXPORT qshapeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
# Run-time data (plants/ieej_benchmark.hpp): the source tree for build-tree use, the install
# location otherwise; QSHAPE_DATA_DIR overrides both. Set on the one source that reads it.
set_property(SOURCE src/plants/ieej_benchmark.cpp APPEND PROPERTY COMPILE_DEFINITIONS
  QSHAPE_FILTERS_SOURCE_DATA_DIR="${CMAKE_CURRENT_SOURCE_DIR}/data"
  QSHAPE_FILTERS_INSTALL_DATA_DIR="${CMAKE_INSTALL_FULL_DATADIR}/qshape")
install(FILES data/ieej_hdd_benchmark.json data/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/qshape)
