// Reader of SDPA sparse (.dat-s) and dense (.dat) files; the format and the map to qshape's
// standard form are documented in qshape/solver/io/sdpa_format.hpp.
#include <cmath>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <unordered_map>
#include <vector>

#include "io/svec_scaling.hpp"
#include "io/text_scanner.hpp"
#include "qshape/solver/io/sdpa_format.hpp"

namespace qshape::solver::io {
namespace {

using detail::looks_numeric;
using detail::TextScanner;

// One block of the SDPA block structure and where its rows start in s.
struct SdpaBlock {
  bool diagonal = false;
  Index order = 0;   // n of an n x n block (diagonal or not)
  Index offset = 0;  // first row of the block in s
};

struct SdpaHeader {
  Index num_variables = 0;
  std::vector<SdpaBlock> blocks;
  Index num_rows = 0;
  Vector c;
};

// Token stream over the header (and the dense data), line by line, remembering where it is.
class TokenStream {
 public:
  explicit TokenStream(TextScanner& scanner) : scanner_(scanner) {}

  // The next token, reading further lines when needed; fails with `what` at the end of the text.
  std::string_view next(const std::string& what) {
    while (index_ >= scanner_.tokens().size()) {
      if (!scanner_.next_line()) scanner_.fail("unexpected end of file while reading " + what);
      index_ = 0;
    }
    return scanner_.tokens()[index_++];
  }
  // Skips the comment lines that may precede the header ('"' or '*' first).
  void skip_leading_comments() {
    while (scanner_.next_line()) {
      const auto& tokens = scanner_.tokens();
      if (tokens.empty()) continue;
      const char first = tokens.front().front();
      if (first == '"' || first == '*') continue;
      index_ = 0;
      return;
    }
    scanner_.fail("unexpected end of file: no SDPA header (m, nblocks, block sizes, c)");
  }
  // True when the rest of the current line starts like a number.
  bool numbers_follow_on_line() const {
    return index_ < scanner_.tokens().size() && looks_numeric(scanner_.tokens()[index_]);
  }
  // Drops the rest of the current line (trailing comment text such as "= mDIM").
  void drop_rest_of_line() { index_ = scanner_.tokens().size(); }
  bool at_line_end() const { return index_ >= scanner_.tokens().size(); }
  // True when no token is left in the text (reads ahead over blank lines).
  bool exhausted() {
    while (at_line_end()) {
      if (!scanner_.next_line()) return true;
      index_ = 0;
    }
    return false;
  }
  const TextScanner& scanner() const { return scanner_; }

 private:
  TextScanner& scanner_;
  std::size_t index_ = 0;
};

Index checked_count(const TextScanner& scanner, std::int64_t value, Index limit,
                    const std::string& what) {
  if (value < 1) scanner.fail(what + " must be at least 1, found " + std::to_string(value));
  if (value > limit)
    scanner.fail(what + " " + std::to_string(value) + " exceeds the reader limit " +
                 std::to_string(limit) + " (ReadLimits::max_rows)");
  return static_cast<Index>(value);
}

SdpaHeader read_header(TokenStream& stream, const SdpaReadOptions& options) {
  const TextScanner& scanner = stream.scanner();
  const Index limit = options.limits.max_rows;
  SdpaHeader header;
  stream.skip_leading_comments();
  header.num_variables =
      checked_count(scanner, scanner.parse_integer(stream.next("m"), "m (number of variables)"),
                    limit, "m (number of variables)");
  if (!stream.numbers_follow_on_line()) stream.drop_rest_of_line();
  const Index num_blocks = checked_count(
      scanner, scanner.parse_integer(stream.next("nblocks"), "nblocks"), limit, "nblocks");
  if (!stream.numbers_follow_on_line()) stream.drop_rest_of_line();

  Index rows = 0;
  for (Index k = 0; k < num_blocks; ++k) {
    const std::string what = "block size " + std::to_string(k + 1);
    const std::int64_t size = scanner.parse_integer(stream.next(what), what);
    if (size == 0) scanner.fail(what + " is 0");
    if (size < -limit || size > limit)
      scanner.fail(what + " " + std::to_string(size) + " exceeds the reader limit " +
                   std::to_string(limit) + " (ReadLimits::max_rows)");
    SdpaBlock block{size < 0, static_cast<Index>(size < 0 ? -size : size), rows};
    rows += block.diagonal ? block.order : svec_size(block.order);
    if (rows > limit)
      scanner.fail("the blocks have " + std::to_string(rows) + "+ rows in total, more than the " +
                   "reader limit " + std::to_string(limit) + " (ReadLimits::max_rows)");
    header.blocks.push_back(block);
  }
  if (stream.numbers_follow_on_line())
    scanner.fail("block structure: more than nblocks = " + std::to_string(num_blocks) +
                 " sizes on this line");
  stream.drop_rest_of_line();
  header.num_rows = rows;

  header.c.resize(header.num_variables);
  for (Index i = 0; i < header.num_variables; ++i) {
    const std::string what = "objective vector c(" + std::to_string(i + 1) + ")";
    header.c(i) = scanner.parse_double(
        stream.next(what + " of " + std::to_string(header.num_variables)), what);
  }
  if (!stream.at_line_end())
    scanner.fail("objective vector: more than m = " + std::to_string(header.num_variables) +
                 " values");
  return header;
}

// Accumulates F_0 into h and F_1..F_m into G (with the signs and svec scaling of the map).
class ProblemBuilder {
 public:
  ProblemBuilder(const SdpaHeader& header, const TextScanner& scanner, const ReadLimits& limits)
      : header_(header), scanner_(scanner), limits_(limits), h_(Vector::Zero(header.num_rows)) {}

