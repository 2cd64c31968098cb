#!/usr/bin/env python3
"""certcheck: an independent check of a dexrot `robust` answer.

Reads a `robust` query and its answer and confirms the answer from the polygon
and the answer alone. It shares no code with dexrot's core: the step graph,
the step maps and their validity intervals are derived here from the model
(proofs/MODEL.md section 14, SPEC.md 2d), in its own exact arithmetic
(roots.py: sums of square roots of rationals). Standard library only.

The geometry (derived, not ported). A node is a triple T = (i, j, k) of
distinct edges whose region r2(T) (the V on e_j whose feet on e_i and on e_k
lie on those closed edges) has positive length; V is measured by its arc length
sigma from v_j. A link T -> T' = (j, k, l) joins two nodes when e_j, e_k are not
parallel. Let X be the corner of lines e_j, e_k. The step keeps |XV|: with
X = v_j + alpha u_j = v_k + beta u_k (u the unit directions) and s_j, s_k the
sides of X on which the edges lie (+1: the edge lies ahead of X), the distance
is a = s_j (sigma - alpha) and the landing point sigma' = beta + s_k a, i.e.
sigma' = slope * sigma + offset with slope = s_j s_k (-1 for every convex
polygon; checked) and offset = beta - slope * alpha. The step is valid on an
interval of sigma, the intersection of
  in_r2              sigma in r2(T)
  positive_distance  a > 0 (open)
  pusher_start       the foot of V on line e_l lies on the closed e_l
  pusher_sweep       G runs on the arc of radius a about X from V to V' inside
                     the wedge of the polygon; where the arc meets direction
                     +u_l or -u_l the pusher's foot, p(X) +- a, stays in [0, |e_l|]
  lands_in_r2        sigma' in r2(T').
Survival sets: W_0(T) = r2(T), W_{m+1}(T) = W_0(T) cap U_links (domain cap
map^-1(W_m(T'))).

Phases (accelerated jumps). A phase (m0, p, Q) claims the states at rounds
m0 + q p are S(q) = S(0) + q delta, delta = W_{m0+p} - W_{m0} endpoint-wise (the
two states must have the same structure). The checker runs p rounds from S(0)
and p rounds from S(Q-1), recording every comparison its round function makes
as a three-way sign, in order (the round function decides nothing else from
numbers). Every value those rounds compute from S(q) is affine in q (the maps
have slope +-1, set operations only choose among values), so every comparison
is the sign of an affine function of q. If the two traces are identical, each
such function has the same sign at q = 0 and q = Q-1, hence on the whole range,
and the rounds from every S(q) take the same path and output an affine function
of q. That function equals S(1) = S(0) + delta at q = 0 and (checked) S(Q) at
q = Q-1, so it is S(q+1) for every q in 0..Q-1: by induction the phase holds
without iterating Q times. When the two traces differ (a comparison that is a
tie at one end, such as a state end meeting a domain end at q = 0), the same
argument is applied to the halves [0, Q/2) and [Q/2, Q), recursively (each
piece checks its two end outputs), so a phase with a few such breakpoints costs
O(log Q) traced runs; a phase that is false fails at some piece.

Usage: certcheck.py [--oracle DEXROT] [FILE ...]. The input (the files, or
stdin) is JSON documents, one per line or pretty-printed: a query followed by
its answer, repeated (a corpus entry stands for its `input`); with --oracle
every document is a query and `DEXROT oracle` answers it. Exit 0 and
"certcheck: OK (...)", or exit 1 and a message naming the first check that
failed.
"""
import json
import os
import sys
from fractions import Fraction
from functools import cmp_to_key

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from roots import Root, parse_rational, parse_root  # noqa: E402


class CheckError(Exception):
    def __init__(self, check, message):
        super().__init__("%s: %s" % (check, message))
        self.check = check


def require(ok, check, message):
    if not ok:
        raise CheckError(check, message)


# ---------------------------------------------------------------- comparisons
TRACE = None  # a list while a phase is being checked: every sign, in order


def cmp(a, b):
    """The three-way sign of a - b; every numeric decision of the rounds goes here."""
    s = (a - b).sign()
    if TRACE is not None:
        TRACE.append(s)
    return s


# ---------------------------------------------------------------- intervals
class Iv:
    """An interval with exact ends: lo, hi Roots or None (-inf / inf) and flags."""
    __slots__ = ("lo", "lc", "hi", "hc")

    def __init__(self, lo, lc, hi, hc):
        self.lo, self.lc, self.hi, self.hc = lo, lc and lo is not None, hi, hc and hi is not None

    def text(self):
        return "%s%s, %s%s" % ("[" if self.lc else "(", "-inf" if self.lo is None else self.lo.text(),
                               "inf" if self.hi is None else self.hi.text(), "]" if self.hc else ")")

    def same(self, o):  # exact structural equality (no trace needed: used outside rounds)
        return (self.lc, self.hc) == (o.lc, o.hc) and self.lo == o.lo and self.hi == o.hi


FULL = Iv(None, False, None, False)


def closed(lo, hi):
    return Iv(lo, True, hi, True)


def cmp_lo(a, b):
    """Order of lower ends: -1 when a starts before b (a closed end before an open one)."""
    if a.lo is None or b.lo is None:
        return (a.lo is not None) - (b.lo is not None)
    c = cmp(a.lo, b.lo)
    return c if c else (b.lc - a.lc)


def cmp_hi(a, b):
    """Order of upper ends: -1 when a ends before b (an open end before a closed one)."""
    if a.hi is None or b.hi is None:
        return (a.hi is None) - (b.hi is None)
    c = cmp(a.hi, b.hi)
    return c if c else (a.hc - b.hc)


