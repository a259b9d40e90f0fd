#pragma once
// The lock around FFTW's planner for the filters library: the solver's process-wide one
// (qshape/solver/fftw_planner_lock.hpp), shared so that no two threads plan at once.
#include <mutex>

namespace qshape::filters::detail {

std::mutex& fftw_planner_mutex();

}  // namespace qshape::filters::detail
