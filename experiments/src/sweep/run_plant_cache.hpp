#pragma once
// The plants of the sweep base "run", shared by the points of a sweep. Step 1 of the case study
// (build_case_study_plants: the Ceres fits of P̂1, P̂2 and the baseline controller) costs more than
// the rest of a point, and depends only on a few config fields (plant_key), so each distinct set
// is built once, on first use, and then only read: points share no mutable state.
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include "case_study/plants_step.hpp"
#include "config/case_study_config.hpp"

namespace qshape::experiments {

// Every config field build_case_study_plants reads (plant model, sample rate, m1, m2). A new
// plant input must be added here, or points with different plants would share one.
std::string plant_key(const CaseStudyConfig& config);

class RunPlantCache {
 public:
  // `keys`: the plant keys the sweep's points need (duplicates allowed).
  explicit RunPlantCache(const std::vector<std::string>& keys);

  // The plants of `config`: built on the first call for its key (calls for the same key wait for
  // it; other keys build in parallel). A key not given to the constructor is built for this call
  // only. Throws what build_case_study_plants throws; a later call tries again.
  std::shared_ptr<const CaseStudyPlants> plants_for(const CaseStudyConfig& config) const;

 private:
  struct Slot {
    std::mutex mutex;
    std::shared_ptr<const CaseStudyPlants> plants;  // set once under `mutex`
  };
  std::map<std::string, std::unique_ptr<Slot>> slots_;  // fixed at construction
};

}  // namespace qshape::experiments
