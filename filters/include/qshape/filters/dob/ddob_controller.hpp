#pragma once
// The baseline controller with its DDOB(s) as one discrete controller in state space, for loops
// that are not built from transfer functions (e.g. the multirate loop of
// systems/multirate_simulation.hpp):
//
//   input   e = -y_m                          (the measured error; reference 0)
//   outputs u_i = C_i e - c_i,  i = 1, 2      (the plant commands, conventions of ddob.hpp)
//   c_i = Q_i [ z^-m_i P̂_i^-1 (y_m - P̂_j u_j) - z^-m_i u_i ]   for an active channel, else 0.
//
// Every block is realised on its own (observer canonical form of each transfer function: C_i,
// the copy of P̂_j, z^-m_i P̂_i^-1, z^-m_i and Q_i), so the states include the hidden modes of the
// copies of P̂_j run by the observers (see nominal_stability.hpp). Without an active channel the
// result is [C1; C2].
#include "qshape/filters/dob/ddob.hpp"
#include "qshape/filters/systems/state_space.hpp"

namespace qshape::filters {

// Throws std::invalid_argument naming the field for sample-time mismatches
// ("controller.c1.sample_time", ...) and "interconnection" for an ill-posed algebraic loop (it
// cannot occur with m_i >= 1 and strictly proper P̂_j).
StateSpace ddob_controller(const DisoController& controller, const Ddob& ddob);

}  // namespace qshape::filters
