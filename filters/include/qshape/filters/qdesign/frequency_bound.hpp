#pragma once
// Frequency specifications of a Q filter: the bounds a design must meet besides causality (15).
//
// Design: value semantics, a std::variant of plain kind structs. Each kind is a small aggregate
// whose member functions own everything the kind means (its cones in terms of the taps, or its
// LMIs in the taps and its own Gram variables; its check after the design, its validation and its
// text form); the free functions below dispatch with std::visit, and the FrequencyBoundKind
// concept makes a kind that forgets a member fail to compile (checked in frequency_bound.cpp).
// Adding a kind = its struct here, one .cpp with its members, one line in the variant and one line
// in the parser table (frequency_bound_text.cpp).
#include <complex>
#include <concepts>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include <Eigen/Core>

#include "qshape/solver/problem.hpp"

namespace qshape::filters {

struct QFilterSpec;
struct ConstraintCheck;
class TransferFunction;

// One cone of a bound, affine in the full tap vector theta = (k_1 .. k_{nk+1}):
//   slack = constant + taps * theta  in  cone.
// Both formulations map theta to their own variables (qfilter_problem.cpp: theta directly;
// qfilter_reduced_problem.cpp: theta = M b).
struct BoundCone {
  solver::ConeSpec cone;
  Eigen::VectorXd constant;
  Eigen::MatrixXd taps;  // cone.size() x (nk + 1)
};

// One LMI of a bound that owns auxiliary variables (the Gram matrices of a band bound), affine in
// v = (theta, aux): F0 + sum_k v_k F_k >= 0, with theta = (k_1 .. k_{nk+1}) at v_0 .. v_nk and
// the bound's own free variables after them. Entries of the lower triangle (row >= col) only;
// each stands for both (row, col) and (col, row).
struct BoundLmiEntry {
  solver::Index variable = -1;  // index into v, or -1 for the constant F0
  solver::Index row = 0;
  solver::Index col = 0;
  double value = 0.0;
};
struct BoundLmi {
  std::string suffix;  // the constraint's name is "bounds[i]." + suffix
  solver::Index order = 0;
  std::vector<BoundLmiEntry> entries;
};
// The LMIs of one bound and how many free variables they use after the taps.
struct BoundLmis {
  solver::Index auxiliary_variables = 0;
  std::vector<BoundLmi> lmis;
};

namespace detail {
// The fields "HZ", "DB" of a point kind's text (after its "KIND:"), both finite numbers; `what`
// names the form in errors. In frequency_bound_text.cpp with the parser, which depends on nothing
// but the standard library (the constraints fuzzer links it alone).
void parse_point_fields(const std::vector<std::string>& fields, std::string_view what, double& hz,
                        double& db);
}  // namespace detail

// |Q(e^{jw})| <= 10^(limit_db/20) at w = 2 pi hz / fs, constraint (19) of the paper. On the unit
// circle |Q| = |z^-m Q| = |1 - F_nf K|, one SOC(3) affine in the taps. Text "q:HZ:DB" or "HZ:DB".
struct QPointBound {
  static constexpr std::string_view kind = "q";
  static constexpr bool owns_lmis = false;
  double hz = 0.0;
  double limit_db = 0.0;

  double limit() const;  // 10^(limit_db / 20)
  std::vector<BoundCone> cones(const QFilterSpec& spec) const;
  BoundLmis lmis(const QFilterSpec&) const { return {}; }
  // |Q| from the designed Q, passed when <= limit (1 + 1e-6).
  ConstraintCheck check(const QFilterSpec& spec, const TransferFunction& q) const;
  void validate(double sample_rate_hz, const std::string& field) const;
  std::string to_string() const;
  std::string describe() const;  // for messages: "|Q| <= -50 dB at 0 Hz"
  // The fields after "q:" (inline: the parser needs no design code).
  static QPointBound from_fields(const std::vector<std::string>& fields) {
    QPointBound b;
    detail::parse_point_fields(fields, "[q:]", b.hz, b.limit_db);
    return b;
  }
};

// |1 - z^-m Q(e^{jw})| = |F_nf K| <= 10^(limit_db/20): the sensitivity factor at one frequency,
// one SOC(3) affine in the taps. Text "sensitivity:HZ:DB".
struct SensitivityPointBound {
  static constexpr std::string_view kind = "sensitivity";
  static constexpr bool owns_lmis = false;
  double hz = 0.0;
  double limit_db = 0.0;

