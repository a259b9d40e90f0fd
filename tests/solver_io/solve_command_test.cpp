// `qshape solve`: exit codes, the JSON keys and objectives in the file's convention, run through
// the qshape_experiments library (CLI::App) and through the built binary.
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "commands/commands.hpp"

namespace fs = std::filesystem;
using qshape::cli::ExitCode;

namespace {

// Written to a private name and renamed into place: ctest runs the test cases as parallel
// processes, several of which write the same file, and a reader must never see it half written.
fs::path temp_file(const std::string& name, const std::string& text) {
  const fs::path dir = fs::temp_directory_path() / "qshape_solve_command_test";
  fs::create_directories(dir);
  const fs::path path = dir / name;
  const fs::path partial = dir / (name + "." + std::to_string(::getpid()) + ".partial");
  std::ofstream(partial) << text;
  fs::rename(partial, path);
  return path;
}

struct RunResult {
  ExitCode code = ExitCode::failure;
  std::string out, err;
};

// Runs `qshape solve ARGS...` in-process, capturing std::cout and std::cerr.
RunResult run_solve(std::vector<std::string> args) {
  CLI::App app{"qshape"};
  qshape::cli::CommandContext context;
  qshape::cli::register_solve_command(app, context);
  args.insert(args.begin(), "solve");
  std::reverse(args.begin(), args.end());  // CLI11 takes the arguments in reverse order
  std::ostringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  RunResult result;
  try {
    app.parse(args);
    result.code = context.exit_code;
  } catch (const CLI::ParseError&) {
    result.code = ExitCode::bad_input;  // what main() returns for a parse error
  }
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  result.out = out.str();
  result.err = err.str();
  return result;
}

// min x1 + x2  s.t.  diag(x1 - 1, x2 - 2) >= 0: optimum 3 at (1, 2), by inspection.
const char* const small_lp = "2\n1\n-2\n1 1\n0 1 1 1 1\n0 1 2 2 2\n1 1 1 1 1\n2 1 2 2 1\n";
// min x  s.t.  x - 1 >= 0 and -x - 1 >= 0: no feasible x (primal infeasible in SDPA's sense).
const char* const infeasible_lp = "1\n1\n-2\n1\n0 1 1 1 1\n0 1 2 2 1\n1 1 1 1 1\n1 1 2 2 -1\n";
// CBF: max x  s.t.  x - 2 <= 0 (L-): the file's optimum is 2.
const char* const max_cbf =
    "VER\n3\nOBJSENSE\nMAX\nVAR\n1 1\nF 1\nCON\n1 1\nL- 1\n"
    "OBJACOORD\n1\n0 1\nACOORD\n1\n0 0 1\nBCOORD\n1\n0 -2\n";

}  // namespace

TEST_CASE("qshape solve --json prints one object with the documented keys", "[cli]") {
  const RunResult r = run_solve({temp_file("small.dat-s", small_lp).string(), "--json"});
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.code == ExitCode::success);
  const nlohmann::json j = nlohmann::json::parse(r.out);
  for (const char* key : {"status", "objective_primal", "objective_dual", "iterations",
                          "solve_time_s", "timings", "dimacs_errors", "backend"})
    CHECK(j.contains(key));
  CHECK(j["dimacs_errors"].size() == 6);
  // The phases (SolveResult::timings) lie inside the solve's wall clock.
  double phases = 0.0;
  for (const char* key : {"setup_s", "residuals_s", "factor_s", "kkt_solve_s", "step_length_s",
                          "scaling_s", "finish_s", "other_s"}) {
    REQUIRE(j["timings"].contains(key));
    CHECK(j["timings"][key].get<double>() >= 0.0);
    phases += j["timings"][key].get<double>();
  }
  CHECK(phases == Approx(j["solve_time_s"].get<double>()).epsilon(1e-9).margin(1e-12));
  CHECK(j["status"] == "optimal");
  CHECK(j["objective_primal"].get<double>() == Approx(3.0).epsilon(1e-7));
  CHECK(j["objective_dual"].get<double>() == Approx(3.0).epsilon(1e-7));
}

TEST_CASE("qshape solve without --json prints a log and a summary", "[cli]") {
  const RunResult r = run_solve({temp_file("small.dat-s", small_lp).string(), "--max-iter", "50",
                                 "--tol", "1e-9", "--backend", "dense"});
  INFO("stdout: " << r.out << "\nstderr: " << r.err);
  REQUIRE(r.code == ExitCode::success);
  CHECK(r.out.find("qshape solve") != std::string::npos);
  // The summary (the engine's log ends with it) once, with the optimum 3 of the inspection above.
  const std::string summary = "optimal: primal 3";
  const std::size_t first = r.out.find(summary);
  REQUIRE(first != std::string::npos);
  CHECK(r.out.find(summary, first + 1) == std::string::npos);
  CHECK(r.out.find("DIMACS errors") != std::string::npos);
}

