// `qshape fit` driven in-process through its CLI11 registration: the --json keys saying how the
// optimum was found (cost, starts, starts_at_best, best_start, warning), the cost against a
// recomputation from the printed coefficients and the CSV, and the warning echoed on stderr.
#include <unistd.h>

#include <cmath>
#include <complex>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <numbers>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <CLI/CLI.hpp>
#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "commands/commands.hpp"

namespace {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

CliRun run_fit(const std::vector<std::string>& args) {
  CLI::App app{"qshape"};
  app.require_subcommand(1);
  qshape::cli::CommandContext context;
  qshape::cli::register_fit_command(app, context);
  std::vector<std::string> storage = {"qshape", "fit"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  CliRun run;
  std::ostringstream out, err;
  auto* old_out = std::cout.rdbuf(out.rdbuf());
  auto* old_err = std::cerr.rdbuf(err.rdbuf());
  try {
    app.parse(static_cast<int>(argv.size()), argv.data());
    run.exit_code = qshape::cli::to_int(context.exit_code);
  } catch (const std::exception& e) {
    err << "qshape: error: " << e.what() << "\n";
  }
  std::cout.rdbuf(old_out);
  std::cerr.rdbuf(old_err);
  run.out = out.str();
  run.err = err.str();
  return run;
}

std::complex<double> poly(const std::vector<double>& c, std::complex<double> q) {
  std::complex<double> v = 0.0;
  for (auto it = c.rbegin(); it != c.rend(); ++it) v = v * q + *it;
  return v;
}

}  // namespace

TEST_CASE("fit --json tells the cost, the starts and the warning", "[cli][fit]") {
  // Two resonances (800 Hz, 5 kHz) and a zero pair, delay 1, with 1 % complex noise.
  const double fs = 26400.0;
  const std::vector<double> num = {0.2, -0.1, 0.05};
  std::vector<double> den = {1.0};
  for (double f0 : {800.0, 5000.0}) {
    const double r = std::exp(-0.02 * 2.0 * std::numbers::pi * f0 / fs);
    const double a = 2.0 * std::numbers::pi * f0 / fs;
    const std::vector<double> s = {1.0, -2.0 * r * std::cos(a), r * r};
    std::vector<double> d(den.size() + 2, 0.0);
    for (std::size_t i = 0; i < den.size(); ++i)
      for (std::size_t j = 0; j < 3; ++j) d[i + j] += den[i] * s[j];
    den = d;
  }
  std::mt19937 rng(3);
  std::normal_distribution<double> normal(0.0, 1.0);
  const auto csv = std::filesystem::temp_directory_path() /
                   ("qshape_fit_cli_" + std::to_string(::getpid()) + ".csv");
  std::vector<double> hz;
  std::vector<std::complex<double>> data;
  {
    std::ofstream out(csv);
    out << "hz,re,im\n";
    for (int k = 0; k < 200; ++k) {
      const double f = 20.0 * std::pow(0.98 * fs / 2 / 20.0, k / 199.0);
      const std::complex<double> q = std::polar(1.0, -2.0 * std::numbers::pi * f / fs);
      std::complex<double> h = q * poly(num, q) / poly(den, q);
      h *= 1.0 + 0.01 * std::complex<double>(normal(rng), normal(rng)) / std::sqrt(2.0);
      out << fmt::format("{:.17g},{:.17g},{:.17g}\n", f, h.real(), h.imag());
      hz.push_back(f);
      data.push_back(h);
    }
  }
  const CliRun run =
      run_fit({csv.string(), "--fs", "26400", "--order", "2/4", "--delay", "1", "--json"});
  std::filesystem::remove(csv);
  INFO(run.err);
  REQUIRE(run.exit_code == 0);
  const nlohmann::json j = nlohmann::json::parse(run.out);
  for (const char* key : {"cost", "starts", "starts_at_best", "best_start", "warning"})
    CHECK(j.contains(key));
  CHECK(j["starts"].get<int>() >= 2);
  CHECK(j["starts_at_best"].get<int>() >= 1);
  CHECK(j["starts_at_best"].get<int>() <= j["starts"].get<int>());
  const std::string warning = j["warning"].get<std::string>();
  CHECK(warning.empty() == (j["starts_at_best"].get<int>() > 1));
  CHECK((run.err.find("warning") != std::string::npos) == !warning.empty());
  // The cost, recomputed from the printed model and the CSV data (relative weighting).
  const auto b = j["num"].get<std::vector<double>>();
  const auto a = j["den"].get<std::vector<double>>();
  double cost = 0.0;
  for (std::size_t k = 0; k < hz.size(); ++k) {
    const std::complex<double> q = std::polar(1.0, -2.0 * std::numbers::pi * hz[k] / fs);
    cost += std::norm((q * poly(b, q) / poly(a, q) - data[k]) / std::abs(data[k]));
  }
  cost *= 0.5;
  CHECK(j["cost"].get<double>() == Approx(cost).epsilon(1e-9));
  // Near the noise level: 1/4 s^2 (2K - unknowns).
  CHECK(cost == Approx(0.25 * 1e-4 * (400 - 8)).epsilon(0.3));
}
