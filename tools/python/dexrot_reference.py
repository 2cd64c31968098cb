"""A pure-Python reference of the oracle's `motion` and `track` (fractions.Fraction).

The same formulas as the core (SPEC 1, Lemmas 1-2; core/include/dexrot/grip.hpp,
tracking.hpp), written plainly on Python's exact rationals: what a planner in
Python would write without dexrot. It validates what the oracle validates on a
good query (strictly convex counterclockwise polygon, two different
non-parallel edges, P on e_i and Q on e_j, k another edge) and answers with the
oracle's out fields; it does not reproduce the oracle's error messages (a bad
query raises ValueError).

Used by tools/python/tests/test_reference.py (its answers equal the oracle's on
varied grips) and by tools/python/bench_side_by_side.py (the speed yardstick of
README "Speed").
"""
import math
import random
from fractions import Fraction

__all__ = ["answer", "text", "random_queries"]


def text(x):
    """A rational as the oracle prints it: "p/q", or "p" when q = 1."""
    return str(x)


def rational(v):
    """A query's rational: Fraction, int or a "p/q" string."""
    if isinstance(v, Fraction):
        return v
    if isinstance(v, (int, str)) and not isinstance(v, bool):
        return Fraction(v)
    raise ValueError("not a rational: %r" % (v,))


def cross(ax, ay, bx, by):
    return ax * by - ay * bx


def half(x, y):
    """0 for arg in [0, pi), 1 for [pi, 2 pi)."""
    return 0 if (y > 0 or (y == 0 and x > 0)) else 1


def check_polygon(v):
    n = len(v)
    if n < 3:
        raise ValueError("degenerate")
    d = [(v[(a + 1) % n][0] - v[a][0], v[(a + 1) % n][1] - v[a][1]) for a in range(n)]
    if any(dx == 0 and dy == 0 for dx, dy in d):
        raise ValueError("degenerate")
    wraps = 0
    for a in range(n):
        (ax, ay), (bx, by) = d[a], d[(a + 1) % n]
        turn = cross(ax, ay, bx, by)
        if turn <= 0:
            raise ValueError("not strictly convex counterclockwise")
        if half(ax, ay) > half(bx, by):
            wraps += 1
    if wraps != 1:
        raise ValueError("not convex")
    return d


def on_edge(v, d, e, p):
    dx, dy = d[e]
    rx, ry = p[0] - v[e][0], p[1] - v[e][1]
    if cross(dx, dy, rx, ry) != 0:
        return False
    s = (rx * dx + ry * dy) / (dx * dx + dy * dy)
    return 0 <= s <= 1


class Grip:
    """Polygon, fixed fingers P on e_i and Q on e_j, validated."""

    def __init__(self, polygon, i, j, P, Q):
        v = [(rational(x), rational(y)) for x, y in polygon]
        d = check_polygon(v)
        n = len(v)
        if not (0 <= i < n and 0 <= j < n) or i == j:
            raise ValueError("bad_index")
        if cross(*d[i], *d[j]) == 0:
            raise ValueError("parallel_edges")
        P = (rational(P[0]), rational(P[1]))
        Q = (rational(Q[0]), rational(Q[1]))
        if not on_edge(v, d, i, P) or not on_edge(v, d, j, Q):
            raise ValueError("not_on_edge")
        self.v, self.d, self.i, self.j, self.P, self.Q = v, d, i, j, P, Q
        # Outward normals n = (d.y, -d.x) and the lines n . x = c of e_i, e_j.
        self.ni = (d[i][1], -d[i][0])
        self.nj = (d[j][1], -d[j][0])
        self.ci = self.ni[0] * v[i][0] + self.ni[1] * v[i][1]
        self.cj = self.nj[0] * v[j][0] + self.nj[1] * v[j][1]
        # X in the body frame: the lines e_i and e_j meet there.
        det = cross(*self.ni, *self.nj)
        self.X = ((self.ci * self.nj[1] - self.cj * self.ni[1]) / det,
                  (self.ni[0] * self.cj - self.nj[0] * self.ci) / det)

    def edge_parameter(self, e, p):
        dx, dy = self.d[e]
        return ((p[0] - self.v[e][0]) * dx + (p[1] - self.v[e][1]) * dy) / (dx * dx + dy * dy)


def pose(g, t):
    """Lemma 1: rotation (c, s) of half-angle tangent t and the translation u."""
    w = 1 + t * t
    c, s = (1 - t * t) / w, 2 * t / w
    a = (c * g.ni[0] - s * g.ni[1], s * g.ni[0] + c * g.ni[1])  # R n_i
    b = (c * g.nj[0] - s * g.nj[1], s * g.nj[0] + c * g.nj[1])  # R n_j
    r1 = a[0] * g.P[0] + a[1] * g.P[1] - g.ci
    r2 = b[0] * g.Q[0] + b[1] * g.Q[1] - g.cj
    det = cross(*a, *b)
    u = ((r1 * b[1] - r2 * a[1]) / det, (a[0] * r2 - b[0] * r1) / det)
    return c, s, u, a, b


def to_plane(c, s, u, p):
    return (c * p[0] - s * p[1] + u[0], s * p[0] + c * p[1] + u[1])


def to_body(c, s, u, p):
    x, y = p[0] - u[0], p[1] - u[1]
    return (c * x + s * y, -s * x + c * y)


def foot(p, q, dx, dy):
    """The foot of p on the line through q with direction (dx, dy)."""
    lam = ((p[0] - q[0]) * dx + (p[1] - q[1]) * dy) / (dx * dx + dy * dy)
    return (q[0] + lam * dx, q[1] + lam * dy)