def is_empty(I):
    if I.lo is None or I.hi is None:
        return False
    c = cmp(I.lo, I.hi)
    return c > 0 or (c == 0 and not (I.lc and I.hc))


def meet(A, B):
    """A cap B, or None when empty."""
    lo = A if cmp_lo(A, B) >= 0 else B
    hi = A if cmp_hi(A, B) <= 0 else B
    I = Iv(lo.lo, lo.lc, hi.hi, hi.hc)
    return None if is_empty(I) else I


def image(I, slope, offset):
    """{slope x + offset : x in I}, slope +-1."""
    lo = None if I.lo is None else (I.lo + offset if slope > 0 else offset - I.lo)
    hi = None if I.hi is None else (I.hi + offset if slope > 0 else offset - I.hi)
    return Iv(lo, I.lc, hi, I.hc) if slope > 0 else Iv(hi, I.hc, lo, I.lc)


def preimage(I, slope, offset):
    """{x : slope x + offset in I}: the image under the inverse map (slope, -slope offset)."""
    return image(I, slope, -offset if slope > 0 else offset)


def normalize(parts):
    """A canonical union: sorted, disjoint, no two parts that touch."""
    parts = sorted(parts, key=cmp_to_key(cmp_lo))
    out = []
    for I in parts:
        if out:
            last = out[-1]
            if last.hi is None:
                continue
            c = 1 if I.lo is None else cmp(I.lo, last.hi)
            if c < 0 or (c == 0 and (I.lc or last.hc)):
                if cmp_hi(I, last) > 0:
                    out[-1] = Iv(last.lo, last.lc, I.hi, I.hc)
                continue
        out.append(I)
    return tuple(out)


def positive_length(S):
    return any(I.lo is None or I.hi is None or cmp(I.lo, I.hi) < 0 for I in S)


def same_set(A, B):
    return len(A) == len(B) and all(a.same(b) for a, b in zip(A, B))


def contains(S, x):
    for I in S:
        if (I.lo is None or cmp(x, I.lo) > 0 or (I.lc and cmp(x, I.lo) == 0)) and \
           (I.hi is None or cmp(x, I.hi) < 0 or (I.hc and cmp(x, I.hi) == 0)):
            return True
    return False


def subset(A, B):
    """A subset of B (both canonical): each part of A inside one part of B."""
    return all(any(cmp_lo(b, a) <= 0 and cmp_hi(a, b) <= 0 for b in B) for a in A)


def parse_interval(s):
    require(isinstance(s, str) and len(s) >= 5 and s[0] in "[(" and s[-1] in "])" and ", " in s,
            "notation", "not an interval: %r" % (s,))
    lo_t, hi_t = s[1:-1].split(", ", 1)
    lo = None if lo_t == "-inf" else parse_root(lo_t)
    hi = None if hi_t == "inf" else parse_root(hi_t)
    return Iv(lo, s[0] == "[", hi, s[-1] == "]")


def parse_set(a):
    require(isinstance(a, list), "notation", "not a list of intervals: %r" % (a,))
    return normalize([parse_interval(s) for s in a])


# ---------------------------------------------------------------- geometry
def cross(a, b):
    return a[0] * b[1] - a[1] * b[0]


def dot(a, b):
    return a[0] * b[0] + a[1] * b[1]


def sub(a, b):
    return (a[0] - b[0], a[1] - b[1])


def param_interval(a, b, top):
    """The s in [0, 1] with a + b s in [0, top] (rational, closed), or None."""
    lo, hi = Fraction(0), Fraction(1)
    if b == 0:
        return (lo, hi) if 0 <= a <= top else None
    e1, e2 = -a / b, (top - a) / b
    lo, hi = max(lo, min(e1, e2)), min(hi, max(e1, e2))
    return (lo, hi) if lo <= hi else None


class Polygon:
    def __init__(self, pts):
        require(isinstance(pts, list) and len(pts) >= 3, "polygon", "expected at least 3 vertices")
        self.v = [(parse_rational(str(x)), parse_rational(str(y))) for x, y in pts]
        n = self.n = len(self.v)
        self.d = [sub(self.v[(i + 1) % n], self.v[i]) for i in range(n)]
        for i in range(n):
            require(cross(self.d[i], self.d[(i + 1) % n]) > 0, "polygon", "not strictly convex counterclockwise")
        turn = sum(1 for i in range(n) if self._angle_wraps(self.d[i], self.d[(i + 1) % n]))
        require(turn == 1, "polygon", "edge directions wind %d times" % turn)
        self.q = [dot(d, d) for d in self.d]
        self.L = [Root.sqrt(q) for q in self.q]

    @staticmethod
    def _angle_wraps(a, b):  # does the direction angle pass 0 going ccw from a to b?
        def half(p):  # 0 for angle in [0, pi), 1 for [pi, 2 pi)
            return 0 if p[1] > 0 or (p[1] == 0 and p[0] > 0) else 1
        return half(a) == 1 and half(b) == 0

    def foot_param(self, e, j):
        """(a, b): the foot on line e_e of v_j + s d_j has e-parameter (a + b s) / |d_e|^2."""
        return dot(sub(self.v[j], self.v[e]), self.d[e]), dot(self.d[j], self.d[e])

    def on_edge(self, e, j):
        """The s in [0, 1] whose point of e_j has its foot on the closed e_e."""
        a, b = self.foot_param(e, j)
        return param_interval(a, b, self.q[e])

    def r2(self, i, j, k):
        """r2 of (i, j, k) as a rational parameter interval of e_j, or None."""
        A, B = self.on_edge(i, j), self.on_edge(k, j)
        if A is None or B is None:
            return None
        lo, hi = max(A[0], B[0]), min(A[1], B[1])
        return (lo, hi) if lo <= hi else None

    def arc(self, j, s):
        """The arc length sigma of edge parameter s on e_j."""
        return self.L[j].scale(s)


