# qshape_solver: the conic interior-point engine. Depends on nothing else in qshape.
file(GLOB_RECURSE QSHAPE_SOLVER_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(qshape_solver ${QSHAPE_SOLVER_SOURCES})
add_library(qshape::solver ALIAS qshape_solver)
set_target_properties(qshape_solver PROPERTIES EXPORT_NAME solver OUTPUT_NAME qshape_solver
                                               VERSION ${PROJECT_VERSION} SOVERSION 0)
target_include_directories(qshape_solver
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${QSHAPE_LAPACK_C_HEADER_DIR})
target_compile_definitions(qshape_solver PUBLIC EIGEN_USE_BLAS)
target_link_libraries(qshape_solver PUBLIC Eigen3::Eigen BLAS::BLAS
                      PRIVATE LAPACK::LAPACK ${CMAKE_DL_LIBS} qshape_deps_suitesparse PkgConfig::FFTW3
                              fmt::fmt)
qshape_set_warnings(qshape_solver)
qshape_precompile_headers(qshape_solver)
install(TARGETS qshape_solver EXPORT qshapeTargets
        LIBRARY DESTINATION ${CMAKE_INSTALL_LIBDIR} ARCHIVE DESTINATION ${CMAKE_INSTALL_LIBDIR}
        RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
install(DIRECTORY include/ DESTINATION ${CMAKE_INSTALL_INCLUDEDIR})
