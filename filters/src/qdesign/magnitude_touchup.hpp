#pragma once
// Restoring the point bounds (19) (every SOC(3) frequency bound: |Q| and |1 - z^-m Q| alike)
// exactly after an interior-point solve.
//
// The engine meets its residuals to 1e-8 relative to data of size 1, so a bound |Q| <= eps can be
// missed by about 1e-10 in absolute terms: nothing at -50 dB, but 4e-5 of eps at -100 dB (the
// IEEJ benchmark's DC bounds). Each bounded value (1 - F K for |Q|, F K for the sensitivity) is
// affine in the taps, so a least-norm change of the free taps k_{m+1} .. k_{nk+1} (the ones (15)
// leaves free, hence (15) still holds exactly) moves each violated value radially inside its bound
// and leaves the others where they are.
#include <Eigen/Core>

#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters::detail {

struct MagnitudeTouchup {
  Eigen::VectorXd taps;           // corrected taps (the input when nothing was done)
  double taps_change_l1 = 0.0;    // ||delta theta||_1, a bound on the change of ||K||_inf
  int corrected_constraints = 0;  // how many bounds were violated and are now met
};

// Returns the input unchanged when no bound is violated, or when the correction would not meet
// every bound (too few free taps for the number of bounds); the verification then reports it.
MagnitudeTouchup touch_up_magnitude_bounds(const QFilterSpec& spec, const Eigen::VectorXd& taps);

}  // namespace qshape::filters::detail
