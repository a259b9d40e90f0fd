#include "case_study/figures_step.hpp"

#include <cmath>
#include <sstream>

#include "plot/gnuplot_figure.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

std::string hz_label(double hz) {
  std::ostringstream s;
  s << hz;
  return s.str();
}

Eigen::VectorXd db(const Eigen::VectorXcd& h) {
  return filters::magnitude_db(h);
}

PlotAxis log_frequency_axis(const LoopAnalysis& loop) {
  return PlotAxis{kFrequencyAxisLabel, true, loop.f_hz[0], loop.f_hz[loop.f_hz.size() - 1]};
}

void figure4(const CaseStudyConfig& config, const LoopAnalysis& loop,
             const std::filesystem::path& out_dir, WrittenFiles& written) {
  DataTable t;
  t.add("frequency_hz", loop.f_hz);
  t.add("p1_db", db(loop.p1));
  t.add("p1_hat_db", db(loop.p1_hat));
  t.add("p1_phase_deg", filters::phase_deg(loop.p1));
  t.add("p1_hat_phase_deg", filters::phase_deg(loop.p1_hat));
  Figure f;
  f.name = "fig4_p1_vs_p1hat";
  f.title = "Fig. 4: VCM generalised plant P_1 and its nominal model P̂_1 (m_1 = " +
            std::to_string(config.m1) + ")";
  f.panels.push_back({"Magnitude",
                      "frequency_hz",
                      log_frequency_axis(loop),
                      PlotAxis{kMagnitudeAxisLabel},
                      {{"p1_db", "P_1 (11th order, notched)"},
                       {"p1_hat_db", "P̂_1 (NMP zero replaced)", LineDash::dashed}},
                      "top right",
                      {}});
  f.panels.push_back({"Phase",
                      "frequency_hz",
                      log_frequency_axis(loop),
                      PlotAxis{"Phase [deg]"},
                      {{"p1_phase_deg", "P_1"}, {"p1_hat_phase_deg", "P̂_1", LineDash::dashed}},
                      "bottom left",
                      {}});
  emit_figure(config, f, t, out_dir, written);
}

void figure5(const CaseStudyConfig& config, const LoopAnalysis& loop,
             const std::filesystem::path& out_dir, WrittenFiles& written) {
  DataTable t;
  t.add("frequency_hz", loop.f_hz);
  t.add("s_baseline_db", db(loop.s_baseline));
  t.add("s_ddob_db", db(loop.s_ddob));
  Figure f;
  f.name = "fig5_sensitivity";
  f.title = "Fig. 5: sensitivity function with and without DDOBs";
  std::vector<double> markers;
  if (config.q1.enabled) markers.push_back(config.q1.center_hz);
  if (config.q2.enabled) markers.push_back(config.q2.center_hz);
  f.panels.push_back({"",
                      "frequency_hz",
                      log_frequency_axis(loop),
                      PlotAxis{kMagnitudeAxisLabel},
                      {{"s_baseline_db", "baseline (no DDOB)"},
                       {"s_ddob_db", "VCM DDOB + MA DDOB", LineDash::dashed}},
                      "bottom right",
                      markers});
  emit_figure(config, f, t, out_dir, written);
}

void figure6(const CaseStudyConfig& config, const CaseStudyCurves& curves,
             const std::filesystem::path& out_dir, WrittenFiles& written) {
  const LoopAnalysis& loop = *curves.loop;
  DataTable t;
  t.add("frequency_hz", loop.f_hz);
  t.add("s_baseline_db", db(loop.s_baseline));
  Figure f;
  f.name = "fig6_q_configurations";
  f.title = "Fig. 6: sensitivity with Q centred at different frequencies (one DDOB at a time)";
  PlotPanel p{"",
              "frequency_hz",
              log_frequency_axis(loop),
              PlotAxis{kMagnitudeAxisLabel},
              {},
              "bottom right",
              {}};
  p.series.push_back({"s_baseline_db", "baseline", LineDash::solid, 2.5, 8});
  int color = 1;
  for (const Figure6Curve& c : curves.figure6) {
    const std::string column =
        "s_" + std::string(c.actuator == "VCM" ? "vcm_" : "ma_") + hz_label(c.center_hz) + "_db";
    t.add(column, db(c.sensitivity));
    p.series.push_back({column, c.actuator + " DDOB, Q at " + hz_label(c.center_hz) + " Hz",
                        c.actuator == "VCM" ? LineDash::dashed : LineDash::dash_dot, 1.8, color++});
  }
  f.panels.push_back(p);
  emit_figure(config, f, t, out_dir, written);
}

