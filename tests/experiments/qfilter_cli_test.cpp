// `qshape qfilter` driven in-process through its CLI11 registration, with the error handling of
// src/main.cpp (CLI11 parse errors and std::invalid_argument -> exit code 2): the documented --json
// keys, bad input naming the flag, the structured and generic backends agreeing, and the SDPA
// exports of both forms.
#include <unistd.h>

#include <atomic>
#include <cmath>
#include <complex>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "case_study/q_design_step.hpp"
#include "commands/commands.hpp"
#include "config/case_study_config.hpp"
#include "qfilter_cli_run.hpp"
#include "qshape/solver/io/sdpa_format.hpp"
#include "qshape/solver/solve.hpp"
#include "test_data.hpp"

namespace {

using qshape::testing::CliRun;
using qshape::testing::run_qfilter;

const std::vector<std::string> kPaper = {"--fs", "26400", "--f0", "1000",
                                         "--bw", "400",   "--m",  "2"};

std::vector<std::string> paper(std::vector<std::string> extra) {
  std::vector<std::string> a = kPaper;
  a.insert(a.end(), extra.begin(), extra.end());
  return a;
}

std::filesystem::path temp_file(const std::string& name) {
  return qshape::testing::qfilter_temp_file("qshape_qfilter_cli_", name);
}

}  // namespace

TEST_CASE("qfilter --json has the documented keys and the reference optimum", "[cli][qfilter]") {
  QSHAPE_REQUIRE_SHARED(csv, "qfilter/reference.csv");  // row fs 26400 f0 1000 m 2 nk 8
  const CliRun run = run_qfilter(paper({"--nk", "8", "--json"}));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  for (const char* key :
       {"status", "gamma", "hinf_k", "hinf_sensitivity_factor", "constraints", "taps", "q_num",
        "q_den", "iterations", "solve_time_s", "formulation", "solver_backend"})
    CHECK(j.contains(key));
  CHECK(j["status"] == "optimal");
  CHECK(j["formulation"] == "reduced");
  CHECK(j["solver_backend"] == "diagonal_sum");
  CHECK(j["verification"]["lmi_certificate"] == "bounded_real_18");
  CHECK(j["gamma"].get<double>() == Approx(1.07241421).epsilon(1e-6));  // reference.csv line 5
  CHECK(j["hinf_k"].get<double>() == Approx(1.07241421).epsilon(1e-6));
  CHECK(j["taps"].size() == 9);
  REQUIRE(j["constraints"].size() == 2);
  for (const auto& c : j["constraints"]) {
    CHECK(c.contains("hz"));
    CHECK(c["limit_db"] == -50.0);
    CHECK(c["achieved_db"].get<double>() <= -50.0 + 1e-5);
  }
}

