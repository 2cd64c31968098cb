#!/usr/bin/env bash
# tools/check_layers.sh [ROOT] - fails when an #include runs up the layer stack
# (ARCHITECTURE.md), or when floating point appears in the exact core:
#
#   core/include/dexrot/   core    the exact library: nothing above it, no JSON, no CGAL
#   tools/io/              io      JSON and the oracle: the core only
#   tools/claims/          claims  generators, claim checks, the registry: core and io
#   tools/dexrot/ ...      CLI     and the other consumers (python, fuzz, properties, bench)
#
# Every file of a layer's folder is checked (sources, headers and the tests
# beside them). Run by the build (target `layers`, part of ALL) and by ctest
# (layers_clean); ctest layers_check_catches runs it on a tree with one
# upward include of each kind and expects each to be reported.
set -uo pipefail
root=${1:-$(dirname "$0")/..}
cd "$root" || exit 2
status=0
cli_headers='(cli|draw|verify|harness|fdp_source|props)\.hpp"|draw/'
check() {  # check DIR REGEX WHY
  [ -d "$1" ] || return 0
  local hits
  hits=$(grep -rnE --include='*.hpp' --include='*.cpp' --include='*.h' \
           "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($2)" "$1" || true)
  if [ -n "$hits" ]; then
    echo "layers: $1 must not include $3:"
    echo "$hits"
    status=1
  fi
}
check core/include "dexrot/(io|claims)/|nlohmann/|CGAL/|rapidcheck|gtest/|gmock/|CLI/|benchmark/|pybind11/" \
  "the io or claims layers, JSON, CGAL, test frameworks or the CLI (the core is the bottom layer)"
check tools/io "dexrot/claims/|rapidcheck|CLI/|pybind11/|$cli_headers" \
  "the claims layer or the CLI (io sits on the core only)"
check tools/claims "CLI/|pybind11/|$cli_headers" \
  "the CLI, the fuzz harnesses or the property suites (claims sit on core and io)"
# No floating point in the exact core (SPEC 1), sources and tests. Exempt by name:
#   interval_filter.hpp       decides orientation signs and surd signs/comparisons (mpq) in
#                             interval arithmetic with outward steps and falls back to exact
#                             whenever the interval contains 0 (core/tests/surd_filter_test
#                             compares every surd answer with the unfiltered cpp_rational one)
#                             (its outward steps on doubles are tested in fuzz/float_orientation_test).
fp=$(grep -rnwE "float|double|long double" core --include=*.hpp --include=*.cpp |
       grep -v "^core/include/dexrot/interval_filter.hpp:" |
       grep -vE "^[^:]+:[0-9]+:\s*//" |
       grep -vE "//.*\b(float|double)\b" || true)
if [ -n "$fp" ]; then echo "layers: floating point in core/:"; echo "$fp"; status=1; fi
[ $status -eq 0 ] && echo "layers: clean (core <- io <- claims <- CLI)"
exit $status
