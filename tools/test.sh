#!/usr/bin/env bash
# The test command (also what CI runs): set up, build, run every test.
# DEXROT_CASES sizes the property suites (default 200 cases per property).
set -euo pipefail
cd "$(dirname "$0")/.."
tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release
ctest --preset release
