#include "sweep/run_plant_cache.hpp"

#include <fmt/format.h>

namespace qshape::experiments {

std::string plant_key(const CaseStudyConfig& config) {
  return fmt::format("{}|{:.17g}|{}|{}", static_cast<int>(config.plant), config.sample_rate_hz,
                     config.m1, config.m2);
}

RunPlantCache::RunPlantCache(const std::vector<std::string>& keys) {
  for (const auto& key : keys)
    if (!slots_.contains(key)) slots_.emplace(key, std::make_unique<Slot>());
}

std::shared_ptr<const CaseStudyPlants> RunPlantCache::plants_for(
    const CaseStudyConfig& config) const {
  const auto it = slots_.find(plant_key(config));
  if (it == slots_.end())
    return std::make_shared<const CaseStudyPlants>(build_case_study_plants(config));
  Slot& slot = *it->second;
  std::lock_guard lock(slot.mutex);
  if (!slot.plants)
    slot.plants = std::make_shared<const CaseStudyPlants>(build_case_study_plants(config));
  return slot.plants;
}

}  // namespace qshape::experiments
