#pragma once
// A lower bound of ||N/D||_inf for a SISO model: |H(e^jw)| on an FFT grid, refined at the largest
// local maxima. Every reported value is |H| evaluated at a frequency, so it never exceeds the
// norm; the grid is fine enough (at least 16 points per coefficient over the circle, and finer
// than the distance of the poles to the unit circle) that the refined value is the norm itself
// unless a peak hides between two grid points.
#include "qshape/filters/systems/transfer_function.hpp"

namespace qshape::filters::detail {

struct GridPeak {
  double value = 0.0;      // max |H(e^jw)| found
  double frequency = 0.0;  // rad/sample in [0, pi], where it was found
  int grid_points = 0;     // points of the FFT grid over the whole circle
};

// H must have finite coefficients and no pole on the unit circle (the caller's stability check).
// The `refined_peaks` largest local maxima of the grid, and every other one within 2 % of the
// largest, are refined by Newton's method on d|H|^2/dw.
GridPeak grid_peak(const TransferFunction& h, int refined_peaks = 4);

}  // namespace qshape::filters::detail
