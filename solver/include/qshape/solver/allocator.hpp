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

#include <cstddef>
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

enum class HeapPrefault : std::uint8_t {
  huge_pages,   // faulted in (as huge pages where the kernel had them) and free for reuse
  not_offered,  // the kernel refused MADV_HUGEPAGE (transparent huge pages off): untouched
  unsupported,  // not glibc's malloc, or a sanitizer's: untouched
};

std::string_view to_string(HeapPrefault prefault);

// For a program about to solve a problem whose buffers need about `bytes`: grows the heap by that
// much (at most 256 MiB, half the free heap tune_allocator_for_repeated_solves() keeps, so free()
// returns none of it), marked for transparent huge pages and touched once per page, then frees
// it for the solve's own allocations. Each 4 KiB page a solve touches first costs a page fault
// (measured here at several microseconds on a virtual machine: 2600 faults at n_k 128 and 9000
// at n_k 256 for `qshape qfilter`); one fault per 2 MiB page replaces 512 of them, and the
// larger pages also save TLB misses. Ask for no more than the solve will certainly touch: the
// pages stay resident until the process ends. Call after tune_allocator_for_repeated_solves()
// (without it glibc would serve the blocks as mappings of their own and unmap them when freed).
HeapPrefault prefault_heap(std::size_t bytes);

}  // namespace qshape::solver
