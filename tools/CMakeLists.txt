
# dexrot draw (tools/dexrot/draw.cpp, the entry, and its pieces in dexrot/draw/):
# exact to decimal, text, the scene model, one builder file per op group (as
# io/ops_*.cpp), framing and clipping, the SVG writer.
set(DEXROT_DRAW_SOURCES
    dexrot/draw.cpp dexrot/draw/decimal.cpp dexrot/draw/text.cpp dexrot/draw/scene.cpp
    dexrot/draw/ops_motion.cpp dexrot/draw/ops_blocking.cpp dexrot/draw/ops_containing.cpp
    dexrot/draw/ops_friction.cpp dexrot/draw/ops_gait.cpp dexrot/draw/ops_robust.cpp dexrot/draw/ops_refused.cpp
    dexrot/draw/frame.cpp dexrot/draw/svg.cpp)

if(DEXROT_BUILD_TOOLS)
  find_package(CLI11 REQUIRED)
  # The command line parse and the drawings, apart from main (fuzz/verify_args.cpp, fuzz/draw_input.cpp).
  add_library(dexrot_cli STATIC dexrot/cli.cpp ${DEXROT_DRAW_SOURCES})
  target_include_directories(dexrot_cli PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/dexrot)
  target_link_libraries(dexrot_cli PUBLIC dexrot::io CLI11::CLI11)
  # verify and merge apart from main (tools/dexrot/merge_test.cpp, fuzz/merge_shards.cpp).
  find_package(Threads REQUIRED)
  add_library(dexrot_verify STATIC dexrot/verify.cpp)
  target_link_libraries(dexrot_verify PUBLIC dexrot_cli dexrot::io dexrot::claims Threads::Threads)
  # verify's shard reports name the build; merge refuses shards of another one.
  target_compile_definitions(dexrot_verify PRIVATE DEXROT_VERSION="${PROJECT_VERSION}")
  add_executable(dexrot dexrot/main.cpp)
  target_link_libraries(dexrot PRIVATE dexrot_verify)
  install(TARGETS dexrot)
endif()

