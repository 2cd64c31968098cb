#!/usr/bin/env python3
"""certcheck_tampered: certcheck accepts real answers and hand-made extensions
(phases, a compact chain, post_fixed, horizon, start_survives), and rejects
each answer with one value changed, naming the check. Usage: test_tampered.py DEXROT"""
import copy
import json
import os
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, HERE)
import certcheck  # noqa: E402
from harness import ask_oracle  # noqa: E402


def q(poly, **kw):
    return dict({"op": "robust", "polygon": poly}, **kw)


TRI = q([[0, 0], [3, 0], [0, 4]])                        # robust, certificate, lap 4 - x
IRR = q([[0, 0], [7, 0], [2, 5]])                        # robust, irrational lengths
R11 = q([[0, 0], [11, 0], [11, 10], [0, 10]])            # not robust, empty_round 21
R101 = q([[0, 0], [101, 0], [101, 100], [0, 100]])       # not robust, empty_round 201
R101_50 = q(R101["polygon"], max_rounds=1)               # undecided at round 1 (the budget)
R101_60 = q(R101["polygon"], steps=60)                   # its horizon: W_60
H50 = q(R101["polygon"], steps=50)                       # its horizon: W_50
QUAD = q([[0, 0], [2, 0], [3, 1], [1, 3]])               # not robust, irrational positions


def edit(a, path, value):
    b = copy.deepcopy(a)
    x = b
    for k in path[:-1]:
        x = x[k]
    x[path[-1]] = value(x[path[-1]]) if callable(value) else value
    return b


