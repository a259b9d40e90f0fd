// The second-order cone Q^n = {(t, u) : t >= ||u||}, J = diag(1, -1, ..., -1).
#include <cmath>
#include <limits>

#include "cones/cone.hpp"

namespace qshape::solver::detail {
namespace {

// v'Jv = t^2 - ||u||^2 written as (t - ||u||)(t + ||u||) to avoid cancellation near the boundary.
double j_norm_squared(ConstVectorRef v) {
  const double t = v(0);
  const double u = v.tail(v.size() - 1).norm();
  return (t - u) * (t + u);
}

class SecondOrderCone final : public Cone {
 public:
  explicit SecondOrderCone(Index dim) : dim_(dim) {}
  ConeKind kind() const override { return ConeKind::second_order; }
  Index size() const override { return dim_; }
  Index degree() const override { return 1; }

  void unit_element(VectorRef e) const override {
    e.setZero();
    e(0) = 1.0;
  }
  double margin(ConstVectorRef v) const override { return v(0) - v.tail(dim_ - 1).norm(); }

  // NT scaling point (Vandenberghe, "The CVXOPT linear and quadratic cone program solvers",
  // sec. 4.2): with s_bar = s / sqrt(s'Js), z_bar = z / sqrt(z'Jz),
  //   gamma = sqrt((1 + z_bar's_bar) / 2),  w_bar = (s_bar + J z_bar) / (2 gamma),
  //   eta = (s'Js / z'Jz)^{1/4};  then W z = W^{-1} s = lambda.
  bool update_scaling(ConstVectorRef s, ConstVectorRef z, ConeScaling::Block& block,
                      VectorRef lambda_s, VectorRef lambda_z,
                      InverseFactor /*inverse: always cheap here*/) const override {
    if (!(margin(s) > 0.0) || !(margin(z) > 0.0)) return false;
    const double s_det = j_norm_squared(s);
    const double z_det = j_norm_squared(z);
    if (!(s_det > 0.0) || !(z_det > 0.0)) return false;
    const Vector s_bar = s / std::sqrt(s_det);
    Vector jz_bar = z / std::sqrt(z_det);
    const double gamma = std::sqrt(0.5 * (1.0 + s_bar.dot(jz_bar)));
    jz_bar.tail(dim_ - 1) *= -1.0;
    SecondOrderScaling w;
    w.eta = std::pow(s_det / z_det, 0.25);
    w.w_bar = (s_bar + jz_bar) / (2.0 * gamma);
    // Restore w_bar'J w_bar = 1 exactly: w0 = sqrt(1 + ||w1||^2).
    w.w_bar(0) = std::sqrt(1.0 + w.w_bar.tail(dim_ - 1).squaredNorm());
    apply_scaling(w, ScalingOperator::W, z, lambda_s);
    if (lambda_z.size() > 0) lambda_z = lambda_s;
    block = std::move(w);
    return true;
  }

  void jordan_product(ConstVectorRef u, ConstVectorRef v, VectorRef out) const override {
    const double head = u.dot(v);
    out.tail(dim_ - 1) = u(0) * v.tail(dim_ - 1) + v(0) * u.tail(dim_ - 1);
    out(0) = head;
  }

  // lambda o x = v:  x0 = (l0 v0 - l1'v1) / (l'Jl),  x1 = (v1 - x0 l1) / l0.
  void jordan_division(ConstVectorRef lambda, ConstVectorRef v, VectorRef out) const override {
    const double l0 = lambda(0);
    const auto l1 = lambda.tail(dim_ - 1);
    const double x0 = (l0 * v(0) - l1.dot(v.tail(dim_ - 1))) / j_norm_squared(lambda);
    out.tail(dim_ - 1) = (v.tail(dim_ - 1) - x0 * l1) / l0;
    out(0) = x0;
  }

