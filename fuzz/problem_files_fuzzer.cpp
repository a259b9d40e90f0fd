// libFuzzer target for the problem-file readers. The first byte picks the reader (SDPA sparse,
// SDPA dense, CBF), the rest is the file. Contract under test: a reader either returns a problem
// that passes validate() or throws std::invalid_argument; anything else (another exception, a
// crash, a sanitizer report, a hang, a huge allocation) is a bug. A parsed SDPA problem must also
// survive the writer's round trip bit for bit.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <stdexcept>
#include <string>
#include <string_view>

#include "qshape/solver/io/cbf_format.hpp"
#include "qshape/solver/io/sdpa_format.hpp"

namespace {

using namespace qshape::solver;

bool same(const ConicProblem& a, const ConicProblem& b) {
  if (a.c.size() != b.c.size() || a.h.size() != b.h.size() || a.cones.size() != b.cones.size())
    return false;
  for (std::size_t k = 0; k < a.cones.size(); ++k)
    if (a.cones[k].kind != b.cones[k].kind || a.cones[k].dim != b.cones[k].dim) return false;
  if (!(a.c.array() == b.c.array()).all() || !(a.h.array() == b.h.array()).all()) return false;
  const SparseMatrix difference = a.G - b.G;
  for (int k = 0; k < difference.outerSize(); ++k)
    for (SparseMatrix::InnerIterator it(difference, k); it; ++it)
      if (it.value() != 0.0) return false;
  return true;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
  // Small limits keep every accepted header within the fuzzer's memory budget.
  io::ReadLimits limits;
  limits.max_rows = 20'000;
  limits.max_entries = 200'000;
  try {
    const int reader = data[0] % 3;
    if (reader == 2) {
      io::CbfReadOptions options;
      options.limits = limits;
      validate(io::parse_cbf(text, "fuzz.cbf", options).problem);
      return 0;
    }
    io::SdpaReadOptions options;
    options.limits = limits;
    const ConicProblem problem = io::parse_sdpa(text, "fuzz.dat-s", reader == 1, options).problem;
    validate(problem);
    const ConicProblem back =
        io::parse_sdpa(io::write_sdpa_string(problem), "fuzz-back.dat-s").problem;
    if (!same(problem, back)) std::abort();  // the writer lost information
  } catch (const std::invalid_argument&) {
    // The expected outcome for malformed input.
  }
  return 0;
}
