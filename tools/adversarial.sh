#!/usr/bin/env bash
# tools/adversarial.sh - issue 11's reproducers and the worst known query of
# each op, with their bounds (ctest label `adversarial`): a lost bound shows at
# once. Builds the release preset's targets first unless --no-build.
#   tools/adversarial.sh [--no-build] [BUILD_DIR]     (default build/release)
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
build=1
if [ "${1:-}" = --no-build ]; then build=0; shift; fi
DIR=${1:-$ROOT/build/release}
if [ $build -eq 1 ]; then
  cmake --build "$DIR" --target adversarial_test dexrot -j2
fi
exec ctest --test-dir "$DIR" -L adversarial --output-on-failure -j2
