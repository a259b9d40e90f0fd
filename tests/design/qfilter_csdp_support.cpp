#include "qfilter_csdp_support.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <atomic>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <vector>

#include "qshape/solver/io/sdpa_format.hpp"
#include "skip.hpp"

namespace qshape::testing {
namespace {

std::filesystem::path fresh_directory() {
  static std::atomic<int> counter{0};
  const auto dir = std::filesystem::temp_directory_path() /
                   ("qshape_csdp_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
  std::filesystem::create_directories(dir);
  return dir;
}

std::string read_all(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

}  // namespace

std::optional<std::filesystem::path> find_csdp() {
  for (const char* p : {"/usr/bin/csdp", "/usr/local/bin/csdp"})
    if (std::filesystem::exists(p)) return std::filesystem::path(p);
  return std::nullopt;
}

bool require_csdp() {
  if (find_csdp()) return true;
  skip_check("csdp not installed (CSDP 6.2, Debian package coinor-csdp)");
  return false;
}

CsdpResult run_csdp(const solver::ConicProblem& problem) {
  CsdpResult out;
  const auto csdp = find_csdp();
  if (!csdp) return out;
  const auto dir = fresh_directory();
  const auto problem_file = dir / "problem.dat-s";
  const auto solution_file = dir / "problem.sol";
  const auto log_file = dir / "csdp.log";
  solver::io::write_sdpa_file(problem, problem_file);
  const std::string command = "cd '" + dir.string() + "' && OMP_NUM_THREADS=1 '" + csdp->string() +
                              "' problem.dat-s problem.sol > csdp.log 2>&1";
  const int status = std::system(command.c_str());
  out.return_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  out.log = read_all(log_file);
  // CSDP solves SDPA's primal min c'x s.t. sum F_i x_i - F_0 >= 0 as its dual; the first line of
  // the solution file is that x. Return code 2 ("dual infeasible" in CSDP's naming) is our
  // problem being infeasible; 0 is success, 3 partial success.
  if (out.return_code == 0 || out.return_code == 3) {
    std::ifstream sol(solution_file);
    std::string line;
    std::getline(sol, line);
    std::istringstream values(line);
    std::vector<double> x;
    double v;
    while (values >> v) x.push_back(v);
    if (static_cast<solver::Index>(x.size()) == problem.num_variables()) {
      out.x = Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
      out.outcome = CsdpOutcome::solved;
    }
  } else if (out.return_code == 2) {
    out.outcome = CsdpOutcome::infeasible;
  }
  std::filesystem::remove_all(dir);
  return out;
}

}  // namespace qshape::testing
