#include <stdexcept>

#include "cones/cone.hpp"

namespace qshape::solver::detail {

std::unique_ptr<Cone> make_cone(const ConeSpec& spec, PsdDirection direction) {
  switch (spec.kind) {
    case ConeKind::nonnegative:
      return make_nonnegative_cone(spec.dim);
    case ConeKind::second_order:
      return make_second_order_cone(spec.dim);
    case ConeKind::psd:
      return make_psd_cone(spec.dim, direction);
  }
  throw std::invalid_argument("cone: unknown kind");
}

}  // namespace qshape::solver::detail