  // Adds entry (i, j) (0-based, either triangle) of block `block` of F_matno. An off-diagonal
  // value arrives as a long double: svec multiplies it by sqrt(2), and doing that in extended
  // precision makes write -> read exact (see write_sdpa).
  void add(Index matno, const SdpaBlock& block, Index i, Index j, long double value) {
    const Index row = block.offset + (block.diagonal ? i : svec_index(block.order, i, j));
    const long double scaled = i == j ? value : value * detail::sqrt2_long;
    const double entry = -static_cast<double>(scaled);
    if (!std::isfinite(entry))
      scanner_.fail("value times sqrt(2) (svec scaling) overflows a double");
    if (++entries_ > limits_.max_entries)
      scanner_.fail("more than " + std::to_string(limits_.max_entries) +
                    " entries (ReadLimits::max_entries)");
    if (entry == 0.0) return;
    if (matno == 0) {
      h_(row) = entry;
    } else {
      triplets_.emplace_back(static_cast<int>(row), static_cast<int>(matno - 1), entry);
    }
  }

  ConicProblem finish(ObjectiveSense sense) {
    ConicProblem problem;
    problem.c = sense == ObjectiveSense::maximize ? Vector(-header_.c) : header_.c;
    problem.A.resize(0, header_.num_variables);
    problem.b.resize(0);
    problem.G.resize(header_.num_rows, header_.num_variables);
    problem.G.setFromTriplets(triplets_.begin(), triplets_.end());
    problem.h = std::move(h_);
    for (const SdpaBlock& block : header_.blocks)
      problem.cones.push_back(
          {block.diagonal ? ConeKind::nonnegative : ConeKind::psd, block.order});
    return problem;
  }

