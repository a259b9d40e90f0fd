// Every malformed CBF file must give std::invalid_argument with "file:line: message".
#include <string>

#include <catch2/catch.hpp>

#include "io_test_helpers.hpp"
#include "qshape/solver/io/cbf_format.hpp"

using namespace qshape::solver::io;
using qshape::testing::require_parse_error;

namespace {

// Lines 1-8: VER 3, VAR with 2 free variables, CON with 2 L+ rows; then the data under test.
const std::string base = "VER\n3\nVAR\n2 1\nF 2\nCON\n2 1\nL+ 2\n";
const std::string psd = "VER\n3\nVAR\n1 1\nF 1\nPSDCON\n1\n2\n";  // PSDCON of order 2

void expect_cbf_error(const std::string& text, int line, const std::string& phrase) {
  require_parse_error([&]() { parse_cbf(text, "bad.cbf"); }, "bad.cbf", line, phrase);
}

}  // namespace

TEST_CASE("CBF: the valid base files parse", "[cbf][bad_input]") {
  REQUIRE_NOTHROW(parse_cbf(base + "ACOORD\n1\n0 1 2.0\n", "ok.cbf"));
  REQUIRE_NOTHROW(parse_cbf(psd + "HCOORD\n1\n0 0 1 0 1.0\n", "ok.cbf"));
}

TEST_CASE("CBF: truncated files", "[cbf][bad_input]") {
  expect_cbf_error("", 0, "empty file");
  expect_cbf_error("VER\n", 1, "unexpected end of file in VER");
  expect_cbf_error(base + "ACOORD\n3\n0 0 1.0\n0 1 2.0\n", 12, "unexpected end of file in ACOORD");
  expect_cbf_error("VER\n3\nVAR\n2 2\nF 1\n", 5, "unexpected end of file in VAR");
}

TEST_CASE("CBF: wrong counts", "[cbf][bad_input]") {
  expect_cbf_error(base + "ACOORD\n3\n0 0 1.0\nBCOORD\n1\n0 1.0\n", 12, "found keyword BCOORD");
  expect_cbf_error("VER\n3\nVAR\n3 1\nF 2\n", 5, "add up to 2 but the size is 3");
  expect_cbf_error("VER\n3\nVAR\n2 1\nF 3\n", 5, "add up to more than 2");
  expect_cbf_error(base + "ACOORD\n1\n0 0\n", 11, "expected 3 fields");
  expect_cbf_error(base + "ACOORD\n-1\n", 10, "negative");
}

TEST_CASE("CBF: out-of-range indices", "[cbf][bad_input]") {
  expect_cbf_error(base + "ACOORD\n1\n2 0 1.0\n", 11, "ACOORD constraint = 2 is outside 0..1");
  expect_cbf_error(base + "ACOORD\n1\n0 5 1.0\n", 11, "ACOORD variable = 5");
  expect_cbf_error(base + "BCOORD\n1\n-1 1.0\n", 11, "BCOORD constraint = -1");
  expect_cbf_error(psd + "DCOORD\n1\n0 2 0 1.0\n", 11, "row k = 2 is outside 0..1");
  expect_cbf_error(psd + "DCOORD\n1\n1 0 0 1.0\n", 11, "PSD constraint = 1");
}

TEST_CASE("CBF: NaN and Inf", "[cbf][bad_input]") {
  expect_cbf_error(base + "ACOORD\n1\n0 0 nan\n", 11, "not finite");
  expect_cbf_error(base + "OBJBCOORD\ninf\n", 10, "not finite");
  expect_cbf_error(base + "BCOORD\n1\n0 1e400\n", 11, "out of the range");
}

TEST_CASE("CBF: non-symmetric or ambiguous entry convention", "[cbf][bad_input]") {
  // CBF gives the lower triangle: (k, l) with k < l is rejected.
  expect_cbf_error(psd + "DCOORD\n1\n0 0 1 1.0\n", 11, "lower triangle only");
  // The same position twice (values equal or not) is rejected.
  expect_cbf_error(psd + "DCOORD\n2\n0 1 0 1.0\n0 1 0 2.0\n", 12, "already given at line 11");
  expect_cbf_error(base + "ACOORD\n2\n0 1 1.0\n0 1 1.0\n", 12, "already given at line 11");
}

TEST_CASE("CBF: structure errors and unsupported features", "[cbf][bad_input]") {
  expect_cbf_error("VAR\n1 1\nF 1\n", 1, "must start with VER");
  expect_cbf_error("VER\n4\n", 2, "not supported");
  expect_cbf_error("VER\n3\nVAR\n1 1\nEXP 1\n", 5, "cone 'EXP' is not supported");
  expect_cbf_error("VER\n3\nVAR\n1 1\nF 1\nINT\n1\n0\n", 6, "integer variables");
  expect_cbf_error("VER\n3\nOBJACOORD\n1\n0 1.0\n", 3, "comes before the VAR section");
  expect_cbf_error(base + "ACOORD\n1\n0 0 1.0\nPSDVAR\n1\n2\n", 12, "comes after a data section");
  expect_cbf_error("VER\n3\nVAR\n1 1\nF 1\nVAR\n1 1\nF 1\n", 6, "VAR appears twice");
  expect_cbf_error("VER\n3\nFOO\n", 3, "unknown keyword");
  expect_cbf_error("VER\n3\nOBJSENSE\nMINIMIZE\n", 4, "expected MIN or MAX");
}
