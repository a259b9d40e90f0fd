#!/usr/bin/env bash
# Installs the Debian packages qshape needs, or prints the exact apt-get line when not root.
# Usage: scripts/install-deps.sh [build|test]
set -euo pipefail
profile="${1:-build}"
packages=(build-essential cmake pkg-config libeigen3-dev libsuitesparse-dev libceres-dev catch2
  libbenchmark-dev libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libfftw3-dev
  libopenblas-pthread-dev liblapacke-dev gnuplot-nox pybind11-dev python3-dev python3-numpy)
if [[ "$profile" == "test" ]]; then
  # Independent references and tools the tests call when present (they skip otherwise).
  packages+=(python3-scipy python3-pytest coinor-csdp sdpa parallel clang libfuzzer-14-dev doxygen)
fi
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
[[ ${#missing[@]} -eq 0 ]] && exit 0
if [[ $(id -u) -eq 0 ]]; then
  echo "qshape: installing ${missing[*]}" >&2
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -qq
  apt-get install -y -qq --no-install-recommends "${missing[@]}" >&2
else
  echo "qshape: missing Debian packages; run:" >&2
  echo "  sudo apt-get install -y ${missing[*]}" >&2
  exit 1
fi
