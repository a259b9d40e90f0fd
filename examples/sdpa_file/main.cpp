// Solves an SDPA file (.dat-s sparse, .dat dense) with a chosen KKT backend and options:
//     sdpa_file FILE [--backend automatic|dense|sparse_ldl|schur] [--maximize] [--tol T]
//               [--max-iterations N] [--verbose]
// --maximize reads the file as "maximise c'x s.t. F(x) >= 0"; the objective is printed in the
// file's own convention.
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <map>
#include <stdexcept>
#include <string>

#include <qshape/solver/io/sdpa_format.hpp>
#include <qshape/solver/solve.hpp>

namespace qs = qshape::solver;

int main(int argc, char** argv) try {
  const std::map<std::string, qs::BackendKind> backends = {
      {"automatic", qs::BackendKind::automatic},
      {"dense", qs::BackendKind::dense},
      {"sparse_ldl", qs::BackendKind::sparse_ldl},
      {"schur", qs::BackendKind::schur}};
  const auto number = [](const std::string& flag, const char* text) {
    char* end = nullptr;
    const double value = std::strtod(text, &end);
    if (end == text || *end != '\0')
      throw std::invalid_argument(flag + ": expected a number, got '" + text + "'");
    return value;
  };
  std::string path;
  qs::io::SdpaReadOptions read;
  qs::Options options;  // defaults of settings.hpp
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    const bool has_value = i + 1 < argc;
    if (arg == "--backend" && has_value && backends.count(argv[i + 1])) {
      options.backend = backends.at(argv[++i]);
    } else if (arg == "--maximize") {
      read.sense = qs::io::ObjectiveSense::maximize;
    } else if (arg == "--tol" && has_value) {
      const double tol = number(arg, argv[++i]);
      options.tolerances.gap_abs = options.tolerances.gap_rel = tol;
      options.tolerances.feasibility = tol;
    } else if (arg == "--max-iterations" && has_value) {
      options.max_iterations = static_cast<int>(number(arg, argv[++i]));
    } else if (arg == "--verbose") {
      options.verbosity = 1;  // one line per iteration on stderr
    } else if (path.empty() && arg.rfind("--", 0) != 0) {
      path = arg;
    } else {
      std::fprintf(stderr, "sdpa_file: bad argument '%s'\n", arg.c_str());
      return 2;
    }
  }
  if (path.empty()) {
    std::fprintf(stderr, "usage: sdpa_file FILE [--backend B] [--maximize] [--tol T] ...\n");
    return 2;
  }
  const qs::io::ProblemFile file = qs::io::read_sdpa_file(path, read);  // .dat-s or .dat
  const qs::SolveResult result = qs::solve(file.problem, options);      // validates the options
  std::printf("%s\n", result.brief_report().c_str());
  std::printf("status: %s\n", std::string(qs::to_string(result.status)).c_str());
  std::printf("objective: %.12g\n",
              qs::io::objective_in_file_convention(file, result.objective_primal));
  return qs::is_solved(result.status) ? 0 : 1;
} catch (const std::exception& e) {  // bad file or options: the message names the line or field
  std::fprintf(stderr, "sdpa_file: %s\n", e.what());
  return 2;
}
