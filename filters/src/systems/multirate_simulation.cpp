#include "qshape/filters/systems/multirate_simulation.hpp"

#include <cmath>
#include <stdexcept>
#include <string>

#include <Eigen/SparseCore>

#include "qshape/filters/systems/discretize.hpp"

namespace qshape::filters {
namespace {

[[noreturn]] void fail(const std::string& field, const std::string& what) {
  throw std::invalid_argument(field + ": " + what);
}

void require_siso(const StateSpace& s, const std::string& field) {
  if (s.inputs() != 1 || s.outputs() != 1) fail(field, "must be single-input single-output");
}

void require_sample_time(const StateSpace& s, double expected, const std::string& field) {
  if (std::abs(s.sample_time() - expected) > 1e-3 * expected) {
    fail(field + ".sample_time", "is " + std::to_string(s.sample_time()) + " s, expected " +
                                     std::to_string(expected) + " s (within 1e-3 relative)");
  }
}

// One SISO discrete system stepped sample by sample. The plants of a modal realisation have a
// block-diagonal A; its exact zeros survive the ZOH, and a sparse product is then much cheaper
// than the dense one on the long fine-rate records.
class SisoStepper {
 public:
  explicit SisoStepper(const StateSpace& s)
      : dense_(s.a()),
        b_(s.b().col(0)),
        c_(s.c().row(0)),
        d_(s.d()(0, 0)),
        x_(Eigen::VectorXd::Zero(s.states())),
        next_(s.states()) {
    const Eigen::Index n = s.states();
    const Eigen::Index nonzeros = (s.a().array() != 0.0).count();
    use_sparse_ = n > 8 && 4 * nonzeros < n * n;
    if (use_sparse_) sparse_ = s.a().sparseView(0.0, 0.0);
  }
  // The output for input u at the current state (before the update).
  double output(double u) const { return c_.dot(x_) + d_ * u; }
  // x <- A x + B u.
  void update(double u) {
    if (use_sparse_) {
      next_.noalias() = sparse_ * x_;
    } else {
      next_.noalias() = dense_ * x_;
    }
    next_ += b_ * u;
    x_.swap(next_);
  }
  double step(double u) {
    const double y = output(u);
    update(u);
    return y;
  }

 private:
  Eigen::MatrixXd dense_;
  Eigen::SparseMatrix<double, Eigen::RowMajor> sparse_;
  bool use_sparse_ = false;
  Eigen::VectorXd b_;
  Eigen::RowVectorXd c_;
  double d_;
  Eigen::VectorXd x_;
  Eigen::VectorXd next_;
};

// The controller (1 input, 2 outputs), dense.
class ControllerStepper {
 public:
  explicit ControllerStepper(const StateSpace& s)
      : s_(s), x_(Eigen::VectorXd::Zero(s.states())), next_(s.states()) {}
  Eigen::Vector2d step(double e) {
    Eigen::Vector2d v = s_.c() * x_ + s_.d().col(0) * e;
    next_.noalias() = s_.a() * x_;
    next_ += s_.b().col(0) * e;
    x_.swap(next_);
    return v;
  }

