// The memory guard of the optimal Q-filter design (qfilter_memory.hpp): the estimate's sizes
// against the problems the builders make, and designs above the limit refused before anything
// is allocated.
#include <string>

#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_memory.hpp"
#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"

using namespace qshape::filters;

namespace {

QFilterSpec paper(int nk) {
  return QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, nk);
}

QFilterSolveOptions with_formulation(QFilterFormulation formulation) {
  QFilterSolveOptions options;
  options.formulation = formulation;
  return options;
}

}  // namespace

TEST_CASE("memory estimate: the sizes it counts are those of the built problems",
          "[qfilter][memory]") {
  for (const QFilterObjective objective :
       {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf}) {
    for (const int nk : {4, 12, 24}) {
      QFilterSpec spec = paper(nk);
      spec.objective = objective;
      INFO("nk " << nk << ", objective " << static_cast<int>(objective));
      const QFilterReducedProblem reduced = build_qfilter_reduced_problem(spec);
      const double n = static_cast<double>(reduced.layout.order);  // PSD block of the reduced form
      const double p = static_cast<double>(spec.constraints.size());
      // Structured route: 8 (64 n^2 + 12 p n + 9 p^2) bytes with n from the built problem.
      CHECK(estimated_design_bytes(spec, QFilterSolveOptions{}) ==
            Approx(8.0 * (64.0 * n * n + 12.0 * p * n + 9.0 * p * p)).epsilon(1e-12));
      // Generic routes: 8 (4 v^2 + 64 n^2) with v the built problem's variables.
      const double v_reduced = static_cast<double>(reduced.problem.num_variables());
      QFilterSolveOptions dense_reduced = with_formulation(QFilterFormulation::reduced);
      dense_reduced.solver.backend = qshape::solver::BackendKind::dense;
      CHECK(estimated_design_bytes(spec, dense_reduced) ==
            Approx(8.0 * (4.0 * v_reduced * v_reduced + 64.0 * n * n)).epsilon(1e-12));
      if (objective == QFilterObjective::k_hinf) {
        // P in S^{n_k}, the n_k + 1 taps and gamma: the variables of the P form (18).
        const double v_p = static_cast<double>(build_qfilter_problem(spec).problem.num_variables());
        CHECK(estimated_design_bytes(spec, with_formulation(QFilterFormulation::p_form)) ==
              Approx(8.0 * (4.0 * v_p * v_p + 64.0 * n * n)).epsilon(1e-12));
      }
    }
  }
}

TEST_CASE("memory guard: a design above the limit is refused naming fir_order",
          "[qfilter][memory]") {
  QFilterSolveOptions options;
  options.memory_limit_bytes = 1u << 20;  // 1 MiB
  // n_k 64: 8 * 64 * 66^2 bytes = 2.2 MB > 1 MiB.
  REQUIRE_THROWS_WITH(design_optimal_qfilter(paper(64), options),
                      Catch::StartsWith("QFilterSpec.fir_order: n_k = 64 needs about") &&
                          Catch::Contains("more than the memory limit of 1 MiB"));
  // n_k 8: 8 * 64 * 10^2 bytes = 51 kB: designed.
  const QFilterDesign small = design_optimal_qfilter(paper(8), options);
  CHECK(small.status == QFilterStatus::optimal);
  // With the machine's own limit, n_k = 100000 (about 4.7 TiB) is refused at once: without the
  // guard the reduced problem's build would throw std::bad_alloc, or its pages the OOM killer.
  REQUIRE(design_memory_limit_bytes(QFilterSolveOptions{}) > 0.0);
  REQUIRE_THROWS_WITH(design_optimal_qfilter(paper(100000)),
                      Catch::StartsWith("QFilterSpec.fir_order: n_k = 100000 needs about 4.7 TiB"));
  // The P form grows as n_k^4: at n_k 512 the estimate is about 518 GiB.
  REQUIRE_THROWS_WITH(
      design_optimal_qfilter(paper(512), with_formulation(QFilterFormulation::p_form)),
      Catch::Contains("for the P form"));
}

TEST_CASE("memory limit: an explicit limit is used as given", "[qfilter][memory]") {
  QFilterSolveOptions options;
  options.memory_limit_bytes = 123456789;
  CHECK(design_memory_limit_bytes(options) == 123456789.0);
}
