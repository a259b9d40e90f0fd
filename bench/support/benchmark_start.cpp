#include "support/benchmark_start.hpp"

#include <benchmark/benchmark.h>

#include "support/allocator_context.hpp"
#include "support/blas_context.hpp"

namespace qshape::bench {

bool start_benchmarks(char* argv0, std::vector<std::string>& remaining) {
  std::vector<char*> args{argv0};
  for (std::string& s : remaining) args.push_back(s.data());
  int count = static_cast<int>(args.size());
  benchmark::Initialize(&count, args.data());
  tune_allocator_and_add_context();
  add_blas_context();
  return !benchmark::ReportUnrecognizedArguments(count, args.data());
}

}  // namespace qshape::bench