  double limit() const;
  std::vector<BoundCone> cones(const QFilterSpec& spec) const;
  BoundLmis lmis(const QFilterSpec&) const { return {}; }
  // |1 - e^{-jwm} Q(e^{jw})| from the designed Q, passed when <= limit (1 + 1e-6).
  ConstraintCheck check(const QFilterSpec& spec, const TransferFunction& q) const;
  void validate(double sample_rate_hz, const std::string& field) const;
  std::string to_string() const;
  std::string describe() const;
  static SensitivityPointBound from_fields(const std::vector<std::string>& fields) {
    SensitivityPointBound b;
    detail::parse_point_fields(fields, "sensitivity:", b.hz, b.limit_db);
    return b;
  }
};

namespace detail {
// The fields "F1-F2", "DB" of a band kind's text (after its "KIND:"); `what` names the form.
void parse_band_fields(const std::vector<std::string>& fields, std::string_view what,
                       double& low_hz, double& high_hz, double& db);
}  // namespace detail

// |Q(e^{jw})| <= 10^(limit_db/20) for every w in the band [2 pi low_hz / fs, 2 pi high_hz / fs],
// exactly (not on a grid). With F_nf = B / A, z^-m Q = E / A, E = A - B K, so the bound is the
// nonnegativity of eps^2 |A|^2 - |E|^2 on the band, a sums-of-squares condition with two Gram
// matrices (filters/src/qdesign/band_gram_lmi.hpp). The LMIs bound |Q| by eps (1 - 1e-5) - 1e-8,
// a margin for the engine's residuals (band_bounds.cpp). Text "q-band:F1-F2:DB".
struct QBandBound {
  static constexpr std::string_view kind = "q-band";
  static constexpr bool owns_lmis = true;
  double low_hz = 0.0;
  double high_hz = 0.0;
  double limit_db = 0.0;

  double limit() const;
  std::vector<BoundCone> cones(const QFilterSpec&) const { return {}; }
  BoundLmis lmis(const QFilterSpec& spec) const;
  // The peak of |Q| over the band on a grid of 64 (L + 1) points (L the degree of E), refined at
  // its local maxima; passed when <= limit (1 + 1e-6). hz is where the peak is.
  ConstraintCheck check(const QFilterSpec& spec, const TransferFunction& q) const;
  void validate(double sample_rate_hz, const std::string& field) const;
  std::string to_string() const;
  std::string describe() const;  // "|Q| <= -50 dB on 11000-13200 Hz"
  static QBandBound from_fields(const std::vector<std::string>& fields) {
    QBandBound b;
    detail::parse_band_fields(fields, "q-band:", b.low_hz, b.high_hz, b.limit_db);
    return b;
  }
};

// |1 - z^-m Q(e^{jw})| = |B K / A| <= 10^(limit_db/20) on the whole band, the same
// sums-of-squares condition (and margin) with E = B K. Text "sensitivity-band:F1-F2:DB".
struct SensitivityBandBound {
  static constexpr std::string_view kind = "sensitivity-band";
  static constexpr bool owns_lmis = true;
  double low_hz = 0.0;
  double high_hz = 0.0;
  double limit_db = 0.0;

