#pragma once
// Step 2b-3: the DDOB loop of the case study in the frequency domain: the Ddob objects, S with and
// without DDOBs, the weights W1, W2 from the model error, the mu of (12) and Theorem 1.
#include <vector>

#include <Eigen/Core>

#include "case_study/plants_step.hpp"
#include "config/case_study_config.hpp"
#include "qshape/filters/dob/ddob.hpp"
#include "qshape/filters/dob/nominal_stability.hpp"
#include "qshape/filters/dob/robust_stability.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"

namespace qshape::experiments {

// The DDOB of the config: both channels, one, or none (then both with Q = 0, the baseline loop).
// q1 / q2 are ignored for a disabled channel.
filters::Ddob make_case_study_ddob(const CaseStudyPlants& plants, int m1, int m2,
                                   const filters::TransferFunction* q1,
                                   const filters::TransferFunction* q2);
// The baseline: both channels present with Q = 0 (no compensation).
filters::Ddob make_baseline_ddob(const CaseStudyPlants& plants, int m1, int m2);

// |W_i(f)| = max(scale |P_i / P̂_i - 1|, floor) (documented in paper.toml, [weights]).
Eigen::VectorXd model_error_weight(const Eigen::VectorXcd& p, const Eigen::VectorXcd& p_hat,
                                   double scale, double floor);

struct LoopAnalysis {
  Eigen::VectorXd f_hz;  // the log grid of the Bode-type curves
  Eigen::VectorXd w;     // rad/sample
  Eigen::VectorXcd p1, p1_hat, p2, p2_hat;
  Eigen::VectorXcd q1, q2;              // zero for a disabled channel
  Eigen::VectorXcd s_baseline, s_ddob;  // true plant, closed forms (dob/closed_loop.hpp)
  Eigen::VectorXd w1, w2;               // |W1|, |W2|
  Eigen::VectorXd mu, mu_term1, mu_term2;
  double mu_peak = 0.0, mu_peak_hz = 0.0;
  filters::NominalStabilityReport stability;
};

// What analyze_case_study_loop does when the loop with DDOBs is unstable.
enum class UnstableLoopHandling {
  reject,  // throw std::invalid_argument naming the q1/q2 keys (`qshape run`)
  report,  // return the analysis; the caller reads maps_from_disturbance_stable(stability)
};

// `ddob` holds the designed Q filters. With `reject`, throws std::invalid_argument naming the
// q1/q2 keys when the loop with DDOBs is unstable (Theorem 1 / the implemented poles).
LoopAnalysis analyze_case_study_loop(const CaseStudyConfig& config, const CaseStudyPlants& plants,
                                     const filters::Ddob& ddob,
                                     UnstableLoopHandling unstable = UnstableLoopHandling::reject);

// True when the maps from d and n are stable: verdict stable or hidden_modes_unstable, or
// `unstable` only through marginal (|z| = 1) poles of copies of P̂ inside the observers (no more
// poles of the implemented loop on or outside the circle than those copies have).
bool maps_from_disturbance_stable(const filters::NominalStabilityReport& report);

// S of the true plant at the given frequencies (Hz) for a DDOB configuration.
Eigen::VectorXcd sensitivity_at(const CaseStudyPlants& plants, const filters::Ddob& ddob,
                                const Eigen::VectorXd& f_hz);

}  // namespace qshape::experiments