void figure7(const CaseStudyConfig& config, const CaseStudyCurves& curves,
             const std::filesystem::path& out_dir, WrittenFiles& written) {
  const PesSimulation& b = *curves.baseline;
  const PesSimulation& d = *curves.ddob;
  const Eigen::Index bins = b.spectrum.frequency_hz.size() - 1;  // DC left out (detrended: ~0)
  auto density_db = [bins](const Eigen::VectorXd& p) {
    return (10.0 * p.tail(bins).array().max(1e-300).log10()).matrix().eval();
  };
  DataTable t;
  t.add("frequency_hz", b.spectrum.frequency_hz.tail(bins));
  t.add("pes_baseline_db", density_db(b.spectrum.density));
  t.add("predicted_baseline_db", density_db(b.predicted_density));
  t.add("pes_ddob_db", density_db(d.spectrum.density));
  t.add("predicted_ddob_db", density_db(d.predicted_density));
  const PlotAxis x{kFrequencyAxisLabel, false, 0.0, 0.5 * config.sample_rate_hz};
  const PlotAxis y{"PSD [dB re 1 nm^2/Hz]"};
  Figure f;
  f.name = "fig7_pes_spectra";
  f.title = "Fig. 7: PES spectra (Welch, L = " + std::to_string(config.welch_segment_length) + ")";
  auto three_sigma = [](double v) {
    std::ostringstream s;
    s.precision(3);
    s << v;
    return s.str();
  };
  f.panels.push_back(
      {"baseline, 3{/Symbol s} = " + three_sigma(b.three_sigma) + " nm",
       "frequency_hz",
       x,
       y,
       {{"pes_baseline_db", "simulated PES"},
        {"predicted_baseline_db", "|S|^2 x disturbance spectrum", LineDash::dashed, 1.5, 7}},
       "top right",
       {}});
  f.panels.push_back(
      {"with VCM + MA DDOB, 3{/Symbol s} = " + three_sigma(d.three_sigma) + " nm",
       "frequency_hz",
       x,
       y,
       {{"pes_ddob_db", "simulated PES", LineDash::solid, 2.0, 2},
        {"predicted_ddob_db", "|S|^2 x disturbance spectrum", LineDash::dashed, 1.5, 7}},
       "top right",
       {}});
  emit_figure(config, f, t, out_dir, written);
}

void figure8(const CaseStudyConfig& config, const CaseStudyCurves& curves,
             const std::filesystem::path& out_dir, WrittenFiles& written) {
  const Eigen::Index n =
      std::min<Eigen::Index>(config.time_trace_samples, curves.baseline->pes.size());
  DataTable t;
  t.add("time_s", Eigen::VectorXd::LinSpaced(n, 0.0, (n - 1) * config.sample_time()));
  t.add("pes_baseline_nm", curves.baseline->pes.head(n));
  t.add("pes_ddob_nm", curves.ddob->pes.head(n));
  const double limit = 1.05 * std::max(curves.baseline->pes.head(n).cwiseAbs().maxCoeff(),
                                       curves.ddob->pes.head(n).cwiseAbs().maxCoeff());
  const PlotAxis x{"Time [s]"};
  const PlotAxis y{"PES [nm]", false, -limit, limit};
  Figure f;
  f.name = "fig8_pes_time";
  f.title = "Fig. 8: PES time traces";
  f.panels.push_back({"baseline",
                      "time_s",
                      x,
                      y,
                      {{"pes_baseline_nm", "baseline", LineDash::solid, 1.0}},
                      "top right",
                      {}});
  f.panels.push_back({"with VCM + MA DDOB",
                      "time_s",
                      x,
                      y,
                      {{"pes_ddob_nm", "VCM + MA DDOB", LineDash::solid, 1.0, 2}},
                      "top right",
                      {}});
  emit_figure(config, f, t, out_dir, written);
}

