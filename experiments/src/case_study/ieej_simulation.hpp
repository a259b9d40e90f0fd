#pragma once
// IEEJ benchmark case, the time simulations: the benchmark's multirate loop
// (filters::simulate_multirate_diso) of one case with the baseline controller or with the DDOBs,
// on the benchmark's disturbances (filters::plants::generate_ieej_disturbances), and the
// statistics of the record after the settling time.
#include "case_study/ieej_models.hpp"
#include "config/case_study_config.hpp"
#include "qshape/filters/plants/ieej_disturbances.hpp"
#include "qshape/filters/signal/welch.hpp"

namespace qshape::experiments {

// The disturbance record of the run: simulation.settle_samples + simulation.samples servo
// samples, fine grid Ts / (multirate factor x ieej.substeps), seeds offset by ieej.seed_offset.
filters::plants::IeejDisturbanceRecord make_ieej_disturbances(const CaseStudyConfig& config,
                                                              const IeejModels& models);

struct IeejRun {
  // PES: the measured error e = d_RRO - y at Ts (what the controllers see) over the record, nm.
  Eigen::VectorXd pes_nm;
  double pes_3sigma_nm = 0.0;
  // The benchmark's own metrics over the same time: 3 sigma of the head position y_c at every
  // fine step, and max |y_pc| (the PZT's displacement, its stroke).
  double position_3sigma_nm = 0.0;
  double pzt_max_nm = 0.0;
  filters::PowerSpectralDensity spectrum;  // Welch PSD of pes_nm (nm^2/Hz)
};

IeejRun simulate_ieej_run(const CaseStudyConfig& config, const IeejModels& models,
                          const IeejCaseModels& c, const filters::StateSpace& controller,
                          const filters::plants::IeejDisturbanceRecord& disturbances);

}  // namespace qshape::experiments
