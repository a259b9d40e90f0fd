#include "case_study/ieej_models.hpp"

#include <cmath>
#include <stdexcept>

#include "case_study/case_study_errors.hpp"
#include "qshape/filters/fit/frequency_data.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

namespace fp = filters::plants;

fp::IeejBenchmark load_benchmark(const CaseStudyConfig& config, std::string& path) {
  try {
    path =
        config.ieej.data_file.empty() ? fp::ieej_benchmark_path().string() : config.ieej.data_file;
    return fp::load_ieej_benchmark(path);
  } catch (const std::invalid_argument& e) {
    throw std::invalid_argument(config.locate("ieej.data_file") + ": " + e.what());
  }
}

filters::StateSpace restate(const filters::StateSpace& s, double ts) {
  return filters::StateSpace(s.a(), s.b(), s.c(), s.d(), ts);
}

// The fit grid of tests/plants/ieej_benchmark_test.cpp: 300 log-spaced points, 10 Hz to Nyquist.
Eigen::VectorXd fit_grid(double ts) {
  return filters::log_grid(10.0, 0.5 / ts * (1.0 - 1e-6), 300);
}

IeejNominalFit fit_path(const filters::StateSpace& path, const filters::fit::FitOptions& options,
                        const std::string& name) {
  const filters::fit::FrequencyResponseData data =
      filters::fit::sample_response(path, fit_grid(path.sample_time()));
  IeejNominalFit r;
  r.band_hz = options.band_high_hz;
  r.fit = filters::fit::fit_frequency_response(data, options);
  if (r.fit.status == filters::fit::FitStatus::failed)
    throw CaseStudyNumericalError("the fit of the nominal model " + name +
                                  " failed: " + r.fit.ceres_brief_report);
  r.model = r.fit.model();
  r.max_relative_error = r.fit.max_relative_error;
  // z^-m P̂^-1 must be stable (Theorem 1): move non-minimum-phase zeros inside the unit circle
  // and re-fit, as the paper plant's P̂1 (plants/paper_nominal.hpp).
  if (!r.model.is_minimum_phase()) {
    filters::fit::NmpReplacementOptions o;
    o.band_high_hz = options.band_high_hz;
    r.replacement = filters::fit::replace_nonminimum_phase_zeros(r.fit, data, o);
    if (r.replacement.status == filters::fit::FitStatus::failed)
      throw CaseStudyNumericalError("the zero replacement of " + name +
                                    " failed: " + r.replacement.ceres_brief_report);
    r.zeros_replaced = true;
    r.model = r.replacement.model();
    r.max_relative_error = r.replacement.max_relative_error_after;
  }
  return r;
}

}  // namespace

