#pragma once
// Q-filter designs: the optimal design of the paper (Sec. 4) solved by the conic engine, and the
// result type shared with the closed-form designs (closed_form.hpp), so benchmarks compare like
// with like.
#include <array>
#include <cstddef>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "qshape/filters/qdesign/qfilter_problem.hpp"
#include "qshape/filters/qdesign/qfilter_reduced_problem.hpp"
#include "qshape/filters/qdesign/qfilter_spec.hpp"
#include "qshape/filters/systems/transfer_function.hpp"
#include "qshape/solver/settings.hpp"
#include "qshape/solver/status.hpp"

namespace qshape::filters {

enum class QFilterStatus {
  optimal,            // solver optimal
  almost_optimal,     // solver met only its reduced tolerances
  infeasible,         // the magnitude bounds cannot be met with nk + 1 taps (certified)
  almost_infeasible,  // infeasibility certificate within the reduced tolerance only
  unbounded,          // cannot happen for a valid spec (gamma >= 0); reported, not hidden
  iteration_limit,
  numerical_error,
  interrupted,
  closed_form,  // computed from a formula, no solver involved
};
std::string_view to_string(QFilterStatus status);
// optimal, almost_optimal or closed_form: taps / Q are available.
bool has_design(QFilterStatus status);
// The status that a solver status maps to.
QFilterStatus qfilter_status_from_solver(solver::SolverStatus status);

enum class QFilterMethod {
  optimal,                 // min gamma, paper Sec. 4
  causal_unique,           // the unique K of (15) for nk + 1 = m
  chen_tomizuka_bandpass,  // narrow-band band-pass Q
  binomial_lowpass,        // Umeno-Hori binomial low-pass Q, discretised
};
std::string_view to_string(QFilterMethod method);

// Which conic form of the optimal problem is solved.
enum class QFilterFormulation {
  reduced,  // P-free: one PSD matrix with diagonal-sum rows (qfilter_reduced_problem.hpp)
  p_form,   // the BRL LMI (18) with P as variables (qfilter_problem.hpp)
};
std::string_view to_string(QFilterFormulation formulation);

// Which LMI the verification evaluated at the returned P.
enum class LmiCertificate {
  none,             // no P (closed forms, no design)
  bounded_real_18,  // the BRL LMI (18) of objective_realisation(spec) (brl_lmi)
  reduced_fir_kyp,  // reduced_certificate_lmi: [Phi'PPhi - E'PE - gamma a~a~', Jg; ., -gamma]
};
std::string_view to_string(LmiCertificate certificate);

enum class CheckOutcome { passed, failed, not_applicable };
std::string_view to_string(CheckOutcome outcome);

// How verify_qfilter bounds the H-infinity norms and checks the certificate LMI.
enum class VerificationLevel {
  // full below kFastVerificationFirOrder, fast from there on (where the level-set eigenproblems
  // of order ~nk and the LMI's eigenvalue solve dominate the verification).
  automatic,
  // Each norm by the certified level-set routine (hinf_norm, a bracket [value, upper_bound]) and
  // the largest eigenvalue of the certificate LMI.
  full,
  // Each norm's lower bound by the peak of |H| on an FFT grid (>= 16 points per coefficient),
  // refined by Newton steps at its largest local maxima; the certificate LMI's largest eigenvalue
  // shown below 1e-7 gamma (the full route's criterion) by one Cholesky factorisation of
  // 1e-7 gamma I - LMI, which for k_hinf also bounds ||K||_inf from above. No eigenvalue solve.
  fast,
};
std::string_view to_string(VerificationLevel level);
// The smallest nk that VerificationLevel::automatic verifies by the fast route.
inline constexpr int kFastVerificationFirOrder = 48;
// The level `level` resolves to for `spec` (full or fast).
VerificationLevel resolved_verification_level(VerificationLevel level, const QFilterSpec& spec);

// The check of one frequency bound (frequency_bound.hpp), recomputed from the designed Q.
struct ConstraintCheck {
  // The bound's kind: "q" or "q-band" (|Q|), "sensitivity" or "sensitivity-band" (|1 - z^-m Q|).
  std::string kind = "q";
  double hz = 0.0;  // the point, or for a band where its peak was found
  std::optional<std::array<double, 2>> band_hz;         // [f1, f2] for a band bound
  double limit_db = 0.0;                                // the bound in dB
  double achieved_db = 0.0;                             // 20 log10 of the bounded magnitude
  CheckOutcome outcome = CheckOutcome::not_applicable;  // magnitude <= bound (1 + 1e-6)
  // A band bound with its Gram matrices (QFilterDesign::band_certificates): 20 log10 of the upper
  // bound on the magnitude that they prove at every frequency of the band, with the design's taps
  // (not a grid), and the check certified <= bound (1 + 1e-4; the solver's residuals enter the
  // proven bound amplified near the notch, band_certificate.cpp). NaN and not_applicable
  // otherwise.
  double certified_db = std::numeric_limits<double>::quiet_NaN();
  CheckOutcome certificate = CheckOutcome::not_applicable;
};

// A band bound's Gram matrices as the solver returned them: Y1 = [Y11, e; e', level] and Y2 of the
// identity level |A|^2 - |E|^2 / level = S_(Y11 - e e' / level) + D S_Y2 (band_gram_lmi.hpp),
// which proves the bound at every frequency of the band once Y11 - E E' / level and Y2 are PSD.
struct BandGramCertificate {
  // Index in spec.bounds of the band it proves. Bands of one kind and one level that overlap or
  // touch are solved as one, their union, with its certificate at the first of them.
  std::size_t bound = 0;
  Eigen::MatrixXd y1;  // order L + 3
  Eigen::MatrixXd y2;  // order L (0 x 0 when L = 0)
};

// Independent checks of a design: every number recomputed from the taps / Q, not taken from the
// solver. Each check's tolerance is given beside it.
// Each norm is a bracket [lower, upper] that holds the true norm: the lower end is |H| attained
// at a frequency (the reported value), the upper end is certified.
struct QFilterVerification {
  VerificationLevel level = VerificationLevel::full;  // the route taken: full or fast
  // ||K||_inf (NaN without FIR K): the level-set value (full) or the refined grid peak (fast).
  double hinf_k = 0.0;
  // Certified upper bound on ||K||_inf: the level-set routine's (full); on the fast route, when
  // the k_hinf certificate (18) passed its Cholesky test, gamma sqrt((1 + 1e-7 (1 + N)) /
  // (1 - 1e-7)) (N = nk states: what an eigenvalue slack of 1e-7 gamma allows, ~1.3e-5 relative
  // at nk 256), else +infinity; NaN without FIR K.
  double hinf_k_upper = 0.0;
  double hinf_k_relative_error = 0.0;  // |hinf_k - gamma| / gamma (NaN when not applicable)
  // Optimal k_hinf only: hinf_k_relative_error <= 1e-6, and on the fast route also lmi_check
  // passed (the certificate is then the bracket's upper end).
  CheckOutcome hinf_k_check = CheckOutcome::not_applicable;
  // ||W (1 - z^-m Q)||_inf (W = 1 unless weighted), the peak of the sensitivity factor, as a
  // bracket [hinf_sensitivity_factor, hinf_sensitivity_factor_upper]: the level-set routine's
  // (full), or [refined grid peak, +infinity] (fast: the sensitivity certificates are checked to
  // their tolerance, but no norm bound is derived from them).
  double hinf_sensitivity_factor = 0.0;
  double hinf_sensitivity_factor_upper = 0.0;
  // Sensitivity objectives: |hinf_sensitivity_factor - gamma| <= 1e-6 gamma, and on the fast
  // route also lmi_check passed.
  CheckOutcome objective_check = CheckOutcome::not_applicable;
  std::vector<ConstraintCheck> constraints;
  CheckOutcome constraints_check = CheckOutcome::not_applicable;
  // max_i<m |coefficient of z^-i of A_nf - B_nf K|, and the check <= 1e-12 (scaled by max|A_nf|).
  double causality_residual = 0.0;
  CheckOutcome causality_check = CheckOutcome::not_applicable;
  // The certificate LMI at the returned taps and P: (18) for the P form and for the reduced form
  // of k_hinf (the same P), and reduced_certificate_lmi for the reduced sensitivity objectives.
  // The check is: largest eigenvalue at gamma <= 1e-7 gamma. full: by the eigenvalues, reported in
  // lmi_max_eigenvalue. fast: by the Cholesky factorisation of 1e-7 gamma I - LMI(gamma), and
  // lmi_max_eigenvalue is NaN (not computed). NaN / not_applicable without P.
  LmiCertificate lmi_certificate = LmiCertificate::none;
  double lmi_max_eigenvalue = 0.0;
  CheckOutcome lmi_check = CheckOutcome::not_applicable;

