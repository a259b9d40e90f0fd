#pragma once
// Ruiz equilibration of the problem data (internal).
//
// The engine solves the scaled problem
//     c~ = sc D c,  A~ = Ea A D,  b~ = sb Ea b,  G~ = Eg G D,  h~ = sb Eg h,
// with positive diagonals D (columns), Ea (equality rows), Eg (cone rows: one scalar per
// second-order or PSD block, so Eg maps K onto K) and scalars sc, sb. A point of the scaled
// problem maps back as
//     x = D x~ / sb,   s = Eg^{-1} s~ / sb,   y = Ea y~ / sc,   z = Eg z~ / sc,
// which preserves Ax = b, Gx + s = h, A'y + G'z + c = 0, cone membership and s'z (up to
// 1/(sb sc)).
#include "qshape/solver/problem.hpp"
#include "qshape/solver/settings.hpp"

namespace qshape::solver::detail {

struct Equilibration {
  Vector D, Ea, Eg;
  double cost_scale = 1.0;  // sc
  double rhs_scale = 1.0;   // sb

  // The identity scaling for these dimensions.
  static Equilibration identity(const ConicProblem& problem);

  void unscale_primal(const Vector& x_scaled, const Vector& s_scaled, Vector& x, Vector& s) const;
  void unscale_dual(const Vector& y_scaled, const Vector& z_scaled, Vector& y, Vector& z) const;
};

// Ruiz iterations on [A; G] (infinity norms, factors clamped to [min_scale, max_scale]), then the
// objective and right-hand-side scalars. With options.equilibrate == false: the identity.
Equilibration equilibrate(const ConicProblem& problem, const Options& options);

// The scaled problem of the definition above.
ConicProblem apply_equilibration(const ConicProblem& problem, const Equilibration& scaling);

// The two halves of equilibrate(), for the Solver object, which redoes only the second while A
// and G keep their values: the Ruiz factors D, Ea, Eg of [A; G] (scalars 1), then sc and sb,
// which depend on c, b, h and those factors.
Equilibration equilibrate_matrices(const ConicProblem& problem, const Options& options);
void equilibrate_vectors(const ConicProblem& problem, const Options& options,
                         Equilibration& scaling);
// The c, b and h (and name) of apply_equilibration() into `scaled`; its A and G are left alone.
void apply_equilibration_to_vectors(const ConicProblem& problem, const Equilibration& scaling,
                                    ConicProblem& scaled);

}  // namespace qshape::solver::detail
