// The conic data of the optimal Q-filter problem, checked against independent dense computations.
#include <cmath>
#include <complex>
#include <numbers>
#include <random>

#include <Eigen/Eigenvalues>
#include <catch2/catch.hpp>

#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/filters/systems/elementary_filters.hpp"

using namespace qshape::filters;
namespace solver = qshape::solver;

namespace {

// y[k] for u = unit impulse, simulated directly from x[k+1] = A x + B u, y = C x + D u.
Eigen::VectorXd impulse_response(const StateSpace& sys, int length) {
  Eigen::VectorXd x = Eigen::VectorXd::Zero(sys.states());
  Eigen::VectorXd y(length);
  for (int k = 0; k < length; ++k) {
    const double u = k == 0 ? 1.0 : 0.0;
    y(k) = (sys.c() * x)(0) + sys.d()(0, 0) * u;
    x = (sys.a() * x + sys.b() * u).eval();
  }
  return y;
}

Eigen::VectorXd random_vector(int n, std::mt19937& rng) {
  std::normal_distribution<double> g;
  Eigen::VectorXd v(n);
  for (int i = 0; i < n; ++i) v(i) = g(rng);
  return v;
}

// K(e^{jw}) F(e^{jw}) summed term by term.
std::complex<double> fk(const QFilterSpec& spec, const Eigen::VectorXd& taps, double w) {
  std::complex<double> k = 0.0;
  for (int j = 0; j < taps.size(); ++j) k += taps(j) * std::polar(1.0, -w * j);
  return spec.notch_numerator.evaluate_unit_circle(w) /
         spec.notch_denominator.evaluate_unit_circle(w) * k;
}

QFilterSpec example_spec(int m, int nk) {
  QFilterSpec spec = QFilterSpec::paper_notch(26400.0, 1000.0, 0.9524, m, nk);
  spec.bounds.push_back(QPointBound{4000.0, -20.0});
  return spec;
}

}  // namespace

TEST_CASE("the realisation of K reproduces its impulse response (reversed C)",
          "[qfilter][realisation]") {
  std::mt19937 rng(7);
  for (int nk : {0, 1, 2, 5, 9}) {
    const Eigen::VectorXd taps = random_vector(nk + 1, rng);
    const BrlRealisation real = fir_realisation(nk, 1.0 / 26400.0);
    const Eigen::VectorXd h = impulse_response(real.at(taps), nk + 4);
    REQUIRE((h.head(nk + 1) - taps).cwiseAbs().maxCoeff() < 1e-15);
    REQUIRE(h.tail(3).cwiseAbs().maxCoeff() == 0.0);
    if (nk >= 2) {
      // The order printed under (18), C = [k_2, ..., k_{nk+1}], gives the taps reversed.
      StateSpace paper(real.a, real.b, taps.tail(nk).transpose(),
                       Eigen::MatrixXd::Constant(1, 1, taps(0)), 1.0 / 26400.0);
      const Eigen::VectorXd hp = impulse_response(paper, nk + 1);
      REQUIRE((hp.tail(nk) - taps.tail(nk).reverse()).cwiseAbs().maxCoeff() < 1e-15);
      REQUIRE((hp - taps).cwiseAbs().maxCoeff() > 1e-3);
    }
  }
}

TEST_CASE("the cascade realisation of F_nf K has the response F K", "[qfilter][realisation]") {
  std::mt19937 rng(11);
  QFilterSpec spec = example_spec(2, 6);
  spec.objective = QFilterObjective::sensitivity_hinf;
  const BrlRealisation real = objective_realisation(spec);
  REQUIRE(real.states() == 2 + 6);
  const Eigen::VectorXd taps = random_vector(7, rng);
  const StateSpace sys = real.at(taps);
  for (double w : {0.0, 0.1, 0.2379, 1.0, 2.5, std::numbers::pi}) {
    const std::complex<double> direct = fk(spec, taps, w);
    // C (zI - A)^-1 B + D evaluated with a dense solve.
    const std::complex<double> z = std::polar(1.0, w);
    const Eigen::MatrixXcd zi_a = z * Eigen::MatrixXcd::Identity(sys.states(), sys.states()) -
                                  sys.a().cast<std::complex<double>>();
    const std::complex<double> ss =
        (sys.c().cast<std::complex<double>>() *
         zi_a.partialPivLu().solve(sys.b().cast<std::complex<double>>()))(0, 0) +
        sys.d()(0, 0);
    REQUIRE(std::abs(ss - direct) < 1e-10 * (1.0 + std::abs(direct)));
  }
}