  // First root of q(alpha) = (v + alpha dv)'J(v + alpha dv) = a alpha^2 + 2 b alpha + c with
  // c = v'Jv > 0; the set of feasible alpha is an interval [0, alpha*]. In every case with a
  // positive root, alpha* = c / (-b + sqrt(b^2 - a c)) (cancellation-free form).
  double max_step(ConstVectorRef v, ConstVectorRef dv) const override {
    const double inf = std::numeric_limits<double>::infinity();
    const double a = dv(0) * dv(0) - dv.tail(dim_ - 1).squaredNorm();
    const double b = v(0) * dv(0) - v.tail(dim_ - 1).dot(dv.tail(dim_ - 1));
    const double c = std::max(j_norm_squared(v), 0.0);
    const double disc = b * b - a * c;
    if (a >= 0.0 && (b >= 0.0 || disc < 0.0)) return inf;
    const double denominator = -b + std::sqrt(std::max(disc, 0.0));
    return denominator > 0.0 ? c / denominator : inf;
  }

 private:
  Index dim_;
};

// W x   = eta (w0 x0 + w1'x1,  x1 + (x0 + w1'x1 / (1 + w0)) w1),
// W^-1 x = (w0 x0 - w1'x1,  x1 + (-x0 + w1'x1 / (1 + w0)) w1) / eta.  W is symmetric.
void apply_w(const SecondOrderScaling& w, bool inverse, ConstVectorRef in, VectorRef out) {
  const Index n = in.size();
  const double w0 = w.w_bar(0);
  const auto w1 = w.w_bar.tail(n - 1);
  const double x0 = in(0);
  const double w1x1 = w1.dot(in.tail(n - 1));
  const double sign = inverse ? -1.0 : 1.0;
  const double factor = inverse ? 1.0 / w.eta : w.eta;
  out.tail(n - 1) = factor * (in.tail(n - 1) + (sign * x0 + w1x1 / (1.0 + w0)) * w1);
  out(0) = factor * (w0 * x0 + sign * w1x1);
}

}  // namespace

std::unique_ptr<Cone> make_second_order_cone(Index dim) {
  return std::make_unique<SecondOrderCone>(dim);
}

void apply_scaling(const SecondOrderScaling& w, ScalingOperator op, ConstVectorRef in,
                   VectorRef out) {
  switch (op) {
    case ScalingOperator::W:
    case ScalingOperator::W_transpose:
      apply_w(w, false, in, out);
      break;
    case ScalingOperator::W_inverse:
    case ScalingOperator::W_inverse_transpose:
      apply_w(w, true, in, out);
      break;
    case ScalingOperator::H:
    case ScalingOperator::H_inverse: {
      const bool inverse = op == ScalingOperator::H_inverse;
      Vector tmp(in.size());
      apply_w(w, inverse, in, tmp);
      apply_w(w, inverse, tmp, out);
      break;
    }
  }
}

// H = eta^2 (2 w w' - J), H^{-1} = eta^{-2} (2 Jw (Jw)' - J); W and W^{-1} column by column.
Eigen::MatrixXd dense_scaling(const SecondOrderScaling& w, ScalingOperator op) {
  const Index n = w.w_bar.size();
  Eigen::MatrixXd out(n, n);
  if (op == ScalingOperator::H || op == ScalingOperator::H_inverse) {
    Vector v = w.w_bar;
    double factor = w.eta * w.eta;
    if (op == ScalingOperator::H_inverse) {
      v.tail(n - 1) *= -1.0;
      factor = 1.0 / factor;
    }
    out = 2.0 * v * v.transpose();
    out(0, 0) -= 1.0;
    out.diagonal().tail(n - 1).array() += 1.0;
    out *= factor;
    return out;
  }
  Vector e = Vector::Zero(n);
  for (Index j = 0; j < n; ++j) {
    e(j) = 1.0;
    Vector column(n);
    apply_scaling(w, op, e, column);
    out.col(j) = column;
    e(j) = 0.0;
  }
  return out;
}

}  // namespace qshape::solver::detail
