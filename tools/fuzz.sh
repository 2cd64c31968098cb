#!/usr/bin/env bash
# tools/fuzz.sh - the libFuzzer harnesses of fuzz/ in one command each
# (fuzz/README.md). Builds with the `fuzz` preset (clang, address + undefined
# sanitizers) into build/fuzz; working corpora and crashes stay under
# build/fuzz (not committed); the small committed seed corpora are
# corpus/fuzz/<harness>/.
#
#   tools/fuzz.sh build                      build every harness (target dexrot_fuzzers)
#   tools/fuzz.sh list                       the harnesses
#   tools/fuzz.sh run H [SECONDS] [JOBS]     fuzz H for SECONDS (default 60) with JOBS
#                                            parallel workers (default 1; -fork=JOBS),
#                                            starting from corpus/fuzz/H and the work corpus
#   tools/fuzz.sh run-all [SECONDS] [PAR]    run every harness, PAR at a time (default 2)
#   tools/fuzz.sh merge H                    merge the work corpus into corpus/fuzz/H: only
#                                            inputs that add edge coverage (-merge=1
#                                            -use_counters=0), at most max_len bytes each
#                                            (fuzz/H.options), named by SHA-1 of content
#   tools/fuzz.sh minimize H CRASH           minimize a crashing input (writes CRASH.min)
#   tools/fuzz.sh reproduce H INPUT...       run H once on inputs (prints the finding)
#   tools/fuzz.sh seed oracle_lines          write generator queries into the work corpus
#                                            (then run and merge)
#   tools/fuzz.sh smoke [SECONDS]            build, then run every harness SECONDS (default 5)
#                                            on a copy of its committed corpus; fails on any
#                                            crash, hang, leak or sanitizer report (CI);
#                                            DEXROT_FUZZ_SMOKE_HARNESSES="H1 H2" builds and
#                                            runs only those
#   tools/fuzz.sh stats                      exec/s and coverage of the last runs (logs)
#
# Extra libFuzzer flags: DEXROT_FUZZ_FLAGS="-only_ascii=1 ...". Another build
# directory: DEXROT_FUZZ_BUILD=build/other (configured by the caller), or
# DEXROT_FUZZ_BUILD=build/fuzz-volume (preset fuzz-volume: -O2 and the
# undefined-behaviour sanitizer only, for long runs: ASan's allocator made the
# claims harnesses 9x slower; replay its corpus in build/fuzz afterwards,
# `tools/fuzz.sh reproduce H build/fuzz-volume/work/H/*`, fuzz/README.md), or
# DEXROT_FUZZ_BUILD=build/fuzz-fast (preset fuzz-fast: -O2, no sanitizer and
# no comparison tracing, about 1.6x the executions of fuzz-volume on
# claims_robust; its findings are the harnesses' own checks, so replay its
# corpus under the sanitizers too).
set -euo pipefail
cd "$(dirname "$0")/.."
ROOT=$PWD
BUILD=$(realpath -m "${DEXROT_FUZZ_BUILD:-build/fuzz}")
WORK=$BUILD/work
CRASHES=$BUILD/crashes
LOGS=$BUILD/logs
export ASAN_OPTIONS=${ASAN_OPTIONS:-detect_leaks=1:abort_on_error=1:symbolize=1}
export UBSAN_OPTIONS=${UBSAN_OPTIONS:-print_stacktrace=1:halt_on_error=1}

die() { echo "fuzz.sh: $*" >&2; exit 2; }