  double limit() const;
  std::vector<BoundCone> cones(const QFilterSpec&) const { return {}; }
  BoundLmis lmis(const QFilterSpec& spec) const;
  ConstraintCheck check(const QFilterSpec& spec, const TransferFunction& q) const;
  void validate(double sample_rate_hz, const std::string& field) const;
  std::string to_string() const;
  std::string describe() const;
  static SensitivityBandBound from_fields(const std::vector<std::string>& fields) {
    SensitivityBandBound b;
    detail::parse_band_fields(fields, "sensitivity-band:", b.low_hz, b.high_hz, b.limit_db);
    return b;
  }
};

using FrequencyBound =
    std::variant<QPointBound, SensitivityPointBound, QBandBound, SensitivityBandBound>;

template <class K>
concept FrequencyBoundKind = requires(const K& k, const QFilterSpec& spec,
                                      const TransferFunction& q, double fs,
                                      const std::string& field,
                                      const std::vector<std::string>& fields) {
  { K::kind } -> std::convertible_to<std::string_view>;
  { k.cones(spec) } -> std::same_as<std::vector<BoundCone>>;
  { k.lmis(spec) } -> std::same_as<BoundLmis>;
  { K::owns_lmis } -> std::convertible_to<bool>;
  { k.check(spec, q) } -> std::same_as<ConstraintCheck>;
  { k.validate(fs, field) } -> std::same_as<void>;
  { k.to_string() } -> std::same_as<std::string>;
  { k.describe() } -> std::same_as<std::string>;
  { K::from_fields(fields) } -> std::same_as<K>;
};

// Dispatch over the variant.
std::string_view kind_of(const FrequencyBound& bound);
std::vector<BoundCone> bound_cones(const FrequencyBound& bound, const QFilterSpec& spec);
BoundLmis bound_lmis(const FrequencyBound& bound, const QFilterSpec& spec);
// Whether any bound of the list owns LMIs (K::owns_lmis: the band kinds), without building them.
// The reduced form writes the band kinds' Gram matrices as further diagonal-sum blocks
// (qfilter_reduced_problem.hpp), the P form as LMIs.
bool has_bound_lmis(const std::vector<FrequencyBound>& bounds);
ConstraintCheck check_bound(const FrequencyBound& bound, const QFilterSpec& spec,
                            const TransferFunction& q);
// Throws std::invalid_argument naming `field` (e.g. "QFilterSpec.bounds[2].hz: ...").
void validate_bound(const FrequencyBound& bound, double sample_rate_hz, const std::string& field);
std::string to_string(const FrequencyBound& bound);  // "q:3000:-20", parse_frequency_bound's form
std::string describe(const FrequencyBound& bound);

// The one text parser (command line, case-study configs, sweep files): "KIND:HZ:DB" with KIND
// one of q, sensitivity, or "KIND:F1-F2:DB" with KIND one of q-band, sensitivity-band; a bare
// "HZ:DB" means "q:HZ:DB". Throws std::invalid_argument saying what is wrong (the caller
// prefixes the file and line or the field).
FrequencyBound parse_frequency_bound(std::string_view text);
// The kinds the parser knows, for help texts: "q, sensitivity, q-band, sensitivity-band".
std::string frequency_bound_kinds();

// The paper's default bounds: |Q| <= -50 dB at DC and at Nyquist.
std::vector<FrequencyBound> paper_default_bounds(double sample_rate_hz);

namespace detail {
// z^-1 at a bound frequency, exactly +-1 at DC and Nyquist so those rows are exactly real.
std::complex<double> unit_point(const QFilterSpec& spec, double hz);
// The point cone |alpha + beta' theta| <= level as SOC(3) rows (level, Re, Im).
BoundCone point_cone(double level, std::complex<double> alpha, const Eigen::VectorXcd& beta);
// d(F_nf K)/d theta at z^-1: F_nf(z^-1) z^-j, j = 0..nk.
Eigen::VectorXcd notch_times_tap_phases(const QFilterSpec& spec, double hz);
// Shortest text that reads back to the same double.
std::string format_bound_number(double v);
void validate_point(double hz, double limit_db, double sample_rate_hz, const std::string& field);
// Fields low_hz < high_hz in [0, fs/2], limit_db finite.
void validate_band(double low_hz, double high_hz, double limit_db, double sample_rate_hz,
                   const std::string& field);
}  // namespace detail

}  // namespace qshape::filters
