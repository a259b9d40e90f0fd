# qshape_filters: the discrete-time systems, filters, DOB/DDOB, Q design, model fitting. Uses the solver.
file(GLOB_RECURSE QSHAPE_FILTERS_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# Ceres, for the model fit's least squares, sits in a module loaded on first use when the library is
# shared (src/fit/least_squares_module.hpp): programs that never fit a model do not load it.
file(GLOB QSHAPE_CERES_MODULE_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/fit/ceres_module/*.cpp)
if(BUILD_SHARED_LIBS)
  list(REMOVE_ITEM QSHAPE_FILTERS_SOURCES ${QSHAPE_CERES_MODULE_SOURCES})
endif()
add_library(qshape_filters ${QSHAPE_FILTERS_SOURCES})
add_library(qshape::filters ALIAS qshape_filters)
set_target_properties(qshape_filters PROPERTIES EXPORT_NAME filters OUTPUT_NAME qshape_filters
                                               VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(qshape_filters
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${QSHAPE_LAPACK_C_HEADER_DIR})
# LAPACK: the QZ of the H-infinity level-set pencil (src/systems/generalized_eigen.cpp).
target_link_libraries(qshape_filters PUBLIC qshape_solver Eigen3::Eigen PRIVATE fmt::fmt nlohmann_json::nlohmann_json PkgConfig::FFTW3 LAPACK::LAPACK ${CMAKE_DL_LIBS})
qshape_set_warnings(qshape_filters)
if(BUILD_SHARED_LIBS)
  # Needs no symbol of qshape_filters (the residual comes as a callback), so it neither links the
  # library nor forms a cycle with it: it is built before, and beside, libqshape_filters.
  add_library(qshape_fit_ceres MODULE ${QSHAPE_CERES_MODULE_SOURCES})
  target_include_directories(qshape_fit_ceres PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src
    $<TARGET_PROPERTY:qshape_filters,INTERFACE_INCLUDE_DIRECTORIES>)
  target_link_libraries(qshape_fit_ceres PRIVATE Ceres::ceres Eigen3::Eigen)
  set_target_properties(qshape_fit_ceres PROPERTIES
    LIBRARY_OUTPUT_DIRECTORY $<TARGET_FILE_DIR:qshape_filters> CXX_VISIBILITY_PRESET hidden
    VISIBILITY_INLINES_HIDDEN ON)
  qshape_set_warnings(qshape_fit_ceres)
  add_dependencies(qshape_filters qshape_fit_ceres)
  target_compile_definitions(qshape_filters PRIVATE
    QSHAPE_LEAST_SQUARES_MODULE_FILE="$<TARGET_FILE_NAME:qshape_fit_ceres>")
  install(TARGETS qshape_fit_ceres LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR})
else()
  target_link_libraries(qshape_filters PRIVATE Ceres::ceres)
  target_compile_definitions(qshape_filters PRIVATE QSHAPE_LEAST_SQUARES_MODULE_BUILTIN)
endif()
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
