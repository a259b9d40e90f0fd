// Every malformed SDPA file must give std::invalid_argument with "file:line: message".
#include <string>

#include <catch2/catch.hpp>

#include "io_test_helpers.hpp"
#include "qshape/solver/io/sdpa_format.hpp"

using namespace qshape::solver::io;
using qshape::testing::require_parse_error;

namespace {

// A valid file (m = 2, blocks {2, -1}); cases below change one line of it.
std::string header(const std::string& blocks = "2 -1", const std::string& c = "1.0 2.0") {
  return "2\n2\n" + blocks + "\n" + c + "\n";  // lines 1-4
}

void expect_sdpa_error(const std::string& text, int line, const std::string& phrase,
                       bool dense = false) {
  const std::string source = dense ? "bad.dat" : "bad.dat-s";
  require_parse_error([&]() { parse_sdpa(text, source, dense); }, source, line, phrase);
}

}  // namespace

TEST_CASE("the valid base file parses", "[sdpa][bad_input]") {
  REQUIRE_NOTHROW(parse_sdpa(header() + "0 1 1 2 1.0\n1 2 1 1 1.0\n", "ok.dat-s"));
}

TEST_CASE("SDPA: truncated files", "[sdpa][bad_input]") {
  expect_sdpa_error("", 0, "no SDPA header");
  expect_sdpa_error("\"only a comment\n", 1, "no SDPA header");
  expect_sdpa_error("2\n2\n2", 3, "unexpected end of file while reading block size 2");
  expect_sdpa_error("2\n2\n2 -1\n1.0", 4, "objective vector c(2)");
  expect_sdpa_error(header() + "0 1 1 2 1.0\n1 2 1", 6, "expected 5 fields");
}

TEST_CASE("SDPA: wrong counts", "[sdpa][bad_input]") {
  expect_sdpa_error(header("2 -1 3"), 3, "more than nblocks");
  expect_sdpa_error(header("2 -1", "1.0 2.0 3.0"), 4, "more than m = 2 values");
  expect_sdpa_error(header() + "0 1 1 2 1.0 7\n", 5, "expected 5 fields");
  expect_sdpa_error("0\n1\n2\n\n", 1, "m (number of variables) must be at least 1");
  expect_sdpa_error("2\n2\n2 0\n1 2\n", 3, "block size 2 is 0");
  expect_sdpa_error("2.5\n2\n2 -1\n1 2\n", 1, "expected an integer");
}

TEST_CASE("SDPA: out-of-range indices", "[sdpa][bad_input]") {
  expect_sdpa_error(header() + "3 1 1 1 1.0\n", 5, "matno 3 is outside 0..2");
  expect_sdpa_error(header() + "-1 1 1 1 1.0\n", 5, "matno -1");
  expect_sdpa_error(header() + "1 3 1 1 1.0\n", 5, "block 3 is outside 1..2");
  expect_sdpa_error(header() + "1 1 3 1 1.0\n", 5, "i = 3 is outside 1..2");
  expect_sdpa_error(header() + "1 1 1 0 1.0\n", 5, "j = 0 is outside 1..2");
  expect_sdpa_error(header() + "1 2 2 2 1.0\n", 5, "i = 2 is outside 1..1");
  expect_sdpa_error("2\n2\n2 99999999999\n1 2\n", 3, "exceeds the reader limit");
}

TEST_CASE("SDPA: NaN, Inf and overflow", "[sdpa][bad_input]") {
  expect_sdpa_error(header() + "1 1 1 1 nan\n", 5, "not finite");
  expect_sdpa_error(header() + "1 1 1 2 -inf\n", 5, "not finite");
  expect_sdpa_error(header() + "1 1 1 1 1e999\n", 5, "out of the range");
  expect_sdpa_error(header() + "1 1 1 2 1e4933\n", 5, "out of the range");
  expect_sdpa_error(header("2 -1", "1.0 NaN"), 4, "not finite");
  expect_sdpa_error(header() + "1 1 1 1 1.0x\n", 5, "expected a number");
}

TEST_CASE("SDPA: non-symmetric or ambiguous entry convention", "[sdpa][bad_input]") {
  // (i,j) and (j,i) with different values: not symmetric.
  expect_sdpa_error(header() + "1 1 1 2 1.0\n1 1 2 1 2.0\n", 6, "already given at line 5");
  // Even with equal values: SDPA would add them, others overwrite; rejected as ambiguous.
  expect_sdpa_error(header() + "1 1 1 2 1.0\n1 1 2 1 1.0\n", 6, "already given at line 5");
  expect_sdpa_error(header() + "0 1 2 2 1.0\n\n0 1 2 2 1.0\n", 7, "already given at line 5");
  // A diagonal block holds only diagonal entries.
  expect_sdpa_error("2\n1\n-3\n1 2\n1 1 1 2 1.0\n", 5, "is diagonal");
  // A dense matrix must be exactly symmetric.
  expect_sdpa_error("1\n1\n2\n1\n{{1 2}{2 1}}\n{{1 2}{2.5 1}}\n", 6, "must be symmetric", true);
}

TEST_CASE("SDPA dense: wrong counts", "[sdpa][bad_input]") {
  expect_sdpa_error("1\n1\n2\n1\n{{1 2}{2 1}}\n{{1 2}{2}}\n", 6, "unexpected end of file", true);
  expect_sdpa_error("1\n1\n-2\n1\n{1 2}\n{1 2}\n3\n", 7, "more values", true);
}
