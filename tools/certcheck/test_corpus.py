#!/usr/bin/env python3
"""certcheck_corpus: certcheck accepts the recomputed answer of every robust query
of the corpus and of a generated sample. Usage: test_corpus.py DEXROT REPO_ROOT"""
import collections
import os
import sys
import time

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import certcheck  # noqa: E402
from harness import ask_oracle, corpus_queries, sample_queries  # noqa: E402


def run(label, named, dexrot):
    answers = ask_oracle(dexrot, [q for _, q in named])
    verdicts, failed, skipped, irrational = collections.Counter(), 0, 0, 0
    t0, c0 = time.perf_counter(), time.process_time()
    for (name, q), a in zip(named, answers):
        if "error" in a:  # a fuzz line the oracle refuses: nothing to check
            skipped += 1
            continue
        try:
            certcheck.check(q, a)
            verdicts[a["verdict"]] += 1
            irrational += len(a["basis"]) > 1
        except certcheck.CheckError as e:
            failed += 1
            print("FAIL %s %s: %s" % (label, name, e))
    dt, cpu = time.perf_counter() - t0, time.process_time() - c0
    print("%s: %d answers checked in %.2f s CPU, %.2f s wall (%s; %d with irrational lengths), %d oracle errors "
          "skipped, %d rejected" % (label, sum(verdicts.values()), cpu, dt, ", ".join("%s %d" % kv for kv in sorted(verdicts.items())),
             irrational, skipped, failed))
    verdicts["irrational"] = irrational
    return verdicts, failed


def main():
    dexrot, root = sys.argv[1], sys.argv[2]
    corpus = corpus_queries(root)
    v1, f1 = run("corpus", corpus, dexrot)
    theorem = [n for n, _ in corpus if "/T." in n]
    v2, f2 = run("sample", sample_queries(), dexrot)
    # Honest: the test must have met every kind of answer it claims to check.
    ok = f1 == 0 and f2 == 0 and len(theorem) >= 6 and v2["robust"] >= 5 and v2["not_robust"] >= 5 and v2["irrational"] >= 20
    print("T.* corpus entries: %d; %s" % (len(theorem), "OK" if ok else "FAILED"))
    return 0 if ok else 1


if __name__ == "__main__":
    sys.exit(main())