TEST_CASE("qfilter bad input: exit code 2 and a message naming the flag", "[cli][qfilter]") {
  struct Case {
    std::vector<std::string> args;
    std::string flag;
  };
  const std::filesystem::path csv = temp_file("bad.csv");
  {
    std::ofstream out(csv);
    out << "hz,db\n0,-50\n20000,-40\n";
  }
  const std::vector<Case> cases = {
      {paper({"--nk", "4", "--m", "7"}), "--m"},                                // m > nk + 1
      {paper({"--nk", "8", "--constraint", "0:nan"}), "--constraint '0:nan'"},  // eps NaN
      {paper({"--nk", "8", "--constraint", "14000:-50"}),
       "--constraint '14000:-50'"},  // above Nyquist 13200
      {paper({"--nk", "8", "--constraints", csv.string()}),
       "--constraints " + csv.string() + ":3"},  // above Nyquist, named FILE:LINE
      {paper({"--nk", "8", "--backend", "fast"}), "--backend"},
      {paper({"--nk", "8", "--verify", "fast"}), "--verify"},
      {paper({"--nk", "8", "--export-sdpa", "x.dat-s", "--export-form", "dual"}), "--export-form"},
      {{"--fs", "26400", "--f0", "20000", "--bw", "400", "--m", "2", "--nk", "8"}, "--f0"},
      // About 5.5 TiB: refused before anything is allocated (else std::bad_alloc or the OOM
      // killer).
      {paper({"--nk", "100000"}), "--nk: QFilterSpec.fir_order: n_k = 100000 needs about"},
  };
  for (const Case& c : cases) {
    const CliRun run = run_qfilter(c.args);
    INFO("expected flag " << c.flag << "; stderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK(run.err.find(c.flag) != std::string::npos);
  }
  std::filesystem::remove(csv);
  // The reader refuses a non-finite bound itself, at its line.
  const std::filesystem::path inf_csv = temp_file("inf.csv");
  std::ofstream(inf_csv) << "hz,db\n0,-50\n1000,inf\n";
  const CliRun run = run_qfilter(paper({"--nk", "8", "--constraints", inf_csv.string()}));
  CHECK(run.exit_code == 2);
  CHECK_THAT(run.err, Catch::Contains(inf_csv.string() + ":3: db: 'inf' is not a finite number"));
  std::filesystem::remove(inf_csv);
}

TEST_CASE("qfilter --verify auto and full: same outcomes, brackets holding the level-set norms",
          "[cli][qfilter]") {
  // nk 64: auto takes the fast route (kFastVerificationFirOrder).
  const CliRun full = run_qfilter(paper({"--nk", "64", "--json", "--verify", "full"}));
  const CliRun fast = run_qfilter(paper({"--nk", "64", "--json"}));
  INFO(full.err << fast.err);
  REQUIRE(full.exit_code == 0);
  REQUIRE(fast.exit_code == 0);
  const nlohmann::json f = nlohmann::json::parse(full.out);
  const nlohmann::json a = nlohmann::json::parse(fast.out);
  CHECK(f["verification"]["level"] == "full");
  CHECK(a["verification"]["level"] == "fast");
  for (const char* check : {"overall", "hinf_k_check", "objective_check", "constraints_check",
                            "causality_check", "lmi_check"})
    CHECK(f["verification"][check] == a["verification"][check]);
  CHECK(a["verification"]["overall"] == "passed");
  CHECK(a["verification"]["lmi_max_eigenvalue"].is_null());
  CHECK(a["verification"]["hinf_sensitivity_factor_upper"].is_null());  // no certificate of it
  const double level_set = f["hinf_k"].get<double>();
  CHECK(a["hinf_k"].get<double>() <= f["verification"]["hinf_k_upper"].get<double>());
  CHECK(level_set <= a["verification"]["hinf_k_upper"].get<double>());
  CHECK(a["hinf_k"].get<double>() == Approx(level_set).epsilon(1e-9));
}

TEST_CASE("qfilter --backend generic and structured agree", "[cli][qfilter]") {
  for (const char* objective : {"k", "sensitivity"}) {
    const auto args = paper({"--nk", "12", "--objective", objective, "--json"});
    std::vector<std::string> structured = args, generic = args;
    structured.insert(structured.end(), {"--backend", "structured"});
    generic.insert(generic.end(), {"--backend", "generic"});
    const CliRun a = run_qfilter(structured);
    const CliRun b = run_qfilter(generic);
    INFO(a.err << b.err);
    REQUIRE(a.exit_code == 0);
    REQUIRE(b.exit_code == 0);
    const auto ja = nlohmann::json::parse(a.out), jb = nlohmann::json::parse(b.out);
    CHECK(ja["formulation"] == "reduced");
    CHECK(jb["formulation"] == "p_form");
    CHECK(jb["solver_backend"] != "diagonal_sum");
    const double ga = ja["gamma"].get<double>(), gb = jb["gamma"].get<double>();
    std::printf("qfilter cli --objective %s: structured %.10f generic %.10f rel %.2e\n", objective,
                ga, gb, std::abs(ga - gb) / gb);
    CHECK(std::abs(ga - gb) <= 1e-7 * gb);
    CHECK(ja["verification"]["overall"] == "passed");
    CHECK(jb["verification"]["overall"] == "passed");
  }
}

TEST_CASE("qfilter --direction: HKM by default on the structured route, NT on request",
          "[cli][qfilter]") {
  const CliRun hkm = run_qfilter(paper({"--nk", "24", "--json"}));
  const CliRun nt = run_qfilter(paper({"--nk", "24", "--json", "--direction", "nt"}));
  const CliRun generic = run_qfilter(paper({"--nk", "8", "--json", "--backend", "generic"}));
  INFO(hkm.err << nt.err << generic.err);
  REQUIRE(hkm.exit_code == 0);
  REQUIRE(nt.exit_code == 0);
  REQUIRE(generic.exit_code == 0);
  const auto jh = nlohmann::json::parse(hkm.out), jn = nlohmann::json::parse(nt.out);
  CHECK(jh["psd_direction"] == "hkm");
  CHECK(jn["psd_direction"] == "nt");
  CHECK(nlohmann::json::parse(generic.out)["psd_direction"] == "nt");
  const double gh = jh["gamma"].get<double>(), gn = jn["gamma"].get<double>();
  CHECK(std::abs(gh - gn) <= 1e-7 * gn);
  CHECK(jh["verification"]["overall"] == "passed");
  // --json alone keeps stderr quiet; --verbose adds the iteration log there, stdout stays JSON.
  CHECK(hkm.err.empty());
  const CliRun verbose = run_qfilter(paper({"--nk", "24", "--json", "--verbose"}));
  REQUIRE(verbose.exit_code == 0);
  CHECK(verbose.err.find("qshape conic IPM") != std::string::npos);
  CHECK(verbose.err.find("tolerances met") != std::string::npos);
  CHECK(nlohmann::json::parse(verbose.out)["gamma"].get<double>() == gh);
  const CliRun bad = run_qfilter(paper({"--nk", "24", "--direction", "xz"}));
  CHECK(bad.exit_code == 2);
  CHECK(bad.err.find("--direction") != std::string::npos);
}

TEST_CASE("qfilter --export-sdpa writes the P form (+gamma) and the reduced dual (-gamma)",
          "[cli][qfilter]") {
  const CliRun solved = run_qfilter(paper({"--nk", "6", "--json"}));
  REQUIRE(solved.exit_code == 0);
  const double gamma = nlohmann::json::parse(solved.out)["gamma"].get<double>();
  for (const char* form : {"p", "reduced"}) {
    const std::filesystem::path file = temp_file(std::string(form) + ".dat-s");
    const CliRun run =
        run_qfilter(paper({"--nk", "6", "--export-sdpa", file.string(), "--export-form", form}));
    INFO(run.err);
    REQUIRE(run.exit_code == 0);
    std::ifstream in(file);
    std::string first;
    std::getline(in, first);
    const bool reduced = std::string(form) == "reduced";
    CHECK(first.find(reduced ? "reduced" : "P form") != std::string::npos);
    // Read back and solve with qshape's engine: the file's optimum is +-gamma.
    const auto read = qshape::solver::io::read_sdpa_file(file);
    const qshape::solver::SolveResult r = qshape::solver::solve(read.problem);
    REQUIRE(r.status == qshape::solver::SolverStatus::optimal);
    const double sign = reduced ? -1.0 : 1.0;
    std::printf("qfilter cli --export-form %s: file optimum %.10f, gamma %.10f\n", form,
                r.objective_primal, gamma);
    CHECK(sign * r.objective_primal == Approx(gamma).epsilon(1e-7));
    std::filesystem::remove(file);
  }
}

TEST_CASE("qfilter --constraint sensitivity:HZ:DB: the bound is imposed and listed with its kind",
          "[cli][qfilter]") {
  const CliRun run =
      run_qfilter(paper({"--nk", "8", "--constraint", "0:-50", "--constraint", "q:13200:-50",
                         "--constraint", "sensitivity:3000:6", "--json"}));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  CHECK(j["status"] == "optimal");
  REQUIRE(j["constraints"].size() == 3);
  CHECK(j["constraints"][0]["kind"] == "q");
  CHECK(j["constraints"][1]["kind"] == "q");
  const auto& s = j["constraints"][2];
  CHECK(s["kind"] == "sensitivity");
  CHECK(s["hz"] == 3000.0);
  CHECK(s["limit_db"] == 6.0);
  CHECK(s["achieved_db"].get<double>() <= 6.0 + 1e-5);
  CHECK(s["check"] == "passed");
  // An unknown kind is bad input naming the option.
  const CliRun bad = run_qfilter(paper({"--nk", "8", "--constraint", "band:1:2"}));
  CHECK(bad.exit_code == 2);
  CHECK_THAT(bad.err, Catch::Contains("--constraint 'band:1:2': unknown bound kind 'band'"));
}

TEST_CASE("qfilter --constraints CSV with kind,hz,db rows", "[cli][qfilter]") {
  const auto csv = temp_file("kinds.csv");
  std::ofstream(csv) << "kind,hz,db\nq,0,-50\n13200,-50\nsensitivity,3000,6\n";
  const CliRun run = run_qfilter(paper({"--nk", "8", "--constraints", csv.string(), "--json"}));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  REQUIRE(j["constraints"].size() == 3);
  CHECK(j["constraints"][2]["kind"] == "sensitivity");
  std::ofstream(csv) << "sensitivity,3000\nfoo,1,2\n";
  const CliRun bad = run_qfilter(paper({"--nk", "8", "--constraints", csv.string()}));
  CHECK(bad.exit_code == 2);
  std::filesystem::remove(csv);
}

TEST_CASE("a run config's sensitivity bound: met by the Q, and the design of qfilter --constraint",
          "[cli][qfilter][config]") {
  // Q1 of the paper's case study (fs 26.4 kHz, 1000 Hz / 400 Hz, m 2, n_k 16) with an extra
  // sensitivity bound near the pass band, where the design without it is above the bound.
  const std::string bound = "sensitivity:1250:-12";
  const auto config = qshape::experiments::parse_case_study_config(
      "[constraints]\nextra = [\"" + bound +
          "\", \"q:11000:-50\", { kind = \"q\", hz = 12000.0, db = -50.0 },\n"
          "  { hz = 12700.0, db = -50.0 }]\n",
      "bounds.toml");
  const qshape::experiments::BandpassQRequest q1{"q1", 1000.0, 400.0, 2, 16, {}};
  const auto design = qshape::experiments::design_bandpass_q(config, q1);
  REQUIRE(qshape::filters::has_design(design.status));

  // |1 - z^-m Q| at 1250 Hz from the numerator and denominator of Q (powers of z^-1).
  auto sensitivity_db = [](const qshape::filters::TransferFunction& q, int m, double hz) {
    const std::complex<double> zi =
        std::polar(1.0, -2.0 * std::numbers::pi * hz / 26400.0);  // z^-1
    auto at = [&](const std::vector<double>& c) {
      std::complex<double> sum = 0.0, power = 1.0;
      for (double ck : c) {
        sum += ck * power;
        power *= zi;
      }
      return sum;
    };
    const std::complex<double> qv =
        at(q.numerator().coefficients()) / at(q.denominator().coefficients());
    return 20.0 * std::log10(std::abs(1.0 - std::pow(zi, m) * qv));
  };
  const double achieved = sensitivity_db(design.q, 2, 1250.0);
  std::printf(
      "config sensitivity bound: |1 - z^-2 Q1| at 1250 Hz = %.6f dB (bound -12), gamma "
      "%.15g\n",
      achieved, design.gamma);
  CHECK(achieved <= -12.0 + 1e-5);
  // Without the bound the same Q is above it: the bound is active.
  const auto free_config = qshape::experiments::parse_case_study_config(
      "[constraints]\nextra = [\"q:11000:-50\", \"q:12000:-50\", \"q:12700:-50\"]\n", "free.toml");
  const auto free_design = qshape::experiments::design_bandpass_q(free_config, q1);
  REQUIRE(qshape::filters::has_design(free_design.status));
  CHECK(sensitivity_db(free_design.q, 2, 1250.0) > -12.0 + 0.1);
  CHECK(design.gamma > free_design.gamma);

  // Second route: qshape qfilter with the same bounds in the same order (DC, Nyquist, extra),
  // and the case study's NT direction (q_design_step.cpp).
  const CliRun run = run_qfilter(
      paper({"--nk", "16", "--constraint", "0:-50", "--constraint", "13200:-50", "--constraint",
             bound, "--constraint", "11000:-50", "--constraint", "q:12000:-50", "--constraint",
             "12700:-50", "--direction", "nt", "--json"}));
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  const double cli_gamma = j["gamma"].get<double>();
  std::printf("qfilter --constraint %s: gamma %.15g\n", bound.c_str(), cli_gamma);
  CHECK(std::abs(cli_gamma - design.gamma) <= 1e-12 * std::abs(design.gamma));
}
