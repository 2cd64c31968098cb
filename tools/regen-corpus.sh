#!/usr/bin/env bash
# tools/regen-corpus.sh - regenerate corpus/counterexamples deterministically.
#
#   tools/regen-corpus.sh            build (preset release), regenerate into a
#                                    temporary folder, then replace
#                                    corpus/counterexamples with it
#   tools/regen-corpus.sh --check    regenerate into a temporary folder and
#                                    compare with corpus/counterexamples byte
#                                    for byte; exit 1 (with the differences)
#                                    when they differ (ctest corpus_regeneration_clean)
#   --no-build                       use the binaries as they are
#   --dexrot PATH, --float-foil PATH the binaries to run (default build/release/...;
#                                    implies --no-build)
#
# What it runs (fixed seeds, so the same files byte for byte):
#   dexrot verify --write-corpus DIR  seed 1, 2000 cases per reading (verify's
#                                     defaults; DEXROT_CASES is ignored here):
#                                     the shrunk counterexample of every failing reading
#   float_foil --out DIR              seed 1, 4000 cases per decision kind:
#                                     corpus/counterexamples/float.* (fuzz/float_foil.cpp)
# The whole folder is rewritten, so an entry of a reading that no longer fails
# disappears. After a regeneration, `git diff --stat corpus` shows what changed.
set -euo pipefail
ROOT=$(cd "$(dirname "$0")/.." && pwd)
check=0 build=1 dexrot="" foil=""
while [ $# -gt 0 ]; do
  case "$1" in
    --check) check=1 ;;
    --no-build) build=0 ;;
    --dexrot) dexrot=$2; build=0; shift ;;
    --float-foil) foil=$2; build=0; shift ;;
    *) echo "usage: tools/regen-corpus.sh [--check] [--no-build] [--dexrot PATH] [--float-foil PATH]" >&2; exit 2 ;;
  esac
  shift
done
dexrot=${dexrot:-$ROOT/build/release/tools/dexrot}
foil=${foil:-$ROOT/build/release/fuzz/float_foil}
if [ "$build" = 1 ]; then
  (cd "$ROOT" && tools/setup.sh >/dev/null && cmake --preset release >/dev/null &&
   cmake --build --preset release --target dexrot float_foil)
fi
for b in "$dexrot" "$foil"; do
  [ -x "$b" ] || { echo "regen-corpus: $b is missing (build the release preset)" >&2; exit 2; }
done

tmp=$(mktemp -d)
trap 'rm -rf "$tmp"' EXIT
out=$tmp/counterexamples
start=$(date +%s)
env -u DEXROT_CASES "$dexrot" verify --write-corpus "$out" --report '' --quiet >"$tmp/verify.md"
"$foil" --out "$out" --quiet >"$tmp/float.md"
echo "regen-corpus: regenerated $(find "$out" -name '*.json' | wc -l) entries in $(( $(date +%s) - start )) s"

committed=$ROOT/corpus/counterexamples
if [ "$check" = 1 ]; then
  if diff -r "$committed" "$out" >"$tmp/diff.txt" 2>&1; then
    echo "regen-corpus: corpus/counterexamples is exactly what regeneration writes"
    exit 0
  fi
  echo "regen-corpus: corpus/counterexamples differs from a fresh regeneration" >&2
  echo "(run tools/regen-corpus.sh and commit the result; or find what made it non-deterministic):" >&2
  diff -rq "$committed" "$out" | sed "s|$tmp/||g" >&2 || true
  head -80 "$tmp/diff.txt" | sed "s|$tmp/||g" >&2
  exit 1
fi
rm -rf "$committed"
mkdir -p "$(dirname "$committed")"
cp -r "$out" "$committed"
cat "$tmp/float.md"
echo "regen-corpus: wrote corpus/counterexamples; see: git status --short corpus"