harnesses() { for o in "$ROOT"/fuzz/*.options; do basename "$o" .options; done; }

binary() { echo "$BUILD/fuzz/fuzz_$1"; }

known() { [ -f "$ROOT/fuzz/$1.options" ] || die "unknown harness '$1' (tools/fuzz.sh list)"; }

# fuzz/<h>.options ([libfuzzer] key = value, the OSS-Fuzz format) as flags.
flags_of() {
  awk -v dir="$ROOT/fuzz" -F'=' '
    /^[[:space:]]*(#|\[|$)/ { next }
    { key = $1; val = substr($0, index($0, "=") + 1)
      gsub(/[[:space:]]/, "", key); gsub(/^[[:space:]]+|[[:space:]]+$/, "", val)
      if (key == "dict") val = dir "/" val
      printf "-%s=%s\n", key, val }' "$ROOT/fuzz/$1.options"
}

option_value() {  # option_value H KEY
  flags_of "$1" | sed -n "s/^-$2=//p"
}

# build_targets T...: these targets, in the preset's tree (build/fuzz,
# build/fuzz-volume, build/fuzz-fast) or in a tree the caller configured.
build_targets() {
  command -v clang++ >/dev/null || die "clang++ not found (tools/setup.sh installs clang and libclang-rt-14-dev)"
  if [ "$BUILD" = "$ROOT/build/fuzz" ] || [ "$BUILD" = "$ROOT/build/fuzz-volume" ] || [ "$BUILD" = "$ROOT/build/fuzz-fast" ]; then
    local preset
    preset=$(basename "$BUILD")
    cmake --preset "$preset" >/dev/null
    cmake --build --preset "$preset" --target "$@"
  else
    cmake --build "$BUILD" --target "$@"
  fi
}

build() { build_targets dexrot_fuzzers; }

# build_only H...: only these harnesses' targets (a shorter build than `build`).
build_only() {
  local targets=()
  for h in "$@"; do targets+=("fuzz_$h"); done
  build_targets "${targets[@]}"
}

ensure_built() { [ -x "$(binary "$1")" ] || build; }

# run H SECONDS JOBS [more flags]: fuzz, logging to $LOGS/H.log.
run_one() {
  local h=$1 secs=$2 jobs=$3; shift 3
  known "$h"; ensure_built "$h"
  mkdir -p "$WORK/$h" "$CRASHES/$h" "$LOGS" "$ROOT/corpus/fuzz/$h"
  local -a flags
  mapfile -t flags < <(flags_of "$h")
  [ "$jobs" -gt 1 ] && flags+=("-fork=$jobs")
  # shellcheck disable=SC2206
  local extra=(${DEXROT_FUZZ_FLAGS:-})
  echo "fuzz.sh: $h for ${secs}s, $jobs job(s); log $LOGS/$h.log, crashes $CRASHES/$h/"
  local rc=0
  "$(binary "$h")" "${flags[@]}" -max_total_time="$secs" -print_final_stats=1 \
     -artifact_prefix="$CRASHES/$h/" "${extra[@]}" "$@" "$WORK/$h" "$ROOT/corpus/fuzz/$h" \
     >"$LOGS/$h.log" 2>&1 || rc=$?
  summary "$h"
  if [ "$rc" -ne 0 ]; then
    echo "fuzz.sh: $h FAILED (exit $rc); the finding:" >&2
    grep -E "dexrot fuzz finding|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|SUMMARY|Test unit written" \
      "$LOGS/$h.log" | head -20 >&2 || true
    return "$rc"
  fi
}

# exec/s, coverage and corpus size of the last run of H (from its log; the
# final stats of a plain run, or the last status line of a -fork run).
summary() {
  local log=$LOGS/$1.log
  [ -f "$log" ] || { echo "$1: no log"; return 0; }
  local execs rate cov ft corp
  last() { grep -oE "$1" "$log" | tail -1 | grep -oE '[0-9]+(/[0-9]+[a-zA-Z]*)?$' || true; }
  execs=$(sed -n 's/^stat::number_of_executed_units: *//p' "$log" | tail -1)
  [ -n "$execs" ] || execs=$(last '^#[0-9]+')
  rate=$(sed -n 's/^stat::average_exec_per_sec: *//p' "$log" | tail -1)
  [ -n "$rate" ] || rate=$(last 'exec/s:? [0-9]+')
  cov=$(last 'cov: [0-9]+')
  ft=$(last 'ft: [0-9]+')
  corp=$(last 'corp: [0-9]+(/[0-9]+[a-zA-Z]*)?')
  printf '%-16s execs %-10s exec/s %-7s cov %-6s ft %-6s corpus %s\n' "$1" "${execs:--}" "${rate:--}" "${cov:--}" \
    "${ft:--}" "${corp:--}"
}

