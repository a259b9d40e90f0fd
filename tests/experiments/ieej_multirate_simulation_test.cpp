// The multirate closed loop of the IEEJ benchmark (filters/systems/multirate_simulation.hpp), its
// disturbances (filters/plants/ieej_disturbances.hpp) and the DDOB controller in state space
// (filters/dob/ddob_controller.hpp), each against an independent route:
//  - the time simulation against an explicit scipy loop (tests/reference/experiments/
//    generate_ieej_multirate_reference.py) on deterministic disturbances;
//  - the lifted sensitivity against the aliasing sum of the fast-rate responses, with the ZOH of
//    the modal plants from their residues (no discretize_zoh, no lifting);
//  - the Welch spectrum of the simulated error against |S|^2 x the input spectra;
//  - the benchmark noise against numpy's draws and scipy-filtered records;
//  - the DDOB controller against the closed forms of dob/closed_loop.hpp.
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <random>

#include <catch2/catch.hpp>
#include <nlohmann/json.hpp>

#include "qshape/filters/dob/closed_loop.hpp"
#include "qshape/filters/dob/ddob_controller.hpp"
#include "qshape/filters/plants/ieej_benchmark.hpp"
#include "qshape/filters/plants/ieej_disturbances.hpp"
#include "qshape/filters/signal/spectrum_check.hpp"
#include "qshape/filters/signal/welch.hpp"
#include "qshape/filters/systems/frequency_response.hpp"
#include "qshape/filters/systems/multirate_simulation.hpp"
#include "test_data.hpp"

namespace qf = qshape::filters;
namespace qp = qshape::filters::plants;
using cd = std::complex<double>;

namespace {

const qp::IeejBenchmark& benchmark() {
  static const qp::IeejBenchmark b = qp::load_ieej_benchmark();
  return b;
}

nlohmann::json reference() {
  std::ifstream in(qshape::testing::reference_dir() / "experiments" /
                   "ieej_multirate_reference.json");
  REQUIRE(in.good());
  return nlohmann::json::parse(in);
}

qf::StateSpace restate(const qf::StateSpace& s, double ts) {
  return qf::StateSpace(s.a(), s.b(), s.c(), s.d(), ts);
}

// [Cd_vcm; Cd_pzt] as one 1-input 2-output controller.
qf::StateSpace stacked_controller(const qp::IeejBenchmark& b) {
  const qf::StateSpace& v = b.cd_vcm();
  const qf::StateSpace& p = b.cd_pzt();
  const Eigen::Index nv = v.states(), np = p.states();
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(nv + np, nv + np);
  a.topLeftCorner(nv, nv) = v.a();
  a.bottomRightCorner(np, np) = p.a();
  Eigen::MatrixXd bb(nv + np, 1);
  bb << v.b(), p.b();
  Eigen::MatrixXd c = Eigen::MatrixXd::Zero(2, nv + np);
  c.topLeftCorner(1, nv) = v.c();
  c.bottomRightCorner(1, np) = p.c();
  Eigen::MatrixXd d(2, 1);
  d << v.d(), p.d();
  return qf::StateSpace(a, bb, c, d, b.sample_time);
}

qf::MultirateDisoLoop rt_loop(int substeps) {
  const auto& b = benchmark();
  const auto& rt = b.find_case("RT");
  const double ts = b.sample_time;
  return qf::MultirateDisoLoop{b.vcm(rt),
                               b.pzt(rt),
                               stacked_controller(b),
                               restate(b.fm_vcm(), ts / 2),
                               restate(b.fm_pzt(), ts / 2),
                               ts,
                               2,
                               substeps};
}

// ZOH of a sum of modes kappa g / (s^2 + 2 zeta w s + w^2) (w = 0: kappa g / s^2) at step t,
// evaluated at z, from the residues: for a simple pole p with residue r,
//   ZOH{r / (s - p)} = (r / p) ((1 - z^-1) / (1 - e^{pT} z^-1) - 1),
// and ZOH{1 / s^2} = T^2 (1 + z^-1) z^-1 / (2 (1 - z^-1)^2).
cd zoh_modal(const std::vector<qp::IeejMode>& modes, double gain, double ff, double zf, double t,
             cd z) {
  const cd zi = 1.0 / z;
  cd h = 0.0;
  for (const auto& m : modes) {
    const double w = 2.0 * std::numbers::pi * m.frequency_hz * ff;
    if (w == 0.0) {
      h += m.kappa * gain * t * t * (1.0 + zi) * zi / (2.0 * (1.0 - zi) * (1.0 - zi));
      continue;
    }
    const double zeta = m.damping * zf;
    const cd p1 = cd(-zeta * w, w * std::sqrt(1.0 - zeta * zeta));
    const cd p2 = std::conj(p1);
    for (const cd& p : {p1, p2}) {
      const cd r = m.kappa * gain / (p == p1 ? (p1 - p2) : (p2 - p1));
      h += (r / p) * ((1.0 - zi) / (1.0 - std::exp(p * t) * zi) - 1.0);
    }
  }
  return h;
}

double pzt_gain(const qp::IeejBenchmark& b, const qp::IeejCase& c) {
  double dc = 0.0;
  for (const auto& m : b.pzt_modes) {
    const double w = 2.0 * std::numbers::pi * m.frequency_hz * c.pzt_freq_factor;
    dc += m.kappa / (w * w);
  }
  return c.pzt_gain / std::abs(dc);
}

// G_i(e^{jw}) = 1/L sum_k P_fast(z_k) F_i(z_k) (1 + z_k^-1 + ... + z_k^-(L-1)),
// z_k = e^{j (w + 2 pi k) / L}: the held input, the fast loop, and the decimation, in frequency.
cd aliased_path(bool vcm, const qf::StateSpace& filter, double w, double ts, int l) {
  const auto& b = benchmark();
  const auto& rt = b.find_case("RT");
  cd g = 0.0;
  for (int k = 0; k < l; ++k) {
    const double theta = (w + 2.0 * std::numbers::pi * k) / l;
    const cd z = std::polar(1.0, theta);
    const cd p =
        vcm ? zoh_modal(b.vcm_modes, b.vcm_gain, rt.vcm_freq_factor, rt.vcm_zeta_factor, ts / l, z)
            : zoh_modal(b.pzt_modes, pzt_gain(b, rt), rt.pzt_freq_factor, rt.pzt_zeta_factor,
                        ts / l, z);
    cd hold = 0.0;
    for (int j = 0; j < l; ++j) hold += std::pow(z, -j);
    g += p * filter.evaluate(theta)(0, 0) * hold;
  }
  return g / static_cast<double>(l);
}

}  // namespace

