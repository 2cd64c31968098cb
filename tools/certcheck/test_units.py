"""certcheck_units (pytest): the number type and a few derived maps."""
import os
import sys
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import certcheck as C  # noqa: E402
from roots import Root, parse_root  # noqa: E402


def R(s):
    return parse_root(s)


def test_canonical_form_and_zero_test():
    assert Root.sqrt(8) == Root.sqrt(2).scale(2)
    assert Root.sqrt(Fraction(1, 2)) == Root.sqrt(2).scale(Fraction(1, 2))
    assert Root.sqrt(49).c == {1: Fraction(7)}
    assert (Root.sqrt(12) - Root.sqrt(3).scale(2)).is_zero()
    assert (Root.sqrt(50) + Root.sqrt(18) - Root.sqrt(2).scale(8)).sign() == 0
    # a radicand with a large square factor (beyond trial division) joins its class
    p = 1000003  # prime
    assert Root.sqrt(p * p * 7) == Root.sqrt(7).scale(p)
    assert Root.sqrt(p * p * 1000033) == Root.sqrt(1000033).scale(p)


def test_signs_of_near_cancellations():
    assert (Root.sqrt(2) + Root.sqrt(3) - Root.sqrt(10)).sign() == -1  # 3.1462... - 3.1623...
    assert (Root.sqrt(10 ** 12 + 1) - Root.rational(10 ** 6)).sign() == 1  # 5e-7
    assert (Root.rational(10 ** 6) - Root.sqrt(10 ** 12 - 1)).sign() == 1
    assert (Root.sqrt(10 ** 20 + 1) - Root.rational(10 ** 10)).sign() == 1  # 5e-11: p must double
    # sqrt(5) + sqrt(6) + sqrt(7) vs sqrt(55): 7.3 vs 7.416
    assert (Root.sqrt(5) + Root.sqrt(6) + Root.sqrt(7) - Root.sqrt(55)).sign() == -1
    # 1 + sqrt(2) squared is 3 + 2 sqrt(2) = 3 + sqrt(8): a zero written two ways
    assert (Root.rational(3) + Root.sqrt(8) - R("3 + 2*sqrt(2)")).sign() == 0
    # convergents of sqrt(2), alternately above and below: -7.2e-5, 3.6e-7, -6.3e-8
    assert (Root.sqrt(2) - Root.rational(Fraction(99, 70))).sign() == -1
    assert (Root.sqrt(2) - Root.rational(Fraction(1393, 985))).sign() == 1
    assert (Root.sqrt(2) - Root.rational(Fraction(3363, 2378))).sign() == -1


def test_notation_round_trip():
    for s in ["0", "3", "-3/4", "sqrt(2)", "-sqrt(29)", "7 + 5*sqrt(2) - sqrt(29)", "-4 + 9/2*sqrt(2)",
              "1/2 - 3/4*sqrt(7) + sqrt(2)"]:
        x = R(s)
        assert R(x.text()) == x
    assert R("7 + 5*sqrt(2) - sqrt(29)") == Root.rational(7) + Root.sqrt(50) - Root.sqrt(29)
    iv = C.parse_interval("(5*sqrt(2) - sqrt(29), 7]")
    assert (iv.lc, iv.hc) == (False, True) and iv.hi == Root.rational(7)
    assert C.parse_interval("(-inf, inf)").lo is None


def test_step_map_around_a_triangle():
    # 3-4-5: around the triangle the step from (i, j, k) keeps the distance to the shared vertex.
    G = C.Graph(C.Polygon([[0, 0], [3, 0], [0, 4]]))
    st = G.step((0, 1, 2), (1, 2, 0), "t")
    assert (st.slope, st.offset) == (-1, Root.rational(5))  # sigma' = |e_1| - sigma
    _, slope, offset, dom = C.compose(G, [(0, 1, 2), (1, 2, 0), (2, 0, 1), (0, 1, 2)], "t")
    assert (slope, offset) == (-1, Root.rational(4)) and dom.text() == "(1, 4)"


def test_compact_chain_reflection_branch():
    # The lap of the 3-4-5 triangle is the reflection 4 - x (an odd walk): period 2.
    G = C.Graph(C.Polygon([[0, 0], [3, 0], [0, 4]]))
    walk = [[1, 2, 0], [2, 0, 1], [0, 1, 2]]

    def chain(sigma, R):
        return {"steps": 3 * R, "start": {"triple": [0, 1, 2], "sigma": sigma}, "segments": [{"triples": walk, "repeat": R}]}
    long = chain("2", 10 ** 9)  # inside the invariant interval: every lap
    long["rotation"] = {"turns": -5 * 10 ** 8, "z": ["1", "0"]}  # each lap turns by -pi
    C.check_chain(G, long, 3 * 10 ** 9)
    long["rotation"] = {"turns": -10 ** 9, "z": ["-1", "0"]}
    try:
        C.check_chain(G, long, 3 * 10 ** 9)
        assert False, "a wrong rotation was accepted"
    except C.CheckError as e:
        assert e.check == "longest_chain"
    C.check_chain(G, chain("7/2", 1), 3)  # in the domain: one lap; lap(7/2) = 1/2 is outside it
    try:
        C.check_chain(G, chain("7/2", 2), 6)
        assert False, "a second lap from 1/2 was accepted"
    except C.CheckError as e:
        assert e.check == "longest_chain"


def test_phase_needs_identical_traces():
    # The 11 x 10 rectangle shrinks by 1 every 2 rounds from round 2 until round 20.
    G = C.Graph(C.Polygon([[0, 0], [11, 0], [11, 10], [0, 10]]))
    W = G.round(G.round(dict(G.W0)))
    SQ, D = C.check_phase(G, W, 2, {"period": 2, "repeats": 9})
    explicit = W
    for _ in range(18):
        explicit = G.round(explicit)
    assert C.same_state(SQ, explicit)
    try:
        C.check_phase(G, W, 2, {"period": 2, "repeats": 10})
        assert False, "a phase past the linear regime was accepted"
    except C.CheckError as e:
        assert e.check == "phase"


def test_phase_of_a_billion_repeats():
    # The (w+1) x w rectangle, w = 10^9: chains die after 2w steps (SPEC 2d). One phase
    # of period 2 from round 2 covers the shrinking; the checker never iterates it.
    w = 10 ** 9
    G = C.Graph(C.Polygon([[0, 0], [w + 1, 0], [w + 1, w], [0, w]]))
    run = C.Run(G, [{"round": 2, "period": 2, "repeats": w - 1}], horizon=w, start=((0, 1, 2), Root()))
    assert run.outcome == ("empty", 2 * w + 1)
    assert run.survives == 2 * w  # the start of the longest chain
    # W_m(0, 1, 2) = [0, w - m/2] for even m (the oracle's w = 100, max_rounds 50: [0, 75])
    assert [I.text() for I in run.horizon_W[(0, 1, 2)]] == ["[0, %d]" % (w - w // 2)]
    try:
        C.Run(G, [{"round": 2, "period": 2, "repeats": w}])
        assert False, "a phase one repeat too long was accepted"
    except C.CheckError as e:
        assert e.check == "phase"
