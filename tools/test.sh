#!/usr/bin/env bash
# The test command (also what CI runs): set up, build, run every test.
# DEXROT_CASES sizes the property suites (default 200 cases per property).
# Then, when clang++ is there, the fuzz smoke: every libFuzzer harness for
# DEXROT_FUZZ_SMOKE_SECONDS (default 5) on its committed corpus (tools/fuzz.sh).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
if command -v clang++ >/dev/null 2>&1; then
  tools/fuzz.sh smoke "${DEXROT_FUZZ_SMOKE_SECONDS:-5}"
else
  echo "test.sh: clang++ not found: skipping the fuzz smoke (tools/fuzz.sh smoke)"
fi
