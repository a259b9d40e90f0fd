// qshape.design_qfilter: the optimal Q filter of the paper (Sec. 4) for its notch F_nf, or the
// closed-form Chen-Tomizuka band-pass Q, built and solved by the same library calls as the
// command line `qshape qfilter`, so both give the same numbers.
#include <array>
#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "argument_checks.hpp"
#include "bindings.hpp"
#include "qshape/filters/qdesign/closed_form.hpp"
#include "qshape/filters/qdesign/qfilter_design.hpp"
#include "qshape/filters/qdesign/qfilter_memory.hpp"
#include "qshape/filters/systems/elementary_filters.hpp"

namespace qshape::python {
namespace {

using filters::FrequencyBound;
using filters::QFilterDesign;
using filters::QFilterSpec;

const char* const kDesignDoc =
    R"doc(design_qfilter(fs, f0, bw=None, alpha=None, m, nk=None, bounds=None,
               objective="k", method="optimal", backend="structured", direction="auto") -> dict

The Q filter of 1 - z^-m Q = F_nf K for the paper's notch
F_nf = (1 - 2 cos w0 z^-1 + z^-2)/(1 - 2 alpha cos w0 z^-1 + alpha^2 z^-2), w0 = 2 pi f0/fs,
with alpha given, or alpha = 1 - pi bw/fs (give exactly one of bw and alpha).
m: delay >= 0; nk: FIR order of K (nk + 1 taps; required for method="optimal").
bounds: [(hz, db), ...] bounds |Q(e^{j 2 pi hz/fs})| <= 10^(db/20); an entry may also be a
band ("q", (f1, f2), db) (|Q| <= 10^(db/20) on the whole band f1..f2 Hz) or
("sensitivity", (f1, f2), db) (|1 - z^-m Q| there), or the text of `qshape qfilter
--constraint`: "q:HZ:DB", "sensitivity:HZ:DB", "q-band:F1-F2:DB", "sensitivity-band:F1-F2:DB".
None gives the paper's -50 dB at DC and at fs/2.  objective: "k" (min ||K||_inf, the paper) or "sensitivity"
(min ||1 - z^-m Q||_inf).  method: "optimal" (conic engine) or "closed-form".
backend: "structured" (reduced P-free form, the default) or "generic" (P form of (18)).
direction: the engine's search direction in the PSD block, "auto" (HKM for "structured", NT
for "generic"), "hkm" or "nt".

Returns the fields of `qshape qfilter --json` (status, gamma, hinf_k, taps, q_num, q_den,
constraints, verification, ...; None where the command prints null) and q, the Q filter as
a TransferFunction (None without a design).  Infeasible bounds are a status, not an error.)doc";

// QFilterSpec::validate() names spec fields; name the Python argument that set them.
std::string argument_for_field(const std::string& message) {
  const std::string prefix = "QFilterSpec.";
  if (message.rfind(prefix, 0) != 0) return "";
  const std::string field = message.substr(prefix.size());
  if (field.rfind("delay", 0) == 0) return "m";
  if (field.rfind("fir_order", 0) == 0) return "nk";
  if (field.rfind("sample_rate_hz", 0) == 0) return "fs";
  if (field.rfind("notch_", 0) == 0) return "f0/bw/alpha";
  if (field.rfind("bounds[", 0) == 0) return field.substr(0, field.find(']') + 1);
  return "";
}

// ("q" | "sensitivity", (f1, f2), db): a band bound on |Q| or |1 - z^-m Q|.
FrequencyBound band_bound(const py::sequence& item, const std::string& name) {
  const py::object on = item[0];
  const std::string kind = py::isinstance<py::str>(on) ? on.cast<std::string>() : "";
  if (kind != "q" && kind != "sensitivity")
    throw py::value_error(name + "[0]: expected \"q\" (|Q|) or \"sensitivity\" (|1 - z^-m Q|)");
  const py::object band = item[1];
  if (!py::isinstance<py::sequence>(band) || py::isinstance<py::str>(band) || py::len(band) != 2)
    throw py::value_error(name + "[1]: expected the band (f1, f2) in Hz");
  const auto edges = py::reinterpret_borrow<py::sequence>(band);
  const double f1 = real_number(edges[0], name + " f1");
  const double f2 = real_number(edges[1], name + " f2");
  const double db = real_number(item[2], name + " db");
  if (kind == "q") return filters::QBandBound{f1, f2, db};
  return filters::SensitivityBandBound{f1, f2, db};
}

