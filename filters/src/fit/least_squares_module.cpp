// Loads the Ceres module next to this library (least_squares_module.hpp).
#include "fit/least_squares_module.hpp"

#ifndef QSHAPE_LEAST_SQUARES_MODULE_BUILTIN
#include <dlfcn.h>

#include <filesystem>
#include <stdexcept>

#include <fmt/format.h>
#endif

namespace qshape::filters::fit::detail {
namespace {

#ifdef QSHAPE_LEAST_SQUARES_MODULE_BUILTIN
const LeastSquaresModule& load_module() {
  return *qshape_least_squares_module();
}
#else
// Any object of this library: dladdr names the file it was loaded from.
const int library_anchor = 0;

std::filesystem::path module_path() {
  Dl_info info{};
  if (dladdr(&library_anchor, &info) == 0 || info.dli_fname == nullptr)
    throw std::runtime_error(
        "model fitting: cannot find the directory of libqshape_filters, "
        "where the Ceres module " QSHAPE_LEAST_SQUARES_MODULE_FILE " lives");
  return std::filesystem::path(info.dli_fname).parent_path() / QSHAPE_LEAST_SQUARES_MODULE_FILE;
}

const LeastSquaresModule& load_module() {
  const std::filesystem::path path = module_path();
  // The handle is kept for the life of the process: Ceres has static state.
  void* handle = dlopen(path.c_str(), RTLD_NOW | RTLD_LOCAL);
  if (handle == nullptr)
    throw std::runtime_error(
        fmt::format("model fitting needs the Ceres module {}: {}", path.string(), dlerror()));
  using Entry = const LeastSquaresModule* (*)();
  const auto entry = reinterpret_cast<Entry>(dlsym(handle, kLeastSquaresModuleEntry));
  const LeastSquaresModule* module = entry != nullptr ? entry() : nullptr;
  if (module == nullptr || module->version != kLeastSquaresModuleVersion ||
      module->solve == nullptr)
    throw std::runtime_error(fmt::format(
        "model fitting: {} is not a Ceres module of this build of qshape (entry point {}, "
        "interface version {} expected)",
        path.string(), kLeastSquaresModuleEntry, kLeastSquaresModuleVersion));
  return *module;
}
#endif

}  // namespace

LeastSquaresOutcome solve_least_squares(const LeastSquaresProblem& problem,
                                        const CeresSettings& settings) {
  static const LeastSquaresModule& module = load_module();
  return module.solve(problem, settings);
}

}  // namespace qshape::filters::fit::detail
