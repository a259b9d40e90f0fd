// Writer of SDPA sparse files: the inverse of parse_sdpa (see sdpa_format.hpp for the map).
#include <charconv>
#include <fstream>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/svec_scaling.hpp"
#include "qshape/solver/io/sdpa_format.hpp"

namespace qshape::solver::io {
namespace {

// Shortest text that reads back to the same value (std::to_chars round-trip guarantee).
template <typename Real>
std::string shortest(Real value) {
  char buffer[64];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

// Where row `r` of s sits in the SDPA block structure.
struct RowPlace {
  int block = 0;  // 1-based
  Index i = 0;    // 1-based, i <= j (upper triangle as SDPLIB writes it)
  Index j = 0;
};

std::vector<RowPlace> row_places(const ConicProblem& problem) {
  std::vector<RowPlace> places;
  places.reserve(static_cast<std::size_t>(problem.num_cone_rows()));
  int block = 0;
  for (const ConeSpec& cone : problem.cones) {
    ++block;
    if (cone.kind == ConeKind::nonnegative) {
      for (Index i = 1; i <= cone.dim; ++i) places.push_back({block, i, i});
      continue;
    }
    for (Index col = 0; col < cone.dim; ++col)
      for (Index row = col; row < cone.dim; ++row) places.push_back({block, col + 1, row + 1});
  }
  return places;
}

void require_sdpa_shape(const ConicProblem& problem) {
  validate(problem);
  if (problem.num_equalities() > 0)
    throw std::invalid_argument(
        "write_sdpa: problem.A has " + std::to_string(problem.num_equalities()) +
        " equality rows; the SDPA format has none (write them as two inequalities first)");
  for (std::size_t k = 0; k < problem.cones.size(); ++k)
    if (problem.cones[k].kind == ConeKind::second_order)
      throw std::invalid_argument("write_sdpa: problem.cones[" + std::to_string(k) +
                                  "] is a second-order cone, which the SDPA format cannot hold");
  if (problem.objective_offset != 0.0)
    throw std::invalid_argument(
        "write_sdpa: problem.objective_offset is nonzero; the SDPA format "
        "has no objective constant");
  if (problem.num_variables() == 0)
    throw std::invalid_argument("write_sdpa: problem.c is empty; SDPA needs m >= 1 variables");
  if (problem.cones.empty())
    throw std::invalid_argument("write_sdpa: problem.cones is empty; SDPA needs a block");
}

// F = -G or -h on the diagonal; off the diagonal the reader multiplies by sqrt(2) in long
// double, so divide in long double and print all long double digits: reading it back rounds to
// the original double.
std::string sdpa_value(double g, const RowPlace& place) {
  if (place.i == place.j) return shortest(-g);
  return shortest(-static_cast<long double>(g) / detail::sqrt2_long);
}

void write_entry(std::ostream& out, Index matno, const RowPlace& place, double g) {
  out << matno << ' ' << place.block << ' ' << place.i << ' ' << place.j << ' '
      << sdpa_value(g, place) << '\n';
}

}  // namespace

void write_sdpa(const ConicProblem& problem, std::ostream& out) {
  require_sdpa_shape(problem);
  const std::vector<RowPlace> places = row_places(problem);
  out << "\"qshape problem " << problem.name << " (SDPA sparse format)\"\n";
  out << problem.num_variables() << " = mDIM\n" << problem.cones.size() << " = nBLOCK\n";
  for (std::size_t k = 0; k < problem.cones.size(); ++k) {
    const ConeSpec& cone = problem.cones[k];
    out << (k == 0 ? "" : " ") << (cone.kind == ConeKind::nonnegative ? -cone.dim : cone.dim);
  }
  out << " = bLOCKsTRUCT\n";
  for (Index i = 0; i < problem.num_variables(); ++i)
    out << (i == 0 ? "" : " ") << shortest(problem.c(i));
  out << '\n';
  for (Index r = 0; r < problem.num_cone_rows(); ++r)
    if (problem.h(r) != 0.0) write_entry(out, 0, places[static_cast<std::size_t>(r)], problem.h(r));
  for (int col = 0; col < problem.G.outerSize(); ++col)
    for (SparseMatrix::InnerIterator it(problem.G, col); it; ++it)
      if (it.value() != 0.0)
        write_entry(out, col + 1, places[static_cast<std::size_t>(it.row())], it.value());
}

std::string write_sdpa_string(const ConicProblem& problem) {
  std::ostringstream out;
  write_sdpa(problem, out);
  return std::move(out).str();
}

void write_sdpa_file(const ConicProblem& problem, const std::filesystem::path& path) {
  const std::string text = write_sdpa_string(problem);  // throws before the file is created
  std::ofstream out(path, std::ios::binary);
  if (!out) throw std::invalid_argument(path.string() + ": cannot create the file");
  out << text;
  if (!out) throw std::invalid_argument(path.string() + ": write error");
}

}  // namespace qshape::solver::io
