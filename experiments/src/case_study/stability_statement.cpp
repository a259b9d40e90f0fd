#include "case_study/stability_statement.hpp"

#include <fmt/format.h>

#include "case_study/loop_analysis_step.hpp"

namespace qshape::experiments {

StabilityStatement describe_stability(const filters::NominalStabilityReport& report,
                                      const std::string& channel1_name,
                                      const std::string& channel2_name) {
  using filters::NominalStabilityIssue;
  StabilityStatement s;
  s.disturbance_maps_stable = maps_from_disturbance_stable(report);
  s.implemented_loop_stable = report.implemented_poles_outside == 0;
  s.disturbance_maps = s.disturbance_maps_stable ? "stable" : "not stable";
  s.implemented_loop = s.implemented_loop_stable ? "stable" : "not stable";
  const int outside = report.implemented_poles_outside;
  if (s.implemented_loop_stable) {
    s.explanation = fmt::format(
        "every pole of the implemented loop is inside the unit circle (spectral radius {:.9f})",
        report.spectral_radius);
    return s;
  }
  if (s.disturbance_maps_stable) {
    // The observer of channel i subtracts P̂_j u_j, so it runs a copy of P̂_j (j = 3 - i).
    const bool copy1 = report.flags.has(NominalStabilityIssue::copy_of_model1_unstable);
    const bool copy2 = report.flags.has(NominalStabilityIssue::copy_of_model2_unstable);
    std::string copies;
    if (copy1)
      copies =
          fmt::format("the copy of P̂1 ({}) run by the {} observer", channel1_name, channel2_name);
    if (copy1 && copy2) copies += " and ";
    if (copy2)
      copies +=
          fmt::format("the copy of P̂2 ({}) run by the {} observer", channel2_name, channel1_name);
    const std::string excited_by = copy1 && copy2 ? "at P1 or P2" : (copy1 ? "at P1" : "at P2");
    s.explanation = fmt::format(
        "{} pole(s) with |z| >= 1 (largest {:.9f}), all of them modes of {}: d and n cannot "
        "excite them, since the copy and the plant see the same input; an input disturbance {} "
        "would",
        outside, report.spectral_radius, copies, excited_by);
    return s;
  }
  std::string causes;
  for (const std::string& m : report.messages) causes += (causes.empty() ? "" : "; ") + m;
  s.explanation = fmt::format("{} pole(s) with |z| >= 1 (largest {:.9f}), not only copy modes: {}",
                              outside, report.spectral_radius, causes);
  return s;
}

}  // namespace qshape::experiments
