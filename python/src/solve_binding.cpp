// qshape.solve: the conic engine on numpy / scipy.sparse data in CVXOPT's conelp form.
#include <cmath>
#include <limits>
#include <map>
#include <string>
#include <string_view>
#include <type_traits>
#include <variant>

#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "argument_checks.hpp"
#include "bindings.hpp"
#include "qshape/solver/dense_kernels.hpp"
#include "qshape/solver/solve.hpp"

namespace qshape::python {
namespace {

using solver::Options;
using solver::PsdDirection;
using solver::Tolerances;

const char* const kSolveDoc = R"doc(solve(c, A, b, G, h, cones, **options) -> SolveResult

Solves  minimise c'x  subject to  A x = b,  s = h - G x,  s in K
with qshape's homogeneous self-dual interior-point engine.

c: (n,) real array.  A: (p, n) and b: (p,), or A=None and b=None for no equalities.
G: (m, n) and h: (m,).  A and G may be dense arrays or any scipy.sparse matrix; exact zeros
are dropped, so both give the same problem.  Every entry must be finite.
cones: CVXOPT's dims, {"l": n_l, "q": [q_1, ...], "s": [n_1, ...]} (missing keys mean none);
s is stacked in that order: n_l nonnegative entries, then second-order cones
(t, u) with t >= ||u|| of q_i entries each, then PSD cones of order n_i in svec form.
svec(S) of an n x n symmetric S has n(n+1)/2 entries: the LOWER triangle column by column
(S00, S10, ..., Sn-1,0, S11, S21, ...), off-diagonal entries multiplied by sqrt(2), so that
svec(X)'svec(Y) = trace(XY).  (This differs from CVXOPT, which stores full n*n columns.)

options: fields of qshape::solver::Options by name: max_iterations, equilibrate,
equilibration_iterations, equilibration_min_scale, equilibration_max_scale,
static_regularization, static_regularization_proportional, dynamic_regularization,
dynamic_threshold, dynamic_growth, dynamic_max_retries, refinement_max_steps,
refinement_rel_tol, refinement_stop_ratio, max_step_fraction, step_fraction_rule ("automatic",
"fixed" or "predictor_adaptive": min(max_step_fraction, 0.9 + 0.09 * the predictor's step);
automatic takes it when a PSD block has an HKM direction), verbosity (log to stderr),
time_limit_s, memory_limit_mib (refuse with ValueError a problem whose estimated memory on its
backend exceeds this many MiB; 0, the default, means this machine's memory),
backend ("automatic", "dense", "sparse_ldl", "schur", "diagonal_sum"), psd_direction ("auto",
"nt", "hkm", "hkm-dual"; the result's psd_direction says which one was taken), and
tolerances / reduced_tolerances as dicts of gap_abs, gap_rel, feasibility, infeasibility.
An unknown name or a bad value raises ValueError naming it.  Ctrl-C stops the solve
(status "interrupted") and raises KeyboardInterrupt.)doc";

using OptionField = std::variant<int Options::*, double Options::*, bool Options::*>;

const std::map<std::string_view, OptionField>& option_fields() {
  static const std::map<std::string_view, OptionField> fields = {
      {"max_iterations", &Options::max_iterations},
      {"equilibrate", &Options::equilibrate},
      {"equilibration_iterations", &Options::equilibration_iterations},
      {"equilibration_min_scale", &Options::equilibration_min_scale},
      {"equilibration_max_scale", &Options::equilibration_max_scale},
      {"static_regularization", &Options::static_regularization},
      {"static_regularization_proportional", &Options::static_regularization_proportional},
      {"dynamic_regularization", &Options::dynamic_regularization},
      {"dynamic_threshold", &Options::dynamic_threshold},
      {"dynamic_growth", &Options::dynamic_growth},
      {"dynamic_max_retries", &Options::dynamic_max_retries},
      {"refinement_max_steps", &Options::refinement_max_steps},
      {"refinement_rel_tol", &Options::refinement_rel_tol},
      {"refinement_stop_ratio", &Options::refinement_stop_ratio},
      {"max_step_fraction", &Options::max_step_fraction},
      {"verbosity", &Options::verbosity},
  };
  return fields;
}

void set_tolerances(Tolerances& tolerances, py::handle value, const std::string& name) {
  if (!py::isinstance<py::dict>(value))
    throw py::value_error(name +
                          ": expected a dict of gap_abs, gap_rel, feasibility, "
                          "infeasibility");
  static const std::map<std::string_view, double Tolerances::*> fields = {
      {"gap_abs", &Tolerances::gap_abs},
      {"gap_rel", &Tolerances::gap_rel},
      {"feasibility", &Tolerances::feasibility},
      {"infeasibility", &Tolerances::infeasibility}};
  for (const auto& [key, item] : py::reinterpret_borrow<py::dict>(value)) {
    const std::string field = text(key, name + " key");
    const auto it = fields.find(field);
    if (it == fields.end())
      throw py::value_error(name + ": unknown tolerance '" + field +
                            "' (expected gap_abs, gap_rel, feasibility or infeasibility)");
    tolerances.*(it->second) = real_number(item, name + "." + field);
  }
}

// The enumerator that `names` gives `value` of the option `option`; ValueError naming the option,
// the unknown word and the `expected` ones otherwise.
template <class Enum>
Enum enumerator(const std::string& option, const std::string& value,
                const std::map<std::string_view, Enum>& names, const std::string& kind,
                const std::string& expected) {
  const auto it = names.find(value);
  if (it == names.end())
    throw py::value_error(option + ": unknown " + kind + " '" + value + "' (expected " + expected +
                          ")");
  return it->second;
}

solver::BackendKind backend_from_name(const std::string& name) {
  static const std::map<std::string_view, solver::BackendKind> kinds = {
      {"automatic", solver::BackendKind::automatic},
      {"dense", solver::BackendKind::dense},
      {"sparse_ldl", solver::BackendKind::sparse_ldl},
      {"schur", solver::BackendKind::schur},
      {"diagonal_sum", solver::BackendKind::diagonal_sum}};
  return enumerator("backend", name, kinds, "backend",
                    "automatic, dense, sparse_ldl, schur or diagonal_sum");
}

Options make_options(const py::kwargs& kwargs) {
  Options options;
  for (const auto& [key, value] : kwargs) {
    const std::string name = py::cast<std::string>(key);
    if (name == "tolerances") {
      set_tolerances(options.tolerances, value, name);
    } else if (name == "reduced_tolerances") {
      set_tolerances(options.reduced_tolerances, value, name);
    } else if (name == "backend") {
      options.backend = backend_from_name(text(value, name));
    } else if (name == "psd_direction") {
      static const std::map<std::string_view, PsdDirection> directions{
          {"auto", PsdDirection::automatic},
          {"nt", PsdDirection::nesterov_todd},
          {"hkm", PsdDirection::hkm},
          {"hkm-dual", PsdDirection::hkm_dual}};
      options.psd_direction =
          enumerator(name, text(value, name), directions, "direction", "auto, nt, hkm or hkm-dual");
    } else if (name == "step_fraction_rule") {
      static const std::map<std::string_view, solver::StepFractionRule> rules{
          {"automatic", solver::StepFractionRule::automatic},
          {"fixed", solver::StepFractionRule::fixed},
          {"predictor_adaptive", solver::StepFractionRule::predictor_adaptive}};
      options.step_fraction_rule = enumerator(name, text(value, name), rules, "rule",
                                              "automatic, fixed or predictor_adaptive");
    } else if (name == "memory_limit_mib") {
      const int mib = integer(value, name);
      if (mib < 0) throw py::value_error(name + ": must be >= 0");
      options.memory_limit_bytes = static_cast<std::size_t>(mib) * 1048576;
    } else if (name == "time_limit_s") {
      // The one option that may be +inf (its default: no limit); real_number refuses infinities.
      const bool unlimited = py::isinstance<py::float_>(value) &&
                             py::cast<double>(value) == std::numeric_limits<double>::infinity();
      options.time_limit_s =
          unlimited ? std::numeric_limits<double>::infinity() : real_number(value, name);
    } else if (const auto it = option_fields().find(name); it != option_fields().end()) {
      std::visit(
          [&](auto field) {
            using T = std::remove_reference_t<decltype(options.*field)>;
            if constexpr (std::is_same_v<T, int>) options.*field = integer(value, name);
            if constexpr (std::is_same_v<T, double>) options.*field = real_number(value, name);
            if constexpr (std::is_same_v<T, bool>) options.*field = boolean(value, name);
          },
          it->second);
    } else {
      throw py::value_error("unknown option '" + name + "' (see help(qshape.solve))");
    }
  }
  options.validate();  // std::invalid_argument "options.<field>" -> ValueError
  return options;
}

// CVXOPT dims: nonnegative, then second-order, then PSD cones. The rows they take must be
// h_size; counting stops at the first excess, so huge sizes cannot overflow the count.
std::vector<solver::ConeSpec> make_cones(py::handle value, Eigen::Index h_size) {
  if (!py::isinstance<py::dict>(value))
    throw py::value_error("cones: expected a dict {\"l\": int, \"q\": [int], \"s\": [int]}");
  const auto dims = py::reinterpret_borrow<py::dict>(value);
  for (const auto& [key, item] : dims) {
    const std::string kind = py::isinstance<py::str>(key) ? py::cast<std::string>(key) : "?";
    if (kind != "l" && kind != "q" && kind != "s")
      throw py::value_error("cones: unknown cone kind '" + std::string(py::str(key)) +
                            "' (expected 'l', 'q' or 's')");
  }
  std::vector<solver::ConeSpec> cones;
  if (dims.contains("l")) {
    const int l = integer(dims["l"], "cones['l']");
    if (l < 0) throw py::value_error("cones['l']: must be >= 0");
    if (l > 0) cones.push_back({solver::ConeKind::nonnegative, l});
  }
  const auto add_list = [&](const char* key, solver::ConeKind kind) {
    if (!dims.contains(key)) return;
    const py::object list = dims[key];
    const std::string name = std::string("cones['") + key + "']";
    if (!py::isinstance<py::sequence>(list) || py::isinstance<py::str>(list))
      throw py::value_error(name + ": expected a list of sizes");
    const auto sizes = py::reinterpret_borrow<py::sequence>(list);
    for (std::size_t i = 0; i < sizes.size(); ++i) {
      const std::string item_name = name + "[" + std::to_string(i) + "]";
      const int size = integer(sizes[i], item_name);
      if (size < 1) throw py::value_error(item_name + ": must be >= 1");
      cones.push_back({kind, size});
    }
  };
  add_list("q", solver::ConeKind::second_order);
  add_list("s", solver::ConeKind::psd);
  Eigen::Index rows = 0;  // each size <= 2^31 (2^31 + 1) / 2: no overflow below h_size + that
  for (const solver::ConeSpec& cone : cones)
    if ((rows += cone.size()) > h_size) break;
  if (rows != h_size)
    throw py::value_error(
        "cones: the cones take " +
        (rows > h_size ? "more than " + std::to_string(h_size) : std::to_string(rows)) +
        " rows of s but h has " + std::to_string(h_size) + " entries");
  return cones;
}

solver::ConicProblem make_problem(py::handle c, py::handle A, py::handle b, py::handle G,
                                  py::handle h, py::handle cones) {
  solver::ConicProblem problem;
  problem.name = "python";
  problem.c = real_vector(c, "c");
  const Eigen::Index n = problem.c.size();
  problem.h = real_vector(h, "h");
  problem.cones = make_cones(cones, problem.h.size());
  problem.G = real_matrix(G, "G", problem.h.size(), n);
  if (A.is_none() != b.is_none())
    throw py::value_error(A.is_none() ? "A: required when b is given (or pass b=None)"
                                      : "b: required when A is given (or pass A=None)");
  if (A.is_none()) {
    problem.b = Eigen::VectorXd(0);
    problem.A = solver::SparseMatrix(0, n);
  } else {
    problem.b = real_vector(b, "b");
    problem.A = real_matrix(A, "A", problem.b.size(), n);
  }
  return problem;
}

py::dict timings_dict(const solver::SolveTimings& t) {
  py::dict d;
  d["setup_s"] = t.setup_s;
  d["residuals_s"] = t.residuals_s;
  d["factor_s"] = t.factor_s;
  d["kkt_solve_s"] = t.kkt_solve_s;
  d["step_length_s"] = t.step_length_s;
  d["scaling_s"] = t.scaling_s;
  d["finish_s"] = t.finish_s;
  d["other_s"] = t.other_s;
  return d;
}

solver::SolveResult solve(py::handle c, py::handle A, py::handle b, py::handle G, py::handle h,
                          py::handle cones, const py::kwargs& kwargs) {
  Options options = make_options(kwargs);
  const solver::ConicProblem problem = make_problem(c, A, b, G, h, cones);
  // Ctrl-C: polled once per iteration; the pending KeyboardInterrupt is raised after the solve.
  options.interrupt = [] {
    py::gil_scoped_acquire gil;
    return PyErr_CheckSignals() != 0;
  };
  solver::SolveResult result;
  {
    py::gil_scoped_release release;
    result = solver::solve(problem, options);
  }
  if (PyErr_Occurred()) throw py::error_already_set();
  return result;
}

}  // namespace

void register_solve(py::module_& m) {
  using solver::SolveResult;
  py::class_<SolveResult>(m, "SolveResult",
                          "Result of qshape.solve: the point (x, y, z, s), the status and the "
                          "accuracy measures.")
      .def_property_readonly(
          "x", [](const SolveResult& r) { return Eigen::VectorXd(r.x); }, "primal point (n,)")
      .def_property_readonly(
          "y", [](const SolveResult& r) { return Eigen::VectorXd(r.y); },
          "multipliers of A x = b (p,)")
      .def_property_readonly(
          "z", [](const SolveResult& r) { return Eigen::VectorXd(r.z); }, "dual cone variable (m,)")
      .def_property_readonly(
          "s", [](const SolveResult& r) { return Eigen::VectorXd(r.s); }, "slack h - G x (m,)")
      .def_property_readonly(
          "status", [](const SolveResult& r) { return std::string(solver::to_string(r.status)); },
          "optimal, almost_optimal, primal_infeasible, dual_infeasible, almost_*, "
          "max_iterations, numerical_error or interrupted")
      .def_readonly("objective_primal", &SolveResult::objective_primal, "c'x (NaN if infeasible)")
      .def_readonly("objective_dual", &SolveResult::objective_dual, "-b'y - h'z")
      .def_readonly("iterations", &SolveResult::iterations)
      .def_readonly("solve_time_s", &SolveResult::solve_time_s)
      .def_property_readonly(
          "timings", [](const SolveResult& r) { return timings_dict(r.timings); },
          "seconds by phase")
      .def_property_readonly(
          "dimacs_errors",
          [](const SolveResult& r) {
            return Eigen::VectorXd(Eigen::Map<const Eigen::VectorXd>(r.dimacs_errors.data(), 6));
          },
          "Mittelmann's six DIMACS errors")
      .def_readonly("backend", &SolveResult::backend, "KKT backend used")
      .def_property_readonly(
          "psd_direction",
          [](const SolveResult& r) { return std::string(to_string(r.psd_direction)); },
          "PSD search direction taken: nt, hkm or hkm-dual")
      .def_readonly("message", &SolveResult::message, "why the solve stopped")
      .def("brief_report", &SolveResult::brief_report)
      .def("full_report", &SolveResult::full_report)
      .def("__repr__",
           [](const SolveResult& r) { return "<qshape.SolveResult " + r.brief_report() + ">"; });

  // Process-wide, as the BLAS's own setting is: the module never changes it by itself.
  m.def(
      "set_blas_threads",
      [](int threads) {
        if (threads < 1) throw py::value_error("threads: must be >= 1");
        return solver::set_blas_threads(threads);
      },
      py::arg("threads"),
      "Threads per BLAS call (OpenBLAS only; False for other BLAS). Process-wide; 1 makes "
      "results independent of the core count and identical to the qshape command line's.");
  m.def(
      "blas_info",
      [] {
        const solver::BlasInfo info = solver::blas_info();
        py::dict d;
        d["name"] = info.name;
        d["threads_per_call"] = info.threads_per_call;
        d["concurrent_calls_safe"] = info.concurrent_calls_safe;
        return d;
      },
      "The BLAS behind the dense kernels: name, threads_per_call, concurrent_calls_safe.");
  m.def("solve", &solve, kSolveDoc, py::arg("c"), py::arg("A"), py::arg("b"), py::arg("G"),
        py::arg("h"), py::arg("cones"));
}

}  // namespace qshape::python
