// The allocator setting of a benchmark run, applied as the qshape command line applies it and
// recorded in Google Benchmark's context (and so in its JSON output).
#pragma once

namespace qshape::bench {

// Calls solver::tune_allocator_for_repeated_solves() and adds "allocator_tuning" (applied or
// unsupported). Call it after benchmark::Initialize and before the first benchmark.
void tune_allocator_and_add_context();

}  // namespace qshape::bench
