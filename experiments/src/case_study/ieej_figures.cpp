#include "case_study/ieej_figures.hpp"

#include <cmath>
#include <sstream>

#include "plot/gnuplot_figure.hpp"
#include "qshape/filters/systems/frequency_response.hpp"

namespace qshape::experiments {
namespace {

std::string number_label(double v, int precision = 4) {
  std::ostringstream s;
  s.precision(precision);
  s << v;
  return s.str();
}

// A linear axis with automatic range, and a series in the default colour.
PlotAxis axis(std::string label) {
  PlotAxis a;
  a.label = std::move(label);
  return a;
}

PlotSeries line(std::string column, std::string label, LineDash dash = LineDash::solid,
                double width = 2.0) {
  PlotSeries s;
  s.column = std::move(column);
  s.label = std::move(label);
  s.dash = dash;
  s.line_width = width;
  return s;
}

PlotAxis log_axis(const IeejFrequencyGrid& g) {
  return PlotAxis{kFrequencyAxisLabel, true, g.f_hz[0], g.f_hz[g.f_hz.size() - 1]};
}

std::vector<double> centres(const IeejCaseStudySummary& s) {
  std::vector<double> m;
  if (s.band1.enabled) m.push_back(s.band1.center_hz);
  if (s.band2.enabled) m.push_back(s.band2.center_hz);
  return m;
}

void pes_spectra(const CaseStudyConfig& config, const IeejCurves& c,
                 const std::filesystem::path& out_dir, WrittenFiles& written) {
  const IeejRun& b = *c.nominal_baseline;
  const Eigen::Index bins = b.spectrum.frequency_hz.size() - 1;  // DC left out (detrended)
  auto density_db = [bins](const Eigen::VectorXd& p) {
    return (10.0 * p.tail(bins).array().max(1e-300).log10()).matrix().eval();
  };
  DataTable t;
  t.add("frequency_hz", b.spectrum.frequency_hz.tail(bins));
  t.add("pes_baseline_db", density_db(b.spectrum.density));
  PlotPanel p{"",
              "frequency_hz",
              PlotAxis{kFrequencyAxisLabel, true, b.spectrum.frequency_hz[1],
                       b.spectrum.frequency_hz[bins]},
              axis("PSD [dB re 1 nm^2/Hz]"),
              {line("pes_baseline_db", "baseline (Cd, Fm of the benchmark), 3{/Symbol s} = " +
                                           number_label(b.pes_3sigma_nm, 3) + " nm")},
              "top left",
              centres(*c.summary)};
  if (c.nominal_ddob != nullptr) {
    t.add("pes_ddob_db", density_db(c.nominal_ddob->spectrum.density));
    p.series.push_back({"pes_ddob_db",
                        "with VCM + PZT DDOB, 3{/Symbol s} = " +
                            number_label(c.nominal_ddob->pes_3sigma_nm, 3) + " nm",
                        LineDash::solid, 1.5, 2});
  }
  Figure f;
  f.name = "ieej_pes_spectra";
  f.title = "IEEJ benchmark, case " + c.summary->nominal_case +
            ": PES spectra (Welch, L = " + std::to_string(config.welch_segment_length) +
            "); dashed lines: DDOB centres";
  f.panels.push_back(p);
  emit_figure(config, f, t, out_dir, written);
}

void three_sigma(const CaseStudyConfig& config, const IeejCurves& c,
                 const std::filesystem::path& out_dir, WrittenFiles& written) {
  const auto& rows = c.summary->cases;
  const Eigen::Index n = static_cast<Eigen::Index>(rows.size());
  Eigen::VectorXd index(n), pb(n), pd(n), yb(n), yd(n);
  std::string names;
  for (Eigen::Index k = 0; k < n; ++k) {
    const IeejCaseRow& r = rows[static_cast<std::size_t>(k)];
    index[k] = static_cast<double>(k + 1);
    pb[k] = r.pes_3sigma_baseline_nm;
    pd[k] = r.pes_3sigma_ddob_nm;
    yb[k] = r.position_3sigma_baseline_nm;
    yd[k] = r.position_3sigma_ddob_nm;
    names += (names.empty() ? "" : ", ") + std::to_string(k + 1) + " " + r.name;
  }
  DataTable t;
  t.add("case", index);
  t.add("pes_3sigma_baseline_nm", pb);
  t.add("pes_3sigma_ddob_nm", pd);
  t.add("position_3sigma_baseline_nm", yb);
  t.add("position_3sigma_ddob_nm", yd);
  const PlotAxis x{"Case (" + names + ")", false, 0.5, n + 0.5};
  Figure f;
  f.name = "ieej_three_sigma";
  f.title = "IEEJ benchmark: 3{/Symbol s} with and without DDOB (designed on " +
            c.summary->nominal_case + ")";
  f.panels.push_back({"PES e = d_{RRO} - y at Ts",
                      "case",
                      x,
                      PlotAxis{"3{/Symbol s} PES [nm]", false, 0.0, std::nullopt},
                      {line("pes_3sigma_baseline_nm", "baseline"),
                       line("pes_3sigma_ddob_nm", "with VCM + PZT DDOB", LineDash::dashed)},
                      "bottom right",
                      {}});
  f.panels.push_back({"head position y_c (the benchmark's metric, Ts/" +
                          std::to_string(c.summary->multirate_factor * c.summary->substeps) +
                          " grid)",
                      "case",
                      x,
                      PlotAxis{"3{/Symbol s} y_c [nm]", false, 0.0, std::nullopt},
                      {line("position_3sigma_baseline_nm", "baseline"),
                       line("position_3sigma_ddob_nm", "with VCM + PZT DDOB", LineDash::dashed)},
                      "bottom right",
                      {}});
  emit_figure(config, f, t, out_dir, written);
}

void sensitivity(const CaseStudyConfig& config, const IeejCurves& c,
                 const std::filesystem::path& out_dir, WrittenFiles& written) {
  const IeejCaseAnalysis& a = *c.analyses.at(c.nominal);
  DataTable t;
  t.add("frequency_hz", c.grid->f_hz);
  t.add("s_baseline_db", filters::magnitude_db(a.s_baseline));
  t.add("s_ddob_db", filters::magnitude_db(a.s_ddob));
  Figure f;
  f.name = "ieej_sensitivity";
  f.title = "IEEJ benchmark, case " + c.summary->nominal_case +
            ": sensitivity e/d_{RRO} of the multirate loop at Ts";
  f.panels.push_back({"",
                      "frequency_hz",
                      log_axis(*c.grid),
                      axis(kMagnitudeAxisLabel),
                      {line("s_baseline_db", "baseline"),
                       line("s_ddob_db", "VCM DDOB + PZT DDOB", LineDash::dashed)},
                      "bottom right",
                      centres(*c.summary)});
  emit_figure(config, f, t, out_dir, written);
}

void q_filters(const CaseStudyConfig& config, const IeejCurves& c,
               const std::filesystem::path& out_dir, WrittenFiles& written) {
  DataTable t;
  t.add("frequency_hz", c.grid->f_hz);
  PlotPanel p{"", "frequency_hz", log_axis(*c.grid), axis(kMagnitudeAxisLabel), {}, "bottom center",
              {}};
  const IeejCaseStudySummary& s = *c.summary;
  if (c.q1.size() > 0) {
    t.add("q1_db", filters::magnitude_db(c.q1));
    p.series.push_back(line("q1_db", "Q_1 (VCM), " + number_label(s.band1.center_hz) + " Hz / " +
                                         number_label(s.band1.bandwidth_hz) + " Hz"));
  }
  if (c.q2.size() > 0) {
    t.add("q2_db", filters::magnitude_db(c.q2));
    p.series.push_back(line("q2_db",
                            "Q_2 (PZT), " + number_label(s.band2.center_hz) + " Hz / " +
                                number_label(s.band2.bandwidth_hz) + " Hz",
                            LineDash::dashed));
  }
  Figure f;
  f.name = "ieej_q_filters";
  f.title = "IEEJ benchmark: optimal Q filters (|Q| <= " + number_label(config.dc_db) +
            " dB at DC, " + number_label(config.nyquist_db) + " dB at Nyquist)";
  f.panels.push_back(p);
  if (!p.series.empty()) emit_figure(config, f, t, out_dir, written);
}

void mu(const CaseStudyConfig& config, const IeejCurves& c, const std::filesystem::path& out_dir,
        WrittenFiles& written) {
  DataTable t;
  t.add("frequency_hz", c.grid->f_hz);
  PlotPanel p{"mu of (12) with |W_i| = max(scale |G_i/P̂_i - 1|, floor) of each case",
              "frequency_hz",
              log_axis(*c.grid),
              PlotAxis{"mu [-]", true, std::nullopt, std::nullopt},
              {},
              "top left",
              {}};
  for (std::size_t k = 0; k < c.analyses.size(); ++k) {
    const std::string name = c.summary->cases[k].name;
    std::string column = "mu_";
    for (char ch : name) column += ch == '+' ? 'p' : ch == '-' ? 'm' : ch;
    t.add(column, c.analyses[k]->mu.cwiseMax(1e-12));
    p.series.push_back({column, name,
                        k < 3   ? LineDash::solid
                        : k < 6 ? LineDash::dashed
                                : LineDash::dash_dot,
                        1.5, static_cast<int>(k + 1)});
  }
  t.add("one", Eigen::VectorXd::Ones(c.grid->f_hz.size()));
  p.series.push_back({"one", "1", LineDash::dotted, 1.5, 0});
  Figure f;
  f.name = "ieej_mu";
  f.title = "IEEJ benchmark: robust stability test (Theorem 2 holds where mu < 1)";
  f.panels.push_back(p);
  emit_figure(config, f, t, out_dir, written);
}

}  // namespace

void write_ieej_outputs(const CaseStudyConfig& config, const IeejCurves& curves,
                        const std::filesystem::path& out_dir, WrittenFiles& written) {
  pes_spectra(config, curves, out_dir, written);
  three_sigma(config, curves, out_dir, written);
  sensitivity(config, curves, out_dir, written);
  q_filters(config, curves, out_dir, written);
  mu(config, curves, out_dir, written);
}

}  // namespace qshape::experiments
