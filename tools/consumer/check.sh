#!/usr/bin/env bash
# check.sh BUILD_DIR WORK_DIR - install dexrot from BUILD_DIR into WORK_DIR/prefix,
# build the unrelated consumer project against it with find_package(dexrot),
# run it, and compare its exact pose with the installed oracle's answer.
set -euo pipefail
build="$1"; work="$2"; here="$(cd "$(dirname "$0")" && pwd)"
rm -rf "$work" && mkdir -p "$work"
cmake --install "$build" --prefix "$work/prefix" >"$work/install.log"
test -f "$work/prefix/lib/cmake/dexrot/dexrotConfig.cmake"
test -f "$work/prefix/lib/cmake/dexrot/dexrotConfigVersion.cmake"
cmake -S "$here" -B "$work/build" -G Ninja -DCMAKE_PREFIX_PATH="$work/prefix" >"$work/configure.log"
cmake --build "$work/build" >"$work/build.log"
got="$("$work/build/consumer")"
answer="$(echo '{"op":"motion","polygon":[[0,0],[4,0],[0,3]],"i":0,"j":2,"P":[2,0],"Q":[0,1],"t":"1/2"}' |
          "$work/prefix/bin/dexrot" oracle)"
# "u":["x","y"] and "R":["c","s"] of the answer, without a JSON tool.
field() { sed -E "s/.*\"$1\":\[\"([^\"]*)\",\"([^\"]*)\"\].*/\1 \2/" <<<"$answer"; }
want="$(field u) $(field R)"
echo "consumer: $got"
echo "oracle:   $want"
test "$got" = "$want"
