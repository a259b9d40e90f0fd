// Dispatch over the frequency-bound kinds, the helpers the point kinds share, and the text parser.
#include "qshape/filters/qdesign/frequency_bound.hpp"

#include <cctype>
#include <charconv>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"

namespace qshape::filters {

static_assert(FrequencyBoundKind<QPointBound>);
static_assert(FrequencyBoundKind<SensitivityPointBound>);

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t\r");
  if (b == std::string_view::npos) return "";
  return std::string(s.substr(b, s.find_last_not_of(" \t\r") - b + 1));
}

// A whole field as a finite double (a NaN or infinite bound has no meaning).
double parse_number(const std::string& text, const std::string& what) {
  std::size_t used = 0;
  double v = 0.0;
  try {
    v = std::stod(text, &used);
  } catch (const std::exception&) {
    throw std::invalid_argument(what + ": '" + text + "' is not a number");
  }
  if (used != text.size()) throw std::invalid_argument(what + ": '" + text + "' is not a number");
  if (!std::isfinite(v))
    throw std::invalid_argument(what + ": '" + text + "' is not a finite number");
  return v;
}

// The parser table: one line per kind.
struct KindEntry {
  std::string_view name;
  FrequencyBound (*parse)(const std::vector<std::string>& fields);
};
template <FrequencyBoundKind K>
FrequencyBound parse_as(const std::vector<std::string>& fields) {
  return K::from_fields(fields);
}
constexpr KindEntry kKinds[] = {
    {QPointBound::kind, &parse_as<QPointBound>},
    {SensitivityPointBound::kind, &parse_as<SensitivityPointBound>},
};

bool starts_with_letter(const std::string& s) {
  return !s.empty() && std::isalpha(static_cast<unsigned char>(s[0])) && s != "inf" && s != "nan" &&
         s.rfind("inf", 0) != 0 && s.rfind("nan", 0) != 0;
}

}  // namespace

std::string_view kind_of(const FrequencyBound& bound) {
  return std::visit([](const auto& b) -> std::string_view { return b.kind; }, bound);
}
std::vector<BoundCone> bound_cones(const FrequencyBound& bound, const QFilterSpec& spec) {
  return std::visit([&](const auto& b) { return b.cones(spec); }, bound);
}
ConstraintCheck check_bound(const FrequencyBound& bound, const QFilterSpec& spec,
                            const TransferFunction& q) {
  return std::visit([&](const auto& b) { return b.check(spec, q); }, bound);
}
void validate_bound(const FrequencyBound& bound, double sample_rate_hz, const std::string& field) {
  std::visit([&](const auto& b) { b.validate(sample_rate_hz, field); }, bound);
}
std::string to_string(const FrequencyBound& bound) {
  return std::visit([](const auto& b) { return b.to_string(); }, bound);
}
std::string describe(const FrequencyBound& bound) {
  return std::visit([](const auto& b) { return b.describe(); }, bound);
}

FrequencyBound parse_frequency_bound(std::string_view text) {
  std::vector<std::string> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t colon = text.find(':', start);
    fields.push_back(trim(text.substr(start, colon - start)));
    if (colon == std::string_view::npos) break;
    start = colon + 1;
  }
  if (!fields.empty() && starts_with_letter(fields[0])) {
    std::string name = fields[0];
    for (char& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    for (const KindEntry& k : kKinds)
      if (k.name == name)
        return k.parse(std::vector<std::string>(fields.begin() + 1, fields.end()));
    throw std::invalid_argument("unknown bound kind '" + fields[0] +
                                "' (known: " + frequency_bound_kinds() + ")");
  }
  return QPointBound::from_fields(fields);  // bare HZ:DB
}

std::string frequency_bound_kinds() {
  std::string out;
  for (const KindEntry& k : kKinds) out += (out.empty() ? "" : ", ") + std::string(k.name);
  return out;
}

std::vector<FrequencyBound> paper_default_bounds(double sample_rate_hz) {
  return {QPointBound{0.0, -50.0}, QPointBound{0.5 * sample_rate_hz, -50.0}};
}

namespace detail {

std::string format_bound_number(double v) {
  char buffer[32];
  const auto r = std::to_chars(buffer, buffer + sizeof buffer, v);
  return std::string(buffer, r.ptr);
}

std::complex<double> unit_point(const QFilterSpec& spec, double hz) {
  if (hz == 0.0) return 1.0;
  if (hz == 0.5 * spec.sample_rate_hz) return -1.0;
  return std::polar(1.0, -2.0 * std::numbers::pi * hz / spec.sample_rate_hz);
}

BoundCone point_cone(double level, std::complex<double> alpha, const Eigen::VectorXcd& beta) {
  BoundCone c{{solver::ConeKind::second_order, 3},
              Eigen::VectorXd(3),
              Eigen::MatrixXd::Zero(3, beta.size())};
  c.constant << level, alpha.real(), alpha.imag();
  c.taps.row(1) = beta.real().transpose();
  c.taps.row(2) = beta.imag().transpose();
  return c;
}

Eigen::VectorXcd notch_times_tap_phases(const QFilterSpec& spec, double hz) {
  const std::complex<double> zinv = unit_point(spec, hz);
  const std::complex<double> f =
      spec.notch_numerator.evaluate(zinv) / spec.notch_denominator.evaluate(zinv);
  Eigen::VectorXcd v(spec.fir_order + 1);
  const double w = 2.0 * std::numbers::pi * hz / spec.sample_rate_hz;
  for (int j = 0; j <= spec.fir_order; ++j) {
    // Exact phases at the real points; elsewhere e^{-jwj} directly (no accumulated powers).
    std::complex<double> phase;
    if (zinv == 1.0)
      phase = 1.0;
    else if (zinv == -1.0)
      phase = (j % 2 == 0) ? 1.0 : -1.0;
    else
      phase = std::polar(1.0, -w * j);
    v(j) = f * phase;
  }
  return v;
}

void parse_point_fields(const std::vector<std::string>& fields, std::string_view what, double& hz,
                        double& db) {
  if (fields.size() != 2)
    throw std::invalid_argument("expected " + std::string(what) + "HZ:DB, e.g. " +
                                std::string(what) + "3000:-20");
  hz = parse_number(fields[0], "hz");
  db = parse_number(fields[1], "db");
}

void validate_point(double hz, double limit_db, double sample_rate_hz, const std::string& field) {
  auto require = [&](bool ok, const std::string& m) {
    if (!ok) throw std::invalid_argument(field + m);
  };
  const double nyquist = 0.5 * sample_rate_hz;
  require(std::isfinite(hz), ".hz: not finite");
  require(hz >= 0.0 && hz <= nyquist, ".hz: " + std::to_string(hz) +
                                          " Hz is outside [0, fs/2] = [0, " +
                                          std::to_string(nyquist) + "]");
  require(!std::isnan(limit_db), ".limit_db: NaN");
  require(std::isfinite(limit_db), ".limit_db: must be finite (10^(dB/20) > 0 and bounded)");
}

}  // namespace detail
}  // namespace qshape::filters