class Step:
    """The link T -> T': its map sigma -> slope sigma + offset and its validity domain."""

    def __init__(self, P, T, T2, r2T, r2T2):
        i, j, k = T
        l = T2[2]
        dj, dk, dl = P.d[j], P.d[k], P.d[l]
        den = cross(dj, dk)
        a_rat = cross(sub(P.v[k], P.v[j]), dk) / den        # X = v_j + a_rat d_j
        b_rat = cross(sub(P.v[j], P.v[k]), dj) / cross(dk, dj)  # X = v_k + b_rat d_k
        X = (P.v[j][0] + a_rat * dj[0], P.v[j][1] + a_rat * dj[1])
        require(X == (P.v[k][0] + b_rat * dk[0], P.v[k][1] + b_rat * dk[1]), "geometry", "corner X")
        side = lambda r: 1 if r <= 0 else (-1 if r >= 1 else 0)  # +1: the edge lies ahead of X
        sj, sk = side(a_rat), side(b_rat)
        require(sj and sk, "geometry", "the corner of e_%d, e_%d lies inside an edge" % (j, k))
        alpha, beta = P.L[j].scale(a_rat), P.L[k].scale(b_rat)
        self.slope = sj * sk
        require(self.slope == -1, "step_map", "slope %d for %s -> %s (a convex polygon has -1)" % (self.slope, T, T2))
        self.offset = beta - (alpha if self.slope > 0 else -alpha)
        parts = {}
        parts["in_r2"] = closed(P.arc(j, r2T[0]), P.arc(j, r2T[1]))
        parts["positive_distance"] = Iv(alpha, False, None, False) if sj > 0 else Iv(None, False, alpha, False)
        ps = P.on_edge(l, j)
        parts["pusher_start"] = None if ps is None else closed(P.arc(j, ps[0]), P.arc(j, ps[1]))
        # The arc of G runs from direction sj dj to sk dk through the wedge (angle < pi).
        w1, w2 = (sj * dj[0], sj * dj[1]), (sk * dk[0], sk * dk[1])
        o = 1 if cross(w1, w2) > 0 else -1
        xl = dot(sub(X, P.v[l]), dl) / P.q[l]  # the e_l parameter of the foot of X
        sweep = FULL
        for e in (1, -1):
            u = (e * dl[0], e * dl[1])
            if o * cross(w1, u) >= 0 and o * cross(u, w2) >= 0:
                # foot parameter (arc) p(X) + e a in [0, |e_l|], a = sj (sigma - alpha)
                lo_a, hi_a = P.L[l].scale(-xl), P.L[l].scale(1 - xl)  # range of e a
                if e * sj > 0:
                    piece = closed(alpha + lo_a, alpha + hi_a)
                else:
                    piece = closed(alpha - hi_a, alpha - lo_a)
                sweep = meet(sweep, piece) if sweep is not None else None
        parts["pusher_sweep"] = sweep
        lands = closed(P.arc(k, r2T2[0]), P.arc(k, r2T2[1]))
        parts["lands_in_r2"] = preimage(lands, self.slope, self.offset)
        self.parts = parts
        dom = FULL
        for name in ("in_r2", "positive_distance", "pusher_start", "pusher_sweep", "lands_in_r2"):
            dom = None if dom is None or parts[name] is None else meet(dom, parts[name])
        self.domain = dom  # None: the step is never valid

    def apply(self, x):
        return (x if self.slope > 0 else -x) + self.offset


class Graph:
    """The Lemma 5 step graph of a polygon."""

    def __init__(self, P):
        self.P = P
        n = P.n
        self.nodes, self.r2 = [], {}
        for i in range(n):
            for j in range(n):
                for k in range(n):
                    if len({i, j, k}) == 3:
                        r = P.r2(i, j, k)
                        if r is not None and r[0] < r[1]:
                            self.nodes.append((i, j, k))
                            self.r2[(i, j, k)] = r
        self.W0 = {T: (closed(P.arc(T[1], r[0]), P.arc(T[1], r[1])),) for T, r in self.r2.items()}
        self.out = {T: [] for T in self.nodes}
        self.steps = {}
        self.link_count = 0
        for T in self.nodes:
            i, j, k = T
            if cross(P.d[j], P.d[k]) == 0:
                continue
            for l in range(n):
                T2 = (j, k, l)
                if l not in (j, k) and T2 in self.r2:
                    self.link_count += 1
                    st = Step(P, T, T2, self.r2[T], self.r2[T2])
                    self.steps[(T, T2)] = st
                    if st.domain is not None:
                        self.out[T].append((T2, st))

    def step(self, T, T2, check):
        st = self.steps.get((tuple(T), tuple(T2)))
        require(st is not None, check, "%s -> %s is not a link" % (list(T), list(T2)))
        return st

    def round(self, W):
        """W_{m+1} from W_m (dicts node -> canonical set; absent = empty)."""
        new = {}
        for T in self.nodes:
            parts = []
            for T2, st in self.out[T]:
                for I in W.get(T2, ()):
                    J = meet(st.domain, preimage(I, st.slope, st.offset))
                    if J is not None:
                        parts.append(J)
            if parts:
                S = tuple(J for J in (meet(self.W0[T][0], I) for I in normalize(parts)) if J is not None)
                if S:
                    new[T] = S
        return new


