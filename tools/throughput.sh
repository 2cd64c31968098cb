#!/usr/bin/env bash
# throughput.sh - queries per second of the built oracle on `motion` and `track`
# (issue 10: a planner's loop over t, piped JSON Lines in and out, one core).
#
#   tools/throughput.sh [DEXROT_BINARY] [QUERIES] [RUNS]
#
# Defaults: build/release/tools/dexrot, 100000 queries, 3 runs. The inputs are
# generated deterministically (one grip of a triangle, t = p/q from a fixed
# linear congruential sequence, ids 0..QUERIES-1); each op runs RUNS times and
# the median CPU time of the oracle process (user seconds, as `time` reports)
# gives the rate. Answers go to /dev/null.
set -euo pipefail

root=$(cd "$(dirname "$0")/.." && pwd)
bin=${1:-$root/build/release/tools/dexrot}
n=${2:-100000}
runs=${3:-3}
[[ -x $bin ]] || { echo "throughput.sh: no executable $bin (build it: cmake --build --preset release --target dexrot)" >&2; exit 2; }
[[ $n =~ ^[1-9][0-9]*$ && $runs =~ ^[1-9][0-9]*$ ]] || { echo "throughput.sh: QUERIES and RUNS are positive integers" >&2; exit 2; }

work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT

# $1: op, $2: extra fields after "j" (track's "k").
generate() {
  awk -v n="$n" -v op="$1" -v extra="$2" 'BEGIN {
    x = 12345
    for (id = 0; id < n; id++) {
      x = (1103515245 * x + 12345) % 2147483648; p = x % 19 - 9
      x = (1103515245 * x + 12345) % 2147483648; q = x % 19 + 1
      printf "{\"op\":\"%s\",\"id\":%d,\"polygon\":[[0,0],[4,0],[1,3]],\"i\":2,\"j\":0,%s\"P\":[\"1/3\",1],\"Q\":[1,0],\"t\":\"%d/%d\"}\n", op, id, extra, p, q
    }
  }'
}

generate motion "" >"$work/motion.jsonl"
generate track '"k":1,' >"$work/track.jsonl"

# The user CPU seconds of one run of the oracle on $1.
user_seconds() {
  local TIMEFORMAT=%U
  { time "$bin" oracle <"$1" >/dev/null; } 2>&1
}

printf '%-8s %10s %12s   (%s queries, median of %s runs, %s)\n' op "user s" "queries/s" "$n" "$runs" "$bin"
for op in motion track; do
  times=()
  for ((r = 0; r < runs; r++)); do times+=("$(user_seconds "$work/$op.jsonl")"); done
  median=$(printf '%s\n' "${times[@]}" | sort -n | awk '{a[NR] = $1} END {print a[int((NR + 1) / 2)]}')
  awk -v op="$op" -v s="$median" -v n="$n" 'BEGIN {printf "%-8s %10.3f %12.0f\n", op, s, (s > 0 ? n / s : 0)}'
done
