// The command line of a qshape benchmark binary: its own options (CLI11) in front of Google
// Benchmark's, which pass through as extras; -h/--help prints both.
#pragma once

#include <iostream>
#include <optional>
#include <string>
#include <utility>

#include <benchmark/benchmark.h>
#include <CLI/CLI.hpp>

namespace qshape::bench {

class BenchCommandLine {
 public:
  explicit BenchCommandLine(std::string description) : app_(std::move(description)) {
    app_.allow_extras();  // --benchmark_* flags go to Google Benchmark
    app_.set_help_flag();
    app_.add_flag("-h,--help", help_, "Print this help and Google Benchmark's flags");
  }

  // Where the binary adds its options; app().remaining() is what goes to start_benchmarks().
  CLI::App& app() { return app_; }

  // Parses argv. An exit code when the program should stop here (CLI11's on a parse error, 0
  // after printing the help); nothing when it goes on.
  std::optional<int> parse(int argc, char** argv) {
    try {
      app_.parse(argc, argv);
    } catch (const CLI::ParseError& error) {
      return app_.exit(error);
    }
    if (!help_) return std::nullopt;
    std::cout << app_.help() << "\nGoogle Benchmark flags (all passed through):\n";
    benchmark::PrintDefaultHelp();
    return 0;
  }

 private:
  CLI::App app_;
  bool help_ = false;
};

}  // namespace qshape::bench
