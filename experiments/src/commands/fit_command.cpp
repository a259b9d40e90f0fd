// `qshape fit FRF.csv --fs HZ --order NUM/DEN --delay M|auto [--band LO:HI] [--replace-nmp]
//  [--integrators K] [--table OUT.csv] [--json]`: reduced-order discrete model z^-m N/D fitted to
// frequency-response data (qshape::filters::fit), optionally with its non-minimum-phase zeros
// replaced. Coefficients are printed in ascending powers of z^-1 with den[0] = 1.
#include <cmath>
#include <fstream>
#include <iostream>
#include <limits>
#include <memory>
#include <stdexcept>
#include <string>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "commands/commands.hpp"
#include "qshape/filters/fit/model_fit.hpp"
#include "qshape/filters/fit/nmp_replacement.hpp"

namespace qshape::cli {

namespace {

namespace fit = qshape::filters::fit;

struct FitArguments {
  std::string file;
  double fs = 0.0;
  std::string order;
  std::string delay = "0";
  std::string band;
  int integrators = 0;
  int max_delay = 4;
  bool replace_nmp = false;
  double replacement_radius = 0.95;
  std::string table;
  bool json = false;
};

int parse_int(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size())
    throw std::invalid_argument(option + ": expected an integer, got '" + text + "'");
  return v;
}

double parse_double(const std::string& text, const std::string& option) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != text.size() || !std::isfinite(v))
    throw std::invalid_argument(option + ": expected a number, got '" + text + "'");
  return v;
}

std::vector<double> coefficients(const filters::Polynomial& p) {
  return p.coefficients();
}

std::string join(const std::vector<double>& v) {
  std::string s;
  for (std::size_t i = 0; i < v.size(); ++i) s += (i ? ", " : "") + fmt::format("{:.17g}", v[i]);
  return s;
}

