// `qshape solve FILE`: reads an SDPA (.dat-s, .dat) or CBF (.cbf) file and solves it with the
// conic engine. Objectives are reported in the file's convention: for SDPA files that is SDPA's
// (objective_primal is what SDPA prints as objValPrimal, objective_dual its objValDual).
#include <cmath>
#include <cstddef>
#include <iostream>
#include <limits>
#include <map>
#include <stdexcept>
#include <string>

#include <nlohmann/json.hpp>

#include "commands/commands.hpp"
#include "output/json_number.hpp"
#include "qshape/solver/io/problem_file.hpp"
#include "qshape/solver/solve.hpp"

namespace qshape::cli {
namespace {

namespace io = qshape::solver::io;
using experiments::json_number;
using solver::BackendKind;
using solver::SolverStatus;

struct SolveArguments {
  std::string file;
  bool json = false;
  double tolerance = 0.0;
  bool tolerance_given = false;  // false: the engine's default tolerances
  int max_iterations = -1;       // negative: the engine's default
  BackendKind backend = BackendKind::automatic;
  std::string direction = "auto";    // auto, nt, hkm or hkm-dual (psd_direction.hpp)
  std::size_t memory_limit_mib = 0;  // 0: this machine's memory
};

solver::Options make_options(const SolveArguments& args) {
  solver::Options options;
  if (args.tolerance_given) {
    if (!(args.tolerance > 0.0) || !std::isfinite(args.tolerance))
      throw std::invalid_argument("--tol: must be a positive finite number");
    options.tolerances.gap_abs = args.tolerance;
    options.tolerances.gap_rel = args.tolerance;
    options.tolerances.feasibility = args.tolerance;
    options.tolerances.infeasibility = args.tolerance;
  }
  if (args.max_iterations >= 0) options.max_iterations = args.max_iterations;
  options.backend = args.backend;
  options.psd_direction = args.direction == "hkm"        ? solver::PsdDirection::hkm
                          : args.direction == "hkm-dual" ? solver::PsdDirection::hkm_dual
                          : args.direction == "nt"       ? solver::PsdDirection::nesterov_todd
                                                         : solver::PsdDirection::automatic;
  options.memory_limit_bytes = args.memory_limit_mib * 1048576;
  if (!args.json) {
    options.verbosity = 1;
    options.log_stream = &std::cout;
  }
  options.validate();
  return options;
}

nlohmann::json to_json(const io::ProblemFile& file, const solver::SolveResult& result) {
  nlohmann::json dimacs = nlohmann::json::array();
  for (const double e : result.dimacs_errors) dimacs.push_back(json_number(e));
  const solver::SolveTimings& t = result.timings;
  const nlohmann::json timings = {
      {"setup_s", t.setup_s},
      {"residuals_s", t.residuals_s},
      {"factor_s", t.factor_s},
      {"kkt_solve_s", t.kkt_solve_s},
      {"step_length_s", t.step_length_s},
      {"scaling_s", t.scaling_s},
      {"finish_s", t.finish_s},
      {"other_s", t.other_s},
  };
  return {
      {"file", file.problem.name},
      {"status", std::string(solver::to_string(result.status))},
      {"objective_primal",
       json_number(io::objective_in_file_convention(file, result.objective_primal))},
      {"objective_dual",
       json_number(io::objective_in_file_convention(file, result.objective_dual))},
      {"iterations", result.iterations},
      {"solve_time_s", result.solve_time_s},
      {"timings", timings},
      {"dimacs_errors", dimacs},
      {"backend", result.backend},
      {"psd_direction", std::string(solver::to_string(result.psd_direction))},
      {"message", result.message},
  };
}

// The engine's log (verbosity 1, on stdout) already ends with result.full_report().
void print_summary(const io::ProblemFile& file, const solver::SolveResult& result) {
  if (file.sense == io::ObjectiveSense::maximize)
    std::cout << "The file maximises; objectives in its convention: primal "
              << io::objective_in_file_convention(file, result.objective_primal) << ", dual "
              << io::objective_in_file_convention(file, result.objective_dual) << "\n";
}

ExitCode run_solve(const SolveArguments& args) {
  io::ProblemFile file;
  solver::Options options;
  try {
    options = make_options(args);
    file = io::read_problem_file(args.file);
  } catch (const std::invalid_argument& e) {
    std::cerr << "qshape solve: error: " << e.what() << "\n";
    return ExitCode::bad_input;
  }
  if (!args.json) {
    const auto& p = file.problem;
    std::cout << "qshape solve " << args.file << ": " << p.num_variables() << " variables, "
              << p.num_equalities() << " equalities, " << p.num_cone_rows() << " cone rows in "
              << p.cones.size() << " cones\n";
  }
  solver::SolveResult result;
  try {
    result = solver::solve(file.problem, options);
  } catch (const std::invalid_argument& e) {  // the problem failed the engine's validation
    std::cerr << "qshape solve: error: " << e.what() << "\n";
    return ExitCode::bad_input;
  }
  if (args.json) {
    std::cout << to_json(file, result).dump() << "\n";
  } else {
    print_summary(file, result);
  }
  return result.status == SolverStatus::numerical_error ? ExitCode::numerical_failure
                                                        : ExitCode::success;
}

}  // namespace

void register_solve_command(CLI::App& app, CommandContext& context) {
  auto* cmd = app.add_subcommand("solve", "Solve a conic problem file (.dat-s, .dat, .cbf)");
  auto args = std::make_shared<SolveArguments>();
  cmd->add_option("FILE", args->file, "SDPA sparse (.dat-s), SDPA dense (.dat) or CBF (.cbf)")
      ->required();
  cmd->add_flag("--json", args->json, "Print one JSON object instead of the log and summary");
  auto* tolerance =
      cmd->add_option("--tol", args->tolerance,
                      "Gap, feasibility and infeasibility tolerance (default: the engine's, 1e-8)");
  cmd->add_option("--max-iter", args->max_iterations, "Iteration limit (default: the engine's)")
      ->check(CLI::NonNegativeNumber);
  const std::map<std::string, BackendKind> backends{{"auto", BackendKind::automatic},
                                                    {"sparse-ldl", BackendKind::sparse_ldl},
                                                    {"dense", BackendKind::dense},
                                                    {"schur", BackendKind::schur},
                                                    {"diagonal-sum", BackendKind::diagonal_sum}};
  cmd->add_option("--backend", args->backend,
                  "KKT backend: auto, sparse-ldl, dense, schur or diagonal-sum (one PSD block "
                  "with diagonal-sum constraints, see diagonal_sum_structure.hpp)")
      ->transform(CLI::CheckedTransformer(backends, CLI::ignore_case));
  cmd->add_option("--direction", args->direction,
                  "Search direction in the PSD blocks: auto (default: hkm-dual on the schur "
                  "backend with a PSD block of order >= 150, else nt), nt, hkm (H(U) = "
                  "sym(S U Z^-1); sparse-ldl, diagonal-sum) or hkm-dual (H^-1(U) = "
                  "sym(Z U S^-1), CSDP's for SDPA files; schur)")
      ->check(CLI::IsMember({"auto", "nt", "hkm", "hkm-dual"}));
  cmd->add_option("--memory-limit-mib", args->memory_limit_mib,
                  "Refuse (exit 2) a problem whose estimated memory on its backend exceeds this "
                  "many MiB (default 0: this machine's memory)")
      ->check(CLI::Range(std::size_t{0}, std::size_t{1} << 40));
  cmd->callback([args, tolerance, &context]() {
    args->tolerance_given = tolerance->count() > 0;
    context.exit_code = run_solve(*args);
  });
}

}  // namespace qshape::cli
