"""The Python binding (issue 10): dexrot.query runs the oracle in-process."""
import json
import os
import subprocess
from fractions import Fraction

import pytest

import dexrot

# The worked triangle of tools/io/oracle_test.cpp: P = (1/3, 1) on e_2, Q = (1, 0) on e_0.
GRIP = {"polygon": [[0, 0], [4, 0], [1, 3]], "i": 2, "j": 0, "P": ["1/3", 1], "Q": [1, 0]}


def motion(t, **extra):
    return {"op": "motion", **GRIP, "t": t, **extra}


def cli_answers(lines):
    """Answers of the built `dexrot oracle` (DEXROT_BINARY, set by ctest)."""
    binary = os.environ.get("DEXROT_BINARY")
    if not binary:
        pytest.skip("DEXROT_BINARY not set (ctest sets it when the CLI is built)")
    run = subprocess.run([binary, "oracle"], input="".join(l + "\n" for l in lines),
                         capture_output=True, text=True, check=True, timeout=60)
    return run.stdout.splitlines()


def test_motion_equals_the_cli_oracle():
    queries = [motion("1/5", id=1), motion("-7/9", id=2), {"op": "track", "k": 1, **GRIP, "t": "3/7", "id": 3},
               motion(0.5, id=4), {"op": "nope"}]
    lines = [json.dumps(q) for q in queries]
    cli = cli_answers(lines)
    assert len(cli) == len(queries)
    for query, line, answer in zip(queries, lines, cli):
        assert dexrot.query(query) == json.loads(answer)
        assert dexrot.query_line(line) == answer


def test_worked_motion_values():
    a = dexrot.query(motion("1/5", id="x"))
    assert a["op"] == "motion" and a["id"] == "x"
    assert a["R"] == ["12/13", "5/13"]  # t = 1/5: cos = (1 - t^2)/(1 + t^2), sin = 2t/(1 + t^2)
    assert all(isinstance(s, str) for s in a["u"] + a["G"] + a["X"] + [a["sP"], a["sQ"]])


def test_fractions_in_and_out():
    by_text = dexrot.query(motion("1/5"))
    by_fraction = dexrot.query({**motion(Fraction(1, 5)), "P": [Fraction(1, 3), Fraction(1)]})
    assert by_fraction == by_text
    f = dexrot.query(motion(Fraction(1, 5)), fractions=True)
    assert f["R"] == [Fraction(12, 13), Fraction(5, 13)]
    assert all(isinstance(x, Fraction) for x in f["u"] + f["G"] + f["X"] + [f["sP"], f["sQ"]])
    assert f["op"] == "motion"
    assert [Fraction(x) for x in by_text["u"]] == f["u"]
    # A big Python int is exact (sent as its decimal string).
    big = dexrot.query(motion(10**30), fractions=True)
    assert big == dexrot.query(motion(str(10**30)), fractions=True)


def test_floats_are_refused_with_the_oracle_parse_error():
    for t in (0.5, 1.0, float("nan"), float("inf")):
        a = dexrot.query(motion(t, id=5))
        assert a["error"]["code"] == "parse"
        assert a["error"]["message"].startswith('field "t": got a floating-point JSON number')
        assert a["id"] == 5 or t != t  # a NaN id aside, id and op are echoed
        assert a["op"] == "motion"
    a = dexrot.query({**motion("1/5"), "P": [1 / 3, 1]})
    assert a["error"]["code"] == "parse" and 'field "P[0]"' in a["error"]["message"]


def test_errors_come_back_as_the_oracle_error_dict():
    assert dexrot.query({"op": "motion"})["error"]["code"] == "parse"
    assert dexrot.query({"op": "nope", "id": 1})["error"]["code"] == "unsupported"
    assert dexrot.query({**motion("1/5"), "j": 2})["error"]["code"] == "bad_index"
    assert dexrot.query({**motion("1/5"), "polygon": [[0, 0], [1, 3], [4, 0]]})["error"]["code"] == "not_ccw"
    deep = []
    for _ in range(100):
        deep = [deep]
    assert dexrot.query({"op": "ops", "id": deep})["error"]["code"] == "too_large"
    # The oracle's answer to a query too deep carries its id and op (as every error answer does).
    too_deep = dexrot.query({"op": "motion", "id": 7, "t": deep})
    assert too_deep["error"]["code"] == "too_large" and too_deep["id"] == 7 and too_deep["op"] == "motion"
    assert "id" not in dexrot.query({"op": "ops", "id": deep})  # the id itself too deep: left out
    with pytest.raises(TypeError):
        dexrot.query({"op": "motion", "t": object()})
    with pytest.raises(TypeError):
        dexrot.query({1: "motion"})
    assert "motion" in dexrot.ops()


def test_a_loop_over_t():
    # The planner's loop: one grip, many t; the answers equal those of one line each.
    ts = [Fraction(p, q) for p in range(-6, 7) for q in (1, 3, 7)]
    answers = [dexrot.query(motion(t), fractions=True) for t in ts]
    for t, a in zip(ts, answers):
        assert a["R"] == [(1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)]
        assert json.loads(dexrot.query_line(json.dumps(motion(str(t))))) == dexrot.query(motion(t))
    bad = dexrot.query(motion("1/0"))  # an error in the loop, then the grip again
    assert bad["error"]["code"] == "parse"
    assert dexrot.query(motion(ts[0]), fractions=True) == answers[0]
