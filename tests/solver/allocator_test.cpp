// tune_allocator_for_repeated_solves, checked by what glibc reports of its heap (mallinfo2):
// by default an 8 MiB block is its own mmap and goes back to the system when freed; after the
// tuning it comes from the heap and stays there, free, for the next solve. ctest runs every
// test case in its own process, so the process-wide setting reaches no other test.
#include <cstddef>
#include <cstdlib>
#include <cstring>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

#include <catch2/catch.hpp>

#include "qshape/solver/allocator.hpp"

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
