// The Solver object (qshape/solver/solver.hpp): the one-shot solve() is this route with a fresh
// PreparedProblem.
#include "qshape/solver/solver.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>
#include <string>

#include "engine/homogeneous_ipm.hpp"
#include "engine/prepared_problem.hpp"

namespace qshape::solver {
namespace {

void check_vector(const Vector& v, Index expected, const char* field) {
  if (v.size() != expected)
    throw std::invalid_argument(std::string(field) + ": has " + std::to_string(v.size()) +
                                " entries but the problem has " + std::to_string(expected));
  if (!v.allFinite()) throw std::invalid_argument(std::string(field) + ": contains NaN or Inf");
}

bool same_pattern(const SparseMatrix& a, const SparseMatrix& b) {
  return a.rows() == b.rows() && a.cols() == b.cols() && a.nonZeros() == b.nonZeros() &&
         std::equal(a.outerIndexPtr(), a.outerIndexPtr() + a.outerSize() + 1, b.outerIndexPtr()) &&
         std::equal(a.innerIndexPtr(), a.innerIndexPtr() + a.nonZeros(), b.innerIndexPtr());
}

bool same_values(const SparseMatrix& a, const SparseMatrix& b) {
  return std::equal(a.valuePtr(), a.valuePtr() + a.nonZeros(), b.valuePtr());
}

bool same_cones(const std::vector<ConeSpec>& a, const std::vector<ConeSpec>& b) {
  return std::equal(
      a.begin(), a.end(), b.begin(), b.end(),
      [](const ConeSpec& x, const ConeSpec& y) { return x.kind == y.kind && x.dim == y.dim; });
}

// `next` (compressed) against the current matrix: same size, same stored entries, finite values.
void check_matrix(const SparseMatrix& next, const SparseMatrix& current, const char* field) {
  if (next.rows() != current.rows() || next.cols() != current.cols())
    throw std::invalid_argument(std::string(field) + ": is " + std::to_string(next.rows()) + " x " +
                                std::to_string(next.cols()) + " but the problem's is " +
                                std::to_string(current.rows()) + " x " +
                                std::to_string(current.cols()));
  if (!same_pattern(next, current))
    throw std::invalid_argument(std::string(field) +
                                ": the sparsity pattern changed (a Solver keeps one pattern; "
                                "build a new Solver for the new one)");
  const Eigen::Map<const Vector> values(next.valuePtr(), next.nonZeros());
  if (!values.allFinite())
    throw std::invalid_argument(std::string(field) + ": contains NaN or Inf");
}

// A or G as given, compressed and (when it has no rows) of full width.
SparseMatrix shaped(const SparseMatrix& M, Index rows, Index cols) {
  SparseMatrix out = M;
  if (out.rows() == 0 && out.cols() == 0) out.resize(rows, cols);
  out.makeCompressed();
  return out;
}

}  // namespace

Solver::Solver(const ConicProblem& problem, const Options& options)
    : options_(options),
      prepared_(detail::prepare(problem, options_, detail::ProblemCopy::always)) {}

Solver::~Solver() = default;
Solver::Solver(Solver&&) noexcept = default;
Solver& Solver::operator=(Solver&&) noexcept = default;

SolveResult Solver::solve() {
  return detail::run_homogeneous_ipm(*prepared_, options_, std::chrono::steady_clock::now());
}

void Solver::update_objective(const Vector& c) {
  ConicProblem& P = prepared_->owned;
  check_vector(c, P.num_variables(), "c");
  P.c = c;
  detail::refresh(*prepared_, options_, false);
}

void Solver::update_rhs(const Vector& b, const Vector& h) {
  ConicProblem& P = prepared_->owned;
  check_vector(b, P.num_equalities(), "b");
  check_vector(h, P.num_cone_rows(), "h");
  P.b = b;
  P.h = h;
  detail::refresh(*prepared_, options_, false);
}

void Solver::update_values(const SparseMatrix& A, const SparseMatrix& G) {
  ConicProblem& P = prepared_->owned;
  SparseMatrix next_a = shaped(A, P.num_equalities(), P.num_variables());
  SparseMatrix next_g = shaped(G, P.num_cone_rows(), P.num_variables());
  check_matrix(next_a, P.A, "A");
  check_matrix(next_g, P.G, "G");
  P.A = std::move(next_a);
  P.G = std::move(next_g);
  detail::refresh(*prepared_, options_, true);
}

void Solver::update(const ConicProblem& next) {
  ConicProblem& P = prepared_->owned;
  if (!same_cones(next.cones, P.cones))
    throw std::invalid_argument("cones: differ from the Solver's (build a new Solver for them)");
  check_vector(next.c, P.num_variables(), "c");
  check_vector(next.b, P.num_equalities(), "b");
  check_vector(next.h, P.num_cone_rows(), "h");
  if (!std::isfinite(next.objective_offset))
    throw std::invalid_argument("objective_offset: not finite");
  SparseMatrix next_a = shaped(next.A, P.num_equalities(), P.num_variables());
  SparseMatrix next_g = shaped(next.G, P.num_cone_rows(), P.num_variables());
  check_matrix(next_a, P.A, "A");
  check_matrix(next_g, P.G, "G");
  const bool matrices_changed = !same_values(next_a, P.A) || !same_values(next_g, P.G);
  P.c = next.c;
  P.b = next.b;
  P.h = next.h;
  P.objective_offset = next.objective_offset;
  P.name = next.name;
  if (matrices_changed) {
    P.A = std::move(next_a);
    P.G = std::move(next_g);
  }
  detail::refresh(*prepared_, options_, matrices_changed);
}

bool Solver::has_shape_of(const ConicProblem& other) const {
  const ConicProblem& P = prepared_->owned;
  if (!same_cones(other.cones, P.cones) || other.num_variables() != P.num_variables() ||
      other.num_equalities() != P.num_equalities() || other.num_cone_rows() != P.num_cone_rows())
    return false;
  return same_pattern(shaped(other.A, P.num_equalities(), P.num_variables()), P.A) &&
         same_pattern(shaped(other.G, P.num_cone_rows(), P.num_variables()), P.G);
}

const ConicProblem& Solver::problem() const {
  return prepared_->problem();
}

}  // namespace qshape::solver
