#include "qshape/solver/fftw_planner_lock.hpp"

namespace qshape::solver {

std::mutex& fftw_planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

}  // namespace qshape::solver
