#!/usr/bin/env bash
# The test command (also what CI runs): set up, build, run every test.
# DEXROT_CASES sizes the property suites (default 200 cases per property).
# Then, when clang++ is there, the fuzz smoke (tools/fuzz.sh smoke): a second
# build tree, build/fuzz (clang, address + undefined sanitizers; about 0.9 GB
# of disk and, on 2 cores, about 8 minutes with the runs), then every
# libFuzzer harness for DEXROT_FUZZ_SMOKE_SECONDS (default 5) on its committed
# corpus. DEXROT_FUZZ_SMOKE=off skips it; DEXROT_FUZZ_SMOKE="H1 H2" builds and
# runs only those harnesses (tools/fuzz.sh list), which shortens the build.
set -euo pipefail
cd "$(dirname "$0")/.."
DEXROT_SETUP_CALLER="tools/test.sh" tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
smoke=${DEXROT_FUZZ_SMOKE:-all}
if [ "$smoke" = off ] || [ "$smoke" = 0 ]; then
  echo "test.sh: DEXROT_FUZZ_SMOKE=$smoke: skipping the fuzz smoke (tools/fuzz.sh smoke)"
elif command -v clang++ >/dev/null 2>&1; then
  echo "test.sh: now the fuzz smoke: a second build (build/fuzz, clang with sanitizers: about 0.9 GB of disk," \
       "about 8 minutes on 2 cores), then each harness ${DEXROT_FUZZ_SMOKE_SECONDS:-5} s." \
       "DEXROT_FUZZ_SMOKE=off skips it; DEXROT_FUZZ_SMOKE=\"oracle_lines\" runs one harness."
  if [ "$smoke" = all ]; then
    tools/fuzz.sh smoke "${DEXROT_FUZZ_SMOKE_SECONDS:-5}"
  else
    # shellcheck disable=SC2086
    DEXROT_FUZZ_SMOKE_HARNESSES="$smoke" tools/fuzz.sh smoke "${DEXROT_FUZZ_SMOKE_SECONDS:-5}"
  fi
else
  echo "test.sh: clang++ not found: skipping the fuzz smoke (tools/fuzz.sh smoke)"
fi
