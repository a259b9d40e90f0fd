#pragma once
// The failure kinds of the case study, mapped to exit codes by `qshape run`:
// std::invalid_argument (bad input: config key, infeasible specification, unstable design) and
// CaseStudyNumericalError (a solver stopped on a numerical problem). CaseStudyInfeasibleError is
// the infeasible-specification kind of bad input, told apart by sweeps (status "infeasible").
#include <stdexcept>

namespace qshape::experiments {

class CaseStudyInfeasibleError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

class CaseStudyNumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace qshape::experiments
