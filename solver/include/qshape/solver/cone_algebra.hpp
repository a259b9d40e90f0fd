#pragma once
// The cone operations of the engine, for tests, diagnostics and custom backends. K is the
// product of `cones` (see problem.hpp for the layout of s and z). Jordan algebra conventions:
//   orthant  u o v = (u_i v_i);  SOC  u o v = (u'v, u0 v1 + v0 u1);  PSD  u o v = svec(UV + VU)/2.
// Every function throws std::invalid_argument when a vector's length differs from the cones'.
#include <vector>

#include "qshape/solver/cone_scaling.hpp"
#include "qshape/solver/problem.hpp"

namespace qshape::solver {

// The unit element e of K: ones, (1, 0, ..., 0), svec(I) per cone.
Vector unit_element(const std::vector<ConeSpec>& cones);

// The NT scaling of an interior pair (s, z) (see cone_scaling.hpp), and lambda = W z.
// Throws std::invalid_argument naming "s" or "z" when one is not strictly inside K.
ConeScaling nt_scaling(const std::vector<ConeSpec>& cones, const Vector& s, const Vector& z,
                       Vector& lambda);

// The scaling of `direction` (NT, or HKM in the PSD blocks and NT elsewhere) and the scaled
// points lambda_s = W^{-T} s, lambda_z = W z; nt_scaling's errors.
ConeScaling psd_direction_scaling(const std::vector<ConeSpec>& cones, PsdDirection direction,
                                  const Vector& s, const Vector& z, Vector& lambda_s,
                                  Vector& lambda_z);

Vector jordan_product(const std::vector<ConeSpec>& cones, const Vector& u, const Vector& v);
// The solution x of lambda o x = v, for lambda in int K.
Vector jordan_division(const std::vector<ConeSpec>& cones, const Vector& lambda, const Vector& v);

// sup { alpha >= 0 : v + alpha dv in K } for v in int K (+inf when the ray stays in K): exact,
// by the closed form for the SOC and by eigenvalues of L^{-1} dV L^{-T} (V = L L') for PSD.
double max_step_to_boundary(const std::vector<ConeSpec>& cones, const Vector& v, const Vector& dv);

}  // namespace qshape::solver