def motion_values(g, t):
    c, s, u, a, b = pose(g, t)
    # G: the force lines P + l a and Q + m b meet there.
    lam = cross(g.Q[0] - g.P[0], g.Q[1] - g.P[1], *b) / cross(*a, *b)
    G = (g.P[0] + lam * a[0], g.P[1] + lam * a[1])
    X = to_plane(c, s, u, g.X)
    sP = g.edge_parameter(g.i, to_body(c, s, u, g.P))
    sQ = g.edge_parameter(g.j, to_body(c, s, u, g.Q))
    return {"u": u, "R": (c, s), "G": G, "X": X, "sP": sP, "sQ": sQ}, (c, s, u)


def track_values(g, k, t):
    if not (0 <= k < len(g.v)) or k in (g.i, g.j):
        raise ValueError("bad_index")
    out, (c, s, u) = motion_values(g, t)
    G, X = out["G"], out["X"]
    dk = g.d[k]
    vk = to_plane(c, s, u, g.v[k])
    rdk = (c * dk[0] - s * dk[1], s * dk[0] + c * dk[1])  # e_k's direction in the plane
    M = foot(G, vk, *rdk)
    D = foot(X, G, rdk[1], -rdk[0])  # the force line through G along the plane normal of e_k
    out["M"], out["D"] = M, D
    out["sM"] = g.edge_parameter(k, to_body(c, s, u, M))
    h = cross(dk[0], dk[1], g.X[0] - g.v[k][0], g.X[1] - g.v[k][1])
    out["h2"] = h * h / (dk[0] * dk[0] + dk[1] * dk[1])
    return out


def as_answer(values, convert):
    out = {}
    for key, x in values.items():
        out[key] = [convert(x[0]), convert(x[1])] if isinstance(x, tuple) else convert(x)
    return out


def answer(query, fractions=False, grip_cache=None):
    """The oracle's answer dict to a good `motion` or `track` query dict.

    grip_cache: an optional one-entry dict (the oracle's "Repeated grips":
    the validated grip is reused while queries repeat polygon, i, j, P, Q)."""
    key = (query["polygon"], query["i"], query["j"], query["P"], query["Q"])
    if grip_cache is not None and grip_cache.get("key") == key:
        g = grip_cache["grip"]
    else:
        g = Grip(*key)
        if grip_cache is not None:
            grip_cache["key"], grip_cache["grip"] = key, g
    t = rational(query["t"])
    op = query["op"]
    values = motion_values(g, t)[0] if op == "motion" else track_values(g, query["k"], t)
    out = as_answer(values, (lambda x: x) if fractions else text)
    out["op"] = op
    if "id" in query:
        out["id"] = query["id"]
    return out


# ---- varied grips: the queries of the side-by-side measurements and tests ----

def _circle_point(rng):
    """A rational point of the unit circle, from a random half-angle tangent."""
    s = Fraction(rng.randint(-40, 40), rng.randint(1, 20))
    w = 1 + s * s
    return ((1 - s * s) / w, 2 * s / w)


def random_grip(rng):
    """A random good grip: a polygon of 3 to 6 rational points on a circle
    (so strictly convex), counterclockwise, scaled and shifted; two
    non-parallel edges i, j with P on e_i and Q on e_j; a third edge k."""
    while True:
        n = rng.randint(3, 6)
        pts = {_circle_point(rng) for _ in range(n)}
        if len(pts) < 3:
            continue
        pts = sorted(pts, key=lambda p: math.atan2(p[1], p[0]))
        r = rng.randint(1, 9)
        cx, cy = Fraction(rng.randint(-9, 9), rng.randint(1, 4)), Fraction(rng.randint(-9, 9), rng.randint(1, 4))
        v = [(cx + r * x, cy + r * y) for x, y in pts]
        n = len(v)
        try:
            d = check_polygon(v)
        except ValueError:
            continue
        i, j = rng.sample(range(n), 2)
        if cross(*d[i], *d[j]) == 0:
            continue
        others = [e for e in range(n) if e not in (i, j)]
        if not others:
            continue
        k = rng.choice(others)

        def on(e):
            a = Fraction(rng.randint(0, 8), 8)
            return (v[e][0] + a * d[e][0], v[e][1] + a * d[e][1])

        return {"polygon": v, "i": i, "j": j, "k": k, "P": on(i), "Q": on(j)}


def random_queries(count, seed=1, op="motion", grips=200, as_text=True):
    """`count` queries of op `motion` or `track`, cycling through `grips`
    random grips (so consecutive queries never repeat a grip when grips > 1),
    t = p/q with p in -9..9 and q in 1..20. Rationals as "p/q" strings
    (as_text) or Fractions."""
    rng = random.Random(seed)
    pool = [random_grip(rng) for _ in range(grips)]
    conv = text if as_text else (lambda x: x)
    out = []
    for n in range(count):
        g = pool[n % grips]
        q = {"op": op, "id": n,
             "polygon": [[conv(x), conv(y)] for x, y in g["polygon"]],
             "i": g["i"], "j": g["j"],
             "P": [conv(g["P"][0]), conv(g["P"][1])], "Q": [conv(g["Q"][0]), conv(g["Q"][1])],
             "t": conv(Fraction(rng.randint(-9, 9), rng.randint(1, 20)))}
        if op == "track":
            q["k"] = g["k"]
        out.append(q)
    return out
