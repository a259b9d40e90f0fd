#pragma once
// The one reader of a frequency bound written as a TOML table, shared by `qshape qfilter --spec`
// ([[bound]]), the case-study configs (constraints.extra) and the sweep files (`constraints`):
//
//     { on = "q" | "sensitivity", hz = F, db = D }           a point bound
//     { on = "q" | "sensitivity", band_hz = [F1, F2], db = D }  a band bound
//
// `on` defaults to "q" (|Q|); "sensitivity" bounds |1 - z^-m Q|. The older key `kind` (any kind
// of parse_frequency_bound: q, sensitivity, q-band, sensitivity-band) may stand instead of `on`.
// The table becomes the text "KIND:HZ:DB" / "KIND:F1-F2:DB" and goes through
// filters::parse_frequency_bound, so that the table and the text know the same kinds.
// Frequencies against Nyquist are left to filters::validate_bound (the caller knows fs).
#include <stdexcept>
#include <string>

#include <toml++/toml.h>

#include "qshape/filters/qdesign/frequency_bound.hpp"

namespace qshape::experiments {

// What is wrong and where: the line of the offending node, the key ("bound[2].band_hz") and the
// reason alone; what() is "KEY: REASON". Each caller puts its file name and line in its own form.
class BoundTableError : public std::invalid_argument {
 public:
  BoundTableError(int line, std::string key, const std::string& reason)
      : std::invalid_argument(key + ": " + reason),
        line_(line),
        key_(std::move(key)),
        reason_(reason) {}
  int line() const { return line_; }
  const std::string& key() const { return key_; }
  const std::string& reason() const { return reason_; }

 private:
  int line_;
  std::string key_;
  std::string reason_;
};

// The bound of table `t`; `item` names the table in errors ("constraints.extra[1]"). Unknown
// keys, a missing or doubled frequency (exactly one of hz and band_hz), wrong types and
// non-finite numbers throw BoundTableError.
filters::FrequencyBound read_bound_table(const toml::table& t, const std::string& item);

// The form for "expected ..." messages: "{ on = \"q\"|\"sensitivity\", hz = F | band_hz = [F1,
// F2], db = D }".
std::string bound_table_form();

}  // namespace qshape::experiments
