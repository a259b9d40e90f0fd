#include "signal/fftw_planner.hpp"

#include "qshape/solver/fftw_planner_lock.hpp"

namespace qshape::filters::detail {

std::mutex& fftw_planner_mutex() {
  return solver::fftw_planner_mutex();
}

}  // namespace qshape::filters::detail