# ---------------------------------------------------------------- rotations
# A step with fixed edges (j, k) turns the body by the rotation carrying -n_j to n_k
# (in the body frame the fixed segment F1 F2 points along n_k at the start, towards
# the foot W on line e_k, and along -n_j at the block, from the foot on e_j to V'):
# the angle in (-pi, pi) of z = conj(-n_j) n_k, of magnitude the wedge angle phi.
# A finished angle is (turns, z): turns whole turns plus arg z in [0, 2 pi).
def step_turn(P, j, k):
    a = (-P.d[j][1], P.d[j][0])  # -n_j, n = (d.y, -d.x)
    b = (P.d[k][1], -P.d[k][0])
    return _integral((dot(a, b), cross(a, b)))


def _integral(z):
    """A positive multiple of z with coprime integer parts (the same direction)."""
    from math import gcd, lcm
    z = (Fraction(z[0]), Fraction(z[1]))
    m = lcm(z[0].denominator, z[1].denominator)
    x, y = int(z[0] * m), int(z[1] * m)
    g = gcd(x, y) or 1
    return (x // g, y // g)


def _upper(z):  # arg z in [0, pi)
    return z[1] > 0 or (z[1] == 0 and z[0] > 0)


def arg_less(a, b):
    return (_upper(a) and not _upper(b)) or (_upper(a) == _upper(b) and cross(a, b) > 0)


def add_turn(angle, dz):
    turns, z = angle
    w = _integral((z[0] * dz[0] - z[1] * dz[1], z[0] * dz[1] + z[1] * dz[0]))
    if dz[1] > 0 and arg_less(w, z):
        turns += 1
    elif dz[1] < 0 and arg_less(z, w):
        turns -= 1
    return turns, w


def walk_turn(P, walk):
    """The rotation of the steps into walk[0], ..., walk[-1] (a step's fixed edges are its target's e_i, e_j)."""
    angle = (0, (1, 0))
    for T2 in walk:
        angle = add_turn(angle, step_turn(P, T2[0], T2[1]))
    return angle


def add_angle(a, b):
    (ta, za), (tb, zb) = a, b
    w = _integral((za[0] * zb[0] - za[1] * zb[1], za[0] * zb[1] + za[1] * zb[0]))
    wrapped = (zb[1] != 0 or zb[0] < 0) and arg_less(w, za)  # arg a + arg b passes 2 pi
    return ta + tb + wrapped, w


def times_angle(a, R):
    """R a, exactly when arg a is 0 or pi (every lap around a polygon), else None past 10^4."""
    t, z = a
    if z[1] == 0:
        return (R * t, z) if z[0] > 0 else (R * t + R // 2, (1, 0) if R % 2 == 0 else (-1, 0))
    if R > 10 ** 4:
        return None
    out = (0, (1, 0))
    for _ in range(R):
        out = add_angle(out, a)
    return out


def check_rotation(angle, given, check):
    """A recomputed angle against an answer's angle object {"turns", "z"}."""
    require(isinstance(given, dict) and isinstance(given.get("z"), list) and len(given["z"]) == 2, check,
            "bad rotation %r" % (given,))
    z = tuple(parse_rational(str(c)) for c in given["z"])
    turns, w = angle
    require(given.get("turns") == turns and cross(w, z) == 0 and dot(w, z) > 0, check,
            "rotation: recomputed %d turns + arg(%s, %s), answer %r" % (turns, w[0], w[1], given))


# ---------------------------------------------------------------- states and phases
def same_state(A, B):
    return A.keys() == B.keys() and all(same_set(A[T], B[T]) for T in A)


def equal_state(A, B):
    """A == B decided through cmp (inside rounds: recorded)."""
    if A.keys() != B.keys():
        return False
    for T in A:
        if len(A[T]) != len(B[T]):
            return False
        for a, b in zip(A[T], B[T]):
            if cmp_lo(a, b) != 0 or cmp_hi(a, b) != 0:
                return False
    return True


def state_delta(A, B):
    """B - A endpoint-wise, or None when the structures differ."""
    if A.keys() != B.keys():
        return None
    D = {}
    for T in A:
        if len(A[T]) != len(B[T]):
            return None
        row = []
        for a, b in zip(A[T], B[T]):
            if (a.lc, a.hc, a.lo is None, a.hi is None) != (b.lc, b.hc, b.lo is None, b.hi is None):
                return None
            row.append((None if a.lo is None else b.lo - a.lo, None if a.hi is None else b.hi - a.hi))
        D[T] = row
    return D


def state_shift(A, D, q):
    """A + q D."""
    return {T: tuple(Iv(None if a.lo is None else a.lo + d[0].scale(q), a.lc,
                        None if a.hi is None else a.hi + d[1].scale(q), a.hc) for a, d in zip(A[T], D[T]))
            for T in A}


def traced_rounds(G, S, p):
    global TRACE
    TRACE = []
    try:
        for _ in range(p):
            S = G.round(S)
        return S, TRACE
    finally:
        TRACE = None


def check_phase(G, S0, m0, ph, budget=2000):
    """(S(Q), delta) for a phase starting from S0 = W_m0, or CheckError (see the module doc)."""
    p, Q = ph.get("period"), ph.get("repeats")
    require(isinstance(p, int) and isinstance(Q, int) and p >= 1 and Q >= 1, "phase", "bad period/repeats %r" % ph)
    S1, _ = traced_rounds(G, S0, p)
    D = state_delta(S0, S1)
    require(D is not None, "phase", "at round %d: W_%d and W_%d differ in structure" % (m0, m0, m0 + p))
    runs = {}

    def at(q):  # the p rounds from S(q): (result, trace)
        if q not in runs:
            require(len(runs) < budget, "phase", "at round %d: more than %d traced runs needed" % (m0, budget))
            runs[q] = traced_rounds(G, state_shift(S0, D, q), p)
        return runs[q]

    def span(lo, hi):  # proves rounds^p(S(q)) = S(q+1) for lo <= q < hi
        for q in (lo, hi - 1):
            require(same_state(at(q)[0], state_shift(S0, D, q + 1)), "phase", "at round %d (period %d, repeats "
                    "%d): %d rounds from S(%d) do not give S(0) + %d delta" % (m0, p, Q, p, q, q + 1))
        if hi - lo > 2 and at(lo)[1] != at(hi - 1)[1]:
            mid = (lo + hi) // 2
            span(lo, mid)
            span(mid, hi)
        elif hi - lo == 2 or at(lo)[1] == at(hi - 1)[1]:
            return

    span(0, Q)
    return state_shift(S0, D, Q), D


def member(W, T, x):
    return T in W and contains(W[T], x)


class Run:
    """The survival sets recomputed round by round, with the answer's phases.

    outcome: ("empty", M) (W_M is the first empty state), ("fixpoint", m)
    (W_m == W_{m+1}, W_m kept in .last) or ("limit", m) after `limit` rounds
    computed one by one (rounds inside phases are not counted)."""

    def __init__(self, G, phases=(), horizon=None, start=None, limit=100000):
        self.horizon_W, self.survives = None, None
        phases = list(phases or [])
        for ph in phases:
            require(isinstance(ph, dict) and isinstance(ph.get("round"), int), "phase", "bad phase %r" % (ph,))
        m, W, prev = 0, dict(G.W0), None
        last_in = None  # the last round whose W_m holds the start
        explicit = 0  # rounds computed one by one (the limit counts these)
        while True:
            if start is not None and member(W, *start):
                last_in = m
            if horizon == m:
                self.horizon_W = W
            if not W:
                self.outcome = ("empty", m)
                break
            if prev is not None and equal_state(prev, W):
                self.outcome = ("fixpoint", m - 1)
                break
            if phases and phases[0]["round"] == m:
                ph = phases.pop(0)
                S0 = W
                SQ, D = check_phase(G, W, m, ph)
                p, Q = ph["period"], ph["repeats"]
                if all(d[0] is None or d[0].is_zero() for row in D.values() for d in row) and \
                        all(d[1] is None or d[1].is_zero() for row in D.values() for d in row):
                    # W_{m+p} = W_m: with W decreasing W_{m+1} = W_m, a fixpoint the next round finds
                    prev, W, m, explicit = W, G.round(W), m + 1, explicit + 1
                    continue
                if horizon is not None and m < horizon < m + Q * p:
                    q, r = divmod(horizon - m, p)
                    H = state_shift(S0, D, q)
                    for _ in range(r):
                        H = G.round(H)
                    self.horizon_W = H
                if start is not None and last_in == m and not member(SQ, *start):
                    last_in = self._last_member(G, S0, D, m, p, Q, start)
                prev, W, m = None, SQ, m + Q * p
                continue
            if phases and phases[0]["round"] <= m:
                raise CheckError("phase", "phase round %r is not after round %d" % (phases[0]["round"], m))
            if explicit >= limit:
                self.outcome = ("limit", m)
                break
            prev, W, m, explicit = W, G.round(W), m + 1, explicit + 1
        if phases:
            raise CheckError("phase", "phase at round %r lies beyond the end (%s at round %d)"
                             % (phases[0]["round"], *self.outcome))
        self.last = W if self.outcome[0] != "fixpoint" else prev
        decided = self.outcome[0] != "limit"
        if horizon is not None and self.horizon_W is None and decided:
            self.horizon_W = self.last  # W_m for every m past the end
        if start is not None:
            if self.outcome[0] == "fixpoint" and member(self.last, *start):
                self.survives = "forever"
            elif decided or last_in is None or last_in < m:
                self.survives = last_in
            # else: still alive at the limit, unknown (None)

    @staticmethod
    def _last_member(G, S0, D, m0, p, Q, start):
        """The last round in [m0, m0 + Q p) whose W holds the start (it is in S(0))."""
        lo, hi = 0, Q  # start in S(lo), not in S(hi) (membership only shrinks)
        while hi - lo > 1:
            mid = (lo + hi) // 2
            if member(state_shift(S0, D, mid), *start):
                lo = mid
            else:
                hi = mid
        W, m = state_shift(S0, D, lo), m0 + lo * p
        for _ in range(p - 1):
            W2 = G.round(W)
            if not member(W2, *start):
                break
            W, m = W2, m + 1
        return m


# ---------------------------------------------------------------- the checks
def triple(t, check):
    require(isinstance(t, list) and len(t) == 3 and all(isinstance(x, int) for x in t), check,
            "not a triple: %r" % (t,))
    return tuple(t)


def survivors_state(a, check):
    require(isinstance(a, list), check, "expected a list of {triple, W}")
    W = {}
    for e in a:
        T = triple(e.get("triple"), check)
        S = parse_set(e.get("W"))
        require(S and not any(is_empty(I) for I in S), check, "empty W for %s" % (list(T),))
        W[T] = S
    return W


def compare_state(mine, theirs, check):
    for T in sorted(set(mine) | set(theirs)):
        a, b = mine.get(T, ()), theirs.get(T, ())
        require(same_set(a, b), check, "W(%s): recomputed %s, answer %s"
                % (list(T), [I.text() for I in a] or "empty", [I.text() for I in b] or "empty"))


def compose(G, walk, check):
    """The steps of a closed or open walk of triples: (steps, slope, offset, domain)."""
    steps = [G.step(walk[t], walk[t + 1], check) for t in range(len(walk) - 1)]
    slope, offset = 1, Root()
    for st in steps:
        slope, offset = slope * st.slope, (offset if st.slope > 0 else -offset) + st.offset
    dom = FULL
    for st in reversed(steps):  # starts from which every later step is valid
        dom = None if dom is None or st.domain is None else meet(st.domain, preimage(dom, st.slope, st.offset))
    return steps, slope, offset, dom


def check_certificate(G, c):
    cyc = [triple(t, "certificate") for t in c.get("cycle") or []]
    require(len(cyc) >= 2 and cyc[0] == cyc[-1], "certificate", "the cycle is not a closed walk")
    _, slope, offset, dom = compose(G, cyc, "certificate")
    lap = c.get("lap") or {}
    require(lap.get("slope") == slope and parse_root(lap.get("offset")) == offset, "certificate",
            "lap map: recomputed x -> %d x + %s, answer %r" % (slope, offset.text(), lap))
    require(dom is not None, "certificate", "the lap is valid from no start")
    D = parse_interval(c.get("domain"))
    require(D.same(dom), "certificate", "domain: recomputed %s, answer %s" % (dom.text(), D.text()))
    J = parse_interval(c.get("invariant"))
    require(not is_empty(J) and subset((J,), (dom,)), "certificate", "the invariant is not inside the domain")
    require(image(J, slope, offset).same(J), "certificate", "lap(J) != J")
    if "lap_rotation" in c:
        check_rotation(walk_turn(G.P, cyc[1:]), c["lap_rotation"], "certificate")
    pos = positive_length((J,))
    require(c.get("positive_length") == pos, "certificate", "positive_length is %r" % c.get("positive_length"))
    return pos


def check_post_fixed(G, a):
    K = survivors_state(a, "post_fixed")
    require(all(T in G.r2 for T in K), "post_fixed", "a triple that is no node")
    FK = G.round(K)
    for T, S in K.items():
        require(subset(S, FK.get(T, ())), "post_fixed", "K(%s) is not inside F(K)" % (list(T),))
    require(any(positive_length(S) for S in K.values()), "post_fixed", "K has no interval of positive length")
    return K


def check_chain_steps(G, T, x, walk, check):
    """Follows the walk from (T, x): every step valid; returns the end (T, x)."""
    for T2 in walk:
        st = G.step(T, T2, check)
        require(st.domain is not None and contains((st.domain,), x), check,
                "the step %s -> %s is not valid from %s" % (list(T), list(T2), x.text()))
        T, x = T2, st.apply(x)
    return T, x


def check_chain(G, ch, steps_wanted):
    check = "longest_chain"
    require(isinstance(ch, dict), check, "missing")
    require(ch.get("steps") == steps_wanted, check, "steps is %r, empty_round - 1 = %d" % (ch.get("steps"), steps_wanted))
    if "triples" in ch or "positions" in ch:  # the explicit form
        tr = [triple(t, check) for t in ch.get("triples") or []]
        pos = [parse_root(x) for x in ch.get("positions") or []]
        require(len(tr) == len(pos) == steps_wanted + 1, check, "%d triples, %d positions for %d steps"
                % (len(tr), len(pos), steps_wanted))
        require(tr[0] in G.r2 and contains(G.W0[tr[0]], pos[0]), check, "the start is not in r2")
        for t in range(steps_wanted):
            T, x = check_chain_steps(G, tr[t], pos[t], [tr[t + 1]], check)
            require(x == pos[t + 1], check, "position %d: recomputed %s, answer %s" % (t + 1, x.text(), pos[t + 1].text()))
        if "rotation" in ch:
            check_rotation(walk_turn(G.P, tr[1:]), ch["rotation"], check)
    if "start" in ch or "segments" in ch:  # the compact form
        st = ch.get("start") or {}
        T, x = triple(st.get("triple"), check), parse_root(st.get("sigma"))
        require(T in G.r2 and contains(G.W0[T], x), check, "the start is not in r2")
        total, turn = 0, (0, (1, 0))
        for seg in ch.get("segments") or []:
            walk = [triple(t, check) for t in seg.get("triples") or []]
            R = seg.get("repeats", seg.get("repeat"))
            require(walk and isinstance(R, int) and R >= 1, check, "bad segment %r" % (seg,))
            total += len(walk) * R
            rep = times_angle(walk_turn(G.P, walk), R)  # every repetition turns the same (targets alone decide)
            turn = None if turn is None or rep is None else add_angle(turn, rep)
            T, x = check_chain_steps(G, T, x, walk, check)  # repetition 1 (from the previous node)
            if R == 1:
                continue
            # Repetitions 2..R are one closed walk from walk[-1]: a lap x -> slope x + c.
            _, slope, c, _ = compose(G, [walk[-1]] + walk, check)
            reps = R - 1
            at = lambda r: (x + c.scale(r)) if slope > 0 else (x if r % 2 == 0 else c - x)
            # Positions are affine in r (translation) or 2-periodic (reflection); domains are intervals.
            for r in sorted({0, reps - 1} if slope > 0 else {0, 1, reps - 2, reps - 1} - {-1}):
                if 0 <= r < reps:
                    check_chain_steps(G, walk[-1], at(r), walk, check)
            T, x = walk[-1], at(reps)
        require(total == steps_wanted, check, "the segments have %d steps, not %d" % (total, steps_wanted))
        if "rotation" in ch and turn is not None:  # (not checked for long laps of other angles)
            check_rotation(turn, ch["rotation"], check)


def check_basis(P, basis):
    """The answer's radicands span exactly the square classes of the edge lengths."""
    require(isinstance(basis, list) and basis and basis[0] == "1", "basis", "expected a list starting with \"1\"")
    mine = {r for L in P.L for r in L.c} | {1}
    theirs = set()
    for b in basis:
        x = Root.sqrt(parse_rational(b))
        require(len(x.c) == 1, "basis", "radicand %r is not positive" % b)
        r = next(iter(x.c))
        require(r not in theirs, "basis", "radicands in one square class: %r" % basis)
        theirs.add(r)
    require(mine == theirs, "basis", "%r does not span the edge lengths' square classes" % basis)


MAX_EXPLICIT = 100000  # rounds computed one by one (the oracle's max_rounds is at most 4096)


def check(query, answer):
    """Checks one answer; returns the list of what was checked or raises CheckError."""
    require(isinstance(answer, dict) and answer.get("op") == "robust", "answer", "not a robust answer")
    require("error" not in answer, "answer", "an error answer: %r" % answer.get("error"))
    P = Polygon(query.get("polygon"))
    G = Graph(P)
    done = []
    require(answer.get("nodes") == len(G.nodes), "nodes", "recomputed %d, answer %r" % (len(G.nodes), answer.get("nodes")))
    require(answer.get("links") == G.link_count, "links", "recomputed %d, answer %r" % (G.link_count, answer.get("links")))
    require(answer.get("n") in (None, P.n), "n", "answer %r for %d vertices" % (answer.get("n"), P.n))
    check_basis(P, answer.get("basis"))
    done.append("graph %d nodes %d links" % (len(G.nodes), G.link_count))

    horizon = answer.get("horizon")  # survivors null: the oracle's budget did not reach W_m (nothing to check)
    if isinstance(horizon, dict) and horizon.get("survivors") is None:
        horizon = None
    hm = horizon.get("steps") if isinstance(horizon, dict) else None
    start = None
    if answer.get("start_survives") is not None:  # null: unknown to the oracle
        st = query.get("start") or {}
        start = (triple(st.get("triple"), "start_survives"), parse_root(str(st.get("sigma"))))
    phases = answer.get("phases") or []
    verdict = answer.get("verdict")
    rounds = answer.get("rounds")
    require(isinstance(rounds, int) and rounds >= 1, "rounds", "bad rounds %r" % (rounds,))
    require(isinstance(phases, list) and all(isinstance(ph, dict) and all(isinstance(ph.get(f), int) and ph[f] >= 1
            for f in ("period", "repeats")) and isinstance(ph.get("round"), int) for ph in phases),
            "phase", "phases: expected [{round, period, repeats}] with positive integers")
    phased = sum(ph["period"] * ph["repeats"] for ph in phases)
    # The explicit rounds the answer claims (its rounds minus those its phases jump); a
    # run that stops there, when the answer's own rounds ran out (undecided, or robust
    # by a certificate before the fixpoint): its survivors are W_rounds.
    stopped = verdict == "undecided" or (verdict == "robust" and not answer.get("fixpoint"))
    require(rounds - phased <= MAX_EXPLICIT, "rounds", "%d rounds outside phases: more than certcheck computes (%d)"
            % (rounds - phased, MAX_EXPLICIT))
    run = Run(G, phases, horizon=hm, start=start, limit=max(rounds - phased, 0) + (0 if stopped else 2))
    kind, m = run.outcome
    if phases:
        done.append("%d phase(s)" % len(phases))
    survivors = survivors_state(answer.get("survivors"), "survivors")
    if verdict in ("robust", "zero_length"):
        proofs = []
        if answer.get("certificate"):
            pos = check_certificate(G, answer["certificate"])
            require(pos or verdict == "zero_length", "certificate", "a robust answer with a zero-length invariant")
            if pos:
                proofs.append("certificate")
            done.append("certificate (%d steps)" % (len(answer["certificate"]["cycle"]) - 1))
        if answer.get("post_fixed") is not None:
            check_post_fixed(G, answer["post_fixed"])
            proofs.append("post_fixed")
            done.append("post_fixed")
        if not stopped:
            require(kind == "fixpoint", "fixpoint", "the answer has a fixpoint, recomputed: %s at round %d" % run.outcome)
            compare_state(run.last, survivors, "survivors")
            pos = any(positive_length(S) for S in run.last.values())
            require(pos == (verdict == "robust"), "verdict", "%s, but W_inf %s positive length"
                    % (verdict, "has" if pos else "has no"))
            if pos:
                proofs.append("fixpoint")
            done.append("survivors at the fixpoint W_%d" % m)
        require(verdict == "zero_length" or proofs, "verdict", "robust without a certificate, post_fixed or fixpoint")
        require(kind != "empty", "verdict", "%s, but W_%d is empty" % (verdict, m))
    elif verdict == "not_robust":
        require(kind == "empty", "empty_round", "recomputed: %s at round %d" % run.outcome)
        require(answer.get("empty_round") == m, "empty_round", "recomputed %d, answer %r" % (m, answer.get("empty_round")))
        require(not survivors, "survivors", "not empty in a not_robust answer")
        require(not answer.get("certificate") and not answer.get("post_fixed"), "verdict", "not_robust with a proof of robustness")
        check_chain(G, answer.get("longest_chain"), m - 1)
        done.append("empty_round %d, longest chain of %d steps" % (m, m - 1))
    elif verdict == "undecided":
        require(not answer.get("certificate"), "verdict", "undecided with a certificate")
    else:
        raise CheckError("verdict", "unknown verdict %r" % (verdict,))
    if stopped:
        require(kind == "limit" and m == rounds, "rounds", "the answer stops at round %d, recomputed: %s at round %d"
                % (rounds, *run.outcome))
        compare_state(run.last, survivors, "survivors")
        done.append("survivors W_%d (rounds ran out)" % m)
    else:
        require(kind != "limit", "rounds", "no fixpoint or empty state within the answer's %d rounds" % rounds)
        want = m if kind == "empty" else m + 1  # the last round computed: W_M empty, or W_{m+1} == W_m
        require(answer.get("rounds") == want, "rounds", "recomputed %d, answer %r" % (want, answer.get("rounds")))
    require(answer.get("fixpoint") == (kind == "fixpoint"), "fixpoint", "answer %r, recomputed %s"
            % (answer.get("fixpoint"), kind))
    extra = None  # a run past the answer's rounds, for a horizon or a start they did not reach
    if (isinstance(hm, int) and run.horizon_W is None) or (start is not None and run.survives is None):
        extra = Run(G, phases, horizon=hm, start=start, limit=min(max(hm or 0, 4096) - phased + 2, MAX_EXPLICIT))
        run.horizon_W = run.horizon_W if run.horizon_W is not None else extra.horizon_W
        run.survives = run.survives if run.survives is not None else extra.survives
    if isinstance(horizon, dict):
        require(isinstance(hm, int) and hm >= 0, "horizon", "bad steps %r" % (hm,))
        require(run.horizon_W is not None, "horizon", "W_%d not reached" % hm)
        compare_state(run.horizon_W, survivors_state(horizon.get("survivors"), "horizon"), "horizon")
        done.append("horizon W_%d" % hm)
    if start is not None:
        require(start[0] in G.r2 and contains(G.W0[start[0]], start[1]), "start_survives",
                "the start is not in r2 of its triple")
        require(run.survives is not None, "start_survives", "not decided within 4096 rounds")
        got = answer["start_survives"]
        require(got == run.survives and type(got) is type(run.survives), "start_survives",
                "recomputed %r, answer %r" % (run.survives, got))
        done.append("start survives %s" % got)
    return ["%s: %s" % (verdict, done[0])] + done[1:]


# ---------------------------------------------------------------- the command
# What a malformed query or answer raises before a check can name it (reported as "input").
MALFORMED = (ValueError, KeyError, IndexError, TypeError, AttributeError, ZeroDivisionError)


def documents(text):
    """The JSON documents of a text: JSON lines, or pretty-printed documents one after another."""
    dec, i, out = json.JSONDecoder(), 0, []
    while True:
        while i < len(text) and text[i].isspace():
            i += 1
        if i == len(text):
            return out
        doc, i = dec.raw_decode(text, i)
        out.append(doc)


def as_query(doc):
    """A query, or the query of a corpus entry (its `input`)."""
    if isinstance(doc, dict) and "polygon" not in doc and isinstance(doc.get("input"), dict):
        return doc["input"]
    return doc


def ask(dexrot, queries):
    import subprocess
    text = "".join(json.dumps(q) + "\n" for q in queries)
    out = subprocess.run([dexrot, "oracle"], input=text, capture_output=True, text=True, check=True).stdout
    return [json.loads(l) for l in out.splitlines()]


def main(argv):
    import argparse
    ap = argparse.ArgumentParser(prog="certcheck.py", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter,
                                 epilog="Without --oracle the input alternates query, answer, query, answer ...")
    ap.add_argument("files", nargs="*", help="JSON files (default: stdin)")
    ap.add_argument("--oracle", metavar="DEXROT", help="every document is a query (or a corpus entry): "
                    "ask `DEXROT oracle` for the answers, then check them")
    args = ap.parse_args(argv[1:])
    try:
        docs = []
        for f in args.files or ["-"]:
            docs += documents(sys.stdin.read() if f == "-" else open(f).read())
        if args.oracle:
            queries = [as_query(d) for d in docs]
            pairs = list(zip(queries, ask(args.oracle, queries)))
        else:
            require(len(docs) % 2 == 0, "input", "%d JSON documents: expected query, answer pairs" % len(docs))
            pairs = [(as_query(q), a) for q, a in zip(docs[0::2], docs[1::2])]
        require(pairs, "input", "no query/answer pair")
    except CheckError as e:
        print("certcheck: FAILED: %s" % e)
        return 1
    except (OSError, ValueError) as e:
        print("certcheck: FAILED: input: %s" % e)
        return 1
    except Exception as e:  # the oracle could not be run
        print("certcheck: FAILED: input: %s: %s" % (type(e).__name__, e))
        return 1
    verdicts, what = {}, []
    for n, (q, a) in enumerate(pairs, 1):
        try:
            require(isinstance(q, dict), "input", "a query is not a JSON object")
            what = check(q, a)
        except CheckError as e:
            print("certcheck: FAILED (answer %d): %s" % (n, e))
            return 1
        except MALFORMED as e:
            print("certcheck: FAILED (answer %d): input: %s: %s" % (n, type(e).__name__, e))
            return 1
        verdicts[a["verdict"]] = verdicts.get(a["verdict"], 0) + 1
    if len(pairs) == 1:
        print("certcheck: OK (%s)" % "; ".join(what))
    else:
        print("certcheck: OK (%d answers: %s)" % (len(pairs), ", ".join("%s %d" % kv for kv in sorted(verdicts.items()))))
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv))
