#pragma once
// Test support: `qshape qfilter <args>` driven in-process through its CLI11 registration, with the
// error handling of src/main.cpp (CLI11 parse errors and std::invalid_argument -> exit code 2),
// stdout and stderr captured.
#include <unistd.h>

#include <atomic>
#include <filesystem>
#include <iostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "commands/commands.hpp"

namespace qshape::testing {

struct CliRun {
  int exit_code = -1;
  std::string out;
  std::string err;
};

// Captures std::cout / std::cerr for the lifetime of the object.
class CaptureStreams {
 public:
  CaptureStreams()
      : old_out_(std::cout.rdbuf(out_.rdbuf())), old_err_(std::cerr.rdbuf(err_.rdbuf())) {}
  ~CaptureStreams() {
    std::cout.rdbuf(old_out_);
    std::cerr.rdbuf(old_err_);
  }
  CaptureStreams(const CaptureStreams&) = delete;
  CaptureStreams& operator=(const CaptureStreams&) = delete;
  std::ostringstream& out() { return out_; }
  std::ostringstream& err() { return err_; }

 private:
  std::ostringstream out_, err_;
  std::streambuf* old_out_;
  std::streambuf* old_err_;
};

// `qshape qfilter <args>` as src/main.cpp runs it.
inline CliRun run_qfilter(const std::vector<std::string>& args) {
  using qshape::cli::ExitCode;
  CLI::App app{"qshape"};
  app.require_subcommand(1);
  qshape::cli::CommandContext context;
  qshape::cli::register_qfilter_command(app, context);
  std::vector<std::string> storage = {"qshape", "qfilter"};
  storage.insert(storage.end(), args.begin(), args.end());
  std::vector<char*> argv;
  for (std::string& s : storage) argv.push_back(s.data());
  CliRun run;
  {
    CaptureStreams capture;
    try {
      app.parse(static_cast<int>(argv.size()), argv.data());
      run.exit_code = qshape::cli::to_int(context.exit_code);
    } catch (const CLI::ParseError& e) {
      const int rc = app.exit(e, capture.out(), capture.err());
      run.exit_code = rc == 0 ? 0 : qshape::cli::to_int(ExitCode::bad_input);
    } catch (const std::invalid_argument& e) {
      capture.err() << "qshape: error: " << e.what() << "\n";
      run.exit_code = qshape::cli::to_int(ExitCode::bad_input);
    }
    run.out = capture.out().str();
    run.err = capture.err().str();
  }
  return run;
}

// A fresh path in the temporary directory: PREFIX, the process id, a counter and NAME.
inline std::filesystem::path qfilter_temp_file(const std::string& prefix, const std::string& name) {
  static std::atomic<int> counter{0};
  return std::filesystem::temp_directory_path() /
         (prefix + std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" + name);
}

}  // namespace qshape::testing
