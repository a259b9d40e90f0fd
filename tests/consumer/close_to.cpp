// close_to VALUE REFERENCE REL_TOL: exit 0 when |VALUE - REFERENCE| <= REL_TOL |REFERENCE|, 1
// when not, 2 for arguments that are not finite numbers. CMake scripts have no floating-point
// arithmetic, so the examples test (run_examples.cmake) compares numbers with this.
#include <cmath>
#include <cstdio>
#include <cstdlib>

namespace {

bool parse(const char* text, double& value) {
  char* end = nullptr;
  value = std::strtod(text, &end);
  return end != text && *end == '\0' && std::isfinite(value);
}

}  // namespace

int main(int argc, char** argv) {
  double value = 0.0, reference = 0.0, tolerance = 0.0;
  if (argc != 4 || !parse(argv[1], value) || !parse(argv[2], reference) ||
      !parse(argv[3], tolerance)) {
    std::fprintf(stderr, "usage: close_to VALUE REFERENCE REL_TOL (finite numbers)\n");
    return 2;
  }
  const double difference = std::abs(value - reference) / std::abs(reference);
  std::printf("%.17g vs %.17g: relative difference %.3g (tolerance %.3g)\n", value, reference,
              difference, tolerance);
  return difference <= tolerance ? 0 : 1;
}
