#include "qshape/solver/allocator.hpp"

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace qshape::solver {

std::string_view to_string(AllocatorTuning tuning) {
  switch (tuning) {
    case AllocatorTuning::applied:
      return "applied";
    case AllocatorTuning::unsupported:
      return "unsupported";
  }
  return "unknown";
}

AllocatorTuning tune_allocator_for_repeated_solves() {
#if defined(__GLIBC__)
  constexpr int kMmapThreshold = 32 << 20;  // HEAP_MAX_SIZE / 2 on 64-bit glibc: its maximum
  constexpr int kTrimThreshold = 512 << 20;
  // mallopt returns 1 on success; the sanitizers' interceptors return 0 (and ignore the call).
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trim_set = mmap_set && mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  return trim_set ? AllocatorTuning::applied : AllocatorTuning::unsupported;
#else
  return AllocatorTuning::unsupported;
#endif
}

}  // namespace qshape::solver