TEST_CASE("multirate simulation reproduces an explicit scipy loop of the benchmark",
          "[multirate][ieej]") {
  const nlohmann::json ref = reference();
  const int samples = ref["samples"].get<int>();
  const int fine = ref["fine_steps_per_sample"].get<int>();
  const qf::MultirateDisoLoop loop = rt_loop(fine / 2);
  REQUIRE(loop.fine_steps_per_sample() == fine);
  const auto& dist = ref["disturbances"];
  const double h = loop.fine_step();
  const Eigen::Index n = static_cast<Eigen::Index>(samples) * fine;
  qf::MultirateDisturbances in;
  in.input1.resize(n);
  in.output.resize(n);
  const double two_pi = 2.0 * std::numbers::pi;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double t = static_cast<double>(i) * h;
    in.input1[i] = dist["A_F"].get<double>() * std::sin(two_pi * dist["F_F"].get<double>() * t);
    in.output[i] = dist["A_P1"].get<double>() * std::sin(two_pi * dist["F_P1"].get<double>() * t) +
                   dist["A_P2"].get<double>() * std::cos(two_pi * dist["F_P2"].get<double>() * t);
  }
  const auto& b = benchmark();
  in.error_offset.resize(samples);
  for (int k = 0; k < samples; ++k)
    in.error_offset[k] =
        b.disturbances.rro_data[static_cast<std::size_t>(k) % 420] * b.disturbances.rro_scale;
  qf::MultirateSimulationOptions options;
  options.keep_fine_position = true;
  const auto sim = qf::simulate_multirate_diso(loop, in, samples, options);

  const auto expected = ref["error"].get<std::vector<double>>();
  REQUIRE(static_cast<int>(expected.size()) == samples);
  const Eigen::Map<const Eigen::VectorXd> e(expected.data(), samples);
  INFO("max |e| " << e.cwiseAbs().maxCoeff() << ", max difference "
                  << (sim.error - e).cwiseAbs().maxCoeff());
  CHECK((sim.error - e).cwiseAbs().maxCoeff() <= 1e-9 * e.cwiseAbs().maxCoeff());
  const auto y_head = ref["fine_position_head"].get<std::vector<double>>();
  const Eigen::Map<const Eigen::VectorXd> y(y_head.data(),
                                            static_cast<Eigen::Index>(y_head.size()));
  CHECK((sim.fine_position.head(y.size()) - y).cwiseAbs().maxCoeff() <=
        1e-9 * y.cwiseAbs().maxCoeff());
}

