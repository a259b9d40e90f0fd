#pragma once
// The linear algebra of every interior-point iteration goes through a KktBackend.
//
// At each iteration the engine needs solutions of the KKT system (H = W'W, see cone_scaling.hpp)
//
//     [ 0  A'  G' ] [dx]   [rx]
//     [ A  0   0  ] [dy] = [ry]                                              (K0)
//     [ G  0  -H  ] [dz]   [rz]
//
// for several right-hand sides per factorisation. A backend factors a regularised version
//
//     [ dp I  A'     G'         ]
//     [ A     -dd I  0          ]                                            (K_reg)
//     [ G     0      -(H + dd I) ]
//
// (dp = Regularization::primal, dd = Regularization::dual; a backend that solves K0 exactly or
// uses another regularisation is fine too), and solve() applies its inverse approximately: the
// engine runs iterative refinement against K0 around it, so a backend only has to be a good
// preconditioner. Lifetime: analyze() once, then for each iteration factor() once and solve() a
// few times. A backend may serve several solves of one shape (the Solver object, solver.hpp):
// between them update_values() brings in new values of A and G, and every solve starts with
// factor(). The problem passed to analyze() outlives the backend, which may keep a reference to
// it; its c, b and h change between solves without a call (built-in backends do not read them).
// One backend object serves one thread.
#include <algorithm>
#include <cstdint>
#include <memory>
#include <string_view>

#include "qshape/solver/cone_scaling.hpp"
#include "qshape/solver/problem.hpp"
#include "qshape/solver/settings.hpp"

namespace qshape::solver {

enum class FactorStatus {
  ok,           // factorised with the requested regularisation
  regularized,  // factorised after enlarging the regularisation (dynamic regularisation)
  failed,       // could not factorise: the engine stops with numerical_error
};

struct Regularization {
  double primal = 1e-8;  // dp >= 0, added to the (x, x) diagonal
  double dual = 1e-8;    // dd >= 0, subtracted from the (y, y) and (z, z) diagonals
  // Dynamic regularisation (Options): a pivot of the wrong sign or with |d| < threshold makes the
  // backend multiply (dp, dd) by growth and refactor, at most max_retries times.
  bool dynamic = true;
  double threshold = 1e-13;
  double growth = 100.0;
  int max_retries = 8;

