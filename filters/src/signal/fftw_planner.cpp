#include "signal/fftw_planner.hpp"

namespace qshape::filters::detail {

std::mutex& fftw_planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace qshape::filters::detail
