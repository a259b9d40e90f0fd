// Every row of ../shared/qfilter/reference.csv (optima from CVXOPT, CSDP and SDPA on the P form)
// reproduced by the REDUCED form on its default backend (design_optimal_qfilter defaults, the
// structured diagonal_sum backend):
// gamma within 1e-6 relative, infeasible rows infeasible, and the recovered P a certificate of
// the original LMI (18).
#include <chrono>
#include <cmath>
#include <cstdio>

#include <catch2/catch.hpp>

#include "qfilter_reference_support.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "test_data.hpp"

using namespace qshape::filters;

namespace {

// Rows with min_nk <= nk <= max_nk; returns how many were checked.
int check_rows(const std::filesystem::path& csv, int min_nk, int max_nk) {
  int checked = 0;
  double worst = 0.0;
  const auto start = std::chrono::steady_clock::now();
  for (const auto& row : qshape::testing::read_qfilter_reference(csv)) {
    if (row.nk < min_nk || row.nk > max_nk) continue;
    INFO("reference.csv line " << row.line << ": f0 " << row.f0_hz << " m " << row.m << " nk "
                               << row.nk);
    const QFilterDesign d = design_optimal_qfilter(row.spec());
    INFO(d.message);
    CHECK(d.formulation == QFilterFormulation::reduced);
    if (!row.feasible) {
      CHECK(d.status == QFilterStatus::infeasible);
      CHECK(d.message.find("bounds[0]") != std::string::npos);
      CHECK(d.message.find("bounds[1]") != std::string::npos);
      std::printf("qfilter reduced line %2d (m=%d nk=%3d): %s, %d it, %.3f s (%s)\n", row.line,
                  row.m, row.nk, std::string(to_string(d.status)).c_str(), d.iterations,
                  d.solve_time_s, d.solver_backend.c_str());
    } else {
      CHECK(d.status == QFilterStatus::optimal);
      if (!has_design(d.status)) {
        std::printf("qfilter reduced line %2d (m=%d nk=%3d): status %s (%s)\n", row.line, row.m,
                    row.nk, std::string(to_string(d.status)).c_str(), d.solver_backend.c_str());
        continue;
      }
      const double rel = std::abs(d.gamma - row.gamma) / row.gamma;
      worst = std::max(worst, rel);
      std::printf(
          "qfilter reduced line %2d (m=%d nk=%3d): gamma %.10f ref %.8f rel %.2e, %d it, %.3f s "
          "(%s)\n",
          row.line, row.m, row.nk, d.gamma, row.gamma, rel, d.iterations, d.solve_time_s,
          d.solver_backend.c_str());
      CHECK(rel <= 1e-6);
      const QFilterVerification& v = d.verification;
      INFO("lmi " << v.lmi_max_eigenvalue << " hinf_k " << v.hinf_k);
      CHECK(v.lmi_certificate == LmiCertificate::bounded_real_18);
      CHECK(v.lmi_check == CheckOutcome::passed);
      CHECK(v.hinf_k_check == CheckOutcome::passed);
      CHECK(v.constraints_check == CheckOutcome::passed);
      CHECK(v.causality_check == CheckOutcome::passed);
    }
    ++checked;
  }
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::printf("qfilter reduced rows nk in [%d, %d]: %d rows, worst rel %.2e, %.2f s total\n",
              min_nk, max_nk, checked, worst, seconds);
  return checked;
}

}  // namespace

// All rows, nk = 64 and 128 included: about 2 s on the structured backend (the P form takes
// minutes at nk = 128 on the generic engine).
TEST_CASE("reference.csv rows by the reduced form", "[qfilter][reduced][reference]") {
  QSHAPE_REQUIRE_SHARED(csv, "qfilter/reference.csv");
  REQUIRE(check_rows(csv, 0, 1000000) >= 15);
}