 private:
  const SdpaHeader& header_;
  const TextScanner& scanner_;
  const ReadLimits& limits_;
  Vector h_;
  std::vector<Eigen::Triplet<double, int>> triplets_;
  Index entries_ = 0;
};

void read_sparse_entries(TextScanner& scanner, const SdpaHeader& header, ProblemBuilder& builder) {
  const Index m = header.num_variables;
  const Index num_blocks = static_cast<Index>(header.blocks.size());
  // Position (matno, row of s) -> line where it was first given, to reject duplicates.
  std::unordered_map<std::int64_t, int> first_line;
  while (scanner.next_nonblank_line()) {
    const auto& tokens = scanner.tokens();
    if (tokens.size() != 5)
      scanner.fail("expected 5 fields 'matno block i j value', found " +
                   std::to_string(tokens.size()));
    const std::int64_t matno = scanner.parse_integer(tokens[0], "matno");
    const std::int64_t block_number = scanner.parse_integer(tokens[1], "block");
    const std::int64_t i = scanner.parse_integer(tokens[2], "i");
    const std::int64_t j = scanner.parse_integer(tokens[3], "j");
    if (matno < 0 || matno > m)
      scanner.fail("matno " + std::to_string(matno) + " is outside 0.." + std::to_string(m));
    if (block_number < 1 || block_number > num_blocks)
      scanner.fail("block " + std::to_string(block_number) + " is outside 1.." +
                   std::to_string(num_blocks));
    const SdpaBlock& block = header.blocks[static_cast<std::size_t>(block_number - 1)];
    for (const auto& [index, name] : {std::pair{i, "i"}, std::pair{j, "j"}}) {
      if (index < 1 || index > block.order)
        scanner.fail(std::string(name) + " = " + std::to_string(index) + " is outside 1.." +
                     std::to_string(block.order) + " of block " + std::to_string(block_number));
    }
    if (block.diagonal && i != j)
      scanner.fail("block " + std::to_string(block_number) +
                   " is diagonal (negative size) but the entry is off the diagonal (i = " +
                   std::to_string(i) + ", j = " + std::to_string(j) + ")");
    const long double value = i == j ? scanner.parse_double(tokens[4], "value")
                                     : scanner.parse_long_double(tokens[4], "value");
    const Index row =
        block.offset + (block.diagonal ? i - 1 : svec_index(block.order, i - 1, j - 1));
    const auto [where, inserted] =
        first_line.try_emplace(matno * (header.num_rows + 1) + row, scanner.line_number());
    if (!inserted)
      scanner.fail("entry (" + std::to_string(i) + "," + std::to_string(j) + ") of block " +
                   std::to_string(block_number) + " of F_" + std::to_string(matno) +
                   " was already given at line " + std::to_string(where->second) +
                   " (as (i,j) or (j,i)); give each entry once, in either triangle");
    builder.add(matno, block, i - 1, j - 1, value);
  }
}

void read_dense_matrices(TokenStream& stream, const SdpaHeader& header, ProblemBuilder& builder) {
  const TextScanner& scanner = stream.scanner();
  for (Index matno = 0; matno <= header.num_variables; ++matno) {
    for (std::size_t b = 0; b < header.blocks.size(); ++b) {
      const SdpaBlock& block = header.blocks[b];
      const std::string where = "F_" + std::to_string(matno) + " block " + std::to_string(b + 1);
      if (block.diagonal) {
        for (Index i = 0; i < block.order; ++i)
          builder.add(matno, block, i, i, scanner.parse_double(stream.next(where), where));
        continue;
      }
      // Upper triangle values as read (row by row), to check symmetry when (j, i) arrives.
      std::vector<long double> upper(static_cast<std::size_t>(svec_size(block.order)));
      for (Index i = 0; i < block.order; ++i) {
        for (Index j = 0; j < block.order; ++j) {
          const std::string what =
              where + " entry (" + std::to_string(i + 1) + "," + std::to_string(j + 1) + ")";
          const long double value = scanner.parse_long_double(stream.next(what), what);
          const auto k = static_cast<std::size_t>(svec_index(block.order, i, j));
          if (j > i) {
            upper[k] = value;
          } else if (j < i && upper[k] != value) {
            scanner.fail(what + " differs from entry (" + std::to_string(j + 1) + "," +
                         std::to_string(i + 1) + "): the matrix must be symmetric");
          }
          if (j >= i) builder.add(matno, block, i, j, value);
        }
      }
    }
  }
  if (!stream.exhausted()) scanner.fail("more values than the dense format needs");
}

}  // namespace

void SdpaReadOptions::validate() const {
  limits.validate();
}

ProblemFile parse_sdpa(std::string_view text, const std::string& source_name, bool dense,
                       const SdpaReadOptions& options) {
  options.validate();
  TextScanner scanner(text, source_name, "{}(),");
  TokenStream stream(scanner);
  const SdpaHeader header = read_header(stream, options);
  ProblemBuilder builder(header, scanner, options.limits);
  if (dense) {
    read_dense_matrices(stream, header, builder);
  } else {
    read_sparse_entries(scanner, header, builder);
  }
  ProblemFile file{builder.finish(options.sense), options.sense};
  file.problem.name = source_name;
  return file;
}

ProblemFile read_sdpa_file(const std::filesystem::path& path, const SdpaReadOptions& options) {
  const std::string text = read_text_file(path);
  const bool dense = path.extension() == ".dat";
  ProblemFile file = parse_sdpa(text, path.filename().string(), dense, options);
  file.problem.name = path.stem().string();
  return file;
}

}  // namespace qshape::solver::io
