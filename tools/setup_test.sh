#!/usr/bin/env bash
# tools/setup_test.sh MODE SCRATCH - tools/setup.sh on a "bare machine", without
# root and without touching the system (ctest setup_messages, setup_sudo).
#   messages: a non-root user (DEXROT_SETUP_UID, and for real under setpriv
#             when run as root) with no sudo on PATH and a package missing gets
#             a message saying what is needed, exit code 1 (not 127, not
#             "sudo: command not found")
#   sudo:     a fake sudo that resets the environment as sudo's env_reset does
#             and a fake apt-get that records what it got: DEBIAN_FRONTEND
#             reaches apt-get, apt's noise goes to the log and not to the
#             terminal, the download and disk figures are printed before the
#             install, and a failing install prints the log's tail.
set -u
mode=$1 w=$2
setup=$(cd "$(dirname "$0")" && pwd)/setup.sh
missing=dexrot-no-such-package-for-setup-test
rm -rf "$w"; mkdir -p "$w"
bad=0
fail() { echo "FAIL: $*"; for f in "$w"/out "$w"/err; do echo "--- $f"; cat "$f"; done; bad=1; }

if [ "$mode" = messages ]; then
  # A PATH with every command of this machine except sudo.
  mkdir "$w/bin"
  for dir in /usr/local/bin /usr/bin /bin /usr/sbin /sbin; do
    [ -d "$dir" ] && ln -s "$dir"/* "$w/bin/" 2>/dev/null  # the first of each name wins
  done
  rm -f "$w/bin/sudo"
  # Never the real apt-get: setup.sh must stop before it.
  rm -f "$w/bin/apt-get"
  printf '#!/bin/sh\necho "FAIL: setup.sh ran apt-get $*" >&2\nexit 99\n' >"$w/bin/apt-get"
  chmod 755 "$w/bin/apt-get"
  bare=(env -i PATH="$w/bin" HOME="$w" DEXROT_SETUP_EXTRA_PACKAGES=$missing DEXROT_SETUP_LOG="$w/log")
  check() {  # the command (setup.sh run as a non-root user)
    "$@" >"$w/out" 2>"$w/err"
    local rc=$?
    [ $rc -eq 1 ] || fail "$*: exit code $rc, want 1"
    for text in "$missing" "needs root" "has no sudo" "apt-get install --no-install-recommends" "git to clone" \
                "180 MB" "1 GB of disk"; do
      grep -qF -- "$text" "$w/err" || fail "$*: no '$text' in the message"
    done
    ! grep -q "command not found" "$w/err" || fail "$*: 'command not found'"
    grep -qF -- "then run ${caller:-tools/setup.sh} again" "$w/err" || fail "$*: the message does not name ${caller:-tools/setup.sh}"
  }
  check "${bare[@]}" DEXROT_SETUP_UID=1000 bash "$setup"
  # Run through tools/verify.sh, the message names that command (issue 21).
  caller="tools/verify.sh --only L3" check "${bare[@]}" DEXROT_SETUP_UID=1000 DEXROT_SETUP_CALLER="tools/verify.sh --only L3" bash "$setup"
  if [ "$(id -u)" -eq 0 ] && command -v setpriv >/dev/null && setpriv --reuid=65534 --regid=65534 --clear-groups true 2>/dev/null &&
     setpriv --reuid=65534 --regid=65534 --clear-groups test -r "$setup"; then
    chmod 777 "$w"
    check setpriv --reuid=65534 --regid=65534 --clear-groups "${bare[@]}" bash "$setup"
  fi
  exit $bad
fi

# mode sudo
mkdir "$w/fake"
cat >"$w/fake/sudo" <<EOF
#!/usr/bin/env bash
# sudo with env_reset: the command gets a fresh environment.
echo "sudo \$*" >>"$w/sudo.calls"
exec env -i PATH="\$PATH" "\$@"
EOF
cat >"$w/fake/apt-get" <<EOF
#!/usr/bin/env bash
echo "apt-get \$* | DEBIAN_FRONTEND=\${DEBIAN_FRONTEND:-unset}" >>"$w/apt.calls"
case " \$* " in
  *" --print-uris "*)
    echo "Reading package lists..."
    echo "0 upgraded, 1 newly installed, 0 to remove and 0 not upgraded."
    echo "Need to get 181 MB of archives."
    echo "After this operation, 1,024 MB of additional disk space will be used."
    echo "'http://deb.debian.org/debian/pool/main/x/x.deb' x.deb 1 MD5Sum:0" ;;
  *" install "*)
    for i in \$(seq 1 300); do echo "Unpacking fake-package-\$i (noise line) ..."; done
    echo "debconf: unable to initialize frontend: Dialog" >&2
    [ ! -e "$w/slow" ] || sleep 17
    [ ! -e "$w/fail" ] || { echo "E: fake failure of the install"; exit 100; } ;;
  *) echo "Hit:1 http://deb.debian.org/debian bookworm InRelease (noise line)" ;;
esac
EOF
chmod +x "$w/fake/sudo" "$w/fake/apt-get"
run() {
  env -u DEBIAN_FRONTEND PATH="$w/fake:$PATH" DEXROT_SETUP_UID=1000 DEXROT_SETUP_EXTRA_PACKAGES=$missing DEXROT_SETUP_LOG="$w/log" \
    bash "$setup" >"$w/out" 2>"$w/err"
}
run; rc=$?
[ $rc -eq 0 ] || fail "exit code $rc, want 0"
grep -q "^apt-get update | DEBIAN_FRONTEND=noninteractive$" "$w/apt.calls" || fail "apt-get update without DEBIAN_FRONTEND"
grep -q "^apt-get install -y --no-install-recommends .*$missing | DEBIAN_FRONTEND=noninteractive$" "$w/apt.calls" ||
  fail "apt-get install without DEBIAN_FRONTEND=noninteractive: $(cat "$w/apt.calls")"
grep -q "^sudo env DEBIAN_FRONTEND=noninteractive .*apt-get install" "$w/sudo.calls" || fail "install not through sudo env"
grep -qF "181 MB to download, 1,024 MB of disk" "$w/out" || fail "no download and disk figures"
grep -qF "5 min to build on 2 cores" "$w/out" || fail "no build time"
grep -qF "$w/log" "$w/out" || fail "the log's place is not said"
[ "$(grep -n 'to download' "$w/out" | cut -d: -f1)" -lt "$(grep -n '^setup: installed' "$w/out" | cut -d: -f1)" ] ||
  fail "the figures come after the install"
! grep -q "noise line\|debconf" "$w/out" "$w/err" || fail "apt's noise reached the terminal"
[ "$(grep -c "noise line" "$w/log")" -eq 301 ] || fail "the noise is not in the log"
# Without DEXROT_SETUP_LOG the log is a new file of this user's (mktemp), named in the output.
mkdir -p "$w/tmp"
env -u DEBIAN_FRONTEND -u DEXROT_SETUP_LOG PATH="$w/fake:$PATH" TMPDIR="$w/tmp" DEXROT_SETUP_UID=1000 \
  DEXROT_SETUP_EXTRA_PACKAGES=$missing bash "$setup" >"$w/out" 2>"$w/err" || fail "default log: exit code $?"
default_log=$(ls "$w"/tmp/dexrot-setup.*.log 2>/dev/null | head -1)
[ -n "$default_log" ] && [ -O "$default_log" ] && grep -qF "$default_log" "$w/out" ||
  fail "default log: no new dexrot-setup.*.log in TMPDIR named in the output"
# A slow install: a progress line counted from the log, none of apt's own lines.
touch "$w/slow"
run; rc=$?
rm -f "$w/slow"
[ $rc -eq 0 ] || fail "slow install: exit code $rc, want 0"
grep -q "^setup: apt-get install is working ([0-9]* s): 0 downloaded, 300 unpacked, 0 set up of 1 packages$" "$w/out" ||
  fail "slow install: no progress line"
! grep -q "noise line" "$w/out" "$w/err" || fail "slow install: apt's noise reached the terminal"
# A failing install: exit code 1, the log's tail on stderr.
touch "$w/fail"
run; rc=$?
[ $rc -eq 1 ] || fail "failing install: exit code $rc, want 1"
grep -qF "E: fake failure of the install" "$w/err" && grep -qF "apt-get install failed" "$w/err" ||
  fail "failing install: no log tail"
exit $bad
