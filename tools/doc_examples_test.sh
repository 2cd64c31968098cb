#!/usr/bin/env bash
# tools/doc_examples_test.sh DEXROT DOC... - every oracle example of the
# documents is a test (issue 20 item 7; ctest doc_examples).
#
# In each fenced code block of each DOC, a command that pipes into
# `dexrot oracle` (`echo '...' | dexrot oracle`, `printf ... | dexrot oracle`,
# any path to the binary, a `\` continuation joined) is run with bash in the
# source tree, the binary DEXROT in place of the document's `dexrot`, and its
# output must be, line for line, the JSON lines printed right after it in the
# document (the lines starting with `{`). A command without printed answers
# fails too: an example that shows no answer cannot be checked. The examples
# are read from the documents when the test runs (a copied list would drift).
set -uo pipefail
[ $# -ge 2 ] || { echo "usage: $0 DEXROT DOC..." >&2; exit 2; }
DEXROT=$(realpath "$1"); shift
ROOT=$(cd "$(dirname "$0")/.." && pwd)
cd "$ROOT" || exit 2
export DEXROT
bad=0 ran=0

check() {  # check DOC LINE COMMAND EXPECTED
  local doc=$1 line=$2 cmd=$3 expected=$4 run got
  # The program: `dexrot`, or any path ending in dexrot, where a command starts.
  run=$(printf '%s' "$cmd" | sed -E 's#(^|[|;&] *)([^ |;&]*/)?dexrot #\1"$DEXROT" #g')
  ran=$((ran + 1))
  if [ -z "$expected" ]; then
    echo "FAIL: $doc:$line: the example prints no answer: $cmd"; bad=1; return
  fi
  got=$(timeout 60 bash -c "$run" 2>&1)
  if [ "$got" != "$expected" ]; then
    echo "FAIL: $doc:$line: $cmd"
    diff <(printf '%s\n' "$expected") <(printf '%s\n' "$got") | sed 's/^/    /'
    bad=1
  fi
}

for doc in "$@"; do
  [ -f "$doc" ] || { echo "FAIL: no document $doc"; bad=1; continue; }
  mapfile -t lines <"$doc"
  fence=0 cmd="" cmd_line=0 expected="" pending=0
  flush() {
    if [ $pending -eq 1 ]; then check "$doc" "$cmd_line" "$cmd" "$expected"; fi
    pending=0 cmd="" expected=""
  }
  for ((n = 0; n < ${#lines[@]}; n++)); do
    l=${lines[n]}
    if [[ $l =~ ^\`\`\` ]]; then
      flush; fence=$((1 - fence)); continue
    fi
    [ $fence -eq 1 ] || continue
    if [ $pending -eq 1 ] && [[ $l == \{* ]]; then
      expected+="${expected:+$'\n'}$l"; continue
    fi
    # A command line (with its continuations).
    full=$l start=$((n + 1))
    while [[ $full == *\\ ]] && ((n + 1 < ${#lines[@]})); do
      n=$((n + 1)); full="${full%\\}${lines[n]}"
    done
    if [[ $full =~ \|[[:space:]]*([^[:space:]|]*/)?dexrot[[:space:]]+oracle ]]; then
      flush; pending=1 cmd=$full cmd_line=$start
    else
      flush
    fi
  done
  flush
done
echo "doc_examples: $ran examples run from $*"
[ $ran -gt 0 ] || { echo "FAIL: no example found"; bad=1; }
exit $bad
