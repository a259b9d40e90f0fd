#pragma once
// Nominal stability of the loop with DDOB(s) (paper Theorem 1), by two routes:
//  - the characteristic polynomial of the proof of Theorem 1, extended to both observers:
//        chi = prod_{active i} (D_Qi N'_P̂i) * chi_baseline(P̂, C),
//    N'_P̂i the numerator of P̂_i without its z^-r factor (the denominator of z^-m_i P̂_i^-1);
//  - the eigenvalues of the state-space interconnection of every block (interconnection.hpp).
// With P = P̂ the second set is the first plus the poles of the copies of P̂_j used inside the
// observer of channel i (y_m - P̂_j u_j) and poles at z = 0 from delays. Those copy modes are
// uncontrollable from d and n (the copy and the true P_j see the same u_j) but an input
// disturbance at P_j excites them, so a copy of an unstable model (e.g. a double-integrator VCM)
// leaves marginal hidden modes even when Theorem 1 holds; the report says so.
#include <complex>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "qshape/filters/dob/ddob.hpp"
#include "qshape/filters/systems/polynomial.hpp"

namespace qshape::filters {

// Individual findings; several may hold at once (see NominalStabilityFlags).
enum class NominalStabilityIssue : std::uint32_t {
  baseline_unstable = 1u << 0,  // the loop without DDOB is not stable (premise of Theorem 1)
  model_mismatch = 1u << 1,     // P != P̂: Theorem 1 does not apply, only the implementation
                                // poles are meaningful
  q1_unstable = 1u << 2,        // Q1 has a pole with |z| >= 1 - margin
  q2_unstable = 1u << 3,
  inverse1_unstable = 1u << 4,  // z^-m1 P̂1^-1 unstable, i.e. P̂1 not minimum phase
  inverse2_unstable = 1u << 5,
  copy_of_model1_unstable = 1u << 6,  // the observer of channel 2 runs a copy of an unstable P̂1
  copy_of_model2_unstable = 1u << 7,
  closed_loop_unstable = 1u << 8,  // a pole of the implemented loop with |z| >= 1 - margin
};

std::string to_string(NominalStabilityIssue issue);

class NominalStabilityFlags {
 public:
  void set(NominalStabilityIssue issue) { bits_ |= static_cast<std::uint32_t>(issue); }
  bool has(NominalStabilityIssue issue) const {
    return (bits_ & static_cast<std::uint32_t>(issue)) != 0;
  }
  bool none() const { return bits_ == 0; }
  std::uint32_t bits() const { return bits_; }

 private:
  std::uint32_t bits_ = 0;
};

enum class NominalStabilityVerdict {
  stable,                 // every pole of the implemented loop inside |z| < 1 - margin
  hidden_modes_unstable,  // the maps from d and n are stable (Theorem 1 polynomial), but copies
                          // of unstable nominal models inside the observers are not
  unstable,
};

std::string to_string(NominalStabilityVerdict verdict);

struct NominalStabilityOptions {
  // Poles count as stable when |z| < 1 - stability_margin. Default 0 (strict unit circle).
  double stability_margin = 0.0;
  // P and P̂ are taken as equal when their normalised coefficients differ by at most this much
  // relative to the largest coefficient. Default 1e-12.
  double model_match_tolerance = 1e-12;
  // Poles with |z| >= 1 - stability_margin - marginal_tolerance count as not stable: repeated
  // poles on the circle (a double integrator) come out of eigenvalue solvers only to about
  // sqrt(machine epsilon). Default 1e-6.
  double marginal_tolerance = 1e-6;
  void validate() const;  // throws std::invalid_argument naming the field
};

struct NominalStabilityReport {
  NominalStabilityVerdict verdict = NominalStabilityVerdict::unstable;
  NominalStabilityFlags flags;
  std::vector<std::string> messages;  // one line per flag set, in flag order

  // Theorem 1 route (built from P̂ and C; meaningful when P = P̂).
  Polynomial characteristic_polynomial;
  std::vector<std::complex<double>> characteristic_roots;
  std::vector<std::complex<double>> baseline_poles;  // roots of chi_baseline(P, C), true plant
  // State-space route: eigenvalues of the implemented loop of Fig. 2.
  Eigen::VectorXcd closed_loop_poles;
  double spectral_radius = 0.0;                 // max |closed_loop_poles|
  double characteristic_spectral_radius = 0.0;  // max |characteristic_roots|
  // Poles with |z| >= 1 - stability_margin - marginal_tolerance: of the implemented loop, and of
  // the copies of P̂_j that the active observers run (the modes d and n cannot excite).
  int implemented_poles_outside = 0;
  int copy_poles_outside = 0;
};

NominalStabilityReport analyze_nominal_stability(const DisoPlant& plant,
                                                 const DisoController& controller, const Ddob& ddob,
                                                 const NominalStabilityOptions& options = {});

}  // namespace qshape::filters
