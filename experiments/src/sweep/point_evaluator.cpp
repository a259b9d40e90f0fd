#include "sweep/point_evaluator.hpp"

#include <stdexcept>

#include "sweep/qfilter_evaluator.hpp"
#include "sweep/run_evaluator.hpp"

namespace qshape::experiments {

std::unique_ptr<PointEvaluator> make_point_evaluator(const SweepSpec& spec) {
  if (spec.base == "qfilter") return make_qfilter_evaluator();
  if (spec.base == "run") return make_run_evaluator(spec);
  throw std::invalid_argument("base '" + spec.base + "': unknown base experiment");
}

}  // namespace qshape::experiments
