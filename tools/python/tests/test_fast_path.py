"""Issue 21: motion and track in-process without a JSON round trip.

dexrot.query answers a motion/track dict of the plain shape straight from the
Python values (grip_query.hpp); anything else goes through the JSON path
(io::answer). A query with "backend": "fast" takes the JSON path on the same
number type, so it is the yardstick: both paths must give equal answers, and
both must equal the plain-fractions reference (dexrot_reference).
"""
import json
from fractions import Fraction

import dexrot
import dexrot_reference as ref

# Grips differ from query to query (200 of them), t varies: the planner's hard case.
MOTION = ref.random_queries(300, seed=11, op="motion")
TRACK = ref.random_queries(300, seed=12, op="track")
AS_FRACTIONS = ref.random_queries(200, seed=13, op="track", as_text=False)


def json_path(q):
    """The same query through the JSON path (same backend: SmallRational)."""
    return {**q, "backend": "fast"}


def counts(queries, predicate):
    return sum(1 for q in queries if predicate(q))


def test_fast_path_equals_the_json_path_and_the_reference():
    for q in MOTION + TRACK:
        a = dexrot.query(q)
        assert "error" not in a, (q, a)
        assert a == dexrot.query(json_path(q))
        assert a == ref.answer(q)
        assert list(a) == sorted(a)  # nlohmann's key order, as the JSON path gives it
    # The hypotheses were met: both ops, triangles to hexagons, ids echoed.
    assert counts(MOTION, lambda q: len(q["polygon"]) == 3) >= 20
    assert counts(MOTION, lambda q: len(q["polygon"]) == 6) >= 20


def test_fractions_are_real_fractions_in_lowest_terms():
    seen = 0
    for q in AS_FRACTIONS:
        a = dexrot.query(q, fractions=True)
        assert a == dexrot.query(json_path(q), fractions=True) == ref.answer(q, fractions=True)
        for key in ("u", "G", "X", "M", "D", "R"):
            for f in a[key]:
                assert type(f) is Fraction
                assert f == Fraction(str(f)) and hash(f) == hash(Fraction(f.numerator, f.denominator))
                assert f.denominator > 0 and __import__("math").gcd(f.numerator, f.denominator) == 1
                assert f + 1 - 1 == f and repr(f) == repr(Fraction(str(f)))
                seen += 1
    assert seen > 1000


def test_the_line_fast_path_is_byte_identical():
    for q in MOTION[:100] + TRACK[:100]:
        line = json.dumps(q)
        assert dexrot.query_line(line) == dexrot.query_line(json.dumps(json_path(q)))
        spaced = json.dumps(q, indent=None, separators=(" , ", " : "))
        assert dexrot.query_line(spaced) == dexrot.query_line(line)


def test_query_many_is_query_of_each():
    batch = MOTION[:50] + [{"op": "nope"}, {**MOTION[0], "j": 99}] + AS_FRACTIONS[:50] + [{"op": "ops"}]
    for fractions in (False, True):
        assert dexrot.query_many(batch, fractions=fractions) == [dexrot.query(q, fractions=fractions) for q in batch]
    assert dexrot.query_many(iter(TRACK[:5])) == [dexrot.query(q) for q in TRACK[:5]]
    assert dexrot.query_many([]) == []


def test_errors_and_other_shapes_get_the_json_path_answer():
    q = MOTION[0]
    tri = [["0", "0"], ["4", "0"], ["1", "3"]]
    cases = [
        {**q, "polygon": [["0", "0"], ["1", "3"], ["4", "0"]]},  # clockwise: not_ccw
        {**q, "polygon": tri, "i": 2, "j": 0, "P": ["1/3", "1"], "Q": ["9", "0"]},  # Q off e_0
        {**q, "j": q["i"]},  # bad_index
        {**TRACK[0], "k": TRACK[0]["i"]},  # k on a fixed finger's edge
        {**q, "t": 0.5},  # a float
        {**q, "t": "1/0"},
        {**q, "t": "+1/2"}, {**q, "t": "0.25"}, {**q, "t": "1234567890123456789/2"},  # other spellings
        {**q, "t": 10**30}, {**q, "t": True}, {**q, "i": 1.0}, {**q, "id": (1, 2)}, {**q, "id": None},
        {k: v for k, v in q.items() if k != "t"},  # missing t
        {**q, "extra": 1}, {**q, "k": 1},  # other keys: ignored by the JSON path
    ]
    for c in cases:
        assert dexrot.query(c) == dexrot.query(json_path(c)), c
        assert dexrot.query(c, fractions=True) == dexrot.query(json_path(c), fractions=True), c
    assert dexrot.query(cases[0])["error"]["code"] == "not_ccw"
    assert dexrot.query(cases[1])["error"]["code"] == "not_on_edge"
    # A grip that failed caches nothing: the good query after it is answered as before.
    assert dexrot.query(q) == ref.answer(q)


def test_values_beyond_64_bits_stay_exact():
    q = {**TRACK[0], "t": "123456789012345678/7", "P": TRACK[0]["P"]}
    a = dexrot.query(q, fractions=True)
    assert a == ref.answer(q, fractions=True)
    assert any(abs(f.numerator) > 2**63 for f in a["M"] + a["D"])  # the mpq fallback was reached
    assert dexrot.query(q) == ref.answer(q)


def test_the_answer_keys_come_sorted_and_the_arguments_read_as_before():
    # The answer dict is built in the JSON path's (sorted) key order.
    for q in (MOTION[0], TRACK[0], AS_FRACTIONS[0]):
        for fractions in (False, True):
            a = dexrot.query(q, fractions=fractions)
            assert list(a) == sorted(a) and a == dexrot.query(json_path(q), fractions=fractions)
    # query(query, *, fractions=False), called without pybind11's dispatch.
    q = MOTION[1]
    assert dexrot.query(q) == dexrot.query(query=q) == dexrot.query(q, fractions=False) == dexrot.query(q, fractions=None)
    assert dexrot.query(q, fractions=1) == dexrot.query(q, fractions=True) != dexrot.query(q)
    for call in (lambda: dexrot.query(q, True), lambda: dexrot.query(), lambda: dexrot.query(q, frac=True),
                 lambda: dexrot.query(q, fractions="yes"), lambda: dexrot.query(q, query=q)):
        try:
            call()
        except TypeError:
            continue
        raise AssertionError("no TypeError")
    # Fractions read and made through their slots are real Fractions.
    f = dexrot.query(AS_FRACTIONS[2], fractions=True)["G"][0]
    assert type(f) is Fraction and f == Fraction(f.numerator, f.denominator) and hash(f) == hash(Fraction(str(f)))


def test_fast_answers_are_not_walked_by_the_cycle_collector():
    # The fast path's dict and its [x, y] lists hold only str / int / Fraction
    # values, so they are untracked (ORACLE.md, "From Python"); the JSON path's
    # answer is an ordinary tracked dict. Equal either way.
    import gc
    for fractions in (False, True):
        a = dexrot.query(TRACK[0], fractions=fractions)
        assert not gc.is_tracked(a)
        assert not any(gc.is_tracked(v) for v in a.values() if isinstance(v, list))
        assert gc.is_tracked(dexrot.query(json_path(TRACK[0]), fractions=fractions))
        assert a == dexrot.query(json_path(TRACK[0]), fractions=fractions)
    # A container put into the dict tracks it again (CPython does that on insertion).
    a["mine"] = [1, 2]
    assert gc.is_tracked(a)
