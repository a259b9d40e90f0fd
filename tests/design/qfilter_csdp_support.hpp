#pragma once
// Test support: solve a conic problem with the external CSDP binary on its SDPA export, as an
// independent solver. Tests call require_csdp() first and return when it is false (skip.hpp).
#include <filesystem>
#include <optional>
#include <string>

#include <Eigen/Core>

#include "qshape/solver/problem.hpp"

namespace qshape::testing {

enum class CsdpOutcome { solved, infeasible, failed };

struct CsdpResult {
  CsdpOutcome outcome = CsdpOutcome::failed;
  int return_code = -1;  // csdp's exit code (0 solved, 2 = our problem infeasible, ...)
  Eigen::VectorXd x;     // CSDP's y = the SDPA variables = qshape's x
  std::string log;       // csdp's stdout
};

// The csdp executable, when installed.
std::optional<std::filesystem::path> find_csdp();

// find_csdp(), or skip_check naming the missing csdp (a failure under CI=true).
bool require_csdp();

// Writes `problem` (which must have an SDPA form) with qshape::solver::io::write_sdpa_file into a
// fresh temporary directory, runs csdp on it (single thread) and reads the solution vector.
CsdpResult run_csdp(const solver::ConicProblem& problem);

}  // namespace qshape::testing
