// SDPLIB acceptance: every problem of ../shared/sdplib ends with the status of optimal.csv in
// SDPA's convention, at least as good as the floor of its row in
// tests/reference/solver_io/sdplib_expected_status.csv (next to CSDP 6.2's verdict on the same
// file), the solved ones within the row's tolerance_rel of the published optimum with DIMACS
// errors <= 1e-7 when optimal, and the infeasible ones with a certificate verified here
// independently of the engine. For every solved
// row, F(x) = h - G x is checked for cone membership by eigenvalues computed here; a row below the
// published window passes only with a strictly feasible x (which proves the reference wrong).
// One ctest per problem (tests/solver_io/CMakeLists.txt sets QSHAPE_SDPLIB_PROBLEM and runs the
// hidden test [.sdplib]); the visible test checks the data set itself.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"
#include "test_data.hpp"

using namespace qshape::solver;

namespace {

struct SdplibRow {
  std::string problem;
  Index m = 0, n = 0;          // variables, sum of block orders
  std::string optimum;         // a number, "primal infeasible" or "dual infeasible"
  double tolerance_rel = 0.0;  // 0 for the infeasible rows
};

std::vector<SdplibRow> read_optimal_csv(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header: problem,m,n,optimal_sdpa_convention,tolerance_rel
  std::vector<SdplibRow> rows;
  while (std::getline(in, line)) {
    if (line.empty()) continue;
    std::vector<std::string> fields;
    std::stringstream ss(line);
    for (std::string field; std::getline(ss, field, ',');) fields.push_back(field);
    fields.resize(5);
    SdplibRow row{fields[0], std::stol(fields[1]), std::stol(fields[2]), fields[3],
                  fields[4].empty() ? 0.0 : std::stod(fields[4])};
    rows.push_back(row);
  }
  return rows;
}

// problem -> expected_qshape_status of sdplib_expected_status.csv ('#' lines are its header).
std::map<std::string, std::string> read_expected_status() {
  const auto path = qshape::testing::reference_dir() / "solver_io" / "sdplib_expected_status.csv";
  std::ifstream in(path);
  REQUIRE(in.good());
  std::map<std::string, std::string> expected;
  for (std::string line; std::getline(in, line);) {
    if (line.empty() || line[0] == '#' || line.rfind("problem,", 0) == 0) continue;
    std::stringstream ss(line);
    std::string problem, status;
    std::getline(ss, problem, ',');
    std::getline(ss, status, ',');
    expected[problem] = status;
  }
  return expected;
}

// The statuses an expected status accepts: it is a floor, so the better status of the same
// kind passes too (optimal on an almost_optimal row, a certificate on an almost_ one).
std::vector<SolverStatus> accepted_statuses(const std::string& floor) {
  using S = SolverStatus;
  if (floor == "optimal") return {S::optimal};
  if (floor == "almost_optimal") return {S::optimal, S::almost_optimal};
  if (floor == "primal_infeasible") return {S::primal_infeasible};
  if (floor == "almost_primal_infeasible")
    return {S::primal_infeasible, S::almost_primal_infeasible};
  if (floor == "dual_infeasible") return {S::dual_infeasible};
  if (floor == "almost_dual_infeasible") return {S::dual_infeasible, S::almost_dual_infeasible};
  return {};
}

// The floor's kind agrees with optimal.csv: a number is solved, an infeasibility is certified.
bool floor_matches_optimum(const std::string& floor, const std::string& optimum) {
  if (optimum == "primal infeasible") return floor.find("primal_infeasible") != std::string::npos;
  if (optimum == "dual infeasible") return floor.find("dual_infeasible") != std::string::npos;
  return floor == "optimal" || floor == "almost_optimal";
}

// Smallest eigenvalue of v over the cones, computed here (not with the engine's cone code).
double smallest_cone_eigenvalue(const std::vector<ConeSpec>& cones, const Vector& v) {
  double smallest = std::numeric_limits<double>::infinity();
  Index offset = 0;
  for (const ConeSpec& cone : cones) {
    const auto block = v.segment(offset, cone.size());
    switch (cone.kind) {
      case ConeKind::nonnegative:
        smallest = std::min(smallest, block.minCoeff());
        break;
      case ConeKind::second_order:
        smallest = std::min(smallest, block(0) - block.tail(cone.dim - 1).norm());
        break;
      case ConeKind::psd: {
        Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(smat(block, cone.dim),
                                                           Eigen::EigenvaluesOnly);
        smallest = std::min(smallest, eig.eigenvalues().minCoeff());
        break;
      }
    }
    offset += cone.size();
  }
  return smallest;
}

// (y, z) with A'y + G'z = 0, z in K, b'y + h'z < 0 proves (P) infeasible (Farkas).
void check_primal_certificate(const ConicProblem& p, const SolveResult& r) {
  const double gap = p.b.dot(r.y) + p.h.dot(r.z);
  const double scale = std::abs(gap);
  REQUIRE(gap < 0.0);
  const Vector residual = p.A.transpose() * r.y + p.G.transpose() * r.z;
  const double relative_residual = residual.norm() / scale / std::max(1.0, p.c.norm());
  const double margin = smallest_cone_eigenvalue(p.cones, r.z) / scale;
  std::cout << "  certificate: b'y + h'z = " << gap
            << ", ||A'y + G'z|| / |b'y + h'z| = " << residual.norm() / scale
            << ", min eig(z) / |b'y + h'z| = " << margin << "\n";
  CHECK(relative_residual <= 1e-6);
  CHECK(margin >= -1e-6);
}

// x with A x = 0, -G x in K, c'x < 0 proves (D) infeasible ((P) unbounded if feasible).
void check_dual_certificate(const ConicProblem& p, const SolveResult& r) {
  const double cx = p.c.dot(r.x);
  const double scale = std::abs(cx);
  REQUIRE(cx < 0.0);
  const double equality = p.A.rows() > 0 ? (p.A * r.x).norm() / scale : 0.0;
  const Vector minus_gx = -(p.G * r.x);
  const double margin = smallest_cone_eigenvalue(p.cones, minus_gx) / scale;
  std::cout << "  certificate: c'x = " << cx << ", ||A x|| / |c'x| = " << equality
            << ", min eig(-G x) / |c'x| = " << margin << "\n";
  CHECK(equality <= 1e-6);
  CHECK(margin >= -1e-6 * std::max(1.0, p.h.norm()));
}

}  // namespace

