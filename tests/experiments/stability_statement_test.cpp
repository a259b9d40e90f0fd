// The stability statement of the summaries: each branch from a report whose flags and pole counts
// are set by hand (the counts themselves come from analyze_nominal_stability, tested in
// tests/design/dob_stability_test.cpp).
#include <catch2/catch.hpp>

#include "case_study/stability_statement.hpp"

namespace qe = qshape::experiments;
using qshape::filters::NominalStabilityIssue;
using qshape::filters::NominalStabilityReport;
using qshape::filters::NominalStabilityVerdict;

TEST_CASE("stability statement: a loop with every pole inside the circle", "[stability_words]") {
  NominalStabilityReport r;
  r.verdict = NominalStabilityVerdict::stable;
  r.spectral_radius = 0.97;
  const qe::StabilityStatement s = qe::describe_stability(r, "VCM", "MA");
  CHECK(s.disturbance_maps == "stable");
  CHECK(s.implemented_loop == "stable");
  CHECK_THAT(s.explanation, Catch::Contains("every pole") && Catch::Contains("0.970000000"));
}

TEST_CASE("stability statement: only the marginal poles of a model copy are on the circle",
          "[stability_words]") {
  NominalStabilityReport r;
  r.verdict = NominalStabilityVerdict::unstable;
  r.flags.set(NominalStabilityIssue::model_mismatch);
  r.flags.set(NominalStabilityIssue::copy_of_model1_unstable);
  r.flags.set(NominalStabilityIssue::closed_loop_unstable);
  r.spectral_radius = 1.00000003;
  r.copy_poles_outside = 2;
  r.implemented_poles_outside = 2;
  const qe::StabilityStatement s = qe::describe_stability(r, "VCM", "MA");
  CHECK(s.disturbance_maps_stable);
  CHECK_FALSE(s.implemented_loop_stable);
  CHECK(s.disturbance_maps == "stable");
  CHECK(s.implemented_loop == "not stable");
  CHECK_THAT(s.explanation, Catch::StartsWith("2 pole(s)") &&
                                Catch::Contains("copy of P̂1 (VCM) run by the MA observer") &&
                                Catch::Contains("input disturbance at P1"));
}

TEST_CASE("stability statement: a pole beyond the copies' makes the maps from d and n unstable",
          "[stability_words]") {
  NominalStabilityReport r;
  r.verdict = NominalStabilityVerdict::unstable;
  r.flags.set(NominalStabilityIssue::copy_of_model1_unstable);
  r.flags.set(NominalStabilityIssue::closed_loop_unstable);
  r.messages = {"copy_of_model1_unstable: ...", "closed_loop_unstable: 3 pole(s) ..."};
  r.spectral_radius = 1.0000001;
  r.copy_poles_outside = 2;
  r.implemented_poles_outside = 3;  // one more than the copy has: not explained by it
  const qe::StabilityStatement s = qe::describe_stability(r, "VCM", "MA");
  CHECK(s.disturbance_maps == "not stable");
  CHECK(s.implemented_loop == "not stable");
  CHECK_THAT(s.explanation, Catch::StartsWith("3 pole(s)") &&
                                Catch::Contains("not only copy modes") &&
                                Catch::Contains("closed_loop_unstable"));
}

TEST_CASE("stability statement: an unstable Q is not excused by a copy", "[stability_words]") {
  NominalStabilityReport r;
  r.verdict = NominalStabilityVerdict::unstable;
  r.flags.set(NominalStabilityIssue::copy_of_model1_unstable);
  r.flags.set(NominalStabilityIssue::q2_unstable);
  r.spectral_radius = 1.0;
  r.copy_poles_outside = 2;
  r.implemented_poles_outside = 2;
  CHECK(qe::describe_stability(r, "VCM", "MA").disturbance_maps == "not stable");
}
