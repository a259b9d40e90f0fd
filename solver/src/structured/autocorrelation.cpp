#include "structured/autocorrelation.hpp"

#include <mutex>
#include <stdexcept>

#include <fftw3.h>

namespace qshape::solver::detail {
namespace {

// FFTW's planner keeps global state; every plan creation and destruction in qshape goes
// through this lock (the solver has no other global state).
std::mutex& fftw_planner_mutex() {
  static std::mutex mutex;
  return mutex;
}

// The smallest 2^a 3^b 5^c 7^d >= n: sizes FFTW transforms fastest.
Index smooth_size(Index n) {
  for (Index m = std::max<Index>(n, 1);; ++m) {
    Index r = m;
    for (Index p : {2, 3, 5, 7})
      while (r % p == 0) r /= p;
    if (r == 1) return m;
  }
}

}  // namespace

Autocorrelation2d::Autocorrelation2d(Index size)
    : size_(size), rows_(smooth_size(2 * size - 1)), cols_(rows_) {
  normalisation_ = 1.0 / (static_cast<double>(rows_) * static_cast<double>(cols_));
  const std::size_t real_count = static_cast<std::size_t>(rows_ * cols_);
  const std::size_t complex_count = static_cast<std::size_t>(rows_ * (cols_ / 2 + 1));
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  real_ = fftw_alloc_real(real_count);
  auto* spectrum = fftw_alloc_complex(complex_count);
  complex_ = spectrum;
  if (real_ == nullptr || spectrum == nullptr) throw std::bad_alloc();
  forward_ = fftw_plan_dft_r2c_2d(static_cast<int>(rows_), static_cast<int>(cols_), real_, spectrum,
                                  FFTW_ESTIMATE);
  inverse_ = fftw_plan_dft_c2r_2d(static_cast<int>(rows_), static_cast<int>(cols_), spectrum, real_,
                                  FFTW_ESTIMATE);
  if (forward_ == nullptr || inverse_ == nullptr)
    throw std::runtime_error("FFTW could not plan the autocorrelation transform");
}

Autocorrelation2d::~Autocorrelation2d() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  if (forward_ != nullptr) fftw_destroy_plan(static_cast<fftw_plan>(forward_));
  if (inverse_ != nullptr) fftw_destroy_plan(static_cast<fftw_plan>(inverse_));
  fftw_free(real_);
  fftw_free(complex_);
}

void Autocorrelation2d::compute(const Eigen::Ref<const Eigen::MatrixXd>& v) {
  const std::size_t real_count = static_cast<std::size_t>(rows_ * cols_);
  std::fill(real_, real_ + real_count, 0.0);
  for (Index i = 0; i < size_; ++i)
    for (Index j = 0; j < size_; ++j) real_[static_cast<std::size_t>(i * cols_ + j)] = v(i, j);
  fftw_execute(static_cast<fftw_plan>(forward_));
  // |F|^2: the transform of the autocorrelation (Wiener-Khinchin).
  auto* spectrum = static_cast<fftw_complex*>(complex_);
  const std::size_t complex_count = static_cast<std::size_t>(rows_ * (cols_ / 2 + 1));
  for (std::size_t k = 0; k < complex_count; ++k) {
    spectrum[k][0] = spectrum[k][0] * spectrum[k][0] + spectrum[k][1] * spectrum[k][1];
    spectrum[k][1] = 0.0;
  }
  fftw_execute(static_cast<fftw_plan>(inverse_));
}

}  // namespace qshape::solver::detail
