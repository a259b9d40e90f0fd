#include "support/external_sdp_solver.hpp"

#include <cmath>
#include <fstream>
#include <limits>
#include <sstream>

namespace qshape::bench {
namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

// The rest of the last line that contains `key`, after `key` and an optional '='.
std::string value_after(std::string_view text, std::string_view key) {
  const std::size_t at = text.rfind(key);
  if (at == std::string_view::npos) return {};
  std::string_view rest = text.substr(at + key.size());
  rest = rest.substr(0, rest.find('\n'));
  const std::size_t begin = rest.find_first_not_of(" \t=");
  return begin == std::string_view::npos ? std::string() : std::string(rest.substr(begin));
}

double number_after(std::string_view text, std::string_view key) {
  std::istringstream in(value_after(text, key));
  double value = kNan;
  in >> value;
  return in ? value : kNan;
}

std::string word_after(std::string_view text, std::string_view key) {
  std::istringstream in(value_after(text, key));
  std::string word;
  in >> word;
  return word;
}

// CSDP's exit codes (CSDP user's guide, "return codes").
std::string csdp_status(int exit_code) {
  switch (exit_code) {
    case 0:
      return "success";
    case 1:
      return "primal_infeasible";
    case 2:
      return "dual_infeasible";
    case 3:
      return "partial_success";
    case 4:
      return "max_iterations";
    case 5:
      return "stuck_primal";
    case 6:
      return "stuck_dual";
    case 7:
      return "lack_of_progress";
    case 8:
      return "singular";
    case 9:
      return "nan_or_inf";
    default:
      return "exit_" + std::to_string(exit_code);
  }
}

std::string read_all(const std::filesystem::path& path) {
  std::ifstream in(path);
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace

std::string_view to_string(ExternalSdpSolver solver) {
  return solver == ExternalSdpSolver::csdp ? "csdp" : "sdpa";
}

std::filesystem::path binary_path(ExternalSdpSolver solver) {
  return solver == ExternalSdpSolver::csdp ? "/usr/bin/csdp" : "/usr/bin/sdpa";
}

bool is_installed(ExternalSdpSolver solver) {
  return std::filesystem::exists(binary_path(solver));
}

std::vector<std::string> command_line(ExternalSdpSolver solver,
                                      const std::filesystem::path& problem_file) {
  if (solver == ExternalSdpSolver::csdp)
    return {binary_path(solver).string(), problem_file.string()};
  return {binary_path(solver).string(),
          "-ds",
          problem_file.string(),
          "-o",
          "/dev/null",
          "-numThreads",
          "1"};
}

ExternalSdpReport parse_csdp_output(std::string_view text, int exit_code) {
  ExternalSdpReport report;
  if (text.empty()) return report;
  report.status = csdp_status(exit_code);
  report.relative_gap = number_after(text, "Real Relative Gap:");
  report.solved = exit_code == 0 || (exit_code == 3 && report.relative_gap <= solved_relative_gap);
  const double iterations = number_after(text, "Iter:");
  if (std::isfinite(iterations)) report.iterations = static_cast<int>(iterations);
  report.objective = number_after(text, "Dual objective value:");
  return report;
}

ExternalSdpReport parse_sdpa_output(std::string_view text) {
  ExternalSdpReport report;
  const std::string phase = word_after(text, "phase.value");  // "phase.value  = pdOPT"
  if (phase.empty()) return report;
  report.status = phase;
  report.relative_gap = number_after(text, "relative gap");
  report.solved =
      phase == "pdOPT" || (phase == "pdFEAS" && report.relative_gap <= solved_relative_gap);
  const double iterations = number_after(text, " Iteration =");
  if (std::isfinite(iterations)) report.iterations = static_cast<int>(iterations);
  report.objective = number_after(text, "objValPrimal");
  return report;
}

ExternalSdpRun run_external_sdp_solver(ExternalSdpSolver solver,
                                       const std::filesystem::path& problem_file,
                                       const std::filesystem::path& stdout_file, double timeout_s) {
  ProcessOptions options;
  options.stdout_path = stdout_file;
  options.timeout_s = timeout_s;
  ExternalSdpRun run;
  run.process = run_process(command_line(solver, problem_file), options);
  if (run.process.outcome != ProcessOutcome::exited) {
    run.report.status = std::string(to_string(run.process.outcome));
    return run;
  }
  const std::string text = read_all(stdout_file);
  run.report = solver == ExternalSdpSolver::csdp ? parse_csdp_output(text, run.process.exit_code)
                                                 : parse_sdpa_output(text);
  return run;
}

}  // namespace qshape::bench
