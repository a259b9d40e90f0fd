#pragma once
// The cones of a spec's frequency bounds with their constraint names, as both conic formulations
// (qfilter_problem.cpp, qfilter_reduced_problem.cpp) add them (internal).
#include <stdexcept>
#include <string>
#include <variant>
#include <vector>

#include "qshape/filters/qdesign/frequency_bound.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters::detail {

struct NamedBoundCone {
  std::string name;  // "bounds[i][k]": cone k of spec.bounds[i]
  BoundCone cone;
};

// Whether spec.bounds[i] is a point bound that a band bound of the same quantity implies: its
// frequency lies in the band and its level is not below the band's (whose LMIs hold a margin
// below the band's level). Its cone would duplicate the band's constraint at that frequency, and
// the duplicate leaves the dual multipliers without a unique value: the Schur complement of the
// structured route then loses its last digits (a point at Nyquist beside a band to Nyquist ended
// almost_optimal in 28 iterations, against optimal in 20 without it).
inline bool implied_by_a_band(const QFilterSpec& spec, std::size_t i) {
  const FrequencyBound& point = spec.bounds[i];
  for (const FrequencyBound& other : spec.bounds) {
    if (const auto* q = std::get_if<QPointBound>(&point))
      if (const auto* band = std::get_if<QBandBound>(&other))
        if (band->low_hz <= q->hz && q->hz <= band->high_hz && band->limit_db <= q->limit_db)
          return true;
    if (const auto* s = std::get_if<SensitivityPointBound>(&point))
      if (const auto* band = std::get_if<SensitivityBandBound>(&other))
        if (band->low_hz <= s->hz && s->hz <= band->high_hz && band->limit_db <= s->limit_db)
          return true;
  }
  return false;
}

// Every cone of spec.bounds, in order, but those of the point bounds implied by a band. The
// formulations take second-order cones only (every kind of frequency_bound.hpp gives SOC(3)s);
// another cone kind is a std::logic_error naming it.
inline std::vector<NamedBoundCone> second_order_bound_cones(const QFilterSpec& spec) {
  std::vector<NamedBoundCone> out;
  for (std::size_t i = 0; i < spec.bounds.size(); ++i) {
    if (implied_by_a_band(spec, i)) continue;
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