  // One step of the dynamic scheme: (dp, dd) times growth, and at least threshold (so a zero
  // regularisation grows too).
  void grow() {
    primal = std::max(primal * growth, threshold);
    dual = std::max(dual * growth, threshold);
  }
};

// What a solve without dx (KktBackend::solve_without_x) returns in place of dx: its products
// with the objective c, with A, and with the rows of G from rows_satisfied_by_construction() on,
// which is all the engine's predictor and the refinement of its solve need (and, with
// x_from_exact_rows, its constant column and corrector too).
struct PrimalProducts {
  double c_dx = 0.0;
  Vector a_dx;       // A dx
  Vector g_dx_rest;  // (G dx) on rows rows_satisfied_by_construction() .. m - 1
};

enum class PrimalRecovery : std::uint8_t { by_solve, from_exact_rows };

class KktBackend {
 public:
  virtual ~KktBackend();
  // Short identifier reported in SolveResult::backend ("dense", "sparse_ldl", "schur", ...).
  virtual std::string_view name() const = 0;
  // Symbolic work (patterns, orderings, allocations) and the values of A and G, once per shape.
  virtual void analyze(const ConicProblem& scaled_problem) = 0;
  // New values of A and G with the sparsity pattern and cones analyze() saw (the same object as
  // analyze()'s, assigned in place): the value-dependent part of analyze() only. The result must
  // be what analyze() on the new values would give. Default: analyze() again.
  virtual void update_values(const ConicProblem& scaled_problem) { analyze(scaled_problem); }
  // Numeric factorisation of K_reg for the scaling of the current iterate.
  virtual FactorStatus factor(const ConeScaling& scaling, const Regularization& reg) = 0;
  // (dx, dy, dz) ~= K_reg^{-1} (rx, ry, rz) with the last successful factorisation. Outputs are
  // resized by the backend; they never alias the inputs.
  virtual void solve(const Vector& rx, const Vector& ry, const Vector& rz, Vector& dx, Vector& dy,
                     Vector& dz) = 0;
  // Regularisation actually used by the last factor() (after any dynamic increase).
  virtual Regularization used_regularization() const = 0;
  // The leading cone rows whose rows of K0, G dx - H dz = rz, solve() satisfies by construction
  // (it computes dx there from rz + H dz). The refinement's residual skips them: there it would
  // only compare two roundings of H dz, which refinement cannot reduce, at the price of a
  // product with H. Default 0: every row is checked.
  virtual Index rows_satisfied_by_construction() const { return 0; }
  // Where dx can come from: solve() (the default), or also x_from_exact_rows().
  virtual PrimalRecovery primal_recovery() const { return PrimalRecovery::by_solve; }
  // dx of a solve whose right side has z-rows rz and whose solution has dz, for a backend whose
  // rows_satisfied_by_construction() determine dx alone (G restricted to them invertible):
  // G_E dx = rz_E + H_E dz_E. That dx is linear in (rz, dz), and refinement corrections have
  // rz_E = 0, so it holds for refined solutions and their linear combinations: the engine forms
  // the dx of its combined direction by one call instead of one per solve. Only called when
  // primal_recovery() is from_exact_rows; false on wrong sizes.
  virtual bool x_from_exact_rows(const Vector& rz, const Vector& dz, Vector& dx) const {
    static_cast<void>(rz), static_cast<void>(dz), static_cast<void>(dx);
    return false;
  }
  // Whether factor() and solve() apply W^{-1}, W^{-T} or H^{-1} of the PSD blocks, and so need
  // R^{-1} from the engine's scaling update (cone_scaling.hpp). Default: formed.
  virtual InverseFactor inverse_factor() const { return InverseFactor::formed; }
  // The system with its z-rows given multiplied by H^{-1}:
  //     A'dy + G'dz = rx,   A dx = ry,   H^{-1} G dx - dz = qz   (K0 with rz = H qz),
  // for the directions that form H^{-1} but not H (PsdDirection::hkm_dual). A backend that offers
  // it returns true and takes dz = H^{-1} G dx - qz, so that the z-rows hold by construction and
  // the refinement checks the x and y rows only. Default false: not offered.
  virtual bool solve_inverse_z_rows(const Vector& rx, const Vector& ry, const Vector& qz,
                                    Vector& dx, Vector& dy, Vector& dz) {
    static_cast<void>(rx), static_cast<void>(ry), static_cast<void>(qz);
    static_cast<void>(dx), static_cast<void>(dy), static_cast<void>(dz);
    return false;
  }
  // (dy, dz) of solve() and, in place of dx, its PrimalProducts with the c given here, for a
  // backend that gets them cheaper than dx itself. Default false: not offered (the engine then
  // calls solve()).
  virtual bool solve_without_x(const Vector& rx, const Vector& ry, const Vector& rz,
                               const Vector& c, PrimalProducts& products, Vector& dy, Vector& dz) {
    static_cast<void>(rx), static_cast<void>(ry), static_cast<void>(rz), static_cast<void>(c);
    static_cast<void>(products), static_cast<void>(dy), static_cast<void>(dz);
    return false;
  }
};

// Structural choice for BackendKind::automatic:
//   diagonal_sum when the problem has a structure of diagonal_sum_structure.hpp (one block or
//              several);
//   schur      when there are no equality rows or few (p <= n), the PSD cones hold most of the
//              cone rows with a largest block of order >= 10 (SDPA-form problems), and either
//              n <= 2000 or its estimated memory (memory_estimate.hpp) is below sparse_ldl's;
//   dense      when n + p + m <= 300 or the KKT matrix is more than 20 % dense;
//   sparse_ldl otherwise.
// A known structure (Options::known_structure) of kind "diagonal_sum" or "diagonal_sum_blocks"
// gives diagonal_sum directly.
BackendKind select_backend(const ConicProblem& problem,
                           const StructureDescription* known_structure = nullptr);
// The same for the PSD direction `direction`: hkm replaces dense and schur, which apply W^{-T}
// or H^{-1} (not formed by HKM), by sparse_ldl; hkm_dual (H^{-1} formed, H not) takes schur.
BackendKind select_backend(const ConicProblem& problem, const StructureDescription* known_structure,
                           PsdDirection direction);

// The direction a solve takes for `requested` on a backend of kind `kind` (never automatic):
// requested itself unless it is automatic; then hkm_dual on the schur backend when the largest
// PSD block has order >= kHkmDualMinOrder, nesterov_todd otherwise. From about that order the NT
// iteration's eigenproblem and its two dozen GEMMs of the block order dominate, which hkm_dual
// (Cholesky factors and products only) avoids; below it the SDPLIB runs of bench/README.md were
// mixed, and gpp100 (no primal interior, a nearly singular Schur matrix under hkm_dual) fails.
inline constexpr Index kHkmDualMinOrder = 150;
PsdDirection resolve_psd_direction(const ConicProblem& problem, BackendKind kind,
                                   PsdDirection requested);

// Builds (but does not analyze) the backend of this kind: select_backend() for automatic,
// options.custom_backend for custom (std::invalid_argument if it is empty or returns null).
std::unique_ptr<KktBackend> make_kkt_backend(BackendKind kind, const ConicProblem& scaled_problem,
                                             const Options& options);

// The built-in backends, for direct use (tests, benchmarks, custom factories that wrap them).
std::unique_ptr<KktBackend> make_dense_backend(const Options& options);
std::unique_ptr<KktBackend> make_sparse_ldl_backend(const Options& options);
// The SDPA/CSDP-style reduced Schur complement backend (solver/src/schur/).
std::unique_ptr<KktBackend> make_schur_backend(const Options& options);
// The structured backend of diagonal_sum_structure.hpp (solver/src/structured/); its analyze()
// throws std::invalid_argument with the reason when the problem lacks that structure.
std::unique_ptr<KktBackend> make_diagonal_sum_backend(const Options& options);
// The same for several diagonal-sum blocks ("diagonal_sum_blocks" of diagonal_sum_structure.hpp);
// BackendKind::diagonal_sum makes it for problems with that structure and not the one-block one.
std::unique_ptr<KktBackend> make_diagonal_sum_blocks_backend(const Options& options);

}  // namespace qshape::solver
