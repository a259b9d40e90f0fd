#pragma once
// IEEJ benchmark case, step 1: the benchmark's plants of every case, its controllers Cd_vcm,
// Cd_pzt and multirate filters Fm_vcm, Fm_pzt (filters/data/ieej_hdd_benchmark.json), the
// Ts-rate actuator paths they form, and the DDOB's nominal models fitted on the nominal case.
//
// Loop of the benchmark (its `timing` description, PyHDDBenchmark function_simulation.py):
// e = -y + d_RRO sampled at Ts; ud = Cd e at Ts; uc = Fm ud at Ts/2 (ud held); uc drives the
// continuous plants through a zero-order hold. The DDOB works at Ts on ud, so the plant it sees
// is the Ts-rate path ud -> y through Fm, the hold and P (filters::lifted_actuator_path), and the
// nominal models P̂1, P̂2 are fitted to that path.
#include <string>
#include <vector>

#include "config/case_study_config.hpp"
#include "qshape/filters/dob/ddob.hpp"
#include "qshape/filters/fit/model_fit.hpp"
#include "qshape/filters/fit/nmp_replacement.hpp"
#include "qshape/filters/plants/ieej_benchmark.hpp"
#include "qshape/filters/systems/multirate_simulation.hpp"

namespace qshape::experiments {

struct IeejCaseModels {
  filters::plants::IeejCase info;
  filters::ContinuousStateSpace vcm;  // P_vcm of the case (VCM input -> position)
  filters::ContinuousStateSpace pzt;  // P_pzt of the case
  filters::StateSpace g1;             // lifted path ud_vcm -> y at Ts (Fm_vcm, hold, P_vcm)
  filters::StateSpace g2;             // lifted path ud_pzt -> y
};

// One fitted nominal model and how well it matches its path.
struct IeejNominalFit {
  filters::fit::FitResult fit;
  bool zeros_replaced = false;                     // the fit was not minimum phase
  filters::fit::NmpReplacementResult replacement;  // only when zeros_replaced
  filters::TransferFunction model = filters::TransferFunction::gain(0.0, 1.0);
  double max_relative_error = 0.0;  // over [10 Hz, band]
  double band_hz = 0.0;
};

struct IeejModels {
  filters::plants::IeejBenchmark benchmark;
  double sample_time = 0.0;  // Ts = timing.Ts_s
  int multirate_factor = 2;  // timing.multirate_factor
  // The benchmark's discrete blocks restated at Ts and Ts/2 (their stated Ts are rounded).
  filters::StateSpace cd_vcm, cd_pzt, fm_vcm, fm_pzt;
  filters::DisoController controller;  // C1 = Cd_vcm, C2 = Cd_pzt as transfer functions
  std::vector<IeejCaseModels> cases;   // in the order of ieej.cases
  int nominal = 0;                     // index of ieej.nominal_case in `cases`
  IeejNominalFit p1_hat;               // VCM path of the nominal case
  IeejNominalFit p2_hat;               // PZT path of the nominal case
  std::string data_file;
};

// Throws std::invalid_argument naming the config key (with its file line): ieej.data_file (not
// readable or malformed, with the loader's field), plant.sample_rate_hz (not the benchmark's
// 1/Ts), ieej.cases / ieej.nominal_case (unknown names); CaseStudyNumericalError when a fit fails.
IeejModels build_ieej_models(const CaseStudyConfig& config);

// [Cd_vcm; Cd_pzt] as one controller e -> (ud_vcm, ud_pzt): the benchmark's baseline.
filters::StateSpace ieej_baseline_controller(const IeejModels& models);

// The multirate loop of one case with a Ts-rate controller (e -> ud_vcm, ud_pzt).
filters::MultirateDisoLoop make_ieej_loop(const IeejModels& models, const IeejCaseModels& c,
                                          const filters::StateSpace& controller, int substeps);

}  // namespace qshape::experiments
