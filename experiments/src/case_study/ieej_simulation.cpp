#include "case_study/ieej_simulation.hpp"

#include "qshape/filters/signal/statistics.hpp"

namespace qshape::experiments {

filters::plants::IeejDisturbanceRecord make_ieej_disturbances(const CaseStudyConfig& config,
                                                              const IeejModels& models) {
  filters::plants::IeejDisturbanceOptions o;
  o.fine_steps_per_sample = models.multirate_factor * config.ieej.substeps;
  o.seed_offset = static_cast<std::uint32_t>(config.ieej.seed_offset);
  return filters::plants::generate_ieej_disturbances(models.benchmark,
                                                     config.settle_samples + config.samples, o);
}

IeejRun simulate_ieej_run(const CaseStudyConfig& config, const IeejModels& models,
                          const IeejCaseModels& c, const filters::StateSpace& controller,
                          const filters::plants::IeejDisturbanceRecord& d) {
  const filters::MultirateDisoLoop loop =
      make_ieej_loop(models, c, controller, config.ieej.substeps);
  // Where the benchmark's disturbances enter: d_f at the VCM input, d_p at the head position,
  // d_RRO on the measured error.
  filters::MultirateDisturbances inputs;
  inputs.input1 = d.rotational;
  inputs.output = d.fan;
  inputs.error_offset = d.rro;
  filters::MultirateSimulationOptions options;
  options.keep_fine_position = true;
  options.keep_fine_plant2 = true;
  const int total = config.settle_samples + config.samples;
  const filters::MultirateSimulationResult sim =
      filters::simulate_multirate_diso(loop, inputs, total, options);

  constexpr double kNm = 1e9;
  IeejRun r;
  r.pes_nm = kNm * sim.error.tail(config.samples);
  r.pes_3sigma_nm = filters::three_sigma(r.pes_nm);
  const Eigen::Index fine =
      static_cast<Eigen::Index>(config.samples) * loop.fine_steps_per_sample();
  r.position_3sigma_nm = kNm * filters::three_sigma(sim.fine_position.tail(fine));
  r.pzt_max_nm = kNm * sim.fine_plant2.tail(fine).cwiseAbs().maxCoeff();
  filters::WelchOptions welch;
  welch.segment_length = config.welch_segment_length;
  welch.overlap = config.welch_overlap;
  r.spectrum = filters::welch_psd(r.pes_nm, models.sample_time, welch);
  return r;
}

}  // namespace qshape::experiments
