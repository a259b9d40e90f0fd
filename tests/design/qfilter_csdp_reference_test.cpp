// Every row of ../shared/qfilter/reference.csv reproduced through the SDPA export of our problem
// builder and the external CSDP solver (independent of qshape's engine). Skipped without csdp or
// without the shared data. Rows with nk > 32 take minutes in CSDP and are in the hidden
// "[.slow]" test.
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "qfilter_csdp_support.hpp"
#include "qfilter_reference_support.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "test_data.hpp"

using namespace qshape::filters;
using qshape::testing::CsdpOutcome;

namespace {

void check_rows_with_csdp(const std::filesystem::path& csv, int min_nk, int max_nk) {
  const auto rows = qshape::testing::read_qfilter_reference(csv);
  REQUIRE(rows.size() >= 10);
  int checked = 0;
  for (const auto& row : rows) {
    if (row.nk < min_nk || row.nk > max_nk) continue;
    INFO("reference.csv line " << row.line << ": f0 " << row.f0_hz << " m " << row.m << " nk "
                               << row.nk);
    const QFilterConicProblem built = build_qfilter_sdpa_problem(row.spec());
    const auto r = qshape::testing::run_csdp(built.problem);
    INFO("csdp return code " << r.return_code << "\n" << r.log);
    if (!row.feasible) {
      REQUIRE(r.outcome == CsdpOutcome::infeasible);
      const QFilterDesign d = design_from_solution(built, QFilterStatus::infeasible, {});
      REQUIRE(d.message.find("bounds[0]") != std::string::npos);
      REQUIRE(d.message.find("bounds[1]") != std::string::npos);
      std::printf("qfilter reference line %2d (m=%d nk=%3d): infeasible (reference infeasible)\n",
                  row.line, row.m, row.nk);
    } else {
      REQUIRE(r.outcome == CsdpOutcome::solved);
      const QFilterDesign d = design_from_solution(built, QFilterStatus::optimal, r.x);
      const double rel = std::abs(d.gamma - row.gamma) / row.gamma;
      std::printf("qfilter reference line %2d (m=%d nk=%3d): gamma csdp %.10f ref %.8f rel %.2e\n",
                  row.line, row.m, row.nk, d.gamma, row.gamma, rel);
      CHECK(rel <= 1e-6);
      const QFilterVerification& v = d.verification;
      CHECK(v.hinf_k_relative_error <= 1e-6);
      CHECK(v.constraints_check == CheckOutcome::passed);
      CHECK(v.causality_check == CheckOutcome::passed);
      CHECK(v.lmi_max_eigenvalue <= 1e-7 * d.gamma);
    }
    ++checked;
  }
  REQUIRE(checked > 0);
}

}  // namespace

TEST_CASE("reference.csv rows with nk <= 32 via CSDP on the SDPA export",
          "[qfilter][csdp][reference]") {
  QSHAPE_REQUIRE_SHARED(csv, "qfilter/reference.csv");
  if (!qshape::testing::require_csdp()) return;
  check_rows_with_csdp(csv, 0, 32);
}

TEST_CASE("reference.csv rows with nk > 32 via CSDP (minutes)",
          "[.slow][qfilter][csdp][reference]") {
  QSHAPE_REQUIRE_SHARED(csv, "qfilter/reference.csv");
  if (!qshape::testing::require_csdp()) return;
  check_rows_with_csdp(csv, 33, 1000000);
}
