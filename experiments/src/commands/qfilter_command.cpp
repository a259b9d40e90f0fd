// `qshape qfilter`: the optimal Q filter of the DSCC 2012 paper (Sec. 4) for the paper's notch
// F_nf, or the closed-form Chen-Tomizuka band-pass Q, with an independent verification, JSON
// output, the SDPA export of the same problem and an optional frequency-response table.
// --backend structured (default) solves the reduced P-free form on the structured diagonal-sum
// backend; --backend generic solves the P form of (18) on the generic engine, for cross-checks.
#include <cmath>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "commands/commands.hpp"
#include "commands/constraint_input.hpp"
#include "commands/qfilter_arguments.hpp"
#include "commands/qfilter_spec_file.hpp"
#include "output/decibels.hpp"
#include "output/json_number.hpp"
#include "qshape/filters/qdesign/closed_form.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_memory.hpp"
#include "qshape/filters/systems/elementary_filters.hpp"
#include "qshape/filters/systems/frequency_response.hpp"
#include "qshape/solver/allocator.hpp"
#include "qshape/solver/io/sdpa_format.hpp"

namespace qshape::cli {
namespace {

using experiments::decibels;

using experiments::json_number;
using filters::FrequencyBound;
using filters::QFilterDesign;
using filters::QFilterSpec;
using filters::QFilterStatus;

double notch_alpha(const QFilterArguments& args) {
  const bool has_bw = !std::isnan(args.bw), has_alpha = !std::isnan(args.alpha);
  if (has_bw == has_alpha) throw std::invalid_argument("give exactly one of --bw and --alpha");
  if (!(std::isfinite(args.fs) && args.fs > 0)) throw std::invalid_argument("--fs: must be > 0");
  return has_alpha ? args.alpha : filters::notch_alpha_from_bandwidth(args.bw, 1.0 / args.fs);
}

// QFilterSpec::validate() names spec fields; on the command line, name the flag that set them.
std::string flag_for_field(const std::string& message, const std::vector<std::string>& sources) {
  const std::string prefix = "QFilterSpec.";
  if (message.rfind(prefix, 0) != 0) return "";
  const std::string field = message.substr(prefix.size());
  if (field.rfind("delay", 0) == 0) return "--m";
  if (field.rfind("fir_order", 0) == 0) return "--nk";
  if (field.rfind("sample_rate_hz", 0) == 0) return "--fs";
  if (field.rfind("notch_", 0) == 0) return "--f0/--bw/--alpha";
  if (field.rfind("bounds[", 0) == 0) {
    const std::size_t index = std::stoul(field.substr(std::string("bounds[").size()));
    if (index < sources.size()) return sources[index];
  }
  return "";
}

void validate_spec(const QFilterSpec& spec, const std::vector<std::string>& sources) {
  try {
    spec.validate();
  } catch (const std::invalid_argument& e) {
    const std::string flag = flag_for_field(e.what(), sources);
    if (flag.empty()) throw;
    throw std::invalid_argument(flag + ": " + e.what());
  }
}

// check_design_memory names fir_order; on the command line --nk set it.
void require_design_memory(const QFilterSpec& spec, const filters::QFilterSolveOptions& options) {
  try {
    filters::check_design_memory(spec, options);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(std::string("--nk: ") + e.what());
  }
}

QFilterSpec make_spec(QFilterArguments& args) {
  if (std::isnan(args.fs)) throw std::invalid_argument("--fs: required (or fs in --spec)");
  if (std::isnan(args.f0)) throw std::invalid_argument("--f0: required (or f0 in --spec)");
  if (args.m < 0) throw std::invalid_argument("--m: required (or m in --spec)");
  if (!std::isfinite(args.f0)) throw std::invalid_argument("--f0: must be a finite frequency");
  const double alpha = notch_alpha(args);
  int nk = args.nk;
  if (args.method == "closed-form") {
    nk = args.m > 0 ? args.m - 1 : 0;
  } else if (nk < 0) {
    throw std::invalid_argument("--nk: required with --method optimal");
  }
  if (!(args.f0 > 0.0 && args.f0 < 0.5 * args.fs))
    throw std::invalid_argument("--f0: the notch centre must lie in (0, fs/2) = (0, " +
                                std::to_string(0.5 * args.fs) + ") Hz");
  QFilterSpec spec = QFilterSpec::paper_notch(args.fs, args.f0, alpha, args.m, nk);
  std::vector<FrequencyBound> constraints;
  args.constraint_sources.clear();
  for (const std::string& c : args.constraints) {
    constraints.push_back(parse_constraint_option(c));
    args.constraint_sources.push_back("--constraint '" + c + "'");
  }
  for (const std::string& b : args.bands) {
    constraints.push_back(parse_band_option(b));
    args.constraint_sources.push_back("--band '" + b + "'");
  }
  // The --spec file's bounds (empty when the command line gives any).
  constraints.insert(constraints.end(), args.file_bounds.begin(), args.file_bounds.end());
  args.constraint_sources.insert(args.constraint_sources.end(), args.file_bound_sources.begin(),
                                 args.file_bound_sources.end());
  if (!args.constraints_file.empty()) {
    const auto more = read_constraints_csv(args.constraints_file, args.constraint_sources);
    constraints.insert(constraints.end(), more.begin(), more.end());
  }
  if (!constraints.empty()) spec.bounds = constraints;  // else the paper's -50 dB defaults
  if (args.objective == "sensitivity") {
    spec.objective = filters::QFilterObjective::sensitivity_hinf;
  } else if (args.objective != "k") {
    throw std::invalid_argument("--objective: expected k or sensitivity");
  }
  validate_spec(spec, args.constraint_sources);
  return spec;
}

filters::QFilterSolveOptions solve_options(const QFilterArguments& args) {
  filters::QFilterSolveOptions options;
  if (args.backend == "structured") {
    options.formulation = filters::QFilterFormulation::reduced;  // solver.backend automatic:
  } else if (args.backend == "generic") {                        // default_reduced_backend()
    options.formulation = filters::QFilterFormulation::p_form;
  } else {
    throw std::invalid_argument("--backend: expected structured or generic, got '" + args.backend +
                                "'");
  }
  // Empty: QFilterDirection::automatic (HKM on the structured route, NT on the generic one).
  if (args.direction == "hkm") {
    options.direction = filters::QFilterDirection::hkm;
  } else if (args.direction == "nt") {
    options.direction = filters::QFilterDirection::nesterov_todd;
  } else if (!args.direction.empty()) {
    throw std::invalid_argument("--direction: expected hkm or nt, got '" + args.direction + "'");
  }
  // Progress on stderr: with --verbose from the start, else for solves that pass a second
  // (none with --json alone, whose caller reads stdout).
  if (args.verbose || !args.json) {
    options.solver.verbosity = 1;
    options.solver.log_delay_s = args.verbose ? 0.0 : 1.0;
  }
  if (args.verify == "auto") {
    options.verification = filters::VerificationLevel::automatic;
  } else if (args.verify == "full") {
    options.verification = filters::VerificationLevel::full;
  } else {
    throw std::invalid_argument("--verify: expected auto or full, got '" + args.verify + "'");
  }
  return options;
}

// Writes the chosen form as SDPA sparse text, with comment lines saying what the file holds.
void export_sdpa(const QFilterArguments& args, const QFilterSpec& spec) {
  std::ostringstream text;
  if (args.export_form == "p") {
    // Causality substituted and each SOC(3) written as a 2x2 PSD block; variables are
    // [k_{m+1} .. k_{nk+1}, gamma, svec(P)] (see build_qfilter_sdpa_problem).
    text << "* qshape qfilter, P form of (18): variables [k_" << spec.delay + 1 << " .. k_"
         << spec.fir_order + 1 << ", gamma, svec(P)]; the optimal value is +gamma\n";
    solver::io::write_sdpa(filters::build_qfilter_sdpa_problem(spec).problem, text);
  } else if (args.export_form == "reduced") {
    const filters::QFilterReducedProblem reduced = filters::build_qfilter_reduced_problem(spec);
    const filters::QFilterReducedSdpaDual dual = filters::build_qfilter_reduced_sdpa_dual(reduced);
    text << "* qshape qfilter, reduced (P-free) form, written as its conic DUAL: variables are "
            "the multipliers of its "
         << dual.equality_multipliers << " equality rows, then 3 per magnitude constraint\n"
         << "* SIGN: the optimal value of this SDPA problem is MINUS gamma (objValPrimal = "
            "-gamma)\n";
    solver::io::write_sdpa(dual.problem, text);
  } else {
    throw std::invalid_argument("--export-form: expected p or reduced, got '" + args.export_form +
                                "'");
  }
  std::ofstream out(args.export_sdpa, std::ios::binary);
  if (!out) throw std::invalid_argument("--export-sdpa " + args.export_sdpa + ": cannot write");
  out << text.str();
  if (!out) throw std::invalid_argument("--export-sdpa " + args.export_sdpa + ": write error");
}

nlohmann::json to_json(const QFilterSpec& spec, const QFilterDesign& d, int smallest_nk) {
  const auto& v = d.verification;
  nlohmann::json constraints = nlohmann::json::array();
  // A band bound adds "band_hz": [f1, f2]; its "hz" is where the band's peak was found.
  // With its Gram certificate also "certified_db" (the proven bound) and "certificate".
  auto with_band = [](nlohmann::json row, const filters::ConstraintCheck& c) {
    if (c.band_hz) row["band_hz"] = {(*c.band_hz)[0], (*c.band_hz)[1]};
    if (c.certificate != filters::CheckOutcome::not_applicable) {
      row["certified_db"] = json_number(c.certified_db);
      row["certificate"] = std::string(filters::to_string(c.certificate));
    }
    return row;
  };
  for (const auto& c : v.constraints)
    constraints.push_back(with_band({{"kind", c.kind},
                                     {"hz", c.hz},
                                     {"limit_db", c.limit_db},
                                     {"achieved_db", json_number(c.achieved_db)},
                                     {"check", std::string(filters::to_string(c.outcome))}},
                                    c));
  if (!filters::has_design(d.status))
    for (const auto& b : spec.bounds) {
      // The kind, hz and limit as the check reports them; no Q, so no achieved value.
      const filters::ConstraintCheck c =
          filters::check_bound(b, spec, filters::TransferFunction::gain(0.0, spec.sample_time()));
      constraints.push_back(with_band(
          {{"kind", c.kind}, {"hz", c.hz}, {"limit_db", c.limit_db}, {"achieved_db", nullptr}}, c));
    }
  nlohmann::json taps = nlohmann::json::array(), num = nlohmann::json::array(),
                 den = nlohmann::json::array();
  for (Eigen::Index i = 0; i < d.taps.size(); ++i) taps.push_back(d.taps(i));
  if (filters::has_design(d.status)) {
    for (double c : d.q.numerator().coefficients()) num.push_back(c);
    for (double c : d.q.denominator().coefficients()) den.push_back(c);
  }
  nlohmann::json out = {
      {"status", std::string(filters::to_string(d.status))},
      {"method", std::string(filters::to_string(d.method))},
      {"message", d.message},
      {"fs_hz", spec.sample_rate_hz},
      {"m", spec.delay},
      {"nk", spec.fir_order},
      {"objective", spec.objective == filters::QFilterObjective::k_hinf ? "k" : "sensitivity"},
      {"gamma", json_number(d.gamma)},
      {"hinf_k", filters::has_design(d.status) ? json_number(v.hinf_k) : nullptr},
      {"hinf_sensitivity_factor",
       filters::has_design(d.status) ? json_number(v.hinf_sensitivity_factor) : nullptr},
      {"constraints", constraints},
      {"taps", taps},
      {"q_num", num},
      {"q_den", den},
      {"iterations", d.iterations},
      {"solve_time_s", d.solve_time_s},
      {"formulation", d.method == filters::QFilterMethod::optimal
                          ? nlohmann::json(std::string(filters::to_string(d.formulation)))
                          : nlohmann::json(nullptr)},
      {"solver_backend", d.solver_backend},
      {"psd_direction", d.method == filters::QFilterMethod::optimal
                            ? nlohmann::json(std::string(solver::to_string(d.psd_direction)))
                            : nlohmann::json(nullptr)},
  };
  if (filters::has_design(d.status)) {
    out["verification"] = {
        {"overall", std::string(filters::to_string(v.overall()))},
        {"level", std::string(filters::to_string(v.level))},
        {"hinf_k_upper", json_number(v.hinf_k_upper)},
        {"hinf_sensitivity_factor_upper", json_number(v.hinf_sensitivity_factor_upper)},
        {"hinf_k_relative_error", json_number(v.hinf_k_relative_error)},
        {"hinf_k_check", std::string(filters::to_string(v.hinf_k_check))},
        {"objective_check", std::string(filters::to_string(v.objective_check))},
        {"constraints_check", std::string(filters::to_string(v.constraints_check))},
        {"causality_residual", json_number(v.causality_residual)},
        {"causality_check", std::string(filters::to_string(v.causality_check))},
        {"lmi_certificate", std::string(filters::to_string(v.lmi_certificate))},
        {"lmi_max_eigenvalue", json_number(v.lmi_max_eigenvalue)},
        {"lmi_check", std::string(filters::to_string(v.lmi_check))}};
  }
  if (smallest_nk >= -1)
    out["smallest_feasible_nk"] = smallest_nk >= 0 ? nlohmann::json(smallest_nk) : nullptr;
  return out;
}

void print_summary(const QFilterSpec& spec, const QFilterDesign& d, int smallest_nk) {
  std::cout << "qshape qfilter: " << filters::to_string(d.method) << ", fs " << spec.sample_rate_hz
            << " Hz, m = " << spec.delay << ", nk = " << spec.fir_order << "\n";
  std::cout << "status: " << filters::to_string(d.status) << " (" << d.message << ")\n";
  if (smallest_nk >= 0) std::cout << "smallest feasible nk: " << smallest_nk << "\n";
  if (smallest_nk == -1) std::cout << "smallest feasible nk: none up to --search-nk\n";
  if (!filters::has_design(d.status)) return;
  const auto& v = d.verification;
  std::cout << std::setprecision(10);
  if (std::isfinite(d.gamma)) std::cout << "gamma:                      " << d.gamma << "\n";
  std::cout << "||K||_inf:                  " << v.hinf_k << "\n"
            << "||1 - z^-m Q||_inf:         " << v.hinf_sensitivity_factor << " ("
            << std::setprecision(4) << decibels(v.hinf_sensitivity_factor) << " dB)\n";
  std::cout << "constraints:\n";
  for (const auto& c : v.constraints) {
    std::cout << "  " << std::setw(16) << c.kind << " " << std::setw(10) << c.hz << " Hz  limit "
              << std::setw(8) << c.limit_db << " dB  achieved " << std::setw(9) << c.achieved_db
              << " dB  " << filters::to_string(c.outcome);
    if (c.band_hz)
      std::cout << "  (peak of the band " << filters::detail::format_bound_number((*c.band_hz)[0])
                << "-" << filters::detail::format_bound_number((*c.band_hz)[1]) << " Hz)";
    if (c.certificate != filters::CheckOutcome::not_applicable)
      std::cout << "\n"
                << std::setw(35) << ""
                << "Gram certificate: <= " << std::setprecision(8) << c.certified_db
                << std::setprecision(10) << " dB on the whole band  "
                << filters::to_string(c.certificate);
    std::cout << "\n";
  }
  std::cout << "taps: " << d.taps.size() << ", Q numerator degree " << d.q.numerator().degree()
            << ", denominator degree " << d.q.denominator().degree() << "\n";
  if (d.method == filters::QFilterMethod::optimal)
    std::cout << "solver: " << d.iterations << " iterations, " << d.solve_time_s << " s ("
              << filters::to_string(d.formulation) << " form, " << d.solver_backend << " backend, "
              << solver::to_string(d.psd_direction) << " direction)\n";
  std::cout << std::setprecision(3) << "verification: " << filters::to_string(v.overall()) << " ("
            << filters::to_string(v.level) << ", causality residual " << v.causality_residual
            << ", " << filters::to_string(v.lmi_certificate) << " LMI ";
  if (v.level == filters::VerificationLevel::fast)
    std::cout << "max eigenvalue < 1e-7 gamma by Cholesky: " << filters::to_string(v.lmi_check)
              << ")\n";
  else
    std::cout << "max eigenvalue " << v.lmi_max_eigenvalue << ")\n";
}

// hz, |Q| in dB, |1 - z^-m Q| in dB on a linear grid from 0 to fs/2.
void write_frequency_response(const std::string& path, const QFilterSpec& spec,
                              const QFilterDesign& d, int points) {
  if (points < 2) throw std::invalid_argument("--points: must be >= 2");
  std::ofstream out(path);
  if (!out) throw std::invalid_argument("--frequency-response " + path + ": cannot write");
  const Eigen::VectorXd f = filters::linear_grid(0.0, 0.5 * spec.sample_rate_hz, points);
  const Eigen::VectorXcd q = filters::frequency_response_hz(d.q, f);
  out << "hz,q_db,sensitivity_db\n" << std::setprecision(12);
  for (Eigen::Index i = 0; i < f.size(); ++i) {
    const double w = 2.0 * std::numbers::pi * f(i) / spec.sample_rate_hz;
    const std::complex<double> s = 1.0 - std::polar(1.0, -w * spec.delay) * q(i);
    out << f(i) << "," << decibels(std::abs(q(i))) << "," << decibels(std::abs(s)) << "\n";
  }
}

ExitCode run_qfilter(QFilterArguments args) {
  const QFilterSpec spec = make_spec(args);
  if (args.method != "optimal" && args.method != "closed-form")
    throw std::invalid_argument("--method: expected optimal or closed-form");
  const filters::QFilterSolveOptions options = solve_options(args);
  if (args.method == "optimal") {
    require_design_memory(spec, options);
    // The design touches at least half of its estimate (which counts what it can hold at once;
    // qfilter_memory_test measures 0.8-0.9 of it): fault that much in at once, as huge pages.
    solver::prefault_heap(
        static_cast<std::size_t>(filters::estimated_design_bytes(spec, options) / 2));
  }
  if (!args.export_sdpa.empty()) {
    if (args.method != "optimal")
      throw std::invalid_argument("--export-sdpa: needs --method optimal");
    export_sdpa(args, spec);
  }
  QFilterDesign design;
  if (args.method == "optimal") {
    design = filters::design_optimal_qfilter(spec, options);
  } else {
    design = filters::design_chen_tomizuka_bandpass(spec.sample_rate_hz, args.f0, notch_alpha(args),
                                                    spec.delay, spec.bounds);
  }
  int smallest = -2;  // not searched
  if (args.search_nk >= 0 && (design.status == QFilterStatus::infeasible ||
                              design.status == QFilterStatus::almost_infeasible))
    smallest = filters::find_smallest_feasible_fir_order(spec, args.search_nk, options).fir_order;
  if (!args.frequency_response.empty() && filters::has_design(design.status))
    write_frequency_response(args.frequency_response, spec, design, args.points);
  if (args.json) {
    std::cout << to_json(spec, design, smallest).dump() << "\n";
  } else {
    print_summary(spec, design, smallest);
  }
  switch (design.status) {
    case QFilterStatus::optimal:
    case QFilterStatus::almost_optimal:
    case QFilterStatus::infeasible:
    case QFilterStatus::almost_infeasible:
    case QFilterStatus::closed_form:
      return ExitCode::success;
    default:
      return ExitCode::numerical_failure;
  }
}

// A message "--fs: why" about a value the --spec file set names that file and line instead.
ExitCode run_qfilter_naming_spec(const QFilterArguments& args) {
  try {
    return run_qfilter(args);
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    const std::size_t colon = what.find(": ");
    const auto origin =
        colon == std::string::npos ? args.origins.end() : args.origins.find(what.substr(0, colon));
    if (origin == args.origins.end()) throw;
    throw std::invalid_argument(origin->second + ": " + what.substr(colon + 2));
  }
}

}  // namespace

void register_qfilter_command(CLI::App& app, CommandContext& context) {
  auto* cmd = app.add_subcommand(
      "qfilter", "Design the optimal (paper Sec. 4) or closed-form band-pass Q filter");
  auto args = std::make_shared<QFilterArguments>();
  // --fs, --f0 and --m are required, on the command line or in --spec (checked in make_spec).
  cmd->add_option("--spec", args->spec_file,
                  "TOML file of the fields below (fs, f0, bw, m, nk, ...: the long options' "
                  "names, '-' -> '_') and [[bound]] tables { on = \"q\"|\"sensitivity\", hz = F "
                  "| band_hz = [F1, F2], db = D }; options given here win over the file");
  cmd->add_option("--fs", args->fs, "Sample rate in Hz (required)");
  cmd->add_option("--f0", args->f0, "Notch (Q pass-band) centre in Hz (required)");
  auto* bw = cmd->add_option("--bw", args->bw, "Notch bandwidth in Hz (alpha = 1 - pi bw / fs)");
  auto* alpha = cmd->add_option("--alpha", args->alpha, "Notch pole radius alpha in [0, 1)");
  bw->excludes(alpha);
  cmd->add_option("--m", args->m, "Delay m >= 0 (relative degree of the nominal plant; required)");
  cmd->add_option("--nk", args->nk, "FIR order nk of K (required for --method optimal)");
  cmd->add_option("--constraint", args->constraints,
                  "Frequency bound KIND:HZ:DB or KIND:F1-F2:DB, KIND one of " +
                      filters::frequency_bound_kinds() +
                      " (q: |Q|, sensitivity: |1 - z^-m Q|, at a point or on the whole band); a "
                      "bare HZ:DB is q:HZ:DB (repeatable; default 0:-50 and fs/2:-50 on |Q|)");
  cmd->add_option("--band", args->bands,
                  "Band bound ON:F1-F2:DB, ON q (|Q| <= DB on F1..F2 Hz) or sensitivity "
                  "(|1 - z^-m Q| <= DB there), e.g. q:11000-13200:-50 (repeatable)");
  cmd->add_option("--constraints", args->constraints_file,
                  "CSV file of 'hz,db' (|Q|) or 'kind,hz,db' bounds");
  cmd->add_option("--objective", args->objective,
                  "k: min ||K||_inf (paper); sensitivity: min ||1 - z^-m Q||_inf")
      ->check(CLI::IsMember({"k", "sensitivity"}));
  cmd->add_option("--method", args->method,
                  "optimal (conic engine) or closed-form (Chen-Tomizuka band-pass)")
      ->check(CLI::IsMember({"optimal", "closed-form"}));
  cmd->add_option("--backend", args->backend,
                  "structured: reduced P-free form on the diagonal-sum backend (default); "
                  "generic: P form of (18) on the generic engine (cross-check)")
      ->check(CLI::IsMember({"structured", "generic"}));
  cmd->add_option("--direction", args->direction,
                  "Search direction of the PSD block: hkm (default with --backend structured) or "
                  "nt (Nesterov-Todd; default with --backend generic)")
      ->check(CLI::IsMember({"hkm", "nt"}));
  cmd->add_option("--export-sdpa", args->export_sdpa,
                  "Write the problem as an SDPA sparse file (.dat-s) for CSDP/SDPA");
  cmd->add_option("--export-form", args->export_form,
                  "Form written by --export-sdpa: p (P form, optimum +gamma, default) or reduced "
                  "(conic dual of the reduced form, optimum -gamma)")
      ->check(CLI::IsMember({"p", "reduced"}));
  cmd->add_option("--frequency-response", args->frequency_response,
                  "Write hz,q_db,sensitivity_db (|Q| and |1 - z^-m Q|) to this CSV");
  cmd->add_option("--points", args->points, "Points of --frequency-response (default 2000)");
  cmd->add_option("--search-nk", args->search_nk,
                  "When infeasible, find the smallest feasible nk up to this value");
  cmd->add_option("--verify", args->verify,
                  "auto: level-set norms and LMI eigenvalues for small nk, FFT-grid lower bounds "
                  "and one Cholesky test of the certificate from nk " +
                      std::to_string(filters::kFastVerificationFirOrder) +
                      " (default); full: the level-set and eigenvalue route at every nk")
      ->check(CLI::IsMember({"auto", "full"}));
  cmd->add_flag("--json", args->json, "Print one JSON object");
  cmd->add_flag("--verbose", args->verbose,
                "The solver's iteration log on stderr (without it: only for solves longer than "
                "about a second, and not with --json)");
  cmd->callback([args, cmd, &context]() {
    QFilterArguments a = *args;
    if (!a.spec_file.empty())
      apply_qfilter_spec_file(
          [cmd](std::string_view option) {
            return cmd->get_option(std::string(option))->count() > 0;
          },
          a);
    context.exit_code = run_qfilter_naming_spec(a);
  });
}

}  // namespace qshape::cli