TEST_CASE("the lifted loop's sensitivity equals the aliasing sum of the fast-rate paths",
          "[multirate][ieej]") {
  const auto& b = benchmark();
  const qf::MultirateDisoLoop loop = rt_loop(10);
  const double ts = loop.sample_time;
  const qf::StateSpace closed = qf::multirate_closed_loop(loop);
  const Eigen::VectorXd f = qf::log_grid(20.0, 24000.0, 60);
  const Eigen::VectorXd w = qf::hz_to_rad_per_sample(f, ts);
  // StateSpace::evaluate (one LU per frequency) is accurate to rounding here; the Schur route of
  // frequency_response() agrees to ~1e-6 relative on this loop (A spans 1e-10 .. 1e10).
  double worst = 0.0;
  for (Eigen::Index k = 0; k < w.size(); ++k) {
    const Eigen::MatrixXcd h = closed.evaluate(w[k]);
    const cd s = h(0, 0), s_d = h(0, 1);
    CHECK(std::abs(s_d + s) <= 1e-12 * std::abs(s));  // e = S (r - d)
    const cd g1 = aliased_path(true, loop.filter1, w[k], ts, 2);
    const cd g2 = aliased_path(false, loop.filter2, w[k], ts, 2);
    const cd c1 = b.cd_vcm().evaluate(w[k])(0, 0), c2 = b.cd_pzt().evaluate(w[k])(0, 0);
    const cd expected = 1.0 / (1.0 + g1 * c1 + g2 * c2);
    worst = std::max(worst, std::abs(s - expected) / std::abs(expected));
  }
  INFO("worst relative difference " << worst);
  CHECK(worst <= 1e-9);
  // The implemented baseline loop is stable.
  CHECK(closed.is_stable());
}

TEST_CASE("the simulated error spectrum matches |S|^2 x the input spectra", "[multirate][pes]") {
  const auto& b = benchmark();
  const auto& rt = b.find_case("RT");
  const qf::MultirateDisoLoop loop = rt_loop(10);
  const int samples = 1 << 15;
  const int per = loop.fine_steps_per_sample();
  const Eigen::Index fine = static_cast<Eigen::Index>(samples) * per;
  // White Gaussian inputs: r at Ts, d at every fine step (its samples at Ts are white with the
  // same variance), d_u1 at every fine step into the VCM.
  constexpr double sigma_r = 1e-9, sigma_d = 1e-9, sigma_u = 3e-9;
  std::mt19937_64 gen(20240917);
  std::normal_distribution<double> normal;
  qf::MultirateDisturbances in;
  in.error_offset.resize(samples);
  for (int k = 0; k < samples; ++k) in.error_offset[k] = sigma_r * normal(gen);
  in.output.resize(fine);
  in.input1.resize(fine);
  for (Eigen::Index i = 0; i < fine; ++i) in.output[i] = sigma_d * normal(gen);
  for (Eigen::Index i = 0; i < fine; ++i) in.input1[i] = sigma_u * normal(gen);
  const auto sim = qf::simulate_multirate_diso(loop, in, samples);
  const int settle = 4096;
  qf::WelchOptions welch;
  welch.segment_length = 1024;
  const auto psd = qf::welch_psd(sim.error.tail(samples - settle), loop.sample_time, welch);

  // Predicted one-sided density: |S|^2 (2 Ts sigma_r^2 + 2 Ts sigma_d^2 + Phi_u), where Phi_u is
  // the density at Ts of the sampled response of P1 (ZOH at h) to white noise at h:
  //   2 sum over the per aliases of sigma_u^2 h |P1_h(e^{j 2 pi (f + k fs) h})|^2.
  const double ts = loop.sample_time, h = loop.fine_step();
  const qf::StateSpace closed = qf::multirate_closed_loop(loop);
  Eigen::VectorXd predicted = Eigen::VectorXd::Zero(psd.frequency_hz.size());
  for (Eigen::Index k = 1; k < psd.frequency_hz.size(); ++k) {
    const double f = psd.frequency_hz[k];
    const cd s = closed.evaluate(2.0 * std::numbers::pi * f * ts)(0, 0);
    double phi_u = 0.0;
    for (int a = 0; a < per; ++a) {
      const cd z = std::polar(1.0, 2.0 * std::numbers::pi * (f + a / ts) * h);
      const cd p = zoh_modal(b.vcm_modes, b.vcm_gain, rt.vcm_freq_factor, rt.vcm_zeta_factor, h, z);
      phi_u += 2.0 * sigma_u * sigma_u * h * std::norm(p);
    }
    predicted[k] =
        std::norm(s) * (2.0 * ts * sigma_r * sigma_r + 2.0 * ts * sigma_d * sigma_d + phi_u);
  }
  qf::SpectrumCheckOptions check;
  check.min_frequency_hz = 200.0;  // the VCM's double integrator: steep, leakage-biased bins
  const auto result = qf::check_spectrum(psd, predicted, check);
  INFO("checked " << result.checked_bins << ", outside " << result.outside_bins << ", worst |ln|"
                  << result.worst_log_ratio << ", mean ln " << result.mean_log_ratio);
  CHECK(result.checked_bins > 300);
  CHECK(result.outside_fraction <= 0.01);
  CHECK(std::abs(result.mean_log_ratio) <= 0.05);
}

