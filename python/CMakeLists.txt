# The Python module `qshape` (pybind11): solve, design_qfilter, TransferFunction, fit and
# ddob_analysis over the qshape libraries. Built only when Python 3 and pybind11 are found, and
# not with sanitizers (an instrumented extension needs the ASan runtime preloaded into python).
if(QSHAPE_SANITIZE)
  message(STATUS "qshape: Python module not built (QSHAPE_SANITIZE is ON)")
  return()
endif()

# Debian's pybind11, numpy and pytest are packages of /usr/bin/python3; prefer it over a python3
# that comes first on PATH (pyenv, a virtualenv) unless the caller chose one.
if(NOT DEFINED Python3_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python3_EXECUTABLE /usr/bin/python3 CACHE FILEPATH "Python interpreter of the qshape module")
endif()
find_package(Python3 3.11 COMPONENTS Interpreter Development.Module)
if(NOT Python3_FOUND)
  message(STATUS "qshape: Python module not built (no Python >= 3.11 with headers: python3-dev)")
  return()
endif()
find_package(pybind11 CONFIG)
if(NOT pybind11_FOUND)
  message(STATUS "qshape: Python module not built (pybind11 not found: pybind11-dev)")
  return()
endif()
message(STATUS "qshape: Python module for ${Python3_EXECUTABLE} (${Python3_VERSION}), "
               "pybind11 ${pybind11_VERSION}")

file(GLOB QSHAPE_PYTHON_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
# NO_EXTRAS: no LTO (a slow serial link for a thin layer over shared libraries) and no strip.
pybind11_add_module(qshape_python NO_EXTRAS ${QSHAPE_PYTHON_SOURCES})
target_link_libraries(qshape_python PRIVATE qshape_filters qshape_solver)
qshape_set_warnings(qshape_python)

# Installed beside Debian's own modules; the libraries are found relative to the module, as the
# installed programs find them (top-level CMakeLists.txt).
set(QSHAPE_PYTHON_INSTALL_DIR lib/python3/dist-packages CACHE STRING
    "Install directory of the Python module, relative to CMAKE_INSTALL_PREFIX")
file(RELATIVE_PATH _qshape_python_to_lib /${QSHAPE_PYTHON_INSTALL_DIR} /${CMAKE_INSTALL_LIBDIR})
set_target_properties(qshape_python PROPERTIES
  OUTPUT_NAME qshape
  LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/python
  INSTALL_RPATH "$ORIGIN/${_qshape_python_to_lib}")
install(TARGETS qshape_python LIBRARY DESTINATION ${QSHAPE_PYTHON_INSTALL_DIR})

if(QSHAPE_BUILD_TESTS)
  # One ctest test runs the whole pytest suite against the module of this build tree. The CLI
  # path lets tests compare with `qshape ... --json`; tests skip without it or ../shared unless
  # CI=true (python/tests/conftest.py).
  set(_qshape_python_env
      "PYTHONPATH=${PROJECT_BINARY_DIR}/python"
      "QSHAPE_SHARED_DIR=${QSHAPE_SHARED_DIR}"
      "QSHAPE_SKIP_LOG=${PROJECT_BINARY_DIR}/skipped_checks.log"
      "PYTHONDONTWRITEBYTECODE=1")  # no __pycache__ in the source tree
  if(TARGET qshape)
    list(APPEND _qshape_python_env "QSHAPE_CLI=$<TARGET_FILE:qshape>")
  endif()
  add_test(NAME python:pytest
           COMMAND ${Python3_EXECUTABLE} -m pytest -q -p no:cacheprovider
                   ${CMAKE_CURRENT_SOURCE_DIR}/tests)
  set_tests_properties(python:pytest PROPERTIES LABELS python ENVIRONMENT "${_qshape_python_env}"
                                                TIMEOUT 300)
endif()