 private:
  const StateSpace& s_;
  Eigen::VectorXd x_;
  Eigen::VectorXd next_;
};

void require_signal(const Eigen::VectorXd& v, Eigen::Index length, const std::string& field) {
  if (v.size() == 0) return;
  if (v.size() != length) {
    fail(field, "must hold " + std::to_string(length) + " values (or none), got " +
                    std::to_string(v.size()));
  }
  if (!v.allFinite()) fail(field, "entries must be finite");
}

// A discrete block re-stated at the clock the simulation uses.
StateSpace at_sample_time(const StateSpace& s, double ts) {
  return StateSpace(s.a(), s.b(), s.c(), s.d(), ts);
}

}  // namespace

void MultirateDisoLoop::validate() const {
  if (!std::isfinite(sample_time) || sample_time <= 0.0)
    fail("sample_time", "must be finite and > 0");
  if (multirate_factor < 1) fail("multirate_factor", "must be >= 1");
  if (substeps < 1) fail("substeps", "must be >= 1");
  auto check_plant = [](const ContinuousStateSpace& p, const std::string& field) {
    if (p.inputs() != 1 || p.outputs() != 1) fail(field, "must be single-input single-output");
    if (p.d()(0, 0) != 0.0)
      fail(field, "must be strictly proper (D = 0): the position is sampled before u is computed");
  };
  check_plant(plant1, "plant1");
  check_plant(plant2, "plant2");
  if (controller.inputs() != 1 || controller.outputs() != 2)
    fail("controller", "must have 1 input (e) and 2 outputs (v1, v2)");
  require_sample_time(controller, sample_time, "controller");
  require_siso(filter1, "filter1");
  require_siso(filter2, "filter2");
  require_sample_time(filter1, sample_time / multirate_factor, "filter1");
  require_sample_time(filter2, sample_time / multirate_factor, "filter2");
}

MultirateSimulationResult simulate_multirate_diso(const MultirateDisoLoop& loop,
                                                  const MultirateDisturbances& disturbances,
                                                  int samples,
                                                  const MultirateSimulationOptions& options) {
  loop.validate();
  if (samples < 1) fail("samples", "must be >= 1");
  const int per_sample = loop.fine_steps_per_sample();
  const Eigen::Index fine = static_cast<Eigen::Index>(samples) * per_sample;
  require_signal(disturbances.input1, fine, "input1");
  require_signal(disturbances.input2, fine, "input2");
  require_signal(disturbances.output, fine, "output");
  require_signal(disturbances.error_offset, samples, "error_offset");

  const double h = loop.fine_step();
  SisoStepper p1(discretize_zoh(loop.plant1, h));
  SisoStepper p2(discretize_zoh(loop.plant2, h));
  SisoStepper f1(loop.filter1);
  SisoStepper f2(loop.filter2);
  ControllerStepper k(loop.controller);

  MultirateSimulationResult r;
  r.error.resize(samples);
  r.commands.resize(samples, 2);
  if (options.keep_fine_position) r.fine_position.resize(fine);
  if (options.keep_fine_plant2) r.fine_plant2.resize(fine);
  auto value = [](const Eigen::VectorXd& v, Eigen::Index i) { return v.size() == 0 ? 0.0 : v[i]; };

  Eigen::Vector2d v = Eigen::Vector2d::Zero();
  double u1 = 0.0, u2 = 0.0;
  for (Eigen::Index n = 0; n < fine; ++n) {
    // 1. The position at t_n from the states after the inputs up to t_{n-1}.
    const double y2 = p2.output(0.0);
    const double y = p1.output(0.0) + y2 + value(disturbances.output, n);
    if (options.keep_fine_position) r.fine_position[n] = y;
    if (options.keep_fine_plant2) r.fine_plant2[n] = y2;
    // 2. The controller at the sample instants.
    if (n % per_sample == 0) {
      const Eigen::Index kk = n / per_sample;
      const double e = value(disturbances.error_offset, kk) - y;
      v = k.step(e);
      r.error[kk] = e;
      r.commands.row(kk) = v.transpose();
    }
    // 3. The multirate filters on the held controller outputs.
    if (n % loop.substeps == 0) {
      u1 = f1.step(v[0]);
      u2 = f2.step(v[1]);
    }
    // 4. The plants over one fine step, inputs held (ZOH).
    p1.update(u1 + value(disturbances.input1, n));
    p2.update(u2 + value(disturbances.input2, n));
  }
  return r;
}

StateSpace lifted_actuator_path(const ContinuousStateSpace& plant, const StateSpace& filter,
                                double sample_time, int multirate_factor) {
  if (!std::isfinite(sample_time) || sample_time <= 0.0)
    fail("sample_time", "must be finite and > 0");
  if (multirate_factor < 1) fail("multirate_factor", "must be >= 1");
  if (plant.inputs() != 1 || plant.outputs() != 1)
    fail("plant", "must be single-input single-output");
  require_siso(filter, "filter");
  const double fast = sample_time / multirate_factor;
  const StateSpace p = discretize_zoh(plant, fast);
  // Series filter -> plant at Ts / L.
  const Eigen::Index nf = filter.states(), np = p.states(), n = nf + np;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  a.topLeftCorner(nf, nf) = filter.a();
  a.bottomLeftCorner(np, nf) = p.b() * filter.c();
  a.bottomRightCorner(np, np) = p.a();
  Eigen::MatrixXd b(n, 1);
  b.topRows(nf) = filter.b();
  b.bottomRows(np) = p.b() * filter.d();
  Eigen::MatrixXd c(1, n);
  c.leftCols(nf) = p.d() * filter.c();
  c.rightCols(np) = p.c();
  const Eigen::MatrixXd d = p.d() * filter.d();
  // Lifting over L fast samples with the input held.
  Eigen::MatrixXd a_lifted = Eigen::MatrixXd::Identity(n, n);
  Eigen::MatrixXd sum = Eigen::MatrixXd::Zero(n, n);
  for (int j = 0; j < multirate_factor; ++j) {
    sum += a_lifted;
    a_lifted = a * a_lifted;
  }
  return StateSpace(a_lifted, sum * b, c, d, sample_time);
}

StateSpace multirate_closed_loop(const MultirateDisoLoop& loop) {
  loop.validate();
  const double ts = loop.sample_time;
  const int l = loop.multirate_factor;
  const StateSpace g1 =
      lifted_actuator_path(loop.plant1, at_sample_time(loop.filter1, ts / l), ts, l);
  const StateSpace g2 =
      lifted_actuator_path(loop.plant2, at_sample_time(loop.filter2, ts / l), ts, l);
  const StateSpace& k = loop.controller;
  const Eigen::Index n1 = g1.states(), n2 = g2.states(), nk = k.states();
  const Eigen::Index n = n1 + n2 + nk;
  // G = [G1 G2] (inputs v1, v2 -> y), K (e -> v1, v2).
  Eigen::MatrixXd cg(1, n1 + n2);
  cg << g1.c(), g2.c();
  Eigen::RowVector2d dg(g1.d()(0, 0), g2.d()(0, 0));
  const Eigen::Vector2d dk = k.d().col(0);
  // e = r - d - y, y = C_G x_G + D_G v, v = C_K x_K + D_K e:
  // (1 + D_G D_K) e = r - d - C_G x_G - D_G C_K x_K.
  const double loop_gain = 1.0 + dg.dot(dk);
  if (std::abs(loop_gain) < 1e-12) fail("loop", "ill-posed algebraic loop (1 + D_G D_K = 0)");
  const double s = 1.0 / loop_gain;
  // e = E_x x + E_u [r; d].
  Eigen::RowVectorXd e_x(n);
  e_x << -s * cg, -s * dg * k.c();
  Eigen::RowVector2d e_u(s, -s);
  // v = C_K x_K + D_K e.
  Eigen::MatrixXd v_x = Eigen::MatrixXd::Zero(2, n);
  v_x.rightCols(nk) = k.c();
  v_x += dk * e_x;
  const Eigen::Matrix2d v_u = dk * e_u;
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  Eigen::MatrixXd b = Eigen::MatrixXd::Zero(n, 2);
  a.block(0, 0, n1, n1) = g1.a();
  a.block(n1, n1, n2, n2) = g2.a();
  a.block(n1 + n2, n1 + n2, nk, nk) = k.a();
  // x_Gi+ = A_Gi x_Gi + B_Gi v_i, x_K+ = A_K x_K + B_K e.
  a.middleRows(0, n1) += g1.b() * v_x.row(0);
  a.middleRows(n1, n2) += g2.b() * v_x.row(1);
  a.middleRows(n1 + n2, nk) += k.b() * e_x;
  b.middleRows(0, n1) = g1.b() * v_u.row(0);
  b.middleRows(n1, n2) = g2.b() * v_u.row(1);
  b.middleRows(n1 + n2, nk) = k.b() * e_u;
  Eigen::MatrixXd c(3, n);
  c.row(0) = e_x;
  c.bottomRows(2) = v_x;
  Eigen::MatrixXd d(3, 2);
  d.row(0) = e_u;
  d.bottomRows(2) = v_u;
  return StateSpace(a, b, c, d, ts);
}

}  // namespace qshape::filters
