// A user program that links only qshape::filters and designs an optimal Q filter, which runs the
// conic engine of libqshape_solver: it must load both libraries without LD_LIBRARY_PATH.
#include <cstdio>

#include <qshape/filters.hpp>

int main() {
  namespace qf = qshape::filters;
  // The paper's VCM notch (fs 26.4 kHz, 1 kHz, 400 Hz wide, m 2) with a short FIR K.
  const qf::QFilterSpec spec = qf::QFilterSpec::paper_notch_bandwidth(26400.0, 1000.0, 400.0, 2, 8);
  const qf::QFilterDesign design = qf::design_optimal_qfilter(spec);
  std::printf("filters-only consumer: status %s, gamma %.9g, verification %s\n",
              std::string(qf::to_string(design.status)).c_str(), design.gamma,
              std::string(qf::to_string(design.verification.overall())).c_str());
  const bool ok = design.status == qf::QFilterStatus::optimal &&
                  design.verification.overall() == qf::CheckOutcome::passed;
  return ok ? 0 : 1;
}