TEST_CASE("the benchmark's disturbances are numpy's draws filtered as the benchmark does",
          "[ieej][disturbance]") {
  const nlohmann::json ref = reference();
  std::mt19937 generator(2);
  const auto draws = ref["numpy_rand_seed2"].get<std::vector<double>>();
  for (double expected : draws) CHECK(qp::numpy_legacy_uniform(generator) == expected);

  const auto& b = benchmark();
  qp::IeejDisturbanceOptions o;
  o.fine_steps_per_sample = ref["fine_steps_per_sample"].get<int>();
  // Only the first mode and the rotational vibration are compared: a benchmark copy with one fan
  // mode isolates it.
  qp::IeejBenchmark one = b;
  one.disturbances.fan_modes.resize(1);
  const auto record = qp::generate_ieej_disturbances(one, 20, o);
  const auto fan = ref["fan_mode0_head"].get<std::vector<double>>();
  const auto rv = ref["rotational_head"].get<std::vector<double>>();
  const Eigen::Map<const Eigen::VectorXd> fan_ref(fan.data(),
                                                  static_cast<Eigen::Index>(fan.size()));
  const Eigen::Map<const Eigen::VectorXd> rv_ref(rv.data(), static_cast<Eigen::Index>(rv.size()));
  REQUIRE(record.fan.size() >= fan_ref.size());
  CHECK((record.fan.head(fan_ref.size()) - fan_ref).cwiseAbs().maxCoeff() <=
        1e-9 * fan_ref.cwiseAbs().maxCoeff());
  CHECK((record.rotational.head(rv_ref.size()) - rv_ref).cwiseAbs().maxCoeff() <=
        1e-9 * rv_ref.cwiseAbs().maxCoeff());
  // The RRO repeats every revolution; another seed offset changes the random records only.
  CHECK(record.rro[0] == b.disturbances.rro_data[0] * b.disturbances.rro_scale);
  o.seed_offset = 100;
  const auto other = qp::generate_ieej_disturbances(one, 20, o);
  CHECK((other.fan - record.fan).norm() > 0.1 * record.fan.norm());
  CHECK(other.rro == record.rro);
}

