#!/usr/bin/env bash
# Builds qshape and runs the whole test suite.  Usage: scripts/run-tests.sh [preset]
# Presets (CMakePresets.json): release (default), debug, asan-ubsan.
# After ctest it prints how many checks were skipped and why (tests/support/skip.hpp); with
# CI=true a check that cannot run fails instead.
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/install-deps.sh test
jobs="$(nproc)"
scripts/configure.sh "$preset"
export CCACHE_BASEDIR="$PWD" CCACHE_NOHASHDIR=1
# Precompiled headers (cmake/QshapePrecompiledHeaders.cmake) are cacheable only with these.
export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
cmake --build --preset "$preset" -j "$jobs"
skip_log="build/$preset/skipped_checks.log"
: > "$skip_log"
status=0
ctest --preset "$preset" -j "$jobs" || status=$?
scripts/skip-summary.sh "$skip_log"
exit "$status"