if(DEXROT_BUILD_TESTS)
  include(GoogleTest)
  # dexrot draw: SVG pictures of queries and of every corpus entry.
  # It links the drawings of dexrot_cli when the tools are built (compiling
  # them a second time here cost about a minute of every clean build).
  if(TARGET dexrot_cli)
    add_executable(draw_test dexrot/draw_test.cpp)
    target_link_libraries(draw_test PRIVATE dexrot_cli dexrot::io_testing GTest::gtest_main)
  else()
    add_executable(draw_test dexrot/draw_test.cpp ${DEXROT_DRAW_SOURCES})
    target_link_libraries(draw_test PRIVATE dexrot::io_testing GTest::gtest_main)
  endif()
  gtest_discover_tests(draw_test DISCOVERY_TIMEOUT 60)
  # Issue 11's reproducers and the worst known query of each op with their
  # bounds (ctest -L adversarial, tools/adversarial.sh).
  if(TARGET dexrot_cli)
    add_executable(adversarial_test dexrot/adversarial_test.cpp)
    target_link_libraries(adversarial_test PRIVATE dexrot_cli dexrot::io_testing GTest::gtest_main)
    gtest_discover_tests(adversarial_test DISCOVERY_TIMEOUT 60 PROPERTIES LABELS adversarial TIMEOUT 120)
  endif()
  # Issue 20 item 7: every `... | dexrot oracle` example of ORACLE.md and README.md prints what the binary answers.
  add_test(NAME doc_examples
           COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/doc_examples_test.sh $<TARGET_FILE:dexrot>
                   ${PROJECT_SOURCE_DIR}/tools/io/ORACLE.md ${PROJECT_SOURCE_DIR}/README.md)
  set_tests_properties(doc_examples PROPERTIES TIMEOUT 300)
  # Issue 20 item 3: `dexrot draw` draws every corpus entry (a refused input too), and each SVG parses as XML.
  find_program(DEXROT_XMLLINT xmllint)
  if(DEXROT_XMLLINT)
    add_test(NAME draw_every_corpus_entry
             COMMAND bash -c [=[
               d=$0 x=$1 corpus=$2 w=$3 bad=0 n=0; rm -rf "$w"; mkdir -p "$w"
               while IFS= read -r -d '' f; do
                 n=$((n + 1))
                 timeout 60 "$d" draw "$f" -o "$w/out.svg" 2>"$w.err" || { echo "FAIL: draw $f: exit $?"; cat "$w.err"; bad=1; continue; }
                 "$x" --noout "$w/out.svg" 2>"$w.err" || { echo "FAIL: $f: the SVG does not parse"; cat "$w.err"; bad=1; }
               done < <(find "$corpus" -name '*.json' -print0 | sort -z)
               echo "draw_every_corpus_entry: $n entries drawn and parsed"
               [ $n -gt 0 ] && exit $bad]=] $<TARGET_FILE:dexrot> ${DEXROT_XMLLINT} ${PROJECT_SOURCE_DIR}/corpus/counterexamples
                     ${CMAKE_CURRENT_BINARY_DIR}/draw_every_corpus_entry)
    set_tests_properties(draw_every_corpus_entry PROPERTIES TIMEOUT 600)
  endif()
  # Issue 20: dexrot merge on edited (untrusted) shard reports.
  if(TARGET dexrot_verify)
    add_executable(merge_test dexrot/merge_test.cpp)
    target_link_libraries(merge_test PRIVATE dexrot_verify dexrot::io_testing GTest::gtest_main)
    gtest_discover_tests(merge_test DISCOVERY_TIMEOUT 60 PROPERTIES TIMEOUT 600)
  endif()
  # The main job end to end on a small budget: every reading gets a verdict
  # (exit 0), the table and the report files are written.
  add_test(NAME verify_smoke
           COMMAND bash -c "set -eo pipefail; \"$0\" verify -n 200 -q --report \"$1\" | tee \"$1.table\"; grep -q 'printed_R | fails .*\\*\\*fails' \"$1/report.md\"; test -s \"$1/report.json\"; grep -Eq '^  L1.printed_u \\[printed_R\\] +fails +[0-9]+/200 +[0-9]+ +[0-9]+$' \"$1.table\"; grep -qF \"the full tables: $1/report.md\" \"$1.table\"; awk 'length > 110 && !/report[.]md/ { print \"too wide: \" length \": \" $0; bad = 1 } END { exit bad }' \"$1.table\""
                   $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/verify_smoke)
  # Issue 11: the oracle's stream contract (tools/io/ORACLE.md, "Lines") and
  # the CLI's input checks, process by process. $0: dexrot, $1: a scratch path.
  add_test(NAME oracle_read_errors
           COMMAND bash -c [=[
             expect() {  # exit code, stderr text, command (stdin as redirected on the call)
               local want=$1 text=$2; shift 2
               timeout 20 "$@" >/dev/null 2>"$w.err"; local rc=$?
               if [ $rc -ne "$want" ] || ! grep -qF -- "$text" "$w.err"; then
                 echo "FAIL: $* (exit $rc, want $want; stderr wants: $text)"; cat "$w.err"; bad=1
               fi
             }
             d=$0 w=$1 bad=0
             expect 1 'dexrot oracle: cannot read line 1 of the input: Bad file descriptor' "$d" oracle <&-
             expect 1 'dexrot oracle: cannot read line 1 of the input: Is a directory' "$d" oracle </
             expect 2 'dexrot draw: cannot read /: Is a directory' "$d" draw /
             expect 2 'dexrot draw: cannot read stdin: Bad file descriptor' "$d" draw <&-
             exit $bad]=] $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/oracle_read_errors)
  add_test(NAME oracle_write_errors
           COMMAND bash -c [=[
             d=$0 w=$1 bad=0
             fail() { echo "FAIL: $*"; cat "$w.err"; bad=1; }
             # A full disk: a message and exit code 1, not exit code 0 with every answer lost.
             printf '{"op":"ops"}\n{"op":"ops"}\n' | timeout 20 "$d" oracle >/dev/full 2>"$w.err"; rc=$?
             [ $rc -eq 1 ] && grep -qF 'cannot write the answer to line 1: No space left on device' "$w.err" ||
               fail "/dev/full: exit $rc"
             # A reader that goes, SIGPIPE ignored: the oracle stops at once (not when the endless input ends).
             (trap '' PIPE; yes '{"op":"ops"}' | timeout 60 "$d" oracle 2>"$w.err" | head -n 1 >"$w.out"
              exit "${PIPESTATUS[1]}"); rc=$?
             [ $rc -eq 1 ] && grep -qF 'Broken pipe (the reader closed the pipe)' "$w.err" && [ "$(wc -l <"$w.out")" -eq 1 ] ||
               fail "reader gone, SIGPIPE ignored: exit $rc"
             # Issue 20 item 5: stdin a file (it never blocks, so the answers go out in 64 KiB blocks), the
             # reader gone after 100000 bytes: the line named is past every answer the reader got whole.
             for n in $(seq 1 30000); do echo "{\"op\":\"ops\",\"id\":$n}"; done >"$w.file"
             (trap '' PIPE; timeout 60 "$d" oracle <"$w.file" 2>"$w.err" | head -c 100000 >"$w.out"
              exit "${PIPESTATUS[0]}"); rc=$?
             line=$(sed -n 's/.*cannot write the answer to line \([0-9]*\):.*/\1/p' "$w.err")
             got=$(wc -l <"$w.out")
             [ $rc -eq 1 ] && [ -n "$line" ] && [ "$line" -gt "$got" ] && [ "$got" -gt 100 ] && [ "$line" -le 30000 ] ||
               fail "stdin a file, reader gone after $got answers: exit $rc, line '$line'"
             # SIGPIPE at its default: killed by it, quietly.
             if env --default-signal=PIPE true 2>/dev/null; then
               yes '{"op":"ops"}' | timeout -s KILL 60 env --default-signal=PIPE "$d" oracle 2>"$w.err" | head -n 1 >/dev/null
               rc=${PIPESTATUS[1]}
               [ $rc -eq 141 ] && [ ! -s "$w.err" ] || fail "reader gone, SIGPIPE default: exit $rc"
             fi
             # A non-blocking stdout and a slow reader: every answer arrives.
             for n in $(seq 1 20000); do echo "{\"op\":\"ops\",\"id\":$n}"; done >"$w.in"
             lines=$(perl -MFcntl -e 'fcntl(STDOUT, F_SETFL, fcntl(STDOUT, F_GETFL, 0) | O_NONBLOCK) or die; exec @ARGV or die' \
                       timeout 60 "$d" oracle <"$w.in" 2>"$w.err" | { sleep 1; wc -l; })
             [ "$lines" -eq 20000 ] && [ ! -s "$w.err" ] || fail "non-blocking stdout: $lines of 20000 answers"
             exit $bad]=] $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/oracle_write_errors)
  add_test(NAME verify_rejects_bad_numbers
           COMMAND bash -c [=[
             d=$0 w=$1 bad=0
             for args in "-n -1" "--cases=-1" "-n 0x10" "-n 0" "-n 1e3" "-n 1.5" "-n +3" "-n 10000001" \
                         "-n 18446744073709551617" "-s -1" "--seed 0x10" "--seed 18446744073709551616"; do
               timeout 20 "$d" verify $args -q --only L1.printed_u --report "" >/dev/null 2>"$w.err"; rc=$?
               if [ $rc -eq 0 ] || [ $rc -eq 124 ] || ! grep -qF 'expected a plain decimal integer from' "$w.err"; then
                 echo "FAIL: verify $args: exit $rc"; cat "$w.err"; bad=1
               fi
             done
             DEXROT_CASES=-1 timeout 20 "$d" verify -q --only L1.printed_u --report "" >/dev/null 2>"$w.err"; rc=$?
             [ $rc -eq 2 ] && grep -qF 'DEXROT_CASES: expected a plain decimal integer' "$w.err" ||
               { echo "FAIL: DEXROT_CASES=-1: exit $rc"; bad=1; }
             # Leading zeros are decimal (CLI11 alone would read 010 as octal 8).
             rm -rf "$w"
             timeout 60 "$d" verify -n 010 -s 007 -q --only L1.printed_u --report "$w" >/dev/null &&
               grep -q '"cases": 10,' "$w/report.json" && grep -q '"seed": 7' "$w/report.json" ||
               { echo "FAIL: -n 010 -s 007 is not 10 cases, seed 7"; bad=1; }
             exit $bad]=] $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/verify_rejects_bad_numbers)
  add_test(NAME verify_unusable_dirs
           COMMAND bash -c [=[
             d=$0 w=$1 bad=0
             rm -rf "$w" "$w.file"; touch "$w.file"
             check() {  # fails at once (not after the work) with exit code 2 and a message
               timeout 30 "$d" verify -q "$@" >/dev/null 2>"$w.err"; local rc=$?
               [ $rc -eq 2 ] && grep -qF "dexrot verify: cannot use $1 " "$w.err" ||
                 { echo "FAIL: verify $*: exit $rc"; cat "$w.err"; bad=1; }
             }
             check --report "$w.file/sub"
             check --report "$w.file"
             check --write-corpus "$w.file/sub" --report "$w"
             if [ -d /proc/self ]; then
               check --report /proc/dexrot_no_such_dir
               check --write-corpus /proc/dexrot_no_such_dir --report ""
             fi
             exit $bad]=] $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/verify_unusable_dirs)
  # Issue 10: verify on every core and on many machines gives one answer. The
  # corpus paths are relative (same text in every table), each run in its own folder.
  # 20 cases a reading: the fewest at which no reading is vacuous (at 8 some
  # are, and verify exits 1).
  add_test(NAME verify_jobs_deterministic
           COMMAND bash -c [=[
             d=$0 w=$1; rm -rf "$w"; mkdir -p "$w/j1" "$w/j3"
             (cd "$w/j1" && timeout 300 "$d" verify -n 20 -j 1 -q --report report --write-corpus corpus >table) || exit 1
             (cd "$w/j3" && timeout 300 "$d" verify -n 20 -j 3 -q --report report --write-corpus corpus >table) || exit 1
             test -s "$w/j1/report/report.json" && test -n "$(ls -A "$w/j1/corpus")" || { echo "FAIL: nothing written"; exit 1; }
             diff -r -x timing.json "$w/j1" "$w/j3" && echo "-j 1 and -j 3: same table, report and corpus"]=]
                   $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/verify_jobs_deterministic)
  add_test(NAME verify_shards_merge
           COMMAND bash -c [=[
             d=$0 w=$1; rm -rf "$w"; mkdir -p "$w/single" "$w/merged"
             (cd "$w/single" && timeout 300 "$d" verify -n 20 -j 2 -q --report report --write-corpus corpus >table) || exit 1
             for k in 1 2 3; do timeout 300 "$d" verify -n 20 -j 1 -q --shard $k/3 --report "$w/shards" >/dev/null || exit 1; done
             (cd "$w/merged" && timeout 300 "$d" merge "$w"/shards/shard-*-of-3.json -q --report report --write-corpus corpus >table) ||
               exit 1
             diff -r -x timing.json "$w/single" "$w/merged" && echo "3 shards merged: the single run's table, report and corpus"]=]
                   $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/verify_shards_merge)
  add_test(NAME verify_merge_rejects
           COMMAND bash -c [=[
             d=$0 w=$1 bad=0; rm -rf "$w"; mkdir -p "$w"
             shard() { timeout 60 "$d" verify -q --only "${ONLY:-L1.printed_u}" --report "$w/$1" "${@:2}" >/dev/null ||
                         { echo "FAIL: shard $*"; bad=1; }; }
             shard a -n 5 --shard 1/2; shard a -n 5 --shard 2/2; shard seed -n 5 -s 2 --shard 2/2
             shard cases -n 6 --shard 2/2; shard three -n 5 --shard 2/3; ONLY=ccw shard only -n 5 --shard 2/2
             sed 's/"claims_fingerprint": "[0-9a-f]*"/"claims_fingerprint": "0000000000000000"/' "$w/a/shard-2-of-2.json" >"$w/build.json"
             sed 's/"dexrot": "[^"]*"/"dexrot": "0.0.0"/' "$w/a/shard-1-of-2.json" >"$w/v1.json"
             sed 's/"dexrot": "[^"]*"/"dexrot": "0.0.0"/' "$w/a/shard-2-of-2.json" >"$w/v2.json"
             echo '{"seed": 1}' >"$w/other.json"
             expect() {  # merge refuses with exit code 2 and this message
               local text=$1; shift
               timeout 60 "$d" merge -q --report "$w/out" "$@" >/dev/null 2>"$w.err"; local rc=$?
               [ $rc -eq 2 ] && grep -qF -- "$text" "$w.err" || { echo "FAIL: merge $* (exit $rc, want: $text)"; cat "$w.err"; bad=1; }
             }
             a1=$w/a/shard-1-of-2.json a2=$w/a/shard-2-of-2.json
             expect 'shard(s) 2/2 missing' "$a1"
             expect 'shard 1/2 is given twice' "$a1" "$a1" "$a2"
             expect 'has seed 2 but' "$a1" "$w/seed/shard-2-of-2.json"
             expect 'has cases 6 but' "$a1" "$w/cases/shard-2-of-2.json"
             expect 'has shards 3 but' "$a1" "$w/three/shard-2-of-3.json"
             expect 'has only "ccw" but' "$a1" "$w/only/shard-2-of-2.json"
             expect 'has claims_fingerprint "0000000000000000" but' "$a1" "$w/build.json"
             expect 'run the shards and the merge with the same build' "$w/v1.json" "$w/v2.json"
             expect 'is not a shard report of dexrot verify --shard K/N' "$w/other.json"
             expect 'cannot read' "$w/none.json"
             timeout 60 "$d" merge -q --report "$w/out" "$a2" "$a1" >/dev/null || { echo "FAIL: a good merge"; bad=1; }
             # verify's own checks on -j and --shard.
             for args in "-j 0" "-j -1" "-j 1025" "--shard 0/2" "--shard 3/2" "--shard 1" "--shard 1/0" "--shard 1/100001" "--shard a/b"; do
               timeout 20 "$d" verify $args -q --only L1.printed_u --report "$w/r" >/dev/null 2>"$w.err"; rc=$?
               [ $rc -ne 0 ] && [ $rc -ne 124 ] && grep -qE 'expected (K/N|a plain decimal)' "$w.err" ||
                 { echo "FAIL: verify $args: exit $rc"; cat "$w.err"; bad=1; }
             done
             timeout 20 "$d" verify --shard 1/2 --write-corpus "$w/c" -q --only L1.printed_u --report "$w/r" >/dev/null 2>"$w.err"
             [ $? -eq 2 ] && grep -qF 'shrunk when the shards are joined' "$w.err" || { echo "FAIL: --shard with --write-corpus"; bad=1; }
             exit $bad]=] $<TARGET_FILE:dexrot> ${CMAKE_CURRENT_BINARY_DIR}/verify_merge_rejects)
  # Issue 10, "first run on a bare machine": tools/setup.sh without root, sudo
  # faked (tools/setup_test.sh says what each checks).
  foreach(mode messages sudo)
    set(name setup_${mode})
    add_test(NAME ${name} COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/setup_test.sh ${mode} ${CMAKE_CURRENT_BINARY_DIR}/${name})
    set_tests_properties(${name} PROPERTIES TIMEOUT 60)
  endforeach()
  set_tests_properties(oracle_read_errors oracle_write_errors verify_rejects_bad_numbers verify_unusable_dirs
                       PROPERTIES LABELS adversarial)
  # The long ones first (ctest's COST; fuzz/CMakeLists.txt, corpus_regeneration_clean, says why).
  set_tests_properties(verify_jobs_deterministic verify_shards_merge verify_smoke setup_sudo PROPERTIES COST 500)
endif()

# certcheck: the independent checker of robust answers (tools/certcheck/README.md).
add_subdirectory(certcheck)

# The search for a counterexample to T.corrected [simple_cycle] (issue 18;
# tools/search/corrected_search.cpp, proofs/MODEL.md section 14). ctest runs a
# small default size; the real runs are in MODEL.md.
if(DEXROT_BUILD_TOOLS)
  add_executable(dexrot_corrected_search search/corrected_search.cpp)
  target_link_libraries(dexrot_corrected_search PRIVATE dexrot::claims dexrot::io CLI11::CLI11)
  if(DEXROT_BUILD_TESTS)
    add_test(NAME corrected_search_smoke
             COMMAND bash -c "set -eo pipefail; \"$0\" -n 3 | tee \"$1\"; grep -q 'near_tangential_symmetric | 3' \"$1\"; grep -q 'counterexamples to T.corrected' \"$1\""
                     $<TARGET_FILE:dexrot_corrected_search> ${CMAKE_CURRENT_BINARY_DIR}/corrected_search_smoke.txt)
    set_tests_properties(corrected_search_smoke PROPERTIES TIMEOUT 300)
  endif()
endif()