TEST_CASE("the DDOB controller in state space gives the closed-form sensitivity", "[ddob]") {
  const double ts = 1.0 / 50400.0;
  // A small DISO example: P1 a double integrator with delay, P2 a first-order actuator; the
  // nominal models differ from the plants so every term of the closed forms counts.
  const qf::TransferFunction p1({0.0, 2e-3, 1.8e-3}, {1.0, -2.0, 1.0}, ts);
  const qf::TransferFunction p2({0.0, 0.3}, {1.0, -0.7}, ts);
  const qf::TransferFunction p1_hat({0.0, 2.1e-3, 1.7e-3}, {1.0, -2.0, 1.0}, ts);
  const qf::TransferFunction p2_hat({0.0, 0.32}, {1.0, -0.68}, ts);
  const qf::DisoController c{qf::TransferFunction({20.0, -38.0, 18.1}, {1.0, -1.2, 0.2}, ts),
                             qf::TransferFunction({0.5}, {1.0, -0.9}, ts)};
  const double w1 = 2.0 * std::numbers::pi * 500.0 * ts, w2 = 2.0 * std::numbers::pi * 4000.0 * ts;
  const qf::TransferFunction q1({0.0, 0.05, -0.05}, {1.0, -1.9 * std::cos(w1), 0.9025}, ts);
  const qf::TransferFunction q2({0.1, 0.0, -0.1}, {1.0, -1.8 * std::cos(w2), 0.81}, ts);
  const qf::Ddob ddob = qf::Ddob::on_both({p1_hat, 1, q1}, {p2_hat, 1, q2});
  const qf::StateSpace k = qf::ddob_controller(c, ddob);
  REQUIRE(k.inputs() == 1);
  REQUIRE(k.outputs() == 2);
  const Eigen::VectorXd w = qf::hz_to_rad_per_sample(qf::log_grid(10.0, 25000.0, 80), ts);
  const auto closed = qf::ddob_loop_response({p1, p2}, c, ddob, w);
  double worst = 0.0;
  for (Eigen::Index i = 0; i < w.size(); ++i) {
    // u = K e, e = -y: L = P1 K1 + P2 K2.
    const Eigen::MatrixXcd kk = k.evaluate(w[i]);
    const cd s = 1.0 / (1.0 + p1.evaluate(w[i]) * kk(0, 0) + p2.evaluate(w[i]) * kk(1, 0));
    worst = std::max(worst, std::abs(s - closed.sensitivity[i]) / std::abs(closed.sensitivity[i]));
  }
  INFO("worst relative difference " << worst);
  CHECK(worst <= 1e-8);
  // Without observers the controller is [C1; C2].
  const qf::TransferFunction zero = qf::TransferFunction::gain(0.0, ts);
  const qf::StateSpace base =
      qf::ddob_controller(c, qf::Ddob::on_both({p1_hat, 1, zero}, {p2_hat, 1, zero}));
  for (double x : {0.01, 0.3, 2.0}) {
    CHECK(std::abs(base.evaluate(x)(0, 0) - c.c1.evaluate(x)) <=
          1e-10 * std::abs(c.c1.evaluate(x)));
    CHECK(std::abs(base.evaluate(x)(1, 0) - c.c2.evaluate(x)) <=
          1e-10 * std::abs(c.c2.evaluate(x)));
  }
}

TEST_CASE("the multirate simulation rejects bad input naming the field", "[multirate]") {
  const qf::MultirateDisoLoop loop = rt_loop(10);
  qf::MultirateDisturbances in;
  in.input1 = Eigen::VectorXd::Zero(7);
  CHECK_THROWS_WITH(qf::simulate_multirate_diso(loop, in, 10),
                    Catch::StartsWith("input1: must hold 200 values"));
  in = {};
  in.error_offset = Eigen::VectorXd::Constant(10, std::nan(""));
  CHECK_THROWS_WITH(qf::simulate_multirate_diso(loop, in, 10),
                    Catch::StartsWith("error_offset: entries must be finite"));
  CHECK_THROWS_WITH(qf::simulate_multirate_diso(loop, {}, 0), Catch::StartsWith("samples"));
  qf::MultirateDisoLoop bad = loop;
  bad.substeps = 0;
  CHECK_THROWS_WITH(qf::simulate_multirate_diso(bad, {}, 10), Catch::StartsWith("substeps"));
  bad = loop;
  bad.multirate_factor = 4;  // Fm runs at Ts/2
  CHECK_THROWS_WITH(qf::simulate_multirate_diso(bad, {}, 10),
                    Catch::StartsWith("filter1.sample_time"));
  bad = loop;
  bad.plant2 = qf::ContinuousStateSpace(loop.plant2.a(), loop.plant2.b(), loop.plant2.c(),
                                        Eigen::MatrixXd::Ones(1, 1));
  CHECK_THROWS_WITH(qf::simulate_multirate_diso(bad, {}, 10), Catch::StartsWith("plant2"));
  bad = loop;
  bad.controller = loop.filter1;
  CHECK_THROWS_WITH(qf::multirate_closed_loop(bad), Catch::StartsWith("controller"));
}
