# All dependencies are Debian packages; scripts/install-deps.sh lists them.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)

# SuiteSparse 5.x on Debian ships neither CMake configs nor pkg-config files, so locate the
# headers and libraries directly and wrap them in one imported target.
find_path(SUITESPARSE_INCLUDE_DIR cholmod.h PATH_SUFFIXES suitesparse REQUIRED)
set(_qshape_ss_libs)
foreach(_lib cholmod amd camd colamd ccolamd ldl suitesparseconfig)
  find_library(SUITESPARSE_${_lib}_LIBRARY NAMES ${_lib} REQUIRED)
  list(APPEND _qshape_ss_libs ${SUITESPARSE_${_lib}_LIBRARY})
endforeach()
if(NOT TARGET qshape_deps_suitesparse)
  add_library(qshape_deps_suitesparse INTERFACE IMPORTED)
  set_target_properties(qshape_deps_suitesparse PROPERTIES
    INTERFACE_INCLUDE_DIRECTORIES "${SUITESPARSE_INCLUDE_DIR}"
    INTERFACE_LINK_LIBRARIES "${_qshape_ss_libs}")
endif()

# Dense kernels: Eigen hands its matrix products, triangular solves and rank updates to the
# system BLAS (EIGEN_USE_BLAS, a public definition of qshape_solver, so that every translation
# unit using qshape instantiates Eigen alike), and the PSD cone calls LAPACK's symmetric
# eigensolvers through the C prototypes of lapack.h (liblapacke-dev). Debian picks the
# BLAS/LAPACK implementation through alternatives; scripts/install-deps.sh installs the pthread
# OpenBLAS, which picks its kernels for the CPU at run time (AVX2/FMA here) while our own code
# stays at the baseline x86-64 ISA.
find_package(BLAS REQUIRED)
find_package(LAPACK REQUIRED)
find_path(QSHAPE_LAPACK_C_HEADER_DIR lapack.h REQUIRED)

pkg_check_modules(FFTW3 REQUIRED IMPORTED_TARGET fftw3)
find_package(Ceres REQUIRED)
find_package(fmt REQUIRED)
find_package(nlohmann_json 3 REQUIRED)

if(QSHAPE_BUILD_EXPERIMENTS)
  find_package(CLI11 CONFIG REQUIRED)
  pkg_check_modules(TOMLPLUSPLUS REQUIRED IMPORTED_TARGET tomlplusplus)
endif()
if(QSHAPE_BUILD_TESTS)
  find_package(Catch2 2 REQUIRED)
endif()
if(QSHAPE_BUILD_BENCH)
  find_package(benchmark REQUIRED)
endif()