void q_filters(const CaseStudyConfig& config, const LoopAnalysis& loop,
               const std::filesystem::path& out_dir, WrittenFiles& written) {
  DataTable t;
  t.add("frequency_hz", loop.f_hz);
  Figure f;
  f.name = "q_filters";
  f.title = "Optimal Q filters";
  PlotPanel p{"",
              "frequency_hz",
              log_frequency_axis(loop),
              PlotAxis{kMagnitudeAxisLabel},
              {},
              "bottom center",
              {}};
  if (config.q1.enabled) {
    t.add("q1_db", db(loop.q1));
    p.series.push_back({"q1_db", "Q_1 (VCM), " + hz_label(config.q1.center_hz) + " Hz / " +
                                     hz_label(config.q1.bandwidth_hz) + " Hz"});
  }
  if (config.q2.enabled) {
    t.add("q2_db", db(loop.q2));
    p.series.push_back({"q2_db",
                        "Q_2 (MA), " + hz_label(config.q2.center_hz) + " Hz / " +
                            hz_label(config.q2.bandwidth_hz) + " Hz",
                        LineDash::dashed});
  }
  t.add("limit_dc_db", Eigen::VectorXd::Constant(loop.f_hz.size(), config.dc_db));
  p.series.push_back({"limit_dc_db", "DC / Nyquist bound", LineDash::dotted, 1.5, 7});
  f.panels.push_back(p);
  if (p.series.size() > 1) emit_figure(config, f, t, out_dir, written);
}

void mu_and_weights(const CaseStudyConfig& config, const LoopAnalysis& loop,
                    const std::filesystem::path& out_dir, WrittenFiles& written) {
  DataTable t;
  t.add("frequency_hz", loop.f_hz);
  t.add("mu", loop.mu);
  t.add("mu_vcm_term", loop.mu_term1);
  t.add("mu_ma_term", loop.mu_term2);
  t.add("one", Eigen::VectorXd::Ones(loop.f_hz.size()));
  t.add("w1_db", (20.0 * loop.w1.array().log10()).matrix());
  t.add("w2_db", (20.0 * loop.w2.array().log10()).matrix());
  Figure f;
  f.name = "mu_weights";
  f.title = "Robust stability: mu of (12) and the weights from the model error";
  f.panels.push_back({"mu (Theorem 2: stable if mu < 1)",
                      "frequency_hz",
                      log_frequency_axis(loop),
                      PlotAxis{"mu [-]"},
                      {{"mu", "mu"},
                       {"mu_vcm_term", "W_1 term", LineDash::dashed, 1.5},
                       {"mu_ma_term", "W_2 term", LineDash::dash_dot, 1.5},
                       {"one", "1", LineDash::dotted, 1.5, 7}},
                      "top left",
                      {}});
  f.panels.push_back({"|W_i| = max(scale |P_i/P̂_i - 1|, floor)",
                      "frequency_hz",
                      log_frequency_axis(loop),
                      PlotAxis{kMagnitudeAxisLabel},
                      {{"w1_db", "|W_1| (VCM)"}, {"w2_db", "|W_2| (MA)", LineDash::dashed}},
                      "top left",
                      {}});
  emit_figure(config, f, t, out_dir, written);
}

}  // namespace

void write_case_study_outputs(const CaseStudyConfig& config, const CaseStudyCurves& curves,
                              const std::filesystem::path& out_dir, WrittenFiles& written) {
  figure4(config, *curves.loop, out_dir, written);
  figure5(config, *curves.loop, out_dir, written);
  if (!curves.figure6.empty()) figure6(config, curves, out_dir, written);
  figure7(config, curves, out_dir, written);
  figure8(config, curves, out_dir, written);
  q_filters(config, *curves.loop, out_dir, written);
  mu_and_weights(config, *curves.loop, out_dir, written);
}

}  // namespace qshape::experiments
