#pragma once
// The cones of a spec's frequency bounds with their constraint names, as both conic formulations
// (qfilter_problem.cpp, qfilter_reduced_problem.cpp) add them (internal).
#include <stdexcept>
#include <string>
#include <vector>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters::detail {

struct NamedBoundCone {
  std::string name;  // "bounds[i][k]": cone k of spec.bounds[i]
  BoundCone cone;
};

// Every cone of spec.bounds, in order. The formulations take second-order cones only (every kind
// of frequency_bound.hpp gives SOC(3)s); another cone kind is a std::logic_error naming it.
inline std::vector<NamedBoundCone> second_order_bound_cones(const QFilterSpec& spec) {
  std::vector<NamedBoundCone> out;
  for (std::size_t i = 0; i < spec.bounds.size(); ++i) {
    std::vector<BoundCone> cones = bound_cones(spec.bounds[i], spec);
    for (std::size_t k = 0; k < cones.size(); ++k) {
      std::string name = "bounds[" + std::to_string(i) + "][" + std::to_string(k) + "]";
      if (cones[k].cone.kind != solver::ConeKind::second_order)
        throw std::logic_error(name + ": only second-order bound cones are supported");
      out.push_back({std::move(name), std::move(cones[k])});
    }
  }
  return out;
}

}  // namespace qshape::filters::detail
