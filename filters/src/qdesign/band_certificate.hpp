#pragma once
// What a band bound's Gram matrices prove (internal). The solver returns Y1 = [Y11, e; e', c]
// (c ~ level) and Y2 (band_gram_lmi.hpp), and the residual of their coefficient identity is
//     rho_k = level r_A(k) - diag_k(Y11) - (d * s2)_k,   k = 0 .. L + 1,
// so on the unit circle level |A|^2 = S_Y11 + D S_Y2 + rho. With Y1 + delta_1 I and Y2 + delta_2 I
// PSD (a Cholesky factorisation), the Schur complement of Y1 + delta_1 I gives
// S_Y11 >= |E_s|^2 / (c + delta_1) - delta_1 (L + 2) (E_s the FIR filter of e), S_Y2 >= -delta_2 L,
// and on the band 0 <= D <= ((c1 - c2) / 2)^2 and |rho| <= |rho_0| + 2 sum_k |rho_k|. Hence
//     |E_s|^2 <= (c + delta_1) (level |A|^2 + slack),
//     slack = delta_1 (L + 2) + delta_2 L D_max + sum |rho|,
// and the design's own E (from its final taps) is within ||E - E_s||_1 of E_s, so at every
// frequency of the band
//     |E| / |A| <= sqrt((c + delta_1) level (1 + slack / (level m))) + ||E - E_s||_1 / sqrt(m),
// m a lower bound on min_band |A|^2.
#include <vector>

#include <Eigen/Core>

#include "qdesign/band_gram_lmi.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/solver/builder.hpp"

namespace qshape::filters::detail {

struct BandCertificateBound {
  // The proven bound on max over the band of |E| / |A|; +infinity when nothing is proven (a
  // matrix of the wrong order, non-finite entries, min |A|^2 not bounded away from zero).
  double magnitude = 0.0;
  double psd_shift = 0.0;          // max(delta_1, delta_2), relative to max |diag|
  double identity_residual = 0.0;  // |rho_0| + 2 sum |rho_k|
  double border_change = 0.0;      // ||E - E_s||_1
};

// `taps` are the design's nk + 1 taps; y1 of order L + 3, y2 of order L (empty when L = 0).
BandCertificateBound certified_band_bound(const BandSumOfSquares& band, const Eigen::VectorXd& taps,
                                          const Eigen::MatrixXd& y1, const Eigen::MatrixXd& y2);

// The Gram matrices of every solved band of `spec` from a solution x of `problem`: the slacks
// s = h - G x of its cones "bounds[i].y1" and "bounds[i].y2" (matrix variables in the reduced
// form, LMIs in the P form; band_gram_lmi.hpp), i the merged band's index in spec.bounds.
std::vector<BandGramCertificate> band_gram_certificates(const QFilterSpec& spec,
                                                        const solver::ConicProblem& problem,
                                                        const solver::ProblemLayout& layout,
                                                        const Eigen::VectorXd& x);

// Sets certified_db and certificate of checks[j] (the check of spec.bounds[j]) for each band bound
// that one of design.band_certificates proves: its own band, or a merged one that contains it at
// the same level.
void check_band_certificates(const QFilterSpec& spec, const QFilterDesign& design,
                             std::vector<ConstraintCheck>& checks);

}  // namespace qshape::filters::detail
