// qshape: command line for optimal Q-filter / DDOB design and the conic solver.
#include <exception>
#include <iostream>
#include <new>
#include <stdexcept>

#include <CLI/CLI.hpp>

#include "commands/commands.hpp"
#include "qshape/solver/allocator.hpp"
#include "qshape/solver/dense_kernels.hpp"

int main(int argc, char** argv) {
  using qshape::cli::ExitCode;
  // Sweeps and case studies solve problem after problem: freed matrices are kept for reuse
  // instead of being faulted in again (allocator.hpp). Unsupported allocators are left alone.
  qshape::solver::tune_allocator_for_repeated_solves();
  // One BLAS thread per call (QSHAPE_BLAS_THREADS overrides): results that do not depend on the
  // machine's core count (dense_kernels.hpp).
  qshape::solver::set_blas_threads_from_environment();
  CLI::App app{"qshape: optimal Q-filter and disturbance-observer design"};
  app.require_subcommand(1);
  qshape::cli::CommandContext context;
  qshape::cli::register_version_command(app, context);
  qshape::cli::register_solve_command(app, context);
  qshape::cli::register_sweep_command(app, context);
  qshape::cli::register_qfilter_command(app, context);
  qshape::cli::register_run_command(app, context);
  qshape::cli::register_fit_command(app, context);
  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int rc = app.exit(e);
    return rc == 0 ? 0 : qshape::cli::to_int(ExitCode::bad_input);
  } catch (const std::invalid_argument& e) {
    std::cerr << "qshape: error: " << e.what() << "\n";
    return qshape::cli::to_int(ExitCode::bad_input);
  } catch (const std::bad_alloc&) {
    std::cerr << "qshape: error: out of memory: the problem is too large for this machine\n";
    return qshape::cli::to_int(ExitCode::failure);
  } catch (const std::exception& e) {
    std::cerr << "qshape: internal error: " << e.what() << "\n";
    return qshape::cli::to_int(ExitCode::failure);
  }
  return qshape::cli::to_int(context.exit_code);
}
