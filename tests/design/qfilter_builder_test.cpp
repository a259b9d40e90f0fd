// The Q-filter formulations written on solver::ProblemBuilder: the names of their blocks and
// constraints, the diagonal-sum description the reduced form carries, and agreement of the full
// (P form) and reduced problems on the optimal gamma (two independent formulations).
#include <cmath>
#include <memory>
#include <stdexcept>
#include <string>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/solver/diagonal_sum_structure.hpp"
#include "qshape/solver/solve.hpp"

using namespace qshape::filters;
namespace solver = qshape::solver;

namespace {

QFilterSpec spec_with_bound(int m, int nk) {
  QFilterSpec spec = QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, m, nk);
  spec.bounds.push_back(QPointBound{3000.0, -20.0});
  return spec;
}

}  // namespace

TEST_CASE("reduced builder attaches the diagonal-sum description", "[qfilter][builder]") {
  for (auto objective : {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf}) {
    QFilterSpec spec = spec_with_bound(2, 7);
    spec.objective = objective;
    const QFilterReducedProblem r = build_qfilter_reduced_problem(spec);
    REQUIRE(r.structure != nullptr);
    CHECK(r.structure->kind() == "diagonal_sum");
    CHECK(std::dynamic_pointer_cast<const solver::DiagonalSumDescription>(r.structure));
    CHECK_FALSE(r.structure->mismatch(r.problem).has_value());
    // The description is not a label: it refuses the P form, which lacks the structure.
    CHECK(r.structure->mismatch(build_qfilter_problem(spec).problem).has_value());
  }
}

TEST_CASE("builder layouts find the named blocks and constraints", "[qfilter][builder]") {
  QFilterSpec spec = spec_with_bound(2, 7);
  spec.lmi_form = LmiForm::p_form_with_positivity;
  const QFilterConicProblem full = build_qfilter_problem(spec);
  const solver::ProblemLayout& f = full.builder_layout;
  CHECK(f.block("taps").offset() == full.layout.free_tap_offset);
  CHECK(f.block("taps").size() == spec.fir_order + 1);
  CHECK(f.block("gamma").offset() == full.layout.gamma_index);
  CHECK(f.block("P").offset() == full.layout.p_offset);
  CHECK(f.block("P").matrix_order() == full.realisation.states());
  CHECK(f.block("P").offset() + f.block("P").size() == full.problem.num_variables());
  CHECK(f.constraint("brl").cone == full.layout.lmi_cone);
  CHECK(f.constraint("brl").matrix_order == full.realisation.states() + 2);
  CHECK(f.constraint("P").cone == full.layout.positivity_cone);
  CHECK(f.constraint("bounds[0][0]").cone == full.layout.first_magnitude_cone);
  CHECK(f.constraint("causality[1]").first_row == 1);
  CHECK_THROWS_AS(f.block("theta"), std::invalid_argument);

  const QFilterReducedProblem reduced = build_qfilter_reduced_problem(spec);
  const solver::ProblemLayout& r = reduced.builder_layout;
  const solver::VariableBlock& x = r.block("X");
  CHECK(x.matrix_order() == reduced.layout.order);
  CHECK(x.size() == reduced.problem.num_variables());
  CHECK(x.svec_index(reduced.layout.fir_length, reduced.layout.fir_length) ==
        reduced.layout.corner_index);
  CHECK(x.svec_index(reduced.layout.fir_length, 3) == reduced.layout.border_index(3));
  CHECK(r.constraint("X").cone == reduced.layout.psd_cone);
  CHECK(r.constraint("causality[0]").first_row == reduced.layout.causality_row_offset);
  CHECK(r.constraint("bounds[0][0]").cone == reduced.layout.first_magnitude_cone);
  CHECK(r.constraint("bounds[2][0]").cone == reduced.layout.first_magnitude_cone + 2);
}

TEST_CASE("full and reduced builders give the same optimal gamma", "[qfilter][builder]") {
  // The paper's objective ||K||_inf; the sensitivity objectives are solved less accurately in the
  // reduced form (qfilter_optimal.cpp), so 1e-8 is asked of this one.
  const QFilterSpec spec = spec_with_bound(2, 10);
  const QFilterConicProblem full = build_qfilter_problem(spec);
  const solver::SolveResult a = solver::solve(full.problem);
  const QFilterReducedProblem reduced = build_qfilter_reduced_problem(spec);
  solver::Options options;
  options.known_structure = reduced.structure;
  const solver::SolveResult b = solver::solve(reduced.problem, options);
  REQUIRE(a.status == solver::SolverStatus::optimal);
  REQUIRE(b.status == solver::SolverStatus::optimal);
  CHECK(a.backend != "diagonal_sum");
  CHECK(b.backend == "diagonal_sum");
  INFO("full " << full.gamma(a.x) << ", reduced " << reduced.gamma(b.x));
  CHECK(std::abs(full.gamma(a.x) - reduced.gamma(b.x)) <= 1e-8);
}
