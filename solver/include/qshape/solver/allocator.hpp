// The C allocator's settings for programs that solve many problems in a row (sweeps, benchmarks,
// the qshape command line).
//
// glibc's malloc serves blocks above a dynamic threshold (128 KiB at start, an order-128 matrix
// is 135 KiB) with fresh mmap pages and returns the free top of its heap to the system; the next
// solve, or the next iteration's temporaries, fault those pages in again. Measured here at
// n_k = 128 (diagonal-sum backend) that is ~2000 page faults per solve and 8 % of its time; at
// n_k = 512, 6 %. Keeping freed memory for reuse removes both.
//
// This is process-wide state, so the library never sets it itself: a program opts in once, at
// start-up. Without a call, GLIBC_TUNABLES=glibc.malloc.mmap_threshold=33554432:
// glibc.malloc.trim_threshold=536870912 has the same effect.
#pragma once

#include <cstdint>
#include <string_view>

namespace qshape::solver {

enum class AllocatorTuning : std::uint8_t {
  applied,      // blocks up to 32 MiB come from the heap; up to 512 MiB of free heap is kept
  unsupported,  // not glibc's malloc (or a sanitizer's, which ignores the settings): unchanged
};

std::string_view to_string(AllocatorTuning tuning);

// Sets M_MMAP_THRESHOLD = 32 MiB (glibc's largest; it also stops the dynamic threshold) and
// M_TRIM_THRESHOLD = 512 MiB. The cost is free memory kept for reuse: at most ~512 MiB of free
// heap top per malloc arena (one per thread that allocates), never more than the peak in use.
AllocatorTuning tune_allocator_for_repeated_solves();

}  // namespace qshape::solver
