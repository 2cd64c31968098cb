#!/usr/bin/env bash
# Installs every Debian package dexrot needs to build, test and fuzz.
# Idempotent: does nothing when all packages are already installed.
# Needs root or sudo when a package is missing (and git to clone the repository).
# On a bare Debian bookworm: about 180 MB to download, 1 GB of disk, then about
# 5 minutes to build on 2 cores. apt/dpkg output goes to $DEXROT_SETUP_LOG
# (default: a new file ${TMPDIR:-/tmp}/dexrot-setup.XXXXXX.log of this user,
# made by mktemp); its tail is printed on failure, and while apt installs a
# progress line every 15 s counts the packages unpacked and set up.
# DEXROT_SETUP_CALLER names the command the user ran (tools/verify.sh and
# tools/test.sh set it) in the message that asks to run it again.
# For tests: DEXROT_SETUP_UID fakes the user id, DEXROT_SETUP_EXTRA_PACKAGES
# adds packages to the list (ctest setup_messages, setup_sudo).
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libgmp-dev libmpfr-dev          # exact rationals (mpq) and CGAL's interval support
  libboost-dev                    # Boost.Multiprecision: mpq_rational, cpp_rational
  libcgal-dev                     # kernel objects and exact predicates (hulls, circle tests)
  librapidcheck-dev libgtest-dev  # property suites
  nlohmann-json3-dev              # the oracle's JSON Lines
  libcli11-dev                    # the command line
  libbenchmark-dev                # benchmarks
  clang libclang-rt-14-dev        # libFuzzer and its sanitizer runtimes
  pybind11-dev python3-dev python3-pytest  # the Python module dexrot and its tests
  python3-venv python3-setuptools python3-wheel  # pip install ./tools/python (ctest python_pip_install)
)
caller=${DEXROT_SETUP_CALLER:-tools/setup.sh}

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
for p in ${DEXROT_SETUP_EXTRA_PACKAGES:-}; do
  packages+=("$p")
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: ${#missing[@]} of ${#packages[@]} Debian packages are missing: ${missing[*]}"
# Root, or sudo. Through sudo, env passes DEBIAN_FRONTEND (sudo's env_reset
# drops it, and debconf then prints frontend fallbacks that look like failures).
uid=${DEXROT_SETUP_UID:-$(id -u)}
as_root=(env DEBIAN_FRONTEND=noninteractive LC_ALL=C)
if [ "$uid" -ne 0 ]; then
  if ! command -v sudo >/dev/null 2>&1; then
    cat >&2 <<EOT
setup: installing them needs root, and this user (uid $uid) is not root and has no sudo.
setup: do one of these, then run $caller again:
  - as root:  apt-get install --no-install-recommends ${missing[*]}
              (or run tools/setup.sh itself as root: su -c tools/setup.sh)
  - as root, once: apt-get install sudo && usermod -aG sudo $(id -un 2>/dev/null || echo USER)
    (log in again), then tools/setup.sh uses sudo
What dexrot needs: Debian bookworm (or newer) with apt, root or sudo for the packages,
git to clone the repository; about 180 MB to download, 1 GB of disk, ~5 min to build on 2 cores.
EOT
    exit 1
  fi
  as_root=(sudo "${as_root[@]}")
fi
if ! command -v apt-get >/dev/null 2>&1; then
  echo "setup: apt-get not found: setup.sh installs Debian packages (Debian bookworm or newer);" \
       "elsewhere install the equivalents of: ${missing[*]}" >&2
  exit 1
fi

# A log of this run's own (a fixed name in /tmp would belong to whoever ran setup first).
if [ -n "${DEXROT_SETUP_LOG:-}" ]; then
  log=$DEXROT_SETUP_LOG
  : >"$log" || { echo "setup: cannot write the log $log (set DEXROT_SETUP_LOG to another file)" >&2; exit 1; }
else
  log=$(mktemp "${TMPDIR:-/tmp}/dexrot-setup.XXXXXX.log") ||
    { echo "setup: cannot create a log in ${TMPDIR:-/tmp} (set DEXROT_SETUP_LOG or TMPDIR)" >&2; exit 1; }
fi
failed() {
  echo "setup: $1 failed; the last lines of $log:" >&2
  tail -n 25 "$log" >&2
  exit 1
}
echo "setup: apt and dpkg output goes to $log"
echo "setup: refreshing the package lists (apt-get update)"
"${as_root[@]}" apt-get update >>"$log" 2>&1 </dev/null || failed "apt-get update"
# What it costs, before installing: apt's own figures for exactly these packages.
plan=$(LC_ALL=C apt-get install --print-uris -y --no-install-recommends "${missing[@]}" 2>>"$log") || true
sizes=$(sed -n -e 's/^Need to get \(.*\) of archives\./\1 to download/p' \
               -e 's/^After this operation, \(.*\) of additional disk space will be used\./\1 of disk/p' <<<"$plan")
sizes=${sizes//$'\n'/, }
total=$(sed -n 's/^[0-9]* upgraded, \([0-9]*\) newly installed.*/\1/p' <<<"$plan")
echo "setup: installing ${#missing[@]} packages: ${sizes:-about 180 MB to download, 1 GB of disk on a bare system}" \
     "(then about 5 min to build on 2 cores)"
# apt is silent for minutes on a bare system: a progress line every 15 s,
# counted from its log (its own lines stay in the log).
"${as_root[@]}" apt-get install -y --no-install-recommends "${missing[@]}" >>"$log" 2>&1 </dev/null &
apt_pid=$!
started=$SECONDS
while kill -0 "$apt_pid" 2>/dev/null; do
  for _ in 1 2 3 4 5 6 7 8 9 10 11 12 13 14 15; do
    sleep 1
    kill -0 "$apt_pid" 2>/dev/null || break 2
  done
  fetched=$(grep -c '^Get:' "$log" || true)
  unpacked=$(grep -c '^Unpacking ' "$log" || true)
  set_up=$(grep -c '^Setting up ' "$log" || true)
  echo "setup: apt-get install is working ($((SECONDS - started)) s): $fetched downloaded," \
       "$unpacked unpacked, $set_up set up${total:+ of $total packages}"
done
wait "$apt_pid" || failed "apt-get install"
echo "setup: installed ${missing[*]}"
