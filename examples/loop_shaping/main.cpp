// Loop shaping for a measured plant: FRF data -> fitted nominal model P-hat -> optimal Q for a
// 300 Hz vibration -> DOB around an integral controller -> sensitivity S and robust-stability mu,
// written as an SVG figure.   Usage: loop_shaping FRF.csv [figure.svg]
// FRF.csv has the header hz,re,im (or hz,mag_db,phase_deg) and was sampled at fs = 10 kHz.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <exception>
#include <fstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

#include <qshape/filters.hpp>

namespace qf = qshape::filters;

// |curves| in dB against log10(f), in a 640 x 400 SVG; -60 .. +20 dB.
void write_svg(const std::string& path, const Eigen::VectorXd& f,
               const std::vector<std::pair<std::string, Eigen::VectorXd>>& curves) {
  const char* colours[] = {"gray", "blue", "red"};
  std::ofstream out(path);
  if (!out) throw std::runtime_error(path + ": cannot write");
  out << "<svg xmlns='http://www.w3.org/2000/svg' width='640' height='400'>\n"
      << "<line x1='40' y1='100' x2='620' y2='100' stroke='black' stroke-dasharray='4'/>\n";
  for (std::size_t c = 0; c < curves.size(); ++c) {
    out << "<polyline fill='none' stroke='" << colours[c % 3] << "' points='";
    for (Eigen::Index k = 0; k < f.size(); ++k) {
      const double x = 40 + 580 * std::log10(f(k) / f(0)) / std::log10(f(f.size() - 1) / f(0));
      const double db = std::clamp(20 * std::log10(std::abs(curves[c].second(k))), -60.0, 20.0);
      out << x << ',' << 20 + 4 * (20 - db) << ' ';
    }
    out << "'/>\n<text x='60' y='" << 350 + 15 * c << "' fill='" << colours[c % 3] << "'>"
        << curves[c].first << "</text>\n";
  }
  out << "<text x='40' y='15'>dB (dashed: 0 dB) against log frequency, " << f(0) << " to "
      << f(f.size() - 1) << " Hz</text>\n</svg>\n";
}

int main(int argc, char** argv) try {
  if (argc < 2) {
    std::fprintf(stderr, "usage: loop_shaping FRF.csv [figure.svg]\n");
    return 2;
  }
  const double fs = 10000.0, ts = 1.0 / fs;
  const qf::fit::FrequencyResponseData data = qf::fit::read_frf_csv(argv[1], ts);

  // P-hat = z^-m N/D with one resonance (N of degree 2), fitted below the unmodelled mode.
  qf::fit::FitOptions fit_options;
  fit_options.numerator_degree = 2;
  fit_options.denominator_degree = 2;
  fit_options.delay = 1;
  fit_options.band_high_hz = 2000.0;
  const qf::fit::FitResult fit = qf::fit::fit_frequency_response(data, fit_options);
  const qf::TransferFunction p_hat = fit.model();
  std::printf("fit: %s, max relative error in band %.3g\n", qf::fit::to_string(fit.status),
              fit.max_relative_error);

  // Optimal Q for a 300 Hz, 100 Hz wide vibration; m = relative degree of P-hat. |Q| is also
  // kept small at the unmodelled 4.2 kHz mode.
  qf::QFilterSpec spec = qf::QFilterSpec::paper_notch_bandwidth(fs, 300.0, 100.0, fit.delay, 16);
  spec.bounds.push_back(qshape::filters::QPointBound{4200.0, -40.0});
  const qf::QFilterDesign q = qf::design_optimal_qfilter(spec);
  std::printf("status: %s\ngamma: %.10g\n", std::string(qf::to_string(q.status)).c_str(), q.gamma);

  // The DOB around the baseline integral controller C = 0.05 / (1 - z^-1).
  const qf::TransferFunction c({0.05}, {1.0, -1.0}, ts);
  const qf::Ddob dob = qf::siso_dob_as_ddob({p_hat, fit.delay, q.q});
  const qf::DisoPlant nominal = qf::siso_plant_as_diso(p_hat);
  const qf::DisoController controller = qf::siso_controller_as_diso(c);
  const auto stability = qf::analyze_nominal_stability(nominal, controller, dob);
  std::printf("nominal stability: %s\n", qf::to_string(stability.verdict).c_str());

  // S on the measured plant (the equivalent controller does not depend on it), baseline S0.
  const Eigen::VectorXcd c_eq = qf::frequency_response_hz(
      qf::ddob_equivalent_controller(dob, controller, 1), data.frequency_hz);
  const Eigen::VectorXcd c_base = qf::frequency_response_hz(c, data.frequency_hz);
  const Eigen::VectorXcd model = qf::frequency_response_hz(p_hat, data.frequency_hz);
  Eigen::VectorXd s(data.size()), s0(data.size());
  Eigen::VectorXd weight(data.size());  // |W| = max(1.5 |P / P-hat - 1|, 0.05), the measured
                                        // model error inflated, as the paper's case study does
  for (int k = 0; k < data.size(); ++k) {
    s(k) = std::abs(1.0 / (1.0 + data.response(k) * c_eq(k)));
    s0(k) = std::abs(1.0 / (1.0 + data.response(k) * c_base(k)));
    weight(k) = std::max(1.5 * std::abs(data.response(k) / model(k) - 1.0), 0.05);
  }
  // mu for P = P-hat (1 + W Delta): (12) is linear in |W|, so the curve for a unit weight times
  // the measured |W| is mu for that (frequency-wise) weight.
  const auto unit = qf::robust_stability_mu(
      nominal, controller, dob, qf::TransferFunction::gain(1.0, ts),
      qf::TransferFunction::gain(0.0, ts), qf::hz_to_rad_per_sample(data.frequency_hz, ts));
  const Eigen::VectorXd mu = unit.mu.cwiseProduct(weight);
  Eigen::Index peak = 0;
  mu.maxCoeff(&peak);
  Eigen::Index k300 = 0;  // the data point nearest 300 Hz
  (data.frequency_hz.array() - 300.0).abs().minCoeff(&k300);
  std::printf("|S| at %.0f Hz: %.1f dB (baseline %.1f dB)\n", data.frequency_hz(k300),
              20 * std::log10(s(k300)), 20 * std::log10(s0(k300)));
  std::printf("mu peak %.3g at %.0f Hz (%s)\n", mu(peak), data.frequency_hz(peak),
              mu(peak) < 1.0 ? "robustly stable" : "mu >= 1: not robustly stable");

  const std::string figure = argc > 2 ? argv[2] : "loop_shaping.svg";
  write_svg(figure, data.frequency_hz, {{"|S0| baseline", s0}, {"|S| with DOB", s}, {"mu", mu}});
  std::printf("figure: %s\n", figure.c_str());
  return q.status == qf::QFilterStatus::optimal ? 0 : 1;
} catch (const std::exception& e) {  // e.g. a bad data file: the message names the file and line
  std::fprintf(stderr, "loop_shaping: %s\n", e.what());
  return 2;
}