TEST_CASE("causal taps solve (15) and match the power series A_nf/B_nf", "[qfilter][causality]") {
  const QFilterSpec spec = example_spec(4, 6);
  const Eigen::VectorXd k = causal_taps(spec.notch_numerator, spec.notch_denominator, 4);
  const Eigen::MatrixXd t = causality_matrix(spec.notch_numerator, 4, 6);
  const Eigen::VectorXd a = causality_rhs(spec.notch_denominator, 4);
  Eigen::VectorXd theta = Eigen::VectorXd::Zero(7);
  theta.head(4) = k;
  REQUIRE((t * theta - a).cwiseAbs().maxCoeff() < 1e-15);
  // Independent route: the series A_nf/B_nf from B_nf * S = A_nf solved by a dense LU.
  Eigen::MatrixXd toeplitz = t.leftCols(4);
  const Eigen::VectorXd series = toeplitz.partialPivLu().solve(a);
  REQUIRE((series - k).cwiseAbs().maxCoeff() < 1e-14);
}

TEST_CASE("cone data of the BRL LMI and of (19) at an arbitrary point", "[qfilter][problem]") {
  std::mt19937 rng(3);
  for (auto objective : {QFilterObjective::k_hinf, QFilterObjective::sensitivity_hinf}) {
    for (auto causality : {CausalityForm::equality_rows, CausalityForm::substituted}) {
      for (auto form : {LmiForm::p_form, LmiForm::p_form_with_positivity}) {
        QFilterSpec spec = example_spec(2, 5);
        spec.objective = objective;
        spec.causality = causality;
        spec.lmi_form = form;
        const QFilterConicProblem built = build_qfilter_problem(spec);
        const int n = built.realisation.states();
        Eigen::VectorXd taps = random_vector(6, rng);
        taps.head(2) = built.fixed_taps;  // a causal point
        const double gamma = 1.7;
        const Eigen::MatrixXd r = Eigen::MatrixXd::Random(n, n);
        const Eigen::MatrixXd p = r * r.transpose();
        const Eigen::VectorXd x = built.point(taps, gamma, p);
        REQUIRE((built.taps(x) - taps).norm() < 1e-15);
        REQUIRE(built.gamma(x) == gamma);
        REQUIRE((built.p(x) - p).norm() < 1e-12 * p.norm());
        const Eigen::VectorXd s = built.problem.h - built.problem.G * x;
        const auto offsets = solver::cone_offsets(built.problem.cones);
        // LMI cone: s = svec(-M) with M from the dense formula.
        const Eigen::MatrixXd m = brl_lmi(built.realisation, taps, gamma, p);
        const auto& lmi = built.problem.cones[static_cast<std::size_t>(built.layout.lmi_cone)];
        REQUIRE(lmi.kind == solver::ConeKind::psd);
        REQUIRE(lmi.dim == n + 2);
        const Eigen::VectorXd s_lmi =
            s.segment(offsets[static_cast<std::size_t>(built.layout.lmi_cone)], lmi.size());
        REQUIRE((s_lmi - solver::svec(-m)).cwiseAbs().maxCoeff() < 1e-12 * (1.0 + m.norm()));
        if (form == LmiForm::p_form_with_positivity) {
          const auto k = static_cast<std::size_t>(built.layout.positivity_cone);
          REQUIRE((s.segment(offsets[k], offsets[k + 1] - offsets[k]) - solver::svec(p)).norm() <
                  1e-12 * p.norm());
        } else {
          REQUIRE(built.layout.positivity_cone == -1);
        }
        // Magnitude cones: (eps, Re(1 - F K), Im(1 - F K)).
        for (std::size_t i = 0; i < spec.bounds.size(); ++i) {
          const auto k = static_cast<std::size_t>(built.layout.first_magnitude_cone) + i;
          const double w =
              2 * std::numbers::pi * std::get<QPointBound>(spec.bounds[i]).hz / spec.sample_rate_hz;
          const std::complex<double> q = 1.0 - fk(spec, taps, w);
          REQUIRE(s(offsets[k]) ==
                  Approx(std::get<QPointBound>(spec.bounds[i]).limit()).epsilon(1e-15));
          REQUIRE(std::abs(s(offsets[k] + 1) - q.real()) < 1e-12 * (1 + std::abs(q)));
          REQUIRE(std::abs(s(offsets[k] + 2) - q.imag()) < 1e-12 * (1 + std::abs(q)));
        }
        // Causality rows.
        if (causality == CausalityForm::equality_rows) {
          REQUIRE(built.problem.num_equalities() == 2);
          REQUIRE((built.problem.A * x - built.problem.b).cwiseAbs().maxCoeff() < 1e-14);
        } else {
          REQUIRE(built.problem.num_equalities() == 0);
          REQUIRE(built.layout.free_tap_count == 4);
        }
      }
    }
  }
}

