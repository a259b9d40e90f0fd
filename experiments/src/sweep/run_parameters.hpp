#pragma once
// Sweep base "run": the parameters a sweep point overrides in a run config (`qshape run`), and
// how each maps onto a CaseStudyConfig field. A parameter left null keeps the config's value.
//
//   config            "builtin:paper" (the compiled-in paper.toml) or a run config path
//   plant             plant case: "paper" (with a plant.model = "paper" config) or a case of the
//                     IEEJ benchmark, "LT" ... "HT-5" (with plant.model = "ieej_benchmark", and
//                     among its ieej.cases when listed): the case the point evaluates. It does
//                     not change the config; a case of the other model is invalid for it.
//   m1, m2            delays of the nominal models (plant.m1, plant.m2)
//   q1_enabled, q1_center_hz, q1_bandwidth_hz, q1_n_k   the VCM DDOB's Q1 ([q1])
//   q2_enabled, q2_center_hz, q2_bandwidth_hz, q2_n_k   the MA DDOB's Q2 ([q2])
//   dc_db, nyquist_db, other_center_db                  |Q| bounds ([constraints])
//   constraints       extra bounds replacing constraints.extra: [[hz, db], ...] (|Q|) and/or
//                     ["KIND:HZ:DB", ...] ("sensitivity:3000:-6"; sweep/bound_parameter.hpp)
//   seed              disturbance seed (disturbance.seed)
//   samples           analysed PES record length (simulation.samples)
//   frequency_points  grid of S, mu and the peaks (output.frequency_points)
#include <map>
#include <string>
#include <string_view>

#include <nlohmann/json.hpp>

#include "config/case_study_config.hpp"

namespace qshape::experiments {

inline constexpr std::string_view kBuiltinPaperConfig = "builtin:paper";

// Every parameter name with its default: "config" -> "builtin:paper", the others null.
nlohmann::json run_default_parameters();

// Kind and range of one parameter value; std::invalid_argument "parameter 'NAME': expected ...".
// "config" must be a non-empty string; null is accepted for every other parameter.
void check_run_parameter(const std::string& name, const nlohmann::json& value);

// Overlays the non-null parameters (all but "config") on `config`, records where each was set
// (`where`: parameter name -> its place in the sweep file, for config.locate() messages), and
// validates the result. std::invalid_argument names the parameter or the config key.
void apply_run_parameters(const nlohmann::json& parameters,
                          const std::map<std::string, KeyLocation>& where, CaseStudyConfig& config);

}  // namespace qshape::experiments
