#include "qshape/solver/cone_algebra.hpp"

#include <stdexcept>
#include <string>

#include "cones/cone_set.hpp"

namespace qshape::solver {
namespace {

void require_length(const std::vector<ConeSpec>& cones, const Vector& v, const char* name) {
  const Index m = cone_offsets(cones).back();
  if (v.size() != m)
    throw std::invalid_argument(std::string(name) + ": has " + std::to_string(v.size()) +
                                " entries but the cones have " + std::to_string(m) + " rows");
}

}  // namespace

Vector unit_element(const std::vector<ConeSpec>& cones) {
  Vector e(cone_offsets(cones).back());
  detail::ConeSet(cones).unit_element(e);
  return e;
}

ConeScaling psd_direction_scaling(const std::vector<ConeSpec>& cones, PsdDirection direction,
                                  const Vector& s, const Vector& z, Vector& lambda_s,
                                  Vector& lambda_z) {
  require_length(cones, s, "s");
  require_length(cones, z, "z");
  const detail::ConeSet set(cones, direction);
  if (!(set.margin(s) > 0.0)) throw std::invalid_argument("s: not in the interior of the cone");
  if (!(set.margin(z) > 0.0)) throw std::invalid_argument("z: not in the interior of the cone");
  ConeScaling scaling(cones);
  lambda_s.resize(s.size());
  lambda_z.resize(z.size());
  if (!set.update_scaling(s, z, scaling, lambda_s, lambda_z))
    throw std::invalid_argument(std::string("s, z: too close to the boundary for a scaling (") +
                                std::string(to_string(direction)) + ")");
  return scaling;
}

ConeScaling nt_scaling(const std::vector<ConeSpec>& cones, const Vector& s, const Vector& z,
                       Vector& lambda) {
  Vector lambda_z;
  return psd_direction_scaling(cones, PsdDirection::nesterov_todd, s, z, lambda, lambda_z);
}

Vector jordan_product(const std::vector<ConeSpec>& cones, const Vector& u, const Vector& v) {
  require_length(cones, u, "u");
  require_length(cones, v, "v");
  Vector out(u.size());
  detail::ConeSet(cones).jordan_product(u, v, out);
  return out;
}

Vector jordan_division(const std::vector<ConeSpec>& cones, const Vector& lambda, const Vector& v) {
  require_length(cones, lambda, "lambda");
  require_length(cones, v, "v");
  Vector out(v.size());
  detail::ConeSet(cones).jordan_division(lambda, v, out);
  return out;
}

double max_step_to_boundary(const std::vector<ConeSpec>& cones, const Vector& v, const Vector& dv) {
  require_length(cones, v, "v");
  require_length(cones, dv, "dv");
  return detail::ConeSet(cones).max_step(v, dv);
}

}  // namespace qshape::solver
