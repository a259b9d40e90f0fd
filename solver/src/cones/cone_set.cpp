#include "cones/cone_set.hpp"

#include <algorithm>
#include <limits>

namespace qshape::solver::detail {

ConeSet::ConeSet(const std::vector<ConeSpec>& specs, PsdDirection psd_direction)
    : specs_(specs), offsets_(cone_offsets(specs)), psd_direction_(psd_direction) {
  cones_.reserve(specs.size());
  for (const ConeSpec& spec : specs) {
    cones_.push_back(make_cone(spec, psd_direction));
    degree_ += spec.degree();
    if (spec.kind == ConeKind::psd && psd_direction != PsdDirection::nesterov_todd)
      nesterov_todd_only_ = false;
  }
}

void ConeSet::unit_element(VectorRef e) const {
  for (std::size_t k = 0; k < cones_.size(); ++k)
    cones_[k]->unit_element(e.segment(offsets_[k], specs_[k].size()));
}

double ConeSet::margin(ConstVectorRef v) const {
  double smallest = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cones_.size(); ++k)
    smallest = std::min(smallest, cones_[k]->margin(v.segment(offsets_[k], specs_[k].size())));
  return smallest;
}

// A point already inside (by the engine's own Cholesky test) needs no margin: its O(n^3)
// eigenproblems are then skipped.
void ConeSet::shift_to_interior(VectorRef v) const {
  if (cones_.empty()) return;
  const double a = -margin_if_outside(v);
  if (a < 0.0) return;
  Vector e(v.size());
  unit_element(e);
  v += (1.0 + a) * e;
}

bool ConeSet::update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling& scaling,
                             VectorRef lambda_s, VectorRef lambda_z, InverseFactor inverse) const {
  // Empty vectors ask the cones for less (Cone::update_scaling): without lambda_z, lambda_s of the
  // NT cones alone.
  Vector none;
  const bool lambda_s_of_nt_only = lambda_z.size() == 0;
  for (std::size_t k = 0; k < cones_.size(); ++k) {
    const Index o = offsets_[k], size = specs_[k].size();
    const bool nt_cone =
        specs_[k].kind != ConeKind::psd || psd_direction_ == PsdDirection::nesterov_todd;
    VectorRef lambda_s_k =
        lambda_s_of_nt_only && !nt_cone ? VectorRef(none) : VectorRef(lambda_s.segment(o, size));
    VectorRef lambda_z_k =
        lambda_z.size() > 0 ? VectorRef(lambda_z.segment(o, size)) : VectorRef(none);
    if (!cones_[k]->update_scaling(s.segment(o, size), z.segment(o, size), scaling.block(k),
                                   lambda_s_k, lambda_z_k, inverse))
      return false;
  }
  return true;
}

bool ConeSet::update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling& scaling,
                             VectorRef lambda, InverseFactor inverse) const {
  Vector none;
  return update_scaling(s, z, scaling, lambda, none, inverse);
}

void ConeSet::jordan_product(ConstVectorRef u, ConstVectorRef v, VectorRef out) const {
  for (std::size_t k = 0; k < cones_.size(); ++k) {
    const Index o = offsets_[k], size = specs_[k].size();
    cones_[k]->jordan_product(u.segment(o, size), v.segment(o, size), out.segment(o, size));
  }
}

void ConeSet::jordan_division(ConstVectorRef lambda, ConstVectorRef v, VectorRef out) const {
  for (std::size_t k = 0; k < cones_.size(); ++k) {
    const Index o = offsets_[k], size = specs_[k].size();
    cones_[k]->jordan_division(lambda.segment(o, size), v.segment(o, size), out.segment(o, size));
  }
}

double ConeSet::margin_if_outside(ConstVectorRef v) const {
  for (std::size_t k = 0; k < cones_.size(); ++k)
    if (!cones_[k]->in_interior(v.segment(offsets_[k], specs_[k].size()))) return margin(v);
  return std::numeric_limits<double>::infinity();
}

double ConeSet::smallest_step(ConstVectorRef v, ConstVectorRef dv, StepOfCone step) const {
  double alpha = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cones_.size(); ++k) {
    const Index o = offsets_[k], size = specs_[k].size();
    alpha = std::min(alpha, ((*cones_[k]).*step)(v.segment(o, size), dv.segment(o, size)));
  }
  return alpha;
}

double ConeSet::max_step(ConstVectorRef v, ConstVectorRef dv) const {
  return smallest_step(v, dv, &Cone::max_step);
}

double ConeSet::max_step_lower_bound(ConstVectorRef v, ConstVectorRef dv) const {
  return smallest_step(v, dv, &Cone::max_step_lower_bound);
}

double ConeSet::max_step_lower_bound(ConstVectorRef v, ConstVectorRef dv,
                                     const ConeScaling& scaling, ScalingSide side) const {
  double alpha = std::numeric_limits<double>::infinity();
  for (std::size_t k = 0; k < cones_.size(); ++k) {
    const Index o = offsets_[k], size = specs_[k].size();
    alpha = std::min(alpha, cones_[k]->max_step_lower_bound_at(
                                v.segment(o, size), dv.segment(o, size), scaling.block(k), side));
  }
  return alpha;
}

void ConeSet::each_cone_term(TermOfCone term, ConstVectorRef ds_a, ConstVectorRef dz_a,
                             double sigma_mu, ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                             const ConeScaling& scaling, VectorRef out) const {
  for (std::size_t k = 0; k < cones_.size(); ++k) {
    const Index o = offsets_[k], size = specs_[k].size();
    (cones_[k].get()->*term)(ds_a.segment(o, size), dz_a.segment(o, size), sigma_mu,
                             lambda_s.segment(o, size), lambda_z.segment(o, size), scaling.block(k),
                             out.segment(o, size));
  }
}

void ConeSet::inverse_combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                                    ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                                    const ConeScaling& scaling, VectorRef out) const {
  each_cone_term(&Cone::inverse_combined_term, ds_a, dz_a, sigma_mu, lambda_s, lambda_z, scaling,
                 out);
}

void ConeSet::combined_term(ConstVectorRef ds_a, ConstVectorRef dz_a, double sigma_mu,
                            ConstVectorRef lambda_s, ConstVectorRef lambda_z,
                            const ConeScaling& scaling, VectorRef out) const {
  each_cone_term(&Cone::combined_term, ds_a, dz_a, sigma_mu, lambda_s, lambda_z, scaling, out);
}

}  // namespace qshape::solver::detail
