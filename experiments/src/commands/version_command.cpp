#include <iostream>

#include "commands/commands.hpp"
#include "qshape/solver/dense_kernels.hpp"

namespace qshape::cli {

void register_version_command(CLI::App& app, CommandContext& context) {
  auto* cmd = app.add_subcommand("version", "Print the qshape version");
  cmd->callback([&context]() {
    const solver::BlasInfo blas = solver::blas_info();
    std::cout << "qshape 0.1.0\n"
              << "dense kernels: " << blas.name << " (" << blas.threads_per_call
              << " thread(s) per call"
              << (blas.concurrent_calls_safe ? "" : "; not safe for concurrent calls") << ")\n";
    context.exit_code = ExitCode::success;
  });
}

}  // namespace qshape::cli
