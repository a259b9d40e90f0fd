#include "qshape/solver/allocator.hpp"

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <vector>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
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

namespace {

constexpr int kMmapThreshold = 32 << 20;  // HEAP_MAX_SIZE / 2 on 64-bit glibc: its maximum
constexpr int kTrimThreshold = 512 << 20;

}  // namespace

std::string_view to_string(HeapPrefault prefault) {
  switch (prefault) {
    case HeapPrefault::huge_pages:
      return "huge_pages";
    case HeapPrefault::not_offered:
      return "not_offered";
    case HeapPrefault::unsupported:
      return "unsupported";
  }
  return "unknown";
}

AllocatorTuning tune_allocator_for_repeated_solves() {
#if defined(__GLIBC__)
  // mallopt returns 1 on success; the sanitizers' interceptors return 0 (and ignore the call).
  const bool mmap_set = mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 1;
  const bool trim_set = mmap_set && mallopt(M_TRIM_THRESHOLD, kTrimThreshold) == 1;
  return trim_set ? AllocatorTuning::applied : AllocatorTuning::unsupported;
#else
  return AllocatorTuning::unsupported;
#endif
}

HeapPrefault prefault_heap(std::size_t bytes) {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  // The sanitizers' interceptors answer 0 (and ignore the setting), glibc 1; the same value again
  // changes nothing.
  if (mallopt(M_MMAP_THRESHOLD, kMmapThreshold) != 1) return HeapPrefault::unsupported;
  constexpr std::size_t kHugePage = std::size_t{2} << 20;
  constexpr std::size_t kSmallPage = 4096;
  constexpr std::size_t kChunk = std::size_t{30} << 20;  // below the mmap threshold: heap memory
  constexpr std::size_t kLimit = std::size_t{kTrimThreshold} / 2;
  bytes = std::min(bytes, kLimit);
  std::vector<void*> chunks;
  chunks.reserve(bytes / kChunk + 1);
  HeapPrefault result = HeapPrefault::huge_pages;
  for (std::size_t done = 0; done < bytes && result == HeapPrefault::huge_pages;) {
    const std::size_t size = std::min(kChunk, bytes - done);
    void* chunk = std::malloc(size);
    if (chunk == nullptr) break;
    chunks.push_back(chunk);
    done += size;
    // The whole huge pages inside the chunk are marked; then one write per 4 KiB page faults in
    // each huge page once (and the chunk's unaligned ends, or pages the kernel had no huge page
    // for, page by page).
    const auto start = reinterpret_cast<std::uintptr_t>(chunk);
    const std::uintptr_t first = (start + kHugePage - 1) & ~(kHugePage - 1);
    const std::uintptr_t last = (start + size) & ~(kHugePage - 1);
    if (last > first && madvise(reinterpret_cast<void*>(first), last - first, MADV_HUGEPAGE) != 0) {
      result = HeapPrefault::not_offered;
      break;
    }
    for (std::uintptr_t page = start; page < start + size; page += kSmallPage)
      *reinterpret_cast<volatile char*>(page) = 0;
  }
  // Freed in reverse order, the chunks merge into the heap's top, which stays (trim threshold).
  for (auto chunk = chunks.rbegin(); chunk != chunks.rend(); ++chunk) std::free(*chunk);
  return result;
#else
  static_cast<void>(bytes);
  return HeapPrefault::unsupported;
#endif
}

}  // namespace qshape::solver
