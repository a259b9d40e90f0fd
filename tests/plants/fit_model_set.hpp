#pragma once
// Reader of tests/reference/plants/fit_models/fit_models.txt (written by generate_fit_models.py
// there): random stable models z^-m N/D and their noisy responses, shared by the multi-start fit
// tests and bench/fit_bench.cpp, with the exact responses of the true models. Malformed files throw
// std::runtime_error naming the line.
#include <algorithm>
#include <cmath>
#include <complex>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include "qshape/filters/fit/fit_options.hpp"
#include "qshape/filters/fit/frequency_data.hpp"

namespace qshape::testing {

struct FitModelCase {
  int id = 0;
  int numerator_degree = 0;
  int denominator_degree = 0;
  int delay = 0;
  double noise = 0.0;
  filters::Polynomial num;  // the true model, without the delay
  filters::Polynomial den;
  filters::fit::FrequencyResponseData noisy;

  filters::fit::FitOptions options() const {
    filters::fit::FitOptions o;
    o.numerator_degree = numerator_degree;
    o.denominator_degree = denominator_degree;
    o.delay = delay;
    return o;
  }
};

class FitModelReader {
 public:
  explicit FitModelReader(const std::string& path) : path_(path), in_(path) {
    if (!in_) throw std::runtime_error(path + ": cannot open");
  }

  std::vector<FitModelCase> read(double sample_time) {
    std::istringstream ls(next_line());
    std::string tag;
    int points = 0;
    if (!(ls >> tag >> points) || tag != "frequencies" || points < 1)
      fail("expected 'frequencies K'");
    std::vector<double> f(static_cast<std::size_t>(points));
    for (double& x : f) x = number(next_line());
    std::vector<FitModelCase> cases;
    for (std::string line; next_line_or_end(line);) {
      FitModelCase c;
      std::istringstream hs(line);
      if (!(hs >> tag >> c.id >> c.numerator_degree >> c.denominator_degree >> c.delay >>
            c.noise) ||
          tag != "model")
        fail("expected 'model ID NB NA DELAY NOISE'");
      c.num = filters::Polynomial(coefficients("num", c.numerator_degree + 1), "num");
      c.den = filters::Polynomial(coefficients("den", c.denominator_degree + 1), "den");
      c.noisy.sample_time = sample_time;
      c.noisy.frequency_hz = Eigen::Map<const Eigen::VectorXd>(f.data(), points);
      c.noisy.response.resize(points);
      for (int k = 0; k < points; ++k) {
        std::istringstream ps(next_line());
        double re = 0.0, im = 0.0;
        if (!(ps >> re >> im)) fail("expected 're im'");
        c.noisy.response[k] = {re, im};
      }
      cases.push_back(std::move(c));
    }
    return cases;
  }

 private:
  [[noreturn]] void fail(const std::string& what) const {
    throw std::runtime_error(path_ + ":" + std::to_string(line_) + ": " + what);
  }
  bool next_line_or_end(std::string& line) {
    while (std::getline(in_, line)) {
      ++line_;
      if (!line.empty() && line[0] != '#') return true;
    }
    return false;
  }
  std::string next_line() {
    std::string line;
    if (!next_line_or_end(line)) fail("unexpected end of file");
    return line;
  }
  double number(const std::string& s) const {
    std::istringstream is(s);
    double v = 0.0;
    if (!(is >> v)) fail("expected a number");
    return v;
  }
  std::vector<double> coefficients(const std::string& tag, int count) {
    std::istringstream is(next_line());
    std::string t;
    std::vector<double> v(static_cast<std::size_t>(count));
    if (!(is >> t) || t != tag) fail("expected '" + tag + "'");
    for (double& x : v)
      if (!(is >> x)) fail("expected " + std::to_string(count) + " coefficients");
    return v;
  }

  std::string path_;
  std::ifstream in_;
  int line_ = 0;
};

// Direct evaluation z^-m N(z^-1)/D(z^-1) of the true model's coefficients on the unit circle.
inline filters::fit::FrequencyResponseData exact_data(const FitModelCase& c) {
  filters::fit::FrequencyResponseData d = c.noisy;
  for (int k = 0; k < d.size(); ++k) {
    const std::complex<double> q =
        std::polar(1.0, -2.0 * std::numbers::pi * d.frequency_hz[k] * c.noisy.sample_time);
    d.response[k] = std::pow(q, c.delay) * c.num.evaluate(q) / c.den.evaluate(q);
  }
  return d;
}

// Rounding floor of evaluating N and D from their monomial coefficients (Horner):
// eps (sum |a_i| / |D(q)| + sum |b_i| / |N(q)|), max over the points, times 100. Lightly damped
// poles make |D| small at the resonances, so two correct evaluations differ by this much.
inline double evaluation_floor(const FitModelCase& c) {
  double sa = 0.0, sb = 0.0, worst = 0.0;
  for (double a : c.den.coefficients()) sa += std::abs(a);
  for (double b : c.num.coefficients()) sb += std::abs(b);
  for (int k = 0; k < c.noisy.size(); ++k) {
    const std::complex<double> q =
        std::polar(1.0, -2.0 * std::numbers::pi * c.noisy.frequency_hz[k] * c.noisy.sample_time);
    worst = std::max(worst, sa / std::abs(c.den.evaluate(q)) + sb / std::abs(c.num.evaluate(q)));
  }
  return 100.0 * 2.2e-16 * worst;
}

}  // namespace qshape::testing
