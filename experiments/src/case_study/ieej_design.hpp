#pragma once
// IEEJ benchmark case, steps 3-5: the DDOB bands from the baseline PES spectrum, the optimal Q
// filters, the DDOB designed once on the nominal case (Theorem 1 with P = P̂), and for every case
// the poles of the implemented loop, the sensitivity and the mu of (12).
#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "case_study/case_study.hpp"
#include "case_study/ieej_models.hpp"
#include "config/case_study_config.hpp"
#include "qshape/filters/dob/ddob.hpp"
#include "qshape/filters/dob/nominal_stability.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/signal/welch.hpp"

namespace qshape::experiments {

// One DDOB band. With center_hz = "auto" the rule is: the centre is the frequency of the highest
// bin of the baseline PES spectrum (Welch) of the nominal case within the channel's search range
// (ieej.vcm_search_hz for q1, ieej.pzt_search_hz for q2); the bandwidth is q_i.bandwidth_hz.
struct IeejBand {
  bool enabled = true;
  bool automatic = false;
  double center_hz = 0.0;
  double bandwidth_hz = 0.0;
  double search_low_hz = 0.0, search_high_hz = 0.0;  // automatic only
  double peak_psd_db = 0.0;  // 10 log10 of the PES density at the centre [dB re 1 nm^2/Hz]
};

// Throws std::invalid_argument naming ieej.vcm_search_hz / ieej.pzt_search_hz when the range
// holds no Welch bin.
IeejBand choose_ieej_band(const CaseStudyConfig& config, int channel,
                          const filters::PowerSpectralDensity& baseline_pes_nm);

struct IeejDesign {
  IeejBand band1, band2;
  std::optional<filters::QFilterDesign> q1, q2;  // empty for a disabled channel
  filters::Ddob ddob;
  filters::Ddob baseline;                    // both channels with Q = 0
  filters::NominalStabilityReport theorem1;  // loop with P = P̂ (the premise of Theorem 1)
  filters::StateSpace ddob_controller;       // e -> (ud_vcm, ud_pzt) with both DDOBs
};

// Designs the Q filters (an infeasible specification names q<i>.n_k, see q_design_step.hpp) and
// checks Theorem 1; a design whose loop with P = P̂ is unstable throws std::invalid_argument
// naming the q1 / q2 keys (and the search range of an automatic centre) and what to change.
IeejDesign design_ieej_ddob(const CaseStudyConfig& config, const IeejModels& models,
                            const IeejBand& band1, const IeejBand& band2);

// The implemented loop of one case: the eigenvalues of the lifted multirate loop
// (filters::multirate_closed_loop) with the case's true plant. With the PZT DDOB, its copy of P̂1
// keeps the two rigid-body poles at z = 1: uncontrollable from the position disturbance and the
// RRO, but driven by the rotational vibration at the VCM input (the PZT command then drifts). When
// all other poles are inside the unit circle the verdict is hidden_modes_unstable.
struct IeejLoopPoles {
  filters::NominalStabilityVerdict verdict = filters::NominalStabilityVerdict::unstable;
  double spectral_radius = 0.0;                 // all poles
  double spectral_radius_without_copies = 0.0;  // all but the copies' poles at z = 1
  int copy_poles = 0;                           // poles taken as the copies' (within 1e-3 of 1)
  int poles_on_or_outside = 0;                  // other poles with |z| >= 1 - 1e-9
};

// `copy_integrators` = number of poles at z = 1 the observers' copies bring (0 for the baseline).
IeejLoopPoles ieej_loop_poles(const filters::StateSpace& closed_loop, int copy_integrators);

struct IeejCaseAnalysis {
  IeejLoopPoles baseline_poles, ddob_poles;
  Eigen::VectorXcd s_baseline, s_ddob;  // e / d_RRO on the frequency grid
  Eigen::VectorXd w1, w2;               // |W_i| = max(scale |G_i / P̂_i - 1|, floor)
  Eigen::VectorXd mu;                   // mu of (12) with the case's weights
  double mu_peak = 0.0, mu_peak_hz = 0.0;
  double mu_baseline_peak = 0.0;  // same weights, Q = 0 (the baseline's own test)
  // 20 log10 |S| at the centre of each enabled DDOB band (design.band1, band2), with and
  // without the DDOBs; NaN for a disabled channel.
  SensitivityAt at_q1{NAN, NAN}, at_q2{NAN, NAN};
};

struct IeejFrequencyGrid {
  Eigen::VectorXd f_hz;
  Eigen::VectorXd w;  // rad/sample
  // mu terms with unit weights (independent of the case: (12) uses P̂ and C only).
  Eigen::VectorXd mu_term1, mu_term2, mu_baseline_term1, mu_baseline_term2;
};

IeejFrequencyGrid make_ieej_grid(const CaseStudyConfig& config, const IeejModels& models,
                                 const IeejDesign& design);

IeejCaseAnalysis analyze_ieej_case(const CaseStudyConfig& config, const IeejModels& models,
                                   const IeejCaseModels& c, const IeejDesign& design,
                                   const IeejFrequencyGrid& grid);

// The design must at least keep the nominal case's own implemented loop stable: an unstable one
// throws std::invalid_argument naming the q1 / q2 keys and what to change ("an unstable design").
void require_stable_on_nominal(const CaseStudyConfig& config, const IeejDesign& design,
                               const IeejCaseAnalysis& nominal);

// "Change the Q specification: <q1 keys>; <q2 keys>; or switch a DDOB off ..." with file lines.
std::string change_q_hint(const CaseStudyConfig& config, const IeejBand& band1,
                          const IeejBand& band2);

}  // namespace qshape::experiments