TEST_CASE("SDPLIB data: every row of optimal.csv has a file of the stated size", "[sdplib_data]") {
  QSHAPE_REQUIRE_SHARED(csv, "sdplib/optimal.csv");
  const std::vector<SdplibRow> rows = read_optimal_csv(csv);
  REQUIRE(rows.size() >= 20);
  const std::map<std::string, std::string> expected = read_expected_status();
  CHECK(expected.size() == rows.size());
  for (const SdplibRow& row : rows) {
    INFO(row.problem);
    REQUIRE(expected.count(row.problem) == 1);
    const std::string& floor = expected.at(row.problem);
    INFO("expected status " << floor);
    CHECK_FALSE(accepted_statuses(floor).empty());
    CHECK(floor_matches_optimum(floor, row.optimum));
    const io::ProblemFile file = io::read_sdpa_file(csv.parent_path() / (row.problem + ".dat-s"));
    CHECK(file.problem.num_variables() == row.m);
    Index order_sum = 0;
    for (const ConeSpec& cone : file.problem.cones) order_sum += cone.dim;
    CHECK(order_sum == row.n);
    CHECK_NOTHROW(validate(file.problem));
  }
}

TEST_CASE("SDPLIB problem (QSHAPE_SDPLIB_PROBLEM) solves as published", "[.sdplib]") {
  const char* name = std::getenv("QSHAPE_SDPLIB_PROBLEM");
  if (name == nullptr)
    return qshape::testing::skip_check("set QSHAPE_SDPLIB_PROBLEM (ctest -L sdplib does)",
                                       qshape::testing::SkipKind::not_applicable);
  QSHAPE_REQUIRE_SHARED(csv, "sdplib/optimal.csv");
  std::optional<SdplibRow> row;
  for (const SdplibRow& r : read_optimal_csv(csv))
    if (r.problem == name) row = r;
  REQUIRE(row.has_value());
  const io::ProblemFile file = io::read_sdpa_file(csv.parent_path() / (row->problem + ".dat-s"));
  const ConicProblem& p = file.problem;
  const SolveResult result = solve(p);
  double max_dimacs = 0.0;
  for (const double e : result.dimacs_errors) max_dimacs = std::max(max_dimacs, std::abs(e));
  std::cout << "SDPLIB " << row->problem << ": status " << to_string(result.status)
            << ", objective " << result.objective_primal << " (dual " << result.objective_dual
            << "), published " << row->optimum << ", iterations " << result.iterations << ", time "
            << result.solve_time_s << " s, backend " << result.backend << ", max |DIMACS| "
            << max_dimacs << "\n  " << result.message << "\n";

  // The status floor of sdplib_expected_status.csv: a row expected optimal fails on
  // almost_optimal; a row expected almost_optimal passes on optimal and says so.
  const std::map<std::string, std::string> expected = read_expected_status();
  REQUIRE(expected.count(row->problem) == 1);
  const std::string& floor = expected.at(row->problem);
  const std::vector<SolverStatus> accepted = accepted_statuses(floor);
  INFO("status " << to_string(result.status) << ", expected at least " << floor);
  REQUIRE(std::find(accepted.begin(), accepted.end(), result.status) != accepted.end());
  std::cout << "  status " << to_string(result.status) << ", expected at least " << floor;
  if (to_string(result.status) != floor)
    std::cout << ": better than the floor (raise it in sdplib_expected_status.csv)";
  std::cout << "\n";

  if (row->optimum == "primal infeasible") {
    check_primal_certificate(p, result);
    return;
  }
  if (row->optimum == "dual infeasible") {
    check_dual_certificate(p, result);
    return;
  }
  const double optimum = std::stod(row->optimum);
  const double rel_error = std::abs(result.objective_primal - optimum) / std::abs(optimum);
  std::cout << "  relative error " << rel_error << " (tolerance " << row->tolerance_rel << ")\n";
  REQUIRE(is_solved(result.status));

  // Cone membership of x itself, F(x) = h - G x in K, by eigenvalues computed here (not with the
  // engine's cone code and not from the returned s), as a primal residual: the violation
  // -min eig F(x) / max(1, ||h||) within the feasibility tolerance of the status.
  const Vector slack = p.h - p.G * result.x;
  const double margin = smallest_cone_eigenvalue(p.cones, slack);
  const double violation = std::max(0.0, -margin) / std::max(1.0, p.h.norm());
  std::cout << "  min eig F(x) = " << margin << ", violation " << violation << "\n";
  const Options defaults;
  if (result.status == SolverStatus::optimal) {
    CHECK(violation <= defaults.tolerances.feasibility);
  } else {
    CHECK(violation <= defaults.reduced_tolerances.feasibility);
  }

  const double window_low = optimum - row->tolerance_rel * std::abs(optimum);
  if (rel_error > row->tolerance_rel && result.objective_primal < window_low) {
    // Below the published window of a minimisation: if x is strictly feasible, the published
    // value cannot be the minimum (SDPLIB's hinf5 and hinf6 carry too few digits for this).
    std::cout << "  objective below the published window (" << window_low << ")\n";
    CHECK(margin > 0.0);
    WARN("published optimum is not a lower bound: x with min eig F(x) = "
         << margin << " > 0 has objective " << result.objective_primal << " < " << window_low);
    return;
  }
  CHECK(rel_error <= row->tolerance_rel);
  if (result.status == SolverStatus::optimal) {
    for (int k = 0; k < 6; ++k) {
      INFO("DIMACS error " << k + 1);
      CHECK(std::abs(result.dimacs_errors[static_cast<std::size_t>(k)]) <= 1e-7);
    }
  } else {
    WARN("almost_optimal: " << result.message);
  }
}
