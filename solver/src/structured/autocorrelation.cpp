#include "structured/autocorrelation.hpp"

#include <algorithm>
#include <map>
#include <mutex>
#include <stdexcept>
#include <utility>

#include <fftw3.h>

#include "qshape/solver/fftw_planner_lock.hpp"

namespace qshape::solver::detail {
namespace {

// The forward and inverse plans of one transform size, made once per process: a sweep solves
// thousands of problems of one size, and planning (even FFTW_ESTIMATE) cost about as much as an
// iteration's transforms at n_k 32. Plans are executed on each object's own buffers through the
// new-array interface, which is thread-safe; fftw_alloc gives every buffer the same alignment.
struct TransformPlans {
  fftw_plan forward = nullptr;
  fftw_plan inverse = nullptr;
};

class PlanCache {
 public:
  ~PlanCache() {
    for (auto& entry : plans_) {
      fftw_destroy_plan(entry.second.forward);
      fftw_destroy_plan(entry.second.inverse);
    }
  }
  // Under fftw_planner_mutex().
  TransformPlans plans(Index rows, Index cols) {
    const auto found = plans_.find({rows, cols});
    if (found != plans_.end()) return found->second;
    const std::size_t real_count = static_cast<std::size_t>(rows * cols);
    const std::size_t complex_count = static_cast<std::size_t>(rows * (cols / 2 + 1));
    double* real = fftw_alloc_real(real_count);
    fftw_complex* spectrum = fftw_alloc_complex(complex_count);
    TransformPlans made;
    if (real != nullptr && spectrum != nullptr) {
      made.forward = fftw_plan_dft_r2c_2d(static_cast<int>(rows), static_cast<int>(cols), real,
                                          spectrum, FFTW_ESTIMATE);
      made.inverse = fftw_plan_dft_c2r_2d(static_cast<int>(rows), static_cast<int>(cols), spectrum,
                                          real, FFTW_ESTIMATE);
    }
    fftw_free(real);
    fftw_free(spectrum);
    if (made.forward == nullptr || made.inverse == nullptr) {
      if (made.forward != nullptr) fftw_destroy_plan(made.forward);
      if (made.inverse != nullptr) fftw_destroy_plan(made.inverse);
      throw std::runtime_error("FFTW could not plan the autocorrelation transform");
    }
    plans_.emplace(std::make_pair(rows, cols), made);
    return made;
  }

 private:
  std::map<std::pair<Index, Index>, TransformPlans> plans_;
};

PlanCache& plan_cache() {
  static PlanCache cache;
  return cache;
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

// The bins holding lags k and -k of a circular correlation of size m >= 2L - 2 (0 <= k < L)
// and the weight of each in the sum over both signs: lag 0 once with weight 2, lag m / 2 (only
// L - 1 with m = 2L - 2, where it and -(L - 1) fold together) once, the others in two bins.
struct SignBins {
  Index bin[2];
  double weight[2];
  int count;
};

SignBins sign_bins(Index k, Index m) {
  if (k == 0) return {{0, 0}, {2.0, 0.0}, 1};
  if (2 * k == m) return {{k, 0}, {1.0, 0.0}, 1};
  return {{k, m - k}, {1.0, 1.0}, 2};
}

}  // namespace

Autocorrelation2d::Autocorrelation2d(Index size)
    : size_(size), rows_(smooth_size(std::max<Index>(2 * size - 2, 1))), cols_(rows_) {
  normalisation_ = 1.0 / (static_cast<double>(rows_) * static_cast<double>(cols_));
  const std::size_t real_count = static_cast<std::size_t>(rows_ * cols_);
  const std::size_t complex_count = static_cast<std::size_t>(rows_ * (cols_ / 2 + 1));
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  const TransformPlans plans = plan_cache().plans(rows_, cols_);
  forward_ = plans.forward;
  inverse_ = plans.inverse;
  real_ = fftw_alloc_real(real_count);
  complex_ = fftw_alloc_complex(complex_count);
  if (real_ == nullptr || complex_ == nullptr) {
    fftw_free(real_);
    fftw_free(complex_);
    throw std::bad_alloc();
  }
}

Autocorrelation2d::~Autocorrelation2d() {
  std::lock_guard<std::mutex> lock(fftw_planner_mutex());
  fftw_free(real_);
  fftw_free(complex_);
  fftw_free(second_complex_);
}

void Autocorrelation2d::transform(const Eigen::Ref<const Eigen::MatrixXd>& v, void* spectrum) {
  const std::size_t real_count = static_cast<std::size_t>(rows_ * cols_);
  std::fill(real_, real_ + real_count, 0.0);
  for (Index i = 0; i < size_; ++i)
    for (Index j = 0; j < size_; ++j) real_[static_cast<std::size_t>(i * cols_ + j)] = v(i, j);
  fftw_execute_dft_r2c(static_cast<fftw_plan>(forward_), real_,
                       static_cast<fftw_complex*>(spectrum));
}

void Autocorrelation2d::compute(const Eigen::Ref<const Eigen::MatrixXd>& a,
                                const Eigen::Ref<const Eigen::MatrixXd>& b) {
  if (second_complex_ == nullptr) {
    const std::size_t complex_count = static_cast<std::size_t>(rows_ * (cols_ / 2 + 1));
    const std::lock_guard<std::mutex> lock(fftw_planner_mutex());  // as the constructor
    second_complex_ = fftw_alloc_complex(complex_count);
    if (second_complex_ == nullptr) throw std::bad_alloc();
  }
  transform(a, complex_);
  transform(b, second_complex_);
  auto* spectrum = static_cast<fftw_complex*>(complex_);
  const auto* other = static_cast<const fftw_complex*>(second_complex_);
  // conj(F_a) F_b: the transform of the cross-correlation.
  const std::size_t complex_count = static_cast<std::size_t>(rows_ * (cols_ / 2 + 1));
  for (std::size_t k = 0; k < complex_count; ++k) {
    const double re = spectrum[k][0] * other[k][0] + spectrum[k][1] * other[k][1];
    const double im = spectrum[k][0] * other[k][1] - spectrum[k][1] * other[k][0];
    spectrum[k][0] = re;
    spectrum[k][1] = im;
  }
  fftw_execute_dft_c2r(static_cast<fftw_plan>(inverse_), spectrum, real_);
}

void Autocorrelation2d::compute(const Eigen::Ref<const Eigen::MatrixXd>& v) {
  transform(v, complex_);
  auto* spectrum = static_cast<fftw_complex*>(complex_);
  // |F|^2: the transform of the autocorrelation (Wiener-Khinchin).
  const std::size_t complex_count = static_cast<std::size_t>(rows_ * (cols_ / 2 + 1));
  for (std::size_t k = 0; k < complex_count; ++k) {
    spectrum[k][0] = spectrum[k][0] * spectrum[k][0] + spectrum[k][1] * spectrum[k][1];
    spectrum[k][1] = 0.0;
  }
  fftw_execute_dft_c2r(static_cast<fftw_plan>(inverse_), spectrum, real_);
}

double Autocorrelation2d::sign_sum(Index k, Index l) const {
  const SignBins rows = sign_bins(k, rows_), cols = sign_bins(l, cols_);
  double sum = 0.0;
  for (int a = 0; a < rows.count; ++a)
    for (int b = 0; b < cols.count; ++b)
      sum += rows.weight[a] * cols.weight[b] *
             real_[static_cast<std::size_t>(rows.bin[a] * cols_ + cols.bin[b])];
  return sum * normalisation_;
}

}  // namespace qshape::solver::detail
