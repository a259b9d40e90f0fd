# The qshape command line: a thin layer over qshape_solver and qshape_filters.
# Everything but main.cpp goes into qshape_experiments so tests can drive the commands directly.
file(GLOB_RECURSE _exp_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
list(REMOVE_ITEM _exp_sources ${CMAKE_CURRENT_SOURCE_DIR}/src/main.cpp)
add_library(qshape_experiments STATIC ${_exp_sources})
target_include_directories(qshape_experiments PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(qshape_experiments PUBLIC qshape_filters qshape_solver CLI11::CLI11
                      PkgConfig::TOMLPLUSPLUS nlohmann_json::nlohmann_json fmt::fmt Threads::Threads)
target_compile_definitions(qshape_experiments PUBLIC
  QSHAPE_EXPERIMENTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}")
qshape_set_warnings(qshape_experiments)
qshape_precompile_headers(qshape_experiments <fmt/format.h> <nlohmann/json.hpp>)
# The built-in default config: configs/paper.toml compiled in as a string (config/builtin_config.hpp).
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/configs/paper.toml QSHAPE_PAPER_TOML)
configure_file(src/config/builtin_config.hpp.in ${CMAKE_CURRENT_BINARY_DIR}/generated/config/builtin_config.hpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/configs/paper.toml)
target_include_directories(qshape_experiments PRIVATE ${CMAKE_CURRENT_BINARY_DIR}/generated)

add_executable(qshape src/main.cpp)
target_link_libraries(qshape PRIVATE qshape_experiments)
# BLAS first among the executable's libraries (a link option precedes CMake's ordered library list):
# OpenBLAS binds some ten thousand of its own symbols at start-up, and each lookup walks the global
# scope in load order.
target_link_options(qshape PRIVATE LINKER:--push-state,--no-as-needed ${BLAS_LIBRARIES}
                    LINKER:--pop-state)
qshape_set_warnings(qshape)
install(TARGETS qshape RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
