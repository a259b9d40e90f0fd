#pragma once
// The process's one lock around FFTW's planner. Creating and destroying plans changes FFTW's
// global state and is not thread-safe (executing a plan on new arrays is), so every qshape
// library that plans (the solver's diagonal-sum Gram matrix, the filters' Welch estimates and
// frequency grids) holds this mutex while it does: two locks would let two threads plan at once.
#include <mutex>

namespace qshape::solver {

std::mutex& fftw_planner_mutex();

}  // namespace qshape::solver
