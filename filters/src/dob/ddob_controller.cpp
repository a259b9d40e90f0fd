#include "qshape/filters/dob/ddob_controller.hpp"

#include <string>

#include "block_diagram.hpp"
#include "qshape/filters/dob/closed_loop.hpp"

namespace qshape::filters {

StateSpace ddob_controller(const DisoController& controller, const Ddob& ddob) {
  using detail::block_output;
  using detail::exogenous;
  using detail::Signal;
  const double ts = ddob.sample_time();
  require_same_sample_time(controller.c1.sample_time(), ts, "controller.c1.sample_time");
  require_same_sample_time(controller.c2.sample_time(), ts, "controller.c2.sample_time");
  detail::BlockDiagram diagram(ts, 1);  // exogenous input 0: e
  const int c1 = diagram.add_block("C1", controller.c1);
  const int c2 = diagram.add_block("C2", controller.c2);
  diagram.connect_input(c1, exogenous(0));
  diagram.connect_input(c2, exogenous(0));
  // Q_i of each active channel (filled below); u_i = C_i e - c_i.
  int q[2] = {-1, -1};
  for (int i = 1; i <= 2; ++i) {
    if (ddob.is_active(i)) q[i - 1] = diagram.add_block(i == 1 ? "Q1" : "Q2", ddob.q_filter(i));
  }
  auto command = [&](int i) {
    const Signal u = block_output(i == 1 ? c1 : c2);
    return q[i - 1] < 0 ? u : u - block_output(q[i - 1]);
  };
  for (int i = 1; i <= 2; ++i) {
    if (q[i - 1] < 0) continue;
    const int j = 3 - i;
    const std::string n = std::to_string(i);
    // The observer's copy of P̂_j, driven by u_j.
    const int copy = diagram.add_block("P_hat" + std::to_string(j) + "_copy_in_observer" + n,
                                       ddob.nominal_model(j));
    diagram.connect_input(copy, command(j));
    // z^-m_i P̂_i^-1 (y_m - P̂_j u_j), y_m = -e.
    const int inverse = diagram.add_block("inverse" + n, ddob_delayed_inverse(ddob, i));
    diagram.connect_input(inverse, exogenous(0, -1.0) - block_output(copy));
    // z^-m_i u_i.
    const int delay = diagram.add_block("delay" + n, TransferFunction::delay(ddob.delay(i), ts));
    diagram.connect_input(delay, command(i));
    diagram.connect_input(q[i - 1], block_output(inverse) - block_output(delay));
  }
  diagram.add_output(command(1));
  diagram.add_output(command(2));
  return diagram.build().system;
}

}  // namespace qshape::filters