// Each bound a pair (hz, db) on |Q|, a band (on, (f1, f2), db), or any text of
// parse_frequency_bound ("sensitivity:HZ:DB", "q-band:F1-F2:DB", ...). Band edges and Nyquist
// are checked by QFilterSpec::validate (named bounds[i] there).
std::vector<FrequencyBound> make_bounds(py::handle bounds) {
  if (!py::isinstance<py::sequence>(bounds) || py::isinstance<py::str>(bounds))
    throw py::value_error(
        "bounds: expected a list of (hz, db) pairs, (\"q\"|\"sensitivity\", (f1, f2), db) "
        "bands or 'kind:...' strings");
  std::vector<FrequencyBound> constraints;
  const auto list = py::reinterpret_borrow<py::sequence>(bounds);
  for (std::size_t i = 0; i < list.size(); ++i) {
    const std::string name = "bounds[" + std::to_string(i) + "]";
    const py::object item = list[i];
    if (py::isinstance<py::str>(item)) {
      try {
        constraints.push_back(filters::parse_frequency_bound(item.cast<std::string>()));
      } catch (const std::invalid_argument& e) {
        throw py::value_error(name + ": " + e.what());
      }
      continue;
    }
    const bool sequence = py::isinstance<py::sequence>(item) && !py::isinstance<py::str>(item);
    if (sequence && py::len(item) == 3) {
      constraints.push_back(band_bound(py::reinterpret_borrow<py::sequence>(item), name));
      continue;
    }
    if (!sequence || py::len(item) != 2)
      throw py::value_error(name +
                            ": expected a pair (hz, db) or a band (\"q\"|\"sensitivity\", (f1, "
                            "f2), db)");
    const auto pair = py::reinterpret_borrow<py::sequence>(item);
    constraints.push_back(filters::QPointBound{real_number(pair[0], name + " hz"),
                                               real_number(pair[1], name + " db")});
  }
  return constraints;
}

double notch_alpha(double fs, py::handle bw, py::handle alpha) {
  if (bw.is_none() == alpha.is_none())
    throw py::value_error("bw/alpha: give exactly one of bw and alpha");
  if (!alpha.is_none()) return real_number(alpha, "alpha");
  try {
    return filters::notch_alpha_from_bandwidth(real_number(bw, "bw"), 1.0 / fs);
  } catch (const std::invalid_argument& e) {
    throw py::value_error(std::string("bw: ") + e.what());
  }
}

py::object number_or_none(double v) {
  return std::isfinite(v) ? py::object(py::float_(v)) : py::object(py::none());
}

py::dict verification_dict(const filters::QFilterVerification& v) {
  py::dict d;
  d["overall"] = std::string(filters::to_string(v.overall()));
  d["level"] = std::string(filters::to_string(v.level));
  d["hinf_k_upper"] = number_or_none(v.hinf_k_upper);
  d["hinf_sensitivity_factor_upper"] = number_or_none(v.hinf_sensitivity_factor_upper);
  d["hinf_k_relative_error"] = number_or_none(v.hinf_k_relative_error);
  d["hinf_k_check"] = std::string(filters::to_string(v.hinf_k_check));
  d["objective_check"] = std::string(filters::to_string(v.objective_check));
  d["constraints_check"] = std::string(filters::to_string(v.constraints_check));
  d["causality_residual"] = number_or_none(v.causality_residual);
  d["causality_check"] = std::string(filters::to_string(v.causality_check));
  d["lmi_certificate"] = std::string(filters::to_string(v.lmi_certificate));
  d["lmi_max_eigenvalue"] = number_or_none(v.lmi_max_eigenvalue);
  d["lmi_check"] = std::string(filters::to_string(v.lmi_check));
  return d;
}

// [f1, f2] of a band bound's check, a list as in the command's JSON.
py::list band_list(const std::array<double, 2>& band) {
  py::list out;
  out.append(band[0]);
  out.append(band[1]);
  return out;
}

// The fields of `qshape qfilter --json`, numpy arrays for the vectors.
py::dict design_dict(const QFilterSpec& spec, const QFilterDesign& d) {
  const bool has = filters::has_design(d.status);
  const auto& v = d.verification;
  py::list constraints;
  for (const auto& c : v.constraints) {
    py::dict row;
    row["kind"] = c.kind;
    row["hz"] = c.hz;
    row["limit_db"] = c.limit_db;
    row["achieved_db"] = number_or_none(c.achieved_db);
    row["check"] = std::string(filters::to_string(c.outcome));
    if (c.band_hz) row["band_hz"] = band_list(*c.band_hz);
    if (c.certificate != filters::CheckOutcome::not_applicable) {
      row["certified_db"] = number_or_none(c.certified_db);
      row["certificate"] = std::string(filters::to_string(c.certificate));
    }
    constraints.append(row);
  }
  if (!has)
    for (const auto& b : spec.bounds) {
      const filters::ConstraintCheck c =
          filters::check_bound(b, spec, filters::TransferFunction::gain(0.0, spec.sample_time()));
      py::dict row;
      row["kind"] = c.kind;
      row["hz"] = c.hz;
      row["limit_db"] = c.limit_db;
      row["achieved_db"] = py::none();
      if (c.band_hz) row["band_hz"] = band_list(*c.band_hz);
      constraints.append(row);
    }
  py::dict out;
  out["status"] = std::string(filters::to_string(d.status));
  out["method"] = std::string(filters::to_string(d.method));
  out["message"] = d.message;
  out["fs_hz"] = spec.sample_rate_hz;
  out["m"] = spec.delay;
  out["nk"] = spec.fir_order;
  out["objective"] = spec.objective == filters::QFilterObjective::k_hinf ? "k" : "sensitivity";
  out["gamma"] = number_or_none(d.gamma);
  out["hinf_k"] = has ? number_or_none(v.hinf_k) : py::none();
  out["hinf_sensitivity_factor"] = has ? number_or_none(v.hinf_sensitivity_factor) : py::none();
  out["constraints"] = constraints;
  out["taps"] = Eigen::VectorXd(d.taps);
  out["q_num"] = has ? d.q.numerator().to_vector() : Eigen::VectorXd(0);
  out["q_den"] = has ? d.q.denominator().to_vector() : Eigen::VectorXd(0);
  out["q"] = has ? py::cast(d.q) : py::object(py::none());
  out["iterations"] = d.iterations;
  out["solve_time_s"] = d.solve_time_s;
  out["formulation"] = d.method == filters::QFilterMethod::optimal
                           ? py::object(py::str(std::string(filters::to_string(d.formulation))))
                           : py::object(py::none());
  out["solver_backend"] = d.solver_backend;
  out["psd_direction"] = d.method == filters::QFilterMethod::optimal
                             ? py::object(py::str(std::string(solver::to_string(d.psd_direction))))
                             : py::object(py::none());
  out["verification"] = has ? py::object(verification_dict(v)) : py::object(py::none());
  return out;
}