def main():
    dexrot = sys.argv[1]
    names = ("TRI", "IRR", "R11", "R101", "R101_50", "R101_60", "QUAD", "H50")
    queries = [TRI, IRR, R11, R101, R101_50, R101_60, QUAD, H50]
    A = dict(zip(names, ask_oracle(dexrot, queries)))
    Q = dict(zip(names, queries))
    bad = 0

    # Hand-made extensions the core does not emit yet (each must be accepted first).
    ext = {}
    ext["phases"] = ("R101", edit(A["R101"], ["phases"], [{"round": 2, "period": 2, "repeats": 99}]))
    seg = [[1, 2, 3], [2, 3, 0], [3, 0, 1], [0, 1, 2]]
    compact = {"steps": 20, "start": {"triple": [0, 1, 2], "sigma": "0"}, "segments": [{"triples": seg, "repeat": 5}],
               "rotation": A["R11"]["longest_chain"]["rotation"]}
    ext["compact_chain"] = ("R11", edit(A["R11"], ["longest_chain"], compact))
    twice = {"cycle": A["TRI"]["certificate"]["cycle"] + A["TRI"]["certificate"]["cycle"][1:], "lap": {"slope": 1, "offset": "0"},
             "domain": "(1, 3)", "invariant": "(1, 3)", "positive_length": True}  # a non-simple closed walk: two laps
    ext["two_laps"] = ("TRI", edit(A["TRI"], ["certificate"], twice))
    ext["post_fixed"] = ("TRI", edit(A["TRI"], ["post_fixed"], A["TRI"]["survivors"]))
    hor = {"steps": 50, "survivors": A["H50"]["horizon"]["survivors"]}
    ext["horizon"] = ("R101", edit(A["R101"], ["horizon"], hor))
    ext["horizon_in_phase"] = ("R101", edit(ext["phases"][1], ["horizon"], hor))
    ext["start_survives"] = ("R101s", edit(A["R101"], ["start_survives"], 200))
    ext["start_in_phase"] = ("R101s", edit(ext["phases"][1], ["start_survives"], 200))
    # past the rounds of an undecided answer: a horizon and a start it did not reach
    ext["horizon_past_rounds"] = ("R101_50", edit(A["R101_50"], ["horizon"], {"steps": 60, "survivors": A["R101_60"]["horizon"]["survivors"]}))
    ext["start_past_rounds"] = ("R101_50s", edit(A["R101_50"], ["start_survives"], 200))
    Q["R101_50s"] = dict(R101_50, start={"triple": [0, 1, 2], "sigma": "0"})
    # the shape of the core's WIP answers (64bc4ba): phases [], explicit_rounds, a horizon and a
    # start the budget did not reach (null: nothing to check), post_fixed = the survivors
    wip = edit(A["TRI"], ["phases"], [])
    wip.update(explicit_rounds=7, horizon={"steps": 10 ** 9, "survivors": None, "budget": "..."}, start_survives=None,
               post_fixed=A["TRI"]["survivors"])
    ext["wip_shape"] = ("TRI", wip)
    ext["start_forever"] = ("TRIs", edit(A["TRI"], ["start_survives"], "forever"))
    Q["R101s"] = dict(R101, start={"triple": [0, 1, 2], "sigma": "0"})
    Q["TRIs"] = dict(TRI, start={"triple": [0, 1, 2], "sigma": "2"})
    accepted = [(k, Q[k], a) for k, a in A.items()] + [(name, Q[k], a) for name, (k, a) in ext.items()]
    for name, query, a in accepted:
        try:
            certcheck.check(query, a)
        except certcheck.CheckError as e:
            print("FAIL: %s rejected: %s" % (name, e))
            bad += 1

    # One value changed: (name, query, answer, the check that must name the failure).
    X = lambda name: ext[name][1]
    tampered = [
        ("lap offset", TRI, edit(A["TRI"], ["certificate", "lap", "offset"], "5"), "certificate"),
        ("domain end", TRI, edit(A["TRI"], ["certificate", "domain"], "(1, 5)"), "certificate"),
        ("invariant end", TRI, edit(A["TRI"], ["certificate", "invariant"], "(1, 7/2)"), "certificate"),
        ("cycle triple", TRI, edit(A["TRI"], ["certificate", "cycle", 1], [1, 0, 2]), "certificate"),
        ("lap_rotation turns", TRI, edit(A["TRI"], ["certificate", "lap_rotation", "turns"], 0), "certificate"),
        ("lap_rotation direction", IRR, edit(A["IRR"], ["certificate", "lap_rotation", "z"], ["-1", "1/1000"]), "certificate"),
        ("chain rotation", R11, edit(A["R11"], ["longest_chain", "rotation", "turns"], -4), "longest_chain"),
        ("survivor end (irrational)", IRR, edit(A["IRR"], ["survivors", 0, "W", 0], "(5*sqrt(2) - sqrt(29), 7 + sqrt(2))"),
         "survivors"),
        ("survivor flag", IRR, edit(A["IRR"], ["survivors", 1, "W", 0], "[-7 + 5*sqrt(2), sqrt(29))"), "survivors"),
        ("empty_round - 1", R11, edit(A["R11"], ["empty_round"], 20), "empty_round"),
        ("empty_round + 1", R11, edit(A["R11"], ["empty_round"], 22), "empty_round"),
        ("verdict", TRI, edit(A["TRI"], ["verdict"], "not_robust"), "empty_round"),
        ("rounds", R11, edit(A["R11"], ["rounds"], 22), "rounds"),
        ("nodes", R11, edit(A["R11"], ["nodes"], 23), "nodes"),
        ("links", R11, edit(A["R11"], ["links"], 31), "links"),
        ("basis", IRR, edit(A["IRR"], ["basis"], ["1", "2", "58"]), "basis"),
        ("chain triple", R11, edit(A["R11"], ["longest_chain", "triples", 5], [1, 2, 0]), "longest_chain"),
        ("chain position (irrational)", QUAD, edit(A["QUAD"], ["longest_chain", "positions", 2], "7/2*sqrt(2) - sqrt(5)"),
         "longest_chain"),
        ("chain steps", QUAD, edit(A["QUAD"], ["longest_chain", "steps"], 4), "longest_chain"),
        ("undecided survivor", R101_50, edit(A["R101_50"], ["survivors", 0, "W", 0], "[0, 74]"), "survivors"),
        ("phase repeats", R101, edit(X("phases"), ["phases", 0, "repeats"], 100), "phase"),
        ("phase period", R101, edit(X("phases"), ["phases", 0, "period"], 3), "phase"),
        ("compact chain repeat", R11, edit(X("compact_chain"), ["longest_chain", "segments", 0, "repeat"], 6), "longest_chain"),
        ("compact chain triple", R11, edit(X("compact_chain"), ["longest_chain", "segments", 0, "triples", 1], [2, 3, 1]),
         "longest_chain"),
        ("compact chain rotation", R11, edit(X("compact_chain"), ["longest_chain", "rotation", "turns"], -4), "longest_chain"),
        ("compact chain start", R11, edit(X("compact_chain"), ["longest_chain", "start", "sigma"], "1"), "longest_chain"),
        ("two laps domain", TRI, edit(X("two_laps"), ["certificate", "domain"], "(1, 4)"), "certificate"),
        ("post_fixed end", TRI, edit(X("post_fixed"), ["post_fixed", 0, "W", 0], "(1, 7/2)"), "post_fixed"),
        ("horizon end", R101, edit(X("horizon"), ["horizon", "survivors", 0, "W", 0], "[0, 76]"), "horizon"),
        ("horizon end in a phase", R101, edit(X("horizon_in_phase"), ["horizon", "survivors", 0, "W", 0], "[0, 76]"),
         "horizon"),
        ("start_survives", Q["R101s"], edit(X("start_survives"), ["start_survives"], 199), "start_survives"),
        ("start_survives in a phase", Q["R101s"], edit(X("start_in_phase"), ["start_survives"], 201), "start_survives"),
        ("start past the rounds", Q["R101_50s"], edit(X("start_past_rounds"), ["start_survives"], 198), "start_survives"),
        ("horizon past the rounds", R101_50, edit(X("horizon_past_rounds"), ["horizon", "steps"], 59), "horizon"),
        ("start_survives forever", Q["TRIs"], edit(X("start_forever"), ["start_survives"], 7), "start_survives"),
    ]
    for name, query, a, want in tampered:
        try:
            certcheck.check(query, a)
            print("FAIL: tampered %s accepted" % name)
            bad += 1
        except certcheck.CheckError as e:
            print("  %-28s -> %s" % (name, e))
            if e.check != want:
                print("FAIL: tampered %s rejected by %r, expected %r: %s" % (name, e.check, want, e))
                bad += 1

    # Malformed answers: every field of three answers deleted or replaced by a value of the
    # wrong kind is refused by a check or as malformed input, never with another exception.
    mutations = 0
    for key in ("TRI", "R11", "QUAD"):
        for field in A[key]:
            for value in ("DEL", None, "x", [], {"a": 1}, -1, "(1, 2)"):
                b = copy.deepcopy(A[key])
                if value == "DEL":
                    del b[field]
                else:
                    b[field] = value
                mutations += 1
                try:
                    certcheck.check(Q[key], b)
                except (certcheck.CheckError,) + certcheck.MALFORMED:
                    pass
                except Exception as e:  # noqa: BLE001 - the point of the test
                    print("FAIL: %s with %s = %r: %s: %s" % (key, field, value, type(e).__name__, e))
                    bad += 1

    # The command: exit 0 and OK, exit 1 naming the check, --help.
    def cli(query, a):
        text = json.dumps(query) + "\n" + json.dumps(a) + "\n"
        return subprocess.run([sys.executable, os.path.join(HERE, "certcheck.py")], input=text,
                              capture_output=True, text=True)
    r = cli(TRI, A["TRI"])
    if r.returncode != 0 or not r.stdout.startswith("certcheck: OK ("):
        print("FAIL: the command on a good answer: %d %s" % (r.returncode, r.stdout)); bad += 1
    r = cli(R11, next(a for name, _, a, _ in tampered if name == "empty_round - 1"))
    if r.returncode != 1 or "empty_round" not in r.stdout:
        print("FAIL: the command on a tampered answer: %d %s" % (r.returncode, r.stdout)); bad += 1
    r = cli(R11, {"op": "robust", "error": {"code": "parse"}})
    if r.returncode != 1 or "FAILED" not in r.stdout:
        print("FAIL: the command on an error answer: %d %s" % (r.returncode, r.stdout)); bad += 1
    r = subprocess.run([sys.executable, os.path.join(HERE, "certcheck.py"), "--help"], capture_output=True, text=True)
    if r.returncode != 0 or "Usage" not in r.stdout:
        print("FAIL: --help"); bad += 1
    print("%d accepted answers (%d hand-made), %d tampered answers rejected by the named check, %d malformed "
          "answers refused: %s" % (len(accepted), len(ext), len(tampered), mutations, "OK" if not bad else "%d FAILED" % bad))
    return 1 if bad else 0


if __name__ == "__main__":
    sys.exit(main())
