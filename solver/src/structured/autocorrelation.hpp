#pragma once
// 2-D autocorrelation of a real matrix (or cross-correlation of two) by FFT (FFTW), for the
// diagonal-sum Gram block:
//   R(a, b) = sum_{j,q} V(j, q) V(j + a, q + b),   |a|, |b| <= L - 1,
// from one zero-padded real-to-complex transform, |.|^2 and the inverse transform:
// O(L^2 log L) instead of the O(L^4) sum. The Gram matrices read only the sums over the four
// signs of (a, b), so the transform can be of size 2L - 2 (n_k = L - 1 is a power of two in most
// designs, and 2 n_k is then one too) instead of the 2L - 1 that every single lag would need:
// only a = L - 1 and a = -(L - 1) then meet in one bin, and their sum is what is read.
// FFTW's planner is not thread-safe, so plans are made under one process-wide mutex, once per
// transform size, and kept for the process; each object executes them on its own buffers
// (new-array execute, which is thread-safe).
#include <Eigen/Core>

#include "qshape/solver/problem.hpp"

namespace qshape::solver::detail {

class Autocorrelation2d {
 public:
  explicit Autocorrelation2d(Index size);  // for L x L inputs
  ~Autocorrelation2d();
  Autocorrelation2d(const Autocorrelation2d&) = delete;
  Autocorrelation2d& operator=(const Autocorrelation2d&) = delete;

  // Computes R of the L x L matrix v (then sign_sum reads it).
  void compute(const Eigen::Ref<const Eigen::MatrixXd>& v);
  // The cross-correlation C(a, b) = sum_{j,q} A(j, q) B(j + a, q + b) of two L x L matrices,
  // IFFT(conj(FFT(A)) .* FFT(B)) (one more forward transform).
  void compute(const Eigen::Ref<const Eigen::MatrixXd>& a,
               const Eigen::Ref<const Eigen::MatrixXd>& b);
  // sum over s, t in {+1, -1} of C(s k, t l) (or R), 0 <= k, l < L; a zero index counts its
  // lag twice, once per sign.
  double sign_sum(Index k, Index l) const;

 private:
  // Zero-padded r2c transform of v into `spectrum` (through real_).
  void transform(const Eigen::Ref<const Eigen::MatrixXd>& v, void* spectrum);

  Index size_;
  Index rows_, cols_;  // padded transform size (>= 2L - 2 each)
  double normalisation_;
  double* real_ = nullptr;          // rows_ x cols_, row-major (FFTW's order)
  void* complex_ = nullptr;         // rows_ x (cols_ / 2 + 1) fftw_complex
  void* second_complex_ = nullptr;  // the same for B of a cross-correlation (made on first use)
  void* forward_ = nullptr;         // fftw_plan, owned by the process-wide cache
  void* inverse_ = nullptr;
};

}  // namespace qshape::solver::detail