  // failed if any check failed, else passed.
  CheckOutcome overall() const;
};

struct QFilterDesign {
  QFilterMethod method = QFilterMethod::optimal;
  QFilterStatus status = QFilterStatus::numerical_error;
  std::string message;  // why; for infeasible, names the constraints
  double sample_time = 0.0;
  int delay = 0;         // m
  Eigen::VectorXd taps;  // k_1 .. k_{nk+1} (empty for binomial_lowpass)
  double gamma = 0.0;    // the solver's optimum (optimal), else ||K||_inf (NaN w/o K)
  // P of the certificate LMI (optimal method only): of (18), N x N (P form, or reduced k_hinf),
  // or of reduced_certificate_lmi, (L-1) x (L-1) (reduced sensitivity objectives).
  Eigen::MatrixXd p;
  QFilterFormulation formulation = QFilterFormulation::p_form;  // which form gave gamma and P
  // Q = z^m (A_nf - B_nf K) / A_nf with the first m (zero) numerator coefficients dropped.
  // Meaningful only when has_design(status).
  TransferFunction q = TransferFunction::gain(0.0, 1.0);
  int iterations = 0;          // solver iterations (0 for closed forms)
  double solve_time_s = 0.0;   // solver wall clock (0 for closed forms)
  std::string solver_backend;  // which KKT backend, for benchmarks
  // The engine's search direction in the PSD block (optimal method; psd_direction.hpp).
  solver::PsdDirection psd_direction = solver::PsdDirection::nesterov_todd;
  // Optimal method: ||delta theta||_1 of the least-norm change of the free taps that restored
  // violated bounds (19) exactly after the solve (0 when none was violated). ||K||_inf moved by
  // at most this much; the solver misses a bound by ~1e-10 absolute, which matters at -100 dB.
  double bound_restoration_l1 = 0.0;
  // Optimal method with band bounds: one per solved band; verify_qfilter checks what they prove
  // (ConstraintCheck::certified_db).
  std::vector<BandGramCertificate> band_certificates;
  QFilterVerification verification;
};

// Q from the taps: z^m (A_nf - B_nf K)/A_nf; the first m coefficients of A_nf - B_nf K are
// dropped (they are zero when (15) holds; callers check it with verify_qfilter).
TransferFunction q_from_taps(const Polynomial& notch_numerator, const Polynomial& notch_denominator,
                             int delay, const Eigen::VectorXd& taps, double sample_time);

// Fills design.verification for `spec` (the taps, Q, gamma and P of `design`) by `level`.
void verify_qfilter(const QFilterSpec& spec, QFilterDesign& design,
                    VerificationLevel level = VerificationLevel::automatic);

// Turns a solution x of built.problem (from any solver) into a design: taps with (15) restored
// exactly, gamma, P, Q, the verification. For infeasible statuses the message names the
// constraints. solver_iterations / time are copied into the design; `verification` is the level
// of verify_qfilter.
QFilterDesign design_from_solution(const QFilterConicProblem& built, QFilterStatus status,
                                   const Eigen::VectorXd& x, int solver_iterations = 0,
                                   double solve_time_s = 0.0,
                                   VerificationLevel verification = VerificationLevel::automatic);

// The same for a solution x of the reduced problem (from any solver): taps = T^+ g with (15)
// restored exactly, gamma = x_c, P by the diagonal recursion, formulation = reduced.
QFilterDesign design_from_solution(const QFilterReducedProblem& built, QFilterStatus status,
                                   const Eigen::VectorXd& x, int solver_iterations = 0,
                                   double solve_time_s = 0.0,
                                   VerificationLevel verification = VerificationLevel::automatic);

// The KKT backend the engine's automatic selection picks for the reduced form: the structured
// diagonal-sum backend (qshape/solver/diagonal_sum_structure.hpp).
solver::BackendKind default_reduced_backend();

// The engine's search direction in the PSD block of a Q-filter solve (psd_direction.hpp).
enum class QFilterDirection {
  automatic,      // hkm for the reduced form (nesterov_todd if solver.backend is dense or
                  // schur, which apply NT only), nesterov_todd for the P form
  nesterov_todd,  // NT scaling (an eigenproblem per iteration)
  hkm,            // HKM: S and Z^{-1} only; with the P form it runs on the sparse_ldl backend
};
std::string_view to_string(QFilterDirection direction);

struct QFilterSolveOptions {
  // Engine options (defaults of settings.hpp). solver.backend = automatic (the default) means
  // select_backend(): default_reduced_backend() for the reduced form, with the engine's switch to
  // dense for a small system (order <= 1000) whose structured solves lose accuracy near the end
  // (SolveResult::message says so); any other value is used as given, without that switch
  // (diagonal_sum applies to the reduced form only).
  solver::Options solver{};
  QFilterFormulation formulation = QFilterFormulation::reduced;
  // Replaces solver.psd_direction (engine_options). automatic gives the reduced form HKM, which
  // needs no eigenproblem per iteration and takes fewer iterations there, and the P form NT,
  // which its default backends (schur, dense) need.
  QFilterDirection direction = QFilterDirection::automatic;
  // Largest estimated peak memory of a design (qfilter_memory.hpp); 0: the machine's memory (the
  // smaller of the physical memory and the process's cgroup limit). A larger estimate is an
  // std::invalid_argument naming fir_order, before anything is allocated.
  std::size_t memory_limit_bytes = 0;
  // How the design is verified (verify_qfilter).
  VerificationLevel verification = VerificationLevel::automatic;
  // Throws std::invalid_argument naming the field ("options.<field>").
  void validate() const;
};

// options.solver with psd_direction set from options.direction and options.formulation.
solver::Options engine_options(const QFilterSolveOptions& options);

// The optimal Q filter of paper Sec. 4 for `spec`, solved by the conic engine in the chosen
// formulation (both give the same gamma). design.solver_backend names the KKT backend.
// std::invalid_argument for a bad spec, or for one whose estimated memory exceeds
// options.memory_limit_bytes (check_design_memory); infeasibility is a status.
QFilterDesign design_optimal_qfilter(const QFilterSpec& spec,
                                     const QFilterSolveOptions& options = {});

struct FirOrderSearch {
  int fir_order = -1;      // the smallest feasible nk in [lower, max], or -1 if none
  std::vector<int> tried;  // nk values whose feasibility was decided, in order
  QFilterStatus last_status = QFilterStatus::infeasible;  // of the last feasibility solve
};

// Smallest nk in [max(spec.delay - 1, 0), max_fir_order] for which the magnitude bounds and
// causality can be met. Feasibility grows with nk (a zero tap can be appended), so the search
// doubles nk and then bisects, solving only the small feasibility SOCP
// (build_qfilter_feasibility_problem) each time (options.formulation does not apply, and a
// diagonal_sum backend is replaced by automatic there). spec.fir_order is ignored. A solve that
// ends neither optimal nor infeasible stops the search with fir_order = -1 and that last_status.
FirOrderSearch find_smallest_feasible_fir_order(const QFilterSpec& spec, int max_fir_order,
                                                const QFilterSolveOptions& options = {});

}  // namespace qshape::filters
