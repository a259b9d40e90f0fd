#pragma once
// The IEEJ designs of the sweep base "run", shared by the points of a sweep. A point evaluates one
// benchmark case against the DDOB designed on ieej.nominal_case (design_ieej_nominal: the model
// fits, the disturbance record, the nominal baseline run and the Q designs), which costs more than
// the case itself and does not depend on the case. So each distinct design is built once, on first
// use, and then only read: points share no mutable state, and a row does not depend on which
// thread built the design (it is a deterministic function of its config).
#include <exception>
#include <map>
#include <memory>
#include <mutex>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "case_study/ieej_computation.hpp"
#include "config/case_study_config.hpp"

namespace qshape::experiments {

// The design a point needs: its parameters but the plant case (the config name and every
// override), so points that differ only in the case share one design.
std::string ieej_design_key(const nlohmann::json& parameters);

class RunIeejDesignCache {
 public:
  // `keys`: the design key of every point of the sweep, one per point (a key repeats once per
  // point that needs it): a design is released after its last point has taken it.
  explicit RunIeejDesignCache(const std::vector<std::string>& keys);

  // The design for `key` of `config`: built on the first call (calls for the same key wait for
  // it; other keys build in parallel). A key not given to the constructor is built for this call
  // only. What the build throws (a bad or infeasible Q specification, an unstable design, a failed
  // fit) is thrown again to every later call for the key: the build is deterministic.
  std::shared_ptr<const IeejNominalDesign> design_for(const std::string& key,
                                                      const CaseStudyConfig& config) const;

 private:
  struct Slot {
    std::mutex mutex;
    long long remaining = 0;  // points still to take it; at 0 the design is released
    std::shared_ptr<const IeejNominalDesign> design;  // under `mutex`
    std::exception_ptr error;                         // the build's failure, under `mutex`
  };
  std::map<std::string, std::unique_ptr<Slot>> slots_;  // fixed at construction
};

}  // namespace qshape::experiments
