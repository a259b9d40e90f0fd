#pragma once
// Specification of the optimal Q-filter problem of the DSCC 2012 paper, Section 4:
//
//     1 - z^-m Q(z^-1) = F_nf(z^-1) K(z^-1),   K = k_1 + k_2 z^-1 + ... + k_{nk+1} z^-nk   (13-14)
//
// with F_nf = B_nf / A_nf a stable notch (or any stable filter), delay m >= 0 and FIR order nk.
// Polynomials follow the library convention: coefficients in ascending powers of z^-1.
#include <optional>
#include <vector>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/systems/polynomial.hpp"
#include "qshape/filters/systems/transfer_function.hpp"

namespace qshape::filters {

enum class QFilterObjective {
  k_hinf,                     // the paper: minimise ||K||_inf (via the bounded-real LMI (18))
  sensitivity_hinf,           // minimise ||F_nf K||_inf = ||1 - z^-m Q||_inf
  weighted_sensitivity_hinf,  // minimise ||W F_nf K||_inf for a given stable weight W
};

enum class LmiForm {
  p_form,                 // LMI (18) only: P > 0 is implied (A stable makes P the Lyapunov sum)
  p_form_with_positivity  // LMI (18) plus P >= 0 as an explicit PSD block (same optimum)
};

enum class CausalityForm {
  equality_rows,  // (15) as equality rows A x = b of the conic problem
  substituted,    // the first m taps are fixed by (15) and removed from the variables
};

struct QFilterSpec {
  double sample_rate_hz = 0.0;         // fs, > 0
  Polynomial notch_numerator{1.0};     // B_nf(z^-1); B_nf[0] != 0 when delay >= 1
  Polynomial notch_denominator{1.0};   // A_nf(z^-1); stable, A_nf[0] != 0
  int delay = 0;                       // m >= 0, m <= fir_order + 1
  int fir_order = 0;                   // nk >= 0 (K has nk + 1 taps)
  std::vector<FrequencyBound> bounds;  // the frequency specifications (19) and others
  QFilterObjective objective = QFilterObjective::k_hinf;
  std::optional<TransferFunction> weight;  // W, only for weighted_sensitivity_hinf; stable
  LmiForm lmi_form = LmiForm::p_form;
  CausalityForm causality = CausalityForm::equality_rows;

  // The paper's notch F_nf = (1 - 2 cos w0 z^-1 + z^-2)/(1 - 2 alpha cos w0 z^-1 + alpha^2 z^-2),
  // w0 = 2 pi f0 / fs, and paper_default_bounds(fs).
  static QFilterSpec paper_notch(double sample_rate_hz, double center_hz, double alpha, int delay,
                                 int fir_order);
  // Same with alpha = 1 - pi bw / fs.
  static QFilterSpec paper_notch_bandwidth(double sample_rate_hz, double center_hz,
                                           double bandwidth_hz, int delay, int fir_order);

  double sample_time() const { return 1.0 / sample_rate_hz; }
  TransferFunction notch_filter() const;  // F_nf = B_nf / A_nf with sample time 1/fs

  // Throws std::invalid_argument naming the field: sample_rate_hz (non-finite or <= 0), delay
  // (< 0 or > fir_order + 1), fir_order (< 0), bounds[i] (by its kind's validate, e.g.
  // bounds[i].hz outside [0, fs/2], bounds[i].limit_db NaN or infinite),
  // notch_denominator (A_nf[0] == 0 or unstable), notch_numerator (B_nf[0] == 0 with delay >= 1,
  // which leaves (15) without solution), weight (missing, unstable, wrong sample time, or given
  // for another objective).
  void validate() const;
};

}  // namespace qshape::filters