int run_fit(const FitArguments& a) {
  if (!(a.fs > 0.0) || !std::isfinite(a.fs)) throw std::invalid_argument("--fs: must be > 0");
  fit::FitOptions o;
  const auto slash = a.order.find('/');
  if (slash == std::string::npos)
    throw std::invalid_argument("--order: expected NUM/DEN, got '" + a.order + "'");
  o.numerator_degree = parse_int(a.order.substr(0, slash), "--order NUM");
  o.denominator_degree = parse_int(a.order.substr(slash + 1), "--order DEN");
  o.integrators = a.integrators;
  if (a.delay == "auto") {
    o.delay_mode = fit::DelayMode::search;
    o.max_delay = a.max_delay;
  } else {
    o.delay = parse_int(a.delay, "--delay");
  }
  if (!a.band.empty()) {
    const auto colon = a.band.find(':');
    if (colon == std::string::npos)
      throw std::invalid_argument("--band: expected LO:HI in Hz, got '" + a.band + "'");
    o.band_low_hz = parse_double(a.band.substr(0, colon), "--band LO");
    o.band_high_hz = parse_double(a.band.substr(colon + 1), "--band HI");
  }
  o.validate();
  const fit::FrequencyResponseData data = fit::read_frf_csv(a.file, 1.0 / a.fs);
  const fit::FitResult r = fit::fit_frequency_response(data, o);

  filters::Polynomial num = r.numerator;
  filters::Polynomial den = r.denominator;
  int delay = r.delay;
  double max_err = r.max_relative_error;
  fit::FitStatus status = r.status;
  std::string report = r.ceres_brief_report;
  std::vector<fit::FitErrorRow> table = r.error_table;
  std::unique_ptr<fit::NmpReplacementResult> rep;
  if (a.replace_nmp) {
    fit::NmpReplacementOptions ro;
    ro.band_low_hz = o.band_low_hz;
    ro.band_high_hz = o.band_high_hz;
    ro.replacement_radius = a.replacement_radius;
    rep = std::make_unique<fit::NmpReplacementResult>(
        fit::replace_nonminimum_phase_zeros(r, data, ro));
    num = rep->numerator;
    den = rep->denominator;
    delay = rep->delay;
    max_err = rep->max_relative_error_after;
    if (status == fit::FitStatus::converged) status = rep->status;
    report += "\n" + rep->ceres_brief_report;
    table = rep->error_table;
  }
  // den[0] = 1 by construction of the fit (monic sections).
  if (!a.table.empty()) {
    std::ofstream out(a.table);
    if (!out) throw std::invalid_argument("--table: cannot write '" + a.table + "'");
    out << "hz,data_re,data_im,model_re,model_im,rel_error,in_band\n";
    for (const auto& row : table)
      out << fmt::format("{:.10g},{:.10g},{:.10g},{:.10g},{:.10g},{:.6g},{}\n", row.frequency_hz,
                         row.data.real(), row.data.imag(), row.model.real(), row.model.imag(),
                         row.relative_error, row.in_band ? 1 : 0);
  }
  if (a.json) {
    nlohmann::json j;
    j["num"] = coefficients(num);
    j["den"] = coefficients(den);
    j["delay"] = delay;
    j["max_rel_error"] = max_err;
    j["status"] = fit::to_string(status);
    j["initial_max_rel_error"] = r.initial_max_relative_error;
    j["cost"] = r.final_cost;
    j["starts"] = r.starts.size();
    j["starts_at_best"] = r.starts_at_best;
    j["best_start"] = r.best_start;
    j["warning"] = r.warning;
    if (rep) {
      j["nmp_max_rel_error_before"] = rep->max_relative_error_before;
      nlohmann::json zs = nlohmann::json::array();
      for (const auto& z : rep->replaced)
        zs.push_back({{"original", {z.original.real(), z.original.imag()}},
                      {"replacement", {z.replacement.real(), z.replacement.imag()}}});
      j["replaced_zeros"] = zs;
    }
    std::cout << j.dump() << "\n";
  } else {
    std::cout << fmt::format("model: z^-{} N(z^-1)/D(z^-1), fs = {} Hz\n", delay, a.fs);
    std::cout << "num: [" << join(coefficients(num)) << "]\n";
    std::cout << "den: [" << join(coefficients(den)) << "]\n";
    std::cout << fmt::format(
        "status: {}\nmax relative error over the band: {:.6g} (linear fit: {:.6g})\n",
        fit::to_string(status), max_err, r.initial_max_relative_error);
    std::cout << fmt::format("cost: {:.6g}, {} of {} starts reached it (best: {})\n", r.final_cost,
                             r.starts_at_best, r.starts.size(), r.best_start);
    if (rep) {
      std::cout << fmt::format(
          "nmp replacement: {} zero(s), worst error before {:.6g}, after {:.6g}\n",
          rep->replaced.size(), rep->max_relative_error_before, rep->max_relative_error_after);
    }
    std::cout << "error table (hz, |data|, |model|, rel_error, in_band):\n";
    for (const auto& row : table)
      std::cout << fmt::format("  {:12.6g} {:12.6g} {:12.6g} {:10.3e} {}\n", row.frequency_hz,
                               std::abs(row.data), std::abs(row.model), row.relative_error,
                               row.in_band ? "*" : "");
  }
  if (!r.warning.empty()) std::cerr << "qshape fit: warning: " << r.warning << "\n";
  if (status != fit::FitStatus::converged) {
    std::cerr << "qshape fit: Ceres did not converge (" << fit::to_string(status) << "):\n"
              << report << "\n";
    return to_int(ExitCode::numerical_failure);
  }
  return to_int(ExitCode::success);
}

}  // namespace

void register_fit_command(CLI::App& app, CommandContext& context) {
  auto args = std::make_shared<FitArguments>();
  auto* cmd = app.add_subcommand("fit", "Fit a discrete model z^-m N/D to frequency-response data");
  cmd->add_option("frf", args->file, "CSV with header hz,re,im or hz,mag_db,phase_deg")->required();
  cmd->add_option("--fs", args->fs, "Sample rate in Hz")->required();
  cmd->add_option("--order", args->order, "NUM/DEN: degrees of N and D in z^-1")->required();
  cmd->add_option("--delay", args->delay, "Delay m (integer) or 'auto' to search 0..--max-delay")
      ->required();
  cmd->add_option("--max-delay", args->max_delay, "Largest delay tried by --delay auto");
  cmd->add_option("--band", args->band, "LO:HI fit band in Hz (default: all data)");
  cmd->add_option("--integrators", args->integrators, "Poles fixed at z = 1 (rigid body)");
  cmd->add_flag("--replace-nmp", args->replace_nmp,
                "Replace non-minimum-phase zeros and re-fit gain and free zeros");
  cmd->add_option("--replacement-radius", args->replacement_radius,
                  "Radius bound of the replaced zeros (default 0.95)");
  cmd->add_option("--table", args->table, "Write the error table (data and model) as CSV");
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->callback([args, &context]() { context.exit_code = static_cast<ExitCode>(run_fit(*args)); });
}

}  // namespace qshape::cli