py::dict design_qfilter(py::handle fs_arg, py::handle f0_arg, py::handle bw, py::handle alpha_arg,
                        py::handle m_arg, py::handle nk_arg, py::handle bounds,
                        const std::string& objective, const std::string& method,
                        const std::string& backend, const std::string& direction) {
  const double fs = real_number(fs_arg, "fs");
  if (!(fs > 0.0)) throw py::value_error("fs: must be > 0");
  const double f0 = real_number(f0_arg, "f0");
  if (!(f0 > 0.0 && f0 < 0.5 * fs))
    throw py::value_error("f0: the notch centre must lie in (0, fs/2) = (0, " +
                          std::to_string(0.5 * fs) + ") Hz");
  const double alpha = notch_alpha(fs, bw, alpha_arg);
  const int m = integer(m_arg, "m");
  if (method != "optimal" && method != "closed-form")
    throw py::value_error("method: expected 'optimal' or 'closed-form', got '" + method + "'");
  int nk = 0;
  if (method == "closed-form") {
    nk = m > 0 ? m - 1 : 0;
  } else if (nk_arg.is_none()) {
    throw py::value_error("nk: required with method='optimal'");
  } else {
    nk = integer(nk_arg, "nk");
  }
  QFilterSpec spec = QFilterSpec::paper_notch(fs, f0, alpha, m, nk);
  if (!bounds.is_none()) spec.bounds = make_bounds(bounds);  // else the paper's -50 dB
  if (objective == "sensitivity") {
    spec.objective = filters::QFilterObjective::sensitivity_hinf;
  } else if (objective != "k") {
    throw py::value_error("objective: expected 'k' or 'sensitivity', got '" + objective + "'");
  }
  try {
    spec.validate();
  } catch (const std::invalid_argument& e) {
    const std::string argument = argument_for_field(e.what());
    throw py::value_error(argument.empty() ? e.what() : argument + ": " + e.what());
  }
  filters::QFilterSolveOptions options;
  if (backend == "structured") {
    options.formulation = filters::QFilterFormulation::reduced;
  } else if (backend == "generic") {
    options.formulation = filters::QFilterFormulation::p_form;
  } else {
    throw py::value_error("backend: expected 'structured' or 'generic', got '" + backend + "'");
  }
  if (direction == "hkm") {
    options.direction = filters::QFilterDirection::hkm;
  } else if (direction == "nt") {
    options.direction = filters::QFilterDirection::nesterov_todd;
  } else if (direction != "auto") {
    throw py::value_error("direction: expected 'auto', 'hkm' or 'nt', got '" + direction + "'");
  }
  QFilterDesign design;
  if (method == "optimal") {
    try {
      filters::check_design_memory(spec, options);
    } catch (const std::invalid_argument& e) {
      throw py::value_error(std::string("nk: ") + e.what());
    }
    py::gil_scoped_release release;
    design = filters::design_optimal_qfilter(spec, options);
  } else {
    py::gil_scoped_release release;
    design = filters::design_chen_tomizuka_bandpass(fs, f0, alpha, m, spec.bounds);
  }
  return design_dict(spec, design);
}

}  // namespace

void register_qfilter(py::module_& m) {
  m.def("design_qfilter", &design_qfilter, kDesignDoc, py::arg("fs"), py::arg("f0"),
        py::arg("bw") = py::none(), py::arg("alpha") = py::none(), py::kw_only(), py::arg("m"),
        py::arg("nk") = py::none(), py::arg("bounds") = py::none(), py::arg("objective") = "k",
        py::arg("method") = "optimal", py::arg("backend") = "structured",
        py::arg("direction") = "auto");
}

}  // namespace qshape::python
