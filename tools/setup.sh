#!/usr/bin/env bash
# Installs every Debian package dexrot needs to build, test and fuzz.
# Idempotent: does nothing when all packages are already installed.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libgmp-dev libmpfr-dev          # exact rationals (mpq) and CGAL's interval support
  libboost-dev                    # Boost.Multiprecision: mpq_rational, cpp_rational
  libcgal-dev                     # kernel objects and exact predicates (hulls, circle tests)
  librapidcheck-dev libgtest-dev  # property suites
  nlohmann-json3-dev              # the oracle's JSON Lines
  libcli11-dev                    # the command line
  libbenchmark-dev                # benchmarks
  clang libclang-rt-14-dev        # libFuzzer and its sanitizer runtimes
  pybind11-dev python3-dev python3-pytest  # the Python module dexrot and its tests
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi
echo "setup: installing ${missing[*]}"
SUDO=""
[ "$(id -u)" -eq 0 ] || SUDO="sudo"
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