merge() {
  local h=$1
  known "$h"; ensure_built "$h"
  local committed=$ROOT/corpus/fuzz/$h cap new
  cap=$(option_value "$h" max_len)
  mkdir -p "$committed" "$WORK/$h"
  new=$(mktemp -d)
  "$(binary "$h")" -merge=1 -use_counters=0 -max_len="${cap:-4096}" -timeout="$(option_value "$h" timeout)" "$new" "$committed" \
    "$WORK/$h" >"$LOGS/$h.merge.log" 2>&1 || { tail -20 "$LOGS/$h.merge.log" >&2; rm -rf "$new"; die "merge of $h failed"; }
  for f in "$new"/*; do  # content-hash names (libFuzzer writes SHA-1 names; make sure)
    [ -f "$f" ] || continue
    local sum
    sum=$(sha1sum "$f" | cut -d' ' -f1)
    [ "$(basename "$f")" = "$sum" ] || mv "$f" "$new/$sum"
  done
  local before after bytes
  before=$(find "$committed" -type f | wc -l)
  rm -rf "$committed"
  mkdir -p "$(dirname "$committed")"
  mv "$new" "$committed"
  chmod 755 "$committed"
  after=$(find "$committed" -type f | wc -l)
  bytes=$(find "$committed" -type f -printf '%s\n' | awk '{s += $1} END {print s + 0}')
  echo "fuzz.sh: corpus/fuzz/$h: $before -> $after inputs ($bytes bytes)"
  [ "$after" -le 300 ] || echo "fuzz.sh: warning: corpus/fuzz/$h has $after inputs; keep the committed corpus small" >&2
}

minimize() {
  local h=$1 crash=$2
  known "$h"; ensure_built "$h"
  [ -f "$crash" ] || die "no such input: $crash"
  "$(binary "$h")" -minimize_crash=1 -max_total_time=120 -timeout="$(option_value "$h" timeout)" \
    -exact_artifact_path="$crash.min" "$crash" || true
  [ -f "$crash.min" ] || die "minimization wrote nothing (does $crash still crash?)"
  echo "fuzz.sh: minimized $(wc -c <"$crash") -> $(wc -c <"$crash.min") bytes: $crash.min"
  "$(binary "$h")" "$crash.min" 2>&1 | grep -E "dexrot fuzz finding|ERROR|runtime error|oracle query" -A2 | head -20 || true
}

smoke() {
  local secs=${1:-5} failed=() tmp list
  list=${DEXROT_FUZZ_SMOKE_HARNESSES:-$(harnesses)}
  for h in $list; do known "$h"; done
  if [ -n "${DEXROT_FUZZ_SMOKE_HARNESSES:-}" ]; then build_only $list; else build; fi
  tmp=$(mktemp -d)
  mkdir -p "$LOGS"
  for h in $list; do
    mkdir -p "$tmp/$h" "$CRASHES/$h"
    [ -d "$ROOT/corpus/fuzz/$h" ] && cp -r "$ROOT/corpus/fuzz/$h/." "$tmp/$h/"
    local -a flags
    mapfile -t flags < <(flags_of "$h")
    if "$(binary "$h")" "${flags[@]}" -max_total_time="$secs" -print_final_stats=1 \
          -artifact_prefix="$CRASHES/$h/" "$tmp/$h" >"$LOGS/$h.log" 2>&1; then
      summary "$h"
    else
      failed+=("$h")
      summary "$h"
      grep -E "dexrot fuzz finding|ERROR: (AddressSanitizer|LeakSanitizer|libFuzzer)|runtime error|SUMMARY|Test unit written" \
        "$LOGS/$h.log" | head -20 >&2 || true
    fi
  done
  rm -rf "$tmp"
  if [ ${#failed[@]} -gt 0 ]; then
    echo "fuzz.sh smoke: FAILED: ${failed[*]} (logs in $LOGS, inputs in $CRASHES)" >&2
    return 1
  fi
  echo "fuzz.sh smoke: every harness ran ${secs}s without a finding"
}

cmd=${1:-}
[ -n "$cmd" ] || { sed -n '2,29p' "$0" | sed 's/^# \{0,1\}//'; exit 2; }
shift
case "$cmd" in
  build) build ;;
  list) harnesses ;;
  run) [ $# -ge 1 ] || die "usage: tools/fuzz.sh run HARNESS [SECONDS] [JOBS]"
       h=$1; run_one "$h" "${2:-60}" "${3:-1}" ;;
  run-all)
    secs=${1:-60} par=${2:-2} pids=() rc=0
    build
    for h in $(harnesses); do
      run_one "$h" "$secs" 1 &
      pids+=($!)
      if [ ${#pids[@]} -ge "$par" ]; then wait "${pids[0]}" || rc=1; pids=("${pids[@]:1}"); fi
    done
    for p in "${pids[@]}"; do wait "$p" || rc=1; done
    echo; for h in $(harnesses); do summary "$h"; done
    exit $rc ;;
  merge) [ $# -eq 1 ] || die "usage: tools/fuzz.sh merge HARNESS"; merge "$1" ;;
  minimize) [ $# -eq 2 ] || die "usage: tools/fuzz.sh minimize HARNESS CRASH_FILE"; minimize "$1" "$2" ;;
  reproduce) [ $# -ge 2 ] || die "usage: tools/fuzz.sh reproduce HARNESS INPUT..."
             h=$1; shift; known "$h"; ensure_built "$h"; "$(binary "$h")" "$@" ;;
  seed)
    [ "${1:-}" = oracle_lines ] || die "only oracle_lines needs seeds; the structured harnesses start from any bytes"
    ensure_built oracle_lines
    mkdir -p "$WORK/oracle_lines"
    "$BUILD/fuzz/fuzz_seed_queries" "$WORK/oracle_lines" 3 ;;
  smoke) smoke "${1:-5}" ;;
  stats) for h in $(harnesses); do summary "$h"; done ;;
  *) die "unknown command '$cmd' (run tools/fuzz.sh without arguments for help)" ;;
esac
