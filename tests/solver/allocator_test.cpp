// tune_allocator_for_repeated_solves, checked by what glibc reports of its heap (mallinfo2):
// by default an 8 MiB block is its own mmap and goes back to the system when freed; after the
// tuning it comes from the heap and stays there, free, for the next solve. prefault_heap, checked
// by the kernel's count of this process's page faults (getrusage). ctest runs every test case in
// its own process, so the process-wide settings reach no other test.
#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <cstring>

#include <fstream>
#include <string>

#include <sys/mman.h>
#include <sys/resource.h>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <catch2/catch.hpp>

#include "qshape/solver/allocator.hpp"
#include "skip.hpp"

namespace qs = qshape::solver;

namespace {

#if defined(__SANITIZE_ADDRESS__) || !defined(__GLIBC__)
constexpr bool kGlibcAllocator = false;
#else
constexpr bool kGlibcAllocator = true;
#endif

constexpr std::size_t kBytes = std::size_t{8} << 20;

#if defined(__GLIBC__)
// The heap's state while an 8 MiB block is held (mmapped bytes) and after it is freed (free
// bytes kept in the heap).
struct HeapReport {
  std::size_t mmapped_while_held = 0;
  std::size_t free_after_release = 0;
};

HeapReport hold_and_release() {
  auto* block = static_cast<unsigned char*>(std::malloc(kBytes));
  REQUIRE(block != nullptr);
  std::memset(block, 1, kBytes);
  HeapReport report;
  report.mmapped_while_held = mallinfo2().hblkhd;
  const unsigned char last = block[kBytes - 1];
  std::free(block);
  REQUIRE(last == 1);
  report.free_after_release = mallinfo2().fordblks;
  return report;
}
#endif

}  // namespace

TEST_CASE("allocator tuning keeps freed large blocks in the heap", "[allocator]") {
  CHECK(qs::to_string(qs::AllocatorTuning::applied) == "applied");
  CHECK(qs::to_string(qs::AllocatorTuning::unsupported) == "unsupported");
  if (!kGlibcAllocator) {
    // AddressSanitizer's malloc ignores mallopt: the call must say so rather than claim success.
    CHECK(qs::tune_allocator_for_repeated_solves() == qs::AllocatorTuning::unsupported);
    return;
  }
#if defined(__GLIBC__)
  const HeapReport untuned = hold_and_release();
  CHECK(untuned.mmapped_while_held >= kBytes);  // its own mapping, unmapped by free()
  REQUIRE(qs::tune_allocator_for_repeated_solves() == qs::AllocatorTuning::applied);
  const HeapReport tuned = hold_and_release();
  INFO("mmapped while held: default " << untuned.mmapped_while_held << ", tuned "
                                      << tuned.mmapped_while_held
                                      << "; free heap after release: " << tuned.free_after_release);
  CHECK(tuned.mmapped_while_held < kBytes);
  CHECK(tuned.free_after_release >= kBytes);  // kept for the next allocation
#endif
}

namespace {

long minor_faults() {
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  return usage.ru_minflt;
}

// Page faults of writing every byte of a fresh heap block of kBytes.
long faults_of_fresh_block() {
  const long before = minor_faults();
  auto* block = static_cast<unsigned char*>(std::malloc(kBytes));
  REQUIRE(block != nullptr);
  std::memset(block, 1, kBytes);
  const long faults = minor_faults() - before;
  const unsigned char last = block[kBytes - 1];
  std::free(block);
  REQUIRE(last == 1);
  return faults;
}

}  // namespace

TEST_CASE("prefault_heap: a solve's first touch of the heap without a page fault per 4 KiB",
          "[allocator]") {
  CHECK(qs::to_string(qs::HeapPrefault::huge_pages) == "huge_pages");
  CHECK(qs::to_string(qs::HeapPrefault::not_offered) == "not_offered");
  CHECK(qs::to_string(qs::HeapPrefault::unsupported) == "unsupported");
  if (!kGlibcAllocator) {
    CHECK(qs::prefault_heap(kBytes) == qs::HeapPrefault::unsupported);
    return;
  }
  REQUIRE(qs::tune_allocator_for_repeated_solves() == qs::AllocatorTuning::applied);
  std::string thp_mode;
  std::getline(std::ifstream("/sys/kernel/mm/transparent_hugepage/enabled"), thp_mode);
  constexpr long kSmallPages = static_cast<long>(kBytes / 4096);
  // The counter sees the faults of fresh memory: each 4 KiB page of a new mapping faults once
  // (unless the kernel gives every process huge pages anyway, THP "always").
  {
    void* mapping =
        mmap(nullptr, kBytes, PROT_READ | PROT_WRITE, MAP_PRIVATE | MAP_ANONYMOUS, -1, 0);
    REQUIRE(mapping != MAP_FAILED);
    const long before = minor_faults();
    std::memset(mapping, 1, kBytes);
    const long faults = minor_faults() - before;
    munmap(mapping, kBytes);
    INFO("THP mode '" << thp_mode << "', faults of a fresh 8 MiB mapping: " << faults);
    if (thp_mode.find("[always]") == std::string::npos) CHECK(faults >= kSmallPages / 2);
  }
  const long before_prefault = minor_faults();
  const qs::HeapPrefault prefault = qs::prefault_heap(4 * kBytes);
  // Fewer than the 8192 small pages when the kernel had huge pages to give (not asserted: a
  // fragmented machine may have none free).
  std::printf("prefault_heap(32 MiB): %ld page faults\n", minor_faults() - before_prefault);
  if (prefault != qs::HeapPrefault::huge_pages)
    return qshape::testing::skip_check(
        "the kernel offers no transparent huge pages (prefault_heap: " +
            std::string(qs::to_string(prefault)) + ", THP mode '" + thp_mode + "')",
        qshape::testing::SkipKind::not_applicable);
  // The prefaulted heap serves the next blocks: at most the block's edges fault, not 2048 pages.
  // (This process's earlier test cases may have left free heap, which serves it as well: ctest
  // runs each case in a fresh process.)
  const long after_prefault = faults_of_fresh_block();
  INFO("after prefault_heap: " << after_prefault);
  CHECK(after_prefault <= kSmallPages / 8);
}
