#!/usr/bin/env bash
# tools/check_layers.sh - fails when an #include runs up the layer stack
# (ARCHITECTURE.md):  core <- io <- support (claims, generators) <- CLI, fuzz.
#   core/include/dexrot/      the exact library: no JSON, no CGAL, nothing above it
#   tools/io/                 JSON and the oracle: the core only
#   properties/support/       claims and generators: core and io, never the CLI
# Run by ctest (layers_clean).
set -euo pipefail
cd "$(dirname "$0")/.."
status=0
check() {  # check DIR REGEX WHY
  local hits
  hits=$(grep -rnE "^[[:space:]]*#[[:space:]]*include[[:space:]]*[<\"]($2)" "$1" || true)
  if [ -n "$hits" ]; then
    echo "layers: $1 must not include $3:"
    echo "$hits"
    status=1
  fi
}
check core/include "dexrot/(io|support|proofs|fuzz)/|nlohmann/|CGAL/|rapidcheck|gtest/|CLI/" "the io, support or tool layers, JSON, CGAL or test frameworks"
check tools/io/include "dexrot/support/|rapidcheck|CLI/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check tools/io/json_io.cpp "dexrot/support/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check tools/io/oracle.cpp "dexrot/support/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check tools/io/ops_blocking.cpp "dexrot/support/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check tools/io/ops_gait.cpp "dexrot/support/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check tools/io/ops_robust.cpp "dexrot/support/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check tools/io/ops_containing.cpp "dexrot/support/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check tools/io/budget.cpp "dexrot/support/|\"(draw|verify)\\.hpp" "the claims or the CLI"
check properties/support "\"(draw|verify)\\.hpp|CLI/" "the CLI"
# No floating point in the exact core (SPEC 1). The one exemption,
# interval_filter.hpp, decides orientation signs in interval arithmetic with
# directed rounding and falls back to exact whenever the interval contains 0.
fp=$(grep -rnwE "float|double|long double" core/include --include=*.hpp | grep -v "^core/include/dexrot/interval_filter.hpp:" | grep -vE "^[^:]+:[0-9]+:\s*//" | grep -vE "//.*\b(float|double)\b" || true)
if [ -n "$fp" ]; then echo "layers: floating point in core/:"; echo "$fp"; status=1; fi
[ $status -eq 0 ] && echo "layers: clean (core <- io <- support <- CLI)"
exit $status