IeejModels build_ieej_models(const CaseStudyConfig& config) {
  std::string path;
  fp::IeejBenchmark b = load_benchmark(config, path);
  const double ts = b.sample_time;
  if (std::abs(config.sample_rate_hz * ts - 1.0) > 1e-9)
    throw std::invalid_argument(config.locate("plant.sample_rate_hz") + ": expected " +
                                std::to_string(1.0 / ts) + " Hz, the benchmark's 1/Ts (" + path +
                                ", timing.Ts_s)");
  const int l = b.multirate_factor;
  filters::StateSpace cd_vcm = restate(b.cd_vcm(), ts), cd_pzt = restate(b.cd_pzt(), ts);
  filters::StateSpace fm_vcm = restate(b.fm_vcm(), ts / l), fm_pzt = restate(b.fm_pzt(), ts / l);

  std::vector<std::string> names = config.ieej.cases;
  if (names.empty())
    for (const fp::IeejCase& c : b.cases) names.push_back(c.name);
  std::string known;
  for (const fp::IeejCase& c : b.cases) known += (known.empty() ? "" : ", ") + c.name;
  std::vector<IeejCaseModels> cases;
  int nominal = -1;
  for (const std::string& name : names) {
    const fp::IeejCase* found = nullptr;
    for (const fp::IeejCase& c : b.cases)
      if (c.name == name) found = &c;
    if (found == nullptr)
      throw std::invalid_argument(config.locate("ieej.cases") + ": no case '" + name +
                                  "' in the benchmark (cases: " + known + ")");
    if (name == config.ieej.nominal_case) nominal = static_cast<int>(cases.size());
    filters::ContinuousStateSpace vcm = b.vcm(*found), pzt = b.pzt(*found);
    filters::StateSpace g1 = filters::lifted_actuator_path(vcm, fm_vcm, ts, l);
    filters::StateSpace g2 = filters::lifted_actuator_path(pzt, fm_pzt, ts, l);
    cases.push_back(
        IeejCaseModels{*found, std::move(vcm), std::move(pzt), std::move(g1), std::move(g2)});
  }
  if (nominal < 0)
    throw std::invalid_argument(
        config.locate("ieej.nominal_case") + ": case '" + config.ieej.nominal_case +
        "' is not among the cases run (ieej.cases; benchmark cases: " + known + ")");

  // The nominal models, fitted as tests/plants/ieej_benchmark_test.cpp fits the plants: VCM
  // z^-m1 N/D with deg 2/4 and the two rigid-body poles fixed at z = 1, PZT z^-m2 N/D 8/8.
  filters::fit::FitOptions ov;
  ov.numerator_degree = 2;
  ov.denominator_degree = 4;
  ov.integrators = 2;
  ov.delay = config.m1;
  ov.band_high_hz = config.ieej.vcm_fit_band_hz;
  filters::fit::FitOptions op;
  op.numerator_degree = 8;
  op.denominator_degree = 8;
  op.delay = config.m2;
  op.band_high_hz = config.ieej.pzt_fit_band_hz;
  const IeejCaseModels& nc = cases[static_cast<std::size_t>(nominal)];
  IeejNominalFit p1 = fit_path(nc.g1, ov, "P̂1 (VCM)");
  IeejNominalFit p2 = fit_path(nc.g2, op, "P̂2 (PZT)");

  filters::DisoController controller{filters::to_transfer_function(cd_vcm),
                                     filters::to_transfer_function(cd_pzt)};
  return IeejModels{std::move(b),
                    ts,
                    l,
                    std::move(cd_vcm),
                    std::move(cd_pzt),
                    std::move(fm_vcm),
                    std::move(fm_pzt),
                    std::move(controller),
                    std::move(cases),
                    nominal,
                    std::move(p1),
                    std::move(p2),
                    path};
}

filters::StateSpace ieej_baseline_controller(const IeejModels& m) {
  const filters::StateSpace& a = m.cd_vcm;
  const filters::StateSpace& b = m.cd_pzt;
  const Eigen::Index na = a.states(), nb = b.states();
  Eigen::MatrixXd aa = Eigen::MatrixXd::Zero(na + nb, na + nb);
  aa.topLeftCorner(na, na) = a.a();
  aa.bottomRightCorner(nb, nb) = b.a();
  Eigen::MatrixXd bb(na + nb, 1);
  bb << a.b(), b.b();
  Eigen::MatrixXd cc = Eigen::MatrixXd::Zero(2, na + nb);
  cc.topLeftCorner(1, na) = a.c();
  cc.bottomRightCorner(1, nb) = b.c();
  Eigen::MatrixXd dd(2, 1);
  dd << a.d(), b.d();
  return filters::StateSpace(aa, bb, cc, dd, m.sample_time);
}

filters::MultirateDisoLoop make_ieej_loop(const IeejModels& m, const IeejCaseModels& c,
                                          const filters::StateSpace& controller, int substeps) {
  return filters::MultirateDisoLoop{c.vcm,    c.pzt,         controller,         m.fm_vcm,
                                    m.fm_pzt, m.sample_time, m.multirate_factor, substeps};
}

}  // namespace qshape::experiments
