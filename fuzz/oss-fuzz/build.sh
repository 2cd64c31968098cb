#!/bin/bash -eu
# OSS-Fuzz / ClusterFuzzLite build script for dexrot's libFuzzer harnesses
# (fuzz/README.md, "Scaling out"). The builder image provides $SRC, $WORK,
# $OUT, $CXX, $CXXFLAGS (sanitizer flags and -fsanitize=fuzzer-no-link) and
# $LIB_FUZZING_ENGINE; all of them reach the build unchanged:
#   CMAKE_CXX_FLAGS=$CXXFLAGS, DEXROT_FUZZ_ENGINE=$LIB_FUZZING_ENGINE.
# Outputs, per harness H (the names in fuzz/*.options): $OUT/H, $OUT/H.options,
# $OUT/H.dict and $OUT/H_seed_corpus.zip (from corpus/fuzz/H).
#
# The runner image has none of the builder's extra packages: the shared
# libraries the harnesses need (GMP, MPFR, gmpxx) are copied to $OUT/lib and
# found through RPATH $ORIGIN/lib. Everything else dexrot uses is header-only
# (Boost.Multiprecision, CGAL, nlohmann/json).
set -eu
src=${DEXROT_SRC:-$SRC/dexrot}
build=$WORK/dexrot-build

# shellcheck disable=SC2016  # $ORIGIN is for the dynamic linker, not the shell
cmake -S "$src" -B "$build" -G Ninja \
  -DCMAKE_CXX_COMPILER="$CXX" \
  -DCMAKE_CXX_FLAGS="$CXXFLAGS" \
  -DCMAKE_BUILD_RPATH='$ORIGIN/lib' \
  -DDEXROT_FUZZ=ON \
  -DDEXROT_FUZZ_ENGINE="$LIB_FUZZING_ENGINE" \
  -DDEXROT_BUILD_TESTS=OFF \
  -DDEXROT_BUILD_TOOLS=OFF
cmake --build "$build" --target dexrot_fuzzers -j"$(nproc)"

mkdir -p "$OUT/lib"
for options in "$src"/fuzz/*.options; do
  h=$(basename "$options" .options)
  cp "$build/fuzz/fuzz_$h" "$OUT/$h"
  ldd "$OUT/$h" | awk -v out="$OUT/" '/lib(gmp|gmpxx|mpfr)\.so/ && index($3, out) != 1 {print $3}' |
    xargs -r -I{} cp -L {} "$OUT/lib/"
  cp "$options" "$OUT/$h.options"
  cp "$src/fuzz/$h.dict" "$OUT/$h.dict"
  rm -f "$OUT/${h}_seed_corpus.zip"
  if [ -n "$(ls -A "$src/corpus/fuzz/$h" 2>/dev/null)" ]; then
    (cd "$src/corpus/fuzz/$h" && zip -q -j "$OUT/${h}_seed_corpus.zip" ./*)
  fi
done
