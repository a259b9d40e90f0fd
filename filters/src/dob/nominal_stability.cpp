#include "qshape/filters/dob/nominal_stability.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "ddob_blocks.hpp"
#include "qshape/filters/dob/closed_loop.hpp"
#include "qshape/filters/dob/interconnection.hpp"

namespace qshape::filters {
namespace {

double max_abs(const std::vector<std::complex<double>>& r) {
  double m = 0.0;
  for (const auto& z : r) m = std::max(m, std::abs(z));
  return m;
}

int count_outside(const std::vector<std::complex<double>>& r, double radius) {
  return static_cast<int>(
      std::count_if(r.begin(), r.end(), [&](auto z) { return std::abs(z) >= radius; }));
}

// Equal after normalising denominator[0] = 1 and padding, within tol * max|coefficient|.
bool same_model(const TransferFunction& a, const TransferFunction& b, double tol) {
  const TransferFunction an = a.normalized(), bn = b.normalized();
  auto close = [tol](const Polynomial& p, const Polynomial& q) {
    const std::size_t n = std::max(p.size(), q.size());
    double scale = 0.0, diff = 0.0;
    for (std::size_t k = 0; k < n; ++k) {
      scale = std::max({scale, std::abs(p[k]), std::abs(q[k])});
      diff = std::max(diff, std::abs(p[k] - q[k]));
    }
    return diff <= tol * scale;
  };
  return close(an.numerator(), bn.numerator()) && close(an.denominator(), bn.denominator());
}

}  // namespace

std::string to_string(NominalStabilityIssue issue) {
  switch (issue) {
    case NominalStabilityIssue::baseline_unstable:
      return "baseline_unstable";
    case NominalStabilityIssue::model_mismatch:
      return "model_mismatch";
    case NominalStabilityIssue::q1_unstable:
      return "q1_unstable";
    case NominalStabilityIssue::q2_unstable:
      return "q2_unstable";
    case NominalStabilityIssue::inverse1_unstable:
      return "inverse1_unstable";
    case NominalStabilityIssue::inverse2_unstable:
      return "inverse2_unstable";
    case NominalStabilityIssue::copy_of_model1_unstable:
      return "copy_of_model1_unstable";
    case NominalStabilityIssue::copy_of_model2_unstable:
      return "copy_of_model2_unstable";
    case NominalStabilityIssue::closed_loop_unstable:
      return "closed_loop_unstable";
  }
  return "unknown";
}

std::string to_string(NominalStabilityVerdict verdict) {
  switch (verdict) {
    case NominalStabilityVerdict::stable:
      return "stable";
    case NominalStabilityVerdict::hidden_modes_unstable:
      return "hidden_modes_unstable";
    case NominalStabilityVerdict::unstable:
      return "unstable";
  }
  return "unknown";
}

void NominalStabilityOptions::validate() const {
  if (!std::isfinite(stability_margin) || stability_margin < 0.0 || stability_margin >= 1.0) {
    throw std::invalid_argument("stability_margin: must be in [0, 1)");
  }
  if (!std::isfinite(model_match_tolerance) || model_match_tolerance < 0.0) {
    throw std::invalid_argument("model_match_tolerance: must be finite and >= 0");
  }
  if (!std::isfinite(marginal_tolerance) || marginal_tolerance < 0.0 ||
      stability_margin + marginal_tolerance >= 1.0) {
    throw std::invalid_argument(
        "marginal_tolerance: must be finite, >= 0 and with "
        "stability_margin below 1");
  }
}

NominalStabilityReport analyze_nominal_stability(const DisoPlant& plant,
                                                 const DisoController& controller, const Ddob& ddob,
                                                 const NominalStabilityOptions& options) {
  options.validate();
  require_consistent_sample_times(plant, controller, ddob);
  const double radius = 1.0 - options.stability_margin - options.marginal_tolerance;
  NominalStabilityReport r;
  auto flag = [&r](NominalStabilityIssue issue, std::string message) {
    r.flags.set(issue);
    r.messages.push_back(to_string(issue) + ": " + std::move(message));
  };

  // Premises of Theorem 1.
  r.baseline_poles = baseline_characteristic_polynomial(plant, controller).roots();
  if (count_outside(r.baseline_poles, radius) > 0) {
    flag(NominalStabilityIssue::baseline_unstable,
         "the baseline loop without DDOB has a pole of modulus " +
             std::to_string(max_abs(r.baseline_poles)));
  }
  const bool matched = same_model(plant.p1, ddob.nominal_model(1), options.model_match_tolerance) &&
                       same_model(plant.p2, ddob.nominal_model(2), options.model_match_tolerance);
  if (!matched) {
    flag(NominalStabilityIssue::model_mismatch,
         "the true plant differs from the nominal models; Theorem 1 does not apply and only the "
         "closed-loop poles of the implementation decide");
  }

  // Theorem 1 polynomial: prod_i D_Qi N'_P̂i times the nominal baseline polynomial.
  const DisoPlant nominal{ddob.nominal_model(1), ddob.nominal_model(2)};
  Polynomial chi = baseline_characteristic_polynomial(nominal, controller);
  int hidden_outside = 0;
  for (int i = 1; i <= 2; ++i) {
    if (!ddob.is_active(i)) continue;
    const std::string tag = std::to_string(i);
    const TransferFunction& q = ddob.q_filter(i);
    const TransferFunction inverse = ddob_delayed_inverse(ddob, i);
    chi = chi * q.denominator() * inverse.denominator();
    if (!q.is_stable(1.0 - radius)) {
      flag(i == 1 ? NominalStabilityIssue::q1_unstable : NominalStabilityIssue::q2_unstable,
           "Q" + tag + " has a pole outside |z| < " + std::to_string(radius));
    }
    if (!inverse.is_stable(1.0 - radius)) {
      flag(i == 1 ? NominalStabilityIssue::inverse1_unstable
                  : NominalStabilityIssue::inverse2_unstable,
           "z^-m" + tag + " P_hat" + tag + "^-1 is unstable: P_hat" + tag +
               " has a zero outside |z| < " + std::to_string(radius) + " (not minimum phase)");
    }
    const int j = 3 - i;
    const auto copy_poles = ddob.nominal_model(j).poles();
    const int outside = count_outside(copy_poles, radius);
    if (outside > 0) {
      hidden_outside += outside;
      flag(j == 1 ? NominalStabilityIssue::copy_of_model1_unstable
                  : NominalStabilityIssue::copy_of_model2_unstable,
           "the observer of channel " + tag + " runs a copy of P_hat" + std::to_string(j) +
               " with " + std::to_string(outside) +
               " pole(s) outside the stability radius; these modes are not excited by d or n "
               "but are by an input disturbance at P" +
               std::to_string(j));
    }
  }
  r.copy_poles_outside = hidden_outside;
  r.characteristic_polynomial = chi;
  r.characteristic_roots = chi.roots();
  r.characteristic_spectral_radius = max_abs(r.characteristic_roots);

  // State-space route.
  const DdobClosedLoop loop = ddob_closed_loop(plant, controller, ddob);
  r.closed_loop_poles = loop.system.poles();
  std::vector<std::complex<double>> poles(r.closed_loop_poles.data(),
                                          r.closed_loop_poles.data() + r.closed_loop_poles.size());
  r.spectral_radius = max_abs(poles);
  const int implementation_outside = count_outside(poles, radius);
  r.implemented_poles_outside = implementation_outside;
  if (implementation_outside > 0) {
    flag(NominalStabilityIssue::closed_loop_unstable,
         std::to_string(implementation_outside) +
             " pole(s) of the implemented loop outside the stability radius (spectral radius " +
             std::to_string(r.spectral_radius) + ")");
  }

  if (implementation_outside == 0) {
    r.verdict = NominalStabilityVerdict::stable;
  } else if (matched && count_outside(r.characteristic_roots, radius) == 0 &&
             implementation_outside <= hidden_outside) {
    r.verdict = NominalStabilityVerdict::hidden_modes_unstable;
  } else {
    r.verdict = NominalStabilityVerdict::unstable;
  }
  return r;
}

}  // namespace qshape::filters
