#!/usr/bin/env python3
"""Side by side: dexrot against the plain-fractions reference (issue 21).

  tools/python/bench_side_by_side.py [--rounds R] [--queries N] [--dexrot BINARY]

Two measurements, each interleaved (round after round, dexrot then the
reference, on the same queries) so that the machine's load hits both alike;
CPU time (the oracle process's user + system time from wait4, the Python
process's own time.process_time), medians over the rounds:

  1. The CLI on a stream of JSON lines (`dexrot oracle < queries`) against the
     reference reading the same lines (json.loads, answer, json.dumps), on
     varied grips: 200 grips in turn, so no query repeats its predecessor's
     grip (dexrot_reference.random_queries), and on one repeated grip.
  2. In-process: dexrot.query(dict) against dexrot_reference.answer(dict), with
     strings and with fractions=True (Fractions in and out), varied and
     repeated grips, and dexrot.query_many(list).

Prints queries/s and the ratio (reference CPU time / dexrot CPU time) per
row, with the machine and its load. The module comes from PYTHONPATH, or from
build/release/tools/python when it is not importable.
"""
import argparse
import json
import os
import platform
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

HERE = Path(__file__).resolve().parent
ROOT = HERE.parent.parent
sys.path.insert(0, str(HERE))
try:
    import dexrot
except ImportError:
    sys.path.insert(0, str(ROOT / "build" / "release" / "tools" / "python"))
    import dexrot
import dexrot_reference as ref


def cli_seconds(binary, path):
    """CPU seconds (user + system) of one `dexrot oracle < path > /dev/null`."""
    with open(path, "rb") as inp, open(os.devnull, "wb") as out:
        p = subprocess.Popen([binary, "oracle"], stdin=inp, stdout=out)
        _, status, usage = os.wait4(p.pid, 0)
    if status != 0:
        sys.exit("bench: dexrot oracle failed (status %d)" % status)
    return usage.ru_utime + usage.ru_stime


def reference_lines_seconds(lines):
    """CPU seconds of the reference answering JSON lines as the oracle does."""
    cache = {}
    start = time.process_time()
    out = []
    for line in lines:
        q = json.loads(line)
        out.append(json.dumps(ref.answer(q, grip_cache=cache), separators=(",", ":"), sort_keys=True))
    return time.process_time() - start


def in_process_seconds(fn, queries):
    start = time.process_time()
    fn(queries)
    return time.process_time() - start


def machine():
    cpu = "?"
    try:
        for line in open("/proc/cpuinfo"):
            if line.startswith("model name"):
                cpu = line.split(":", 1)[1].strip()
                break
    except OSError:
        pass
    return "%s, %d CPUs, %s, Python %s" % (cpu, os.cpu_count() or 0, platform.platform(), platform.python_version())


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--rounds", type=int, default=3)
    ap.add_argument("--queries", type=int, default=20000, help="queries per CLI run (the reference answers a tenth)")
    ap.add_argument("--dexrot", default=str(ROOT / "build" / "release" / "tools" / "dexrot"))
    ap.add_argument("--only", choices=["cli", "python"], help="one of the two measurements")
    a = ap.parse_args()
    load0 = os.getloadavg()[0]
    print("machine: %s; load %.1f at the start" % (machine(), load0))
    print("dexrot module: %s" % dexrot.__file__)
    rows = []

    def row(name, n_dexrot, t_dexrot, n_ref, t_ref):
        d, r = statistics.median(t_dexrot), statistics.median(t_ref)
        rate_d, rate_r = n_dexrot / d, n_ref / r
        rows.append((name, rate_d, rate_r, rate_d / rate_r))
        print("  %-44s dexrot %9.0f q/s   reference %7.0f q/s   %5.1fx" % (name, rate_d, rate_r, rate_d / rate_r),
              flush=True)

    if a.only in (None, "cli"):
        if not os.access(a.dexrot, os.X_OK):
            sys.exit("bench: no executable %s (build it: cmake --build --preset release --target dexrot)" % a.dexrot)
        print("\n1. The CLI, JSON lines in and out (%d queries per dexrot run, %d for the reference, %d rounds):"
              % (a.queries, a.queries // 10, a.rounds))
        with tempfile.TemporaryDirectory() as tmp:
            for op in ("motion", "track"):
                for grips, label in ((200, "varied grips (200 in turn)"), (1, "one repeated grip")):
                    lines = [json.dumps(q, separators=(",", ":"))
                             for q in ref.random_queries(a.queries, seed=5, op=op, grips=grips)]
                    path = Path(tmp) / ("%s-%d.jsonl" % (op, grips))
                    path.write_text("\n".join(lines) + "\n")
                    few = lines[: a.queries // 10]
                    td, tr = [], []
                    for _ in range(a.rounds):
                        td.append(cli_seconds(a.dexrot, path))
                        tr.append(reference_lines_seconds(few))
                    row("%s, %s" % (op, label), len(lines), td, len(few), tr)

    if a.only in (None, "python"):
        n = a.queries // 4
        print("\n2. In-process from Python (%d queries for dexrot, %d for the reference, %d rounds):"
              % (n, n // 10, a.rounds))
        for fractions in (False, True):
            for op in ("motion", "track"):
                for grips, label in ((200, "varied grips"), (1, "one grip")):
                    qs = ref.random_queries(n, seed=6, op=op, grips=grips, as_text=not fractions)
                    few = qs[: n // 10]
                    kind = "Fractions" if fractions else "strings"

                    # Each keeps its answers (a planner uses them), as query_many does.
                    def run_dexrot(queries, f=fractions):
                        return [dexrot.query(q, fractions=f) for q in queries]

                    def run_many(queries, f=fractions):
                        return dexrot.query_many(queries, fractions=f)

                    def run_ref(queries, f=fractions):
                        cache = {}
                        return [ref.answer(q, fractions=f, grip_cache=cache) for q in queries]

                    td, tm, tr = [], [], []
                    for _ in range(a.rounds):
                        td.append(in_process_seconds(run_dexrot, qs))
                        tm.append(in_process_seconds(run_many, qs))
                        tr.append(in_process_seconds(run_ref, few))
                    row("query %s, %s, %s" % (op, label, kind), len(qs), td, len(few), tr)
                    row("query_many %s, %s, %s" % (op, label, kind), len(qs), tm, len(few), tr)

    print("\nload %.1f at the end (1-minute average; %.1f at the start)" % (os.getloadavg()[0], load0))
    return 0


if __name__ == "__main__":
    sys.exit(main())