TEST_CASE("qshape solve: infeasible is a status (exit 0), maximising files keep their sign",
          "[cli]") {
  const RunResult infeasible =
      run_solve({temp_file("infeasible.dat-s", infeasible_lp).string(), "--json"});
  INFO("stdout: " << infeasible.out << "\nstderr: " << infeasible.err);
  REQUIRE(infeasible.code == ExitCode::success);
  CHECK(nlohmann::json::parse(infeasible.out)["status"] == "primal_infeasible");

  const RunResult maximum = run_solve({temp_file("max.cbf", max_cbf).string(), "--json"});
  INFO("stdout: " << maximum.out << "\nstderr: " << maximum.err);
  REQUIRE(maximum.code == ExitCode::success);
  CHECK(nlohmann::json::parse(maximum.out)["objective_primal"].get<double>() ==
        Approx(2.0).epsilon(1e-7));
}

TEST_CASE("qshape solve: bad input gives exit code 2 and the message on stderr", "[cli]") {
  const RunResult missing = run_solve({"/nonexistent/problem.dat-s"});
  CHECK(missing.code == ExitCode::bad_input);
  CHECK(missing.err.find("cannot open") != std::string::npos);

  const RunResult malformed =
      run_solve({temp_file("malformed.dat-s", "2\n1\n2\n1 1\n0 1 3 1 1.0\n").string(), "--json"});
  CHECK(malformed.code == ExitCode::bad_input);
  CHECK(malformed.err.find("malformed.dat-s:5:") != std::string::npos);
  CHECK(malformed.out.empty());

  const RunResult cbf = run_solve({temp_file("malformed.cbf", "VER\n3\nVAR\n1 1\nF 2\n").string()});
  CHECK(cbf.code == ExitCode::bad_input);
  CHECK(cbf.err.find("malformed.cbf:5:") != std::string::npos);

  CHECK(run_solve({temp_file("problem.txt", small_lp).string()}).code == ExitCode::bad_input);
  const std::string good = temp_file("small.dat-s", small_lp).string();
  CHECK(run_solve({good, "--tol", "-1"}).code == ExitCode::bad_input);
  CHECK(run_solve({good, "--tol", "nan"}).code == ExitCode::bad_input);
  CHECK(run_solve({good, "--backend", "magic"}).code == ExitCode::bad_input);
  CHECK(run_solve({good, "--max-iter", "-3"}).code == ExitCode::bad_input);
}

TEST_CASE("the qshape binary returns the exit codes of qshape solve", "[cli]") {
  const auto exit_code = [](const std::string& args) {
    const std::string command =
        std::string(QSHAPE_CLI_BINARY) + " solve " + args + " > /dev/null 2>&1";
    const int status = std::system(command.c_str());
    REQUIRE(WIFEXITED(status));
    return WEXITSTATUS(status);
  };
  CHECK(exit_code(temp_file("small.dat-s", small_lp).string() + " --json") == 0);
  CHECK(exit_code(temp_file("infeasible.dat-s", infeasible_lp).string()) == 0);
  CHECK(exit_code(temp_file("truncated.dat-s", "2\n1\n2\n1").string()) == 2);
  CHECK(exit_code(temp_file("nan.dat-s", "1\n1\n1\n1\n1 1 1 1 nan\n").string()) == 2);
  CHECK(exit_code("--backend magic " + temp_file("small.dat-s", small_lp).string()) == 2);
}

TEST_CASE("qshape solve --direction: hkm-dual on the Schur backend, bad pairs exit 2", "[cli]") {
  const std::string good = temp_file("small.dat-s", small_lp).string();
  for (const char* direction : {"auto", "nt", "hkm", "hkm-dual"}) {
    const RunResult r = run_solve({good, "--json", "--direction", direction});
    INFO(direction << " stdout: " << r.out << "\nstderr: " << r.err);
    REQUIRE(r.code == ExitCode::success);
    const nlohmann::json j = nlohmann::json::parse(r.out);
    CHECK(j["status"] == "optimal");
    CHECK(j["objective_primal"].get<double>() == Approx(3.0).epsilon(1e-7));
    // auto takes NT here (no PSD block of the threshold order).
    const std::string expected = std::string(direction) == "auto" ? "nt" : direction;
    CHECK(j["psd_direction"] == expected);
    if (std::string(direction) == "hkm-dual") CHECK(j["backend"] == "schur");
  }
  const RunResult dense = run_solve({good, "--direction", "hkm-dual", "--backend", "dense"});
  CHECK(dense.code == ExitCode::bad_input);
  CHECK(dense.err.find("options.psd_direction") != std::string::npos);
  CHECK(run_solve({good, "--direction", "sideways"}).code == ExitCode::bad_input);
}
