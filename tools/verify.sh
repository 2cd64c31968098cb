#!/usr/bin/env bash
# The main job: set up, build, verify every claim and print the table.
# Extra arguments go to `dexrot verify` (e.g. --cases 5000, --seed 7, -j 4, --shard 2/8).
set -euo pipefail
cd "$(dirname "$0")/.."
DEXROT_SETUP_CALLER="tools/verify.sh${*:+ $*}" tools/setup.sh
cmake --preset release >/dev/null
cmake --build --preset release --target dexrot
exec build/release/tools/dexrot verify "$@"
