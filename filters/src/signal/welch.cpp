#include "qshape/filters/signal/welch.hpp"

#include <cmath>
#include <complex>
#include <memory>
#include <mutex>
#include <stdexcept>
#include <string>

#include <fftw3.h>

#include "signal/fftw_planner.hpp"

namespace qshape::filters {
namespace {

// Every plan creation and destruction goes through the library's planner lock, so parallel
// sweeps can call welch_psd concurrently.
using detail::fftw_planner_mutex;

// A real-to-complex plan of length L with its own buffers, destroyed under the planner lock.
class RealFft {
 public:
  explicit RealFft(int length) : length_(length) {
    in_ = static_cast<double*>(fftw_malloc(sizeof(double) * static_cast<std::size_t>(length)));
    out_ = static_cast<fftw_complex*>(
        fftw_malloc(sizeof(fftw_complex) * static_cast<std::size_t>(length / 2 + 1)));
    if (in_ == nullptr || out_ == nullptr) {
      release();
      throw std::bad_alloc();
    }
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    plan_ = fftw_plan_dft_r2c_1d(length, in_, out_, FFTW_ESTIMATE);
    if (plan_ == nullptr) {
      release();
      throw std::runtime_error("welch_psd: FFTW could not create a plan");
    }
  }
  RealFft(const RealFft&) = delete;
  RealFft& operator=(const RealFft&) = delete;
  ~RealFft() { release(); }

  double* input() { return in_; }
  void execute() { fftw_execute(plan_); }
  double power(int k) const { return out_[k][0] * out_[k][0] + out_[k][1] * out_[k][1]; }

 private:
  void release() {
    std::lock_guard<std::mutex> lock(fftw_planner_mutex());
    if (plan_ != nullptr) fftw_destroy_plan(plan_);
    if (in_ != nullptr) fftw_free(in_);
    if (out_ != nullptr) fftw_free(out_);
    plan_ = nullptr;
    in_ = nullptr;
    out_ = nullptr;
  }
  int length_;
  double* in_ = nullptr;
  fftw_complex* out_ = nullptr;
  fftw_plan plan_ = nullptr;
};

// Welch (1967): the variance reduction of averaging K overlapping segments shifted by `step`.
double equivalent_degrees_of_freedom(const Eigen::VectorXd& w, int segments, int step) {
  const double w2 = w.squaredNorm();
  const auto length = static_cast<int>(w.size());
  double correlation_sum = 0.0;
  for (int l = 1; l < segments; ++l) {
    const int shift = l * step;
    if (shift >= length) break;
    const double c = w.head(length - shift).dot(w.tail(length - shift));
    const double rho = (c * c) / (w2 * w2);
    correlation_sum += (1.0 - static_cast<double>(l) / segments) * rho;
  }
  return 2.0 * segments / (1.0 + 2.0 * correlation_sum);
}

}  // namespace

void WelchOptions::validate() const {
  if (segment_length < 2)
    throw std::invalid_argument("segment_length: must be >= 2, got " +
                                std::to_string(segment_length));
  if (!std::isfinite(overlap) || overlap < 0.0 || overlap >= 1.0)
    throw std::invalid_argument("overlap: must be in [0, 1), got " + std::to_string(overlap));
}

int WelchOptions::overlap_samples() const {
  // The small offset keeps an overlap given as noverlap / L from rounding down to noverlap - 1.
  return static_cast<int>(std::floor(overlap * segment_length + 1e-9));
}

double PowerSpectralDensity::bin_width_hz() const {
  if (frequency_hz.size() < 2) return 0.0;
  return frequency_hz[1] - frequency_hz[0];
}

PowerSpectralDensity welch_psd(const Eigen::VectorXd& x, double sample_time,
                               const WelchOptions& options) {
  options.validate();
  if (!std::isfinite(sample_time) || sample_time <= 0.0)
    throw std::invalid_argument("sample_time: must be finite and > 0");
  const int length = options.segment_length;
  if (x.size() < length)
    throw std::invalid_argument("x: " + std::to_string(x.size()) +
                                " samples, fewer than segment_length = " + std::to_string(length));
  if (!x.allFinite()) throw std::invalid_argument("x: signal holds a non-finite value");

  const int step = length - options.overlap_samples();
  const auto n = static_cast<int>(x.size());
  const int segments = (n - length) / step + 1;
  const Eigen::VectorXd w = make_window(options.window, length);
  const int bins = length / 2 + 1;

  RealFft fft(length);
  Eigen::VectorXd accumulated = Eigen::VectorXd::Zero(bins);
  for (int s = 0; s < segments; ++s) {
    Eigen::Map<Eigen::VectorXd> buffer(fft.input(), length);
    buffer = x.segment(static_cast<Eigen::Index>(s) * step, length);
    if (options.detrend == Detrend::constant) buffer.array() -= buffer.mean();
    buffer.array() *= w.array();
    fft.execute();
    for (int k = 0; k < bins; ++k) accumulated[k] += fft.power(k);
  }

  const double fs = 1.0 / sample_time;
  const double scale = 1.0 / (fs * w.squaredNorm() * segments);
  PowerSpectralDensity psd;
  psd.sample_time = sample_time;
  psd.segments = segments;
  psd.degrees_of_freedom = equivalent_degrees_of_freedom(w, segments, step);
  psd.frequency_hz.resize(bins);
  psd.density.resize(bins);
  for (int k = 0; k < bins; ++k) {
    psd.frequency_hz[k] = k * fs / length;
    // One-sided: fold the negative frequencies, except the unpaired DC and (even L) Nyquist bins.
    const bool unpaired = (k == 0) || (length % 2 == 0 && k == length / 2);
    psd.density[k] = accumulated[k] * scale * (unpaired ? 1.0 : 2.0);
  }
  return psd;
}

WelchConfidence welch_confidence(double degrees_of_freedom, double z) {
  if (!std::isfinite(degrees_of_freedom) || degrees_of_freedom < 2.0)
    throw std::invalid_argument("degrees_of_freedom: must be >= 2");
  if (!std::isfinite(z) || z <= 0.0) throw std::invalid_argument("z: must be finite and > 0");
  const double nu = degrees_of_freedom;
  const double a = 2.0 / (9.0 * nu);
  // Wilson-Hilferty: (chi2 / nu)^(1/3) is approximately normal with mean 1 - a, variance a.
  const double lower_base = 1.0 - a - z * std::sqrt(a);
  const double upper_base = 1.0 - a + z * std::sqrt(a);
  if (lower_base <= 0.0)
    throw std::invalid_argument("z: too large for " + std::to_string(nu) +
                                " degrees of freedom (lower chi-square quantile not positive)");
  WelchConfidence c;
  c.degrees_of_freedom = nu;
  c.z = z;
  c.lower_factor = 1.0 / (upper_base * upper_base * upper_base);
  c.upper_factor = 1.0 / (lower_base * lower_base * lower_base);
  return c;
}

}  // namespace qshape::filters
