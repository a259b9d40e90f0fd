// The built `qshape` binary on bad files of each kind a user writes: a run config (`qshape run`),
// the hz,db bounds of `qshape qfilter --constraints` and an FRF CSV (`qshape fit`). Each must
// exit with code 2 (bad input, src/main.cpp) and name the file and the line on stderr.
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <string>
#include <vector>

#include <catch2/catch.hpp>

namespace {

struct Run {
  int exit_code = -1;
  std::string err;
};

std::filesystem::path scratch_dir() {
  const auto dir = std::filesystem::temp_directory_path() /
                   ("qshape-bad-input-cli-" + std::to_string(::getpid()));
  std::filesystem::create_directories(dir);
  return dir;
}

// Writes `text` to DIR/NAME and runs `qshape ARGS...` with FILE in place of "{}".
Run run_on_file(const std::string& name, const std::string& text, const std::string& args) {
  const auto dir = scratch_dir();
  const auto file = dir / name;
  std::ofstream(file, std::ios::binary) << text;
  std::string command = args;
  command.replace(command.find("{}"), 2, file.string());
  const auto err = dir / (name + ".err");
  const int status = std::system(
      (std::string(QSHAPE_CLI_PATH) + " " + command + " > /dev/null 2> " + err.string()).c_str());
  std::ifstream in(err);
  return {WIFEXITED(status) ? WEXITSTATUS(status) : -1,
          std::string(std::istreambuf_iterator<char>(in), {})};
}

struct BadFile {
  std::string text;
  int line;  // the line stderr must name
};

void check_all(const std::string& name, const std::vector<BadFile>& files,
               const std::string& args) {
  const std::string path = (scratch_dir() / name).string();
  for (const BadFile& f : files) {
    const Run run = run_on_file(name, f.text, args);
    INFO("file:\n" << f.text << "stderr: " << run.err);
    CHECK(run.exit_code == 2);
    CHECK_THAT(run.err, Catch::Contains(path + ":" + std::to_string(f.line) + ": "));
  }
}

}  // namespace

TEST_CASE("qshape run: a bad config exits 2 naming FILE:LINE", "[cli][config]") {
  const auto out = (scratch_dir() / "run-out").string();
  check_all("bad-run.toml",
            {
                {"[q1]\ncenter_hz = = 3\n", 2},                     // syntax
                {"[plant]\nsample_rate_hz = nan\n", 2},             // NaN
                {"\n\n[q2]\nn_k = 1e3\n", 4},                       // wrong type
                {"[figure6]\nvcm_centers_hz = [100, 20000]\n", 2},  // list element
                {"[plant]\nmodel = \"ieej_benchmark\"\nsample_rate_hz = 5990\n[q1]\n"
                 "center_hz = 1000\n[q2]\ncenter_hz = 2000\nbandwidth_hz = 500\n",
                 3},  // an [ieej] default beyond Nyquist
            },
            "run {} --out " + out);
}

TEST_CASE("qshape qfilter --constraints: a bad bound file exits 2 naming FILE:LINE",
          "[cli][qfilter]") {
  check_all("bad-bounds.csv",
            {
                {"hz,db\n0,-50\n1000,inf\n", 3},
                {"hz,db\n0,-50,3\n", 2},
                {"# bounds\n\n0,minus fifty\n", 3},
                {"hz,db\n0,-50\n20000,-40\n", 3},  // above Nyquist (13.2 kHz)
            },
            "qfilter --fs 26400 --f0 1000 --bw 400 --m 2 --nk 8 --constraints {}");
}

TEST_CASE("qshape fit: a bad FRF file exits 2 naming FILE:LINE", "[cli][fit]") {
  check_all("bad-frf.csv",
            {
                {"freq,re,im\n10,1,0\n", 1},
                {"hz,re,im\n10,1,0\n20,nan,0\n", 3},
                {"hz,mag_db,phase_deg\n10,0,0\n20,7000,0\n", 3},
                {"hz,re,im\n10,1,0\n5,1,0\n", 3},
                {"hz,re,im\n10,1,0\n600,1,0\n", 3},  // above Nyquist (500 Hz)
            },
            "fit {} --fs 1000 --order 2/2 --delay 1");
}

TEST_CASE("qshape solve: a problem over --memory-limit-mib exits 2 with the estimate",
          "[cli][solve][memory]") {
  // min y s.t. y I - I >= 0 in one PSD block of order 30 (optimum 1). Its svec size is 465, so
  // the sparse KKT matrix holds a dense 465^2 block (about 8 MB at 38 bytes an entry); the
  // Schur route needs a few hundred KB.
  std::string file = "1\n1\n30\n1.0\n";
  for (int i = 1; i <= 30; ++i) {
    file += "0 1 " + std::to_string(i) + " " + std::to_string(i) + " 1.0\n";
    file += "1 1 " + std::to_string(i) + " " + std::to_string(i) + " 1.0\n";
  }
  const Run refused =
      run_on_file("identity30.dat-s", file, "solve --backend sparse-ldl --memory-limit-mib 4 {}");
  INFO("stderr: " << refused.err);
  CHECK(refused.exit_code == 2);
  CHECK_THAT(refused.err, Catch::Contains("sparse_ldl backend"));
  CHECK_THAT(refused.err, Catch::Contains("more than the memory limit of 4 MiB"));
  CHECK_THAT(refused.err, Catch::Contains("the schur backend"));
  // The automatic choice (the Schur backend for an SDPA-form problem) fits the same limit.
  const Run accepted = run_on_file("identity30.dat-s", file, "solve --memory-limit-mib 4 {}");
  INFO("stderr: " << accepted.err);
  CHECK(accepted.exit_code == 0);
}
