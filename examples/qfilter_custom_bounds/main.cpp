// The optimal Q filter of the VCM DDOB of the paper (DSCC 2012, Sec. 4: band-pass at 1 kHz,
// 400 Hz wide, fs = 26.4 kHz, m = 2, nk = 16) with extra bounds on |Q|: -60 dB at 3 kHz (the
// centre of the other DDOB) and -50 dB at 11, 12 and 12.7 kHz, where the nominal model misses the
// plant. The same calls as `qshape qfilter --fs 26400 --f0 1000 --bw 400 --m 2 --nk 16
// --constraint 0:-50 --constraint 13200:-50 --constraint 3000:-60 ...`.
#include <cstdio>
#include <string>

#include <qshape/filters/qdesign/qfilter_design.hpp>
#include <qshape/solver/dense_kernels.hpp>

namespace qf = qshape::filters;

int main() {
  // One BLAS thread per call (QSHAPE_BLAS_THREADS overrides), as `qshape` sets it: then gamma
  // does not depend on the machine's core count and equals the command line's to the last bits.
  qshape::solver::set_blas_threads_from_environment();
  qf::QFilterSpec spec = qf::QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, 16);
  // Replaces the paper's defaults (-50 dB at DC and at fs/2), so they are listed again.
  spec.bounds = {qf::QPointBound{0.0, -50.0},     qf::QPointBound{13200.0, -50.0},
                 qf::QPointBound{3000.0, -60.0},  qf::QPointBound{11000.0, -50.0},
                 qf::QPointBound{12000.0, -50.0}, qf::QPointBound{12700.0, -50.0}};
  const qf::QFilterDesign design = qf::design_optimal_qfilter(spec);  // reduced form

  const qf::QFilterVerification& v = design.verification;
  std::printf("status: %s (%s)\n", std::string(qf::to_string(design.status)).c_str(),
              design.message.c_str());
  std::printf("gamma: %.17g\n", design.gamma);
  std::printf("||K||_inf: %.12g (relative error to gamma %.2g, %s)\n", v.hinf_k,
              v.hinf_k_relative_error, std::string(qf::to_string(v.hinf_k_check)).c_str());
  std::printf("||1 - z^-m Q||_inf: %.6g\n", v.hinf_sensitivity_factor);
  for (const qf::ConstraintCheck& c : v.constraints)
    std::printf("  |Q| at %7.0f Hz: %8.3f dB (limit %5.1f dB) %s\n", c.hz, c.achieved_db,
                c.limit_db, std::string(qf::to_string(c.outcome)).c_str());
  std::printf("causality residual %.2g (%s), LMI max eigenvalue %.2g (%s)\n", v.causality_residual,
              std::string(qf::to_string(v.causality_check)).c_str(), v.lmi_max_eigenvalue,
              std::string(qf::to_string(v.lmi_check)).c_str());
  std::printf("verification: %s\n", std::string(qf::to_string(v.overall())).c_str());
  return design.status == qf::QFilterStatus::optimal ? 0 : 1;
}
