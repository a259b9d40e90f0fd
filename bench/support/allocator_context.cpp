#include "support/allocator_context.hpp"

#include <string>

#include <benchmark/benchmark.h>

#include "qshape/solver/allocator.hpp"

namespace qshape::bench {

void tune_allocator_and_add_context() {
  const solver::AllocatorTuning tuning = solver::tune_allocator_for_repeated_solves();
  benchmark::AddCustomContext("allocator_tuning", std::string(solver::to_string(tuning)));
}

}  // namespace qshape::bench