TEST_CASE("the BRL LMI at hand-computed points for one and two taps", "[qfilter][problem]") {
  // nk = 0: M = [-g, k1; k1, -g] <= 0 iff g >= |k1|.
  const BrlRealisation r0 = fir_realisation(0, 1.0);
  Eigen::VectorXd k(1);
  k << -0.8;
  auto max_eig = [](const Eigen::MatrixXd& m) {
    return Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd>(m).eigenvalues().maxCoeff();
  };
  REQUIRE(max_eig(brl_lmi(r0, k, 0.8, Eigen::MatrixXd(0, 0))) == Approx(0.0).margin(1e-15));
  REQUIRE(max_eig(brl_lmi(r0, k, 0.79, Eigen::MatrixXd(0, 0))) > 0.0);
  // nk = 1: K = k1 + k2 z^-1 with k1 k2 > 0 has ||K|| = k1 + k2. By hand, at g = k1 + k2 and
  // P = k2, M = [-P, 0, k2; 0, P - g, k1; k2, k1, -g] has -M (1, 1, 1)' = 0 and Schur complement
  // g - k2^2/P - k1^2/(g - P) = 0: negative semidefinite and singular. A smaller g fails with it.
  const BrlRealisation r1 = fir_realisation(1, 1.0);
  Eigen::VectorXd k2(2);
  k2 << 0.5, 0.3;
  const Eigen::MatrixXd p = Eigen::MatrixXd::Constant(1, 1, 0.3);
  REQUIRE(max_eig(brl_lmi(r1, k2, 0.8, p)) == Approx(0.0).margin(1e-14));
  REQUIRE(max_eig(brl_lmi(r1, k2, 0.8 * (1 - 1e-6), p)) > 0.0);
}

TEST_CASE("the SDPA form writes each SOC(3) as [t+u1, u2; u2, t-u1]", "[qfilter][problem]") {
  QFilterSpec spec = example_spec(2, 4);
  const QFilterConicProblem soc = build_qfilter_problem([&] {
    QFilterSpec s = spec;
    s.causality = CausalityForm::substituted;
    return s;
  }());
  const QFilterConicProblem sdpa = build_qfilter_sdpa_problem(spec);
  REQUIRE(sdpa.problem.num_equalities() == 0);
  for (const auto& cone : sdpa.problem.cones) REQUIRE(cone.kind == solver::ConeKind::psd);
  std::mt19937 rng(5);
  const Eigen::VectorXd x = random_vector(static_cast<int>(soc.problem.num_variables()), rng);
  const Eigen::VectorXd s1 = soc.problem.h - soc.problem.G * x;
  const Eigen::VectorXd s2 = sdpa.problem.h - sdpa.problem.G * x;
  const auto o1 = solver::cone_offsets(soc.problem.cones);
  const auto o2 = solver::cone_offsets(sdpa.problem.cones);
  for (std::size_t i = 0; i < spec.bounds.size(); ++i) {
    const auto k = static_cast<std::size_t>(soc.layout.first_magnitude_cone) + i;
    const auto k2 = static_cast<std::size_t>(sdpa.layout.first_magnitude_cone) + i;
    const double t = s1(o1[k]), u1 = s1(o1[k] + 1), u2 = s1(o1[k] + 2);
    Eigen::Matrix2d expected;
    expected << t + u1, u2, u2, t - u1;
    REQUIRE((solver::smat(s2.segment(o2[k2], 3), 2) - expected).norm() < 1e-13);
  }
  // The LMI (18) is the same in both.
  const auto l1 = static_cast<std::size_t>(soc.layout.lmi_cone);
  const auto l2 = static_cast<std::size_t>(sdpa.layout.lmi_cone);
  REQUIRE(o1[l1 + 1] - o1[l1] == o2[l2 + 1] - o2[l2]);
  REQUIRE(
      (s1.segment(o1[l1], o1[l1 + 1] - o1[l1]) - s2.segment(o2[l2], o2[l2 + 1] - o2[l2])).norm() ==
      0.0);
}
