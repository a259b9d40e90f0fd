#pragma once
// The one lock of the filters library around FFTW's planner (plan creation and destruction keep
// global state and are not thread-safe; executing a plan is).
#include <mutex>

namespace qshape::filters::detail {

std::mutex& fftw_planner_mutex();

}  // namespace qshape::filters::detail
