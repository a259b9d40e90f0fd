#include "sweep/run_ieej_design_cache.hpp"

namespace qshape::experiments {

std::string ieej_design_key(const nlohmann::json& parameters) {
  nlohmann::json design = parameters;
  design.erase("plant");
  return design.dump();  // object keys sorted: the same parameters give the same key
}

RunIeejDesignCache::RunIeejDesignCache(const std::vector<std::string>& keys) {
  for (const auto& key : keys) {
    auto& slot = slots_[key];
    if (!slot) slot = std::make_unique<Slot>();
    ++slot->remaining;
  }
}

std::shared_ptr<const IeejNominalDesign> RunIeejDesignCache::design_for(
    const std::string& key, const CaseStudyConfig& config) const {
  const auto it = slots_.find(key);
  if (it == slots_.end())
    return std::make_shared<const IeejNominalDesign>(design_ieej_nominal(config));
  Slot& slot = *it->second;
  std::lock_guard lock(slot.mutex);
  if (slot.error) std::rethrow_exception(slot.error);
  std::shared_ptr<const IeejNominalDesign> design = slot.design;
  if (!design) {
    try {
      design = std::make_shared<const IeejNominalDesign>(design_ieej_nominal(config));
    } catch (...) {
      slot.error = std::current_exception();
      throw;
    }
  }
  // Kept while points still need it; a resumed or sharded sweep takes fewer and keeps it.
  slot.design = --slot.remaining > 0 ? design : nullptr;
  return design;
}

}  // namespace qshape::experiments
