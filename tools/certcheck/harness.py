"""Shared by certcheck's tests: the robust queries of the corpus, a generated
sample of polygons, and asking `dexrot oracle` for their answers."""
import glob
import json
import os
import random
import sys
from fractions import Fraction

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import certcheck  # noqa: E402


def corpus_queries(root):
    """(name, query) for every corpus entry whose input is a robust query, and
    every robust query line of the oracle's fuzz corpus that the oracle answers."""
    out = []
    for path in sorted(glob.glob(os.path.join(root, "corpus", "counterexamples", "**", "*.json"), recursive=True)):
        with open(path) as f:
            entry = json.load(f)
        q = entry.get("input")
        if isinstance(q, dict) and q.get("op") == "robust":
            out.append((os.path.relpath(path, root), {"op": "robust", "polygon": q["polygon"]}))
    for path in sorted(glob.glob(os.path.join(root, "corpus", "fuzz", "*", "*"))):
        try:
            with open(path, encoding="utf-8") as f:
                lines = f.read().splitlines()
        except (UnicodeDecodeError, OSError):
            continue
        for line in lines:
            try:
                q = json.loads(line)
            except ValueError:
                continue
            if isinstance(q, dict) and q.get("op") == "robust" and isinstance(q.get("polygon"), list):
                out.append((os.path.relpath(path, root), q))
    return out


def _hull(pts):
    pts = sorted(set(pts))
    if len(pts) < 3:
        return pts

    def turn(o, a, b):
        return (a[0] - o[0]) * (b[1] - o[1]) - (a[1] - o[1]) * (b[0] - o[0])
    lower, upper = [], []
    for p in pts:
        while len(lower) >= 2 and turn(lower[-2], lower[-1], p) <= 0:
            lower.pop()
        lower.append(p)
    for p in reversed(pts):
        while len(upper) >= 2 and turn(upper[-2], upper[-1], p) <= 0:
            upper.pop()
        upper.append(p)
    return lower[:-1] + upper[:-1]


def _text(p):
    return [str(Fraction(c)) for c in p]


def _tangential(ts, scale):
    """The polygon circumscribed about the circle of radius `scale` touching it at the
    rational points of half-angle tangents ts (increasing): rational vertices."""
    pts = [((1 - t * t) / (1 + t * t), 2 * t / (1 + t * t)) for t in ts]
    verts = []
    for a, b in zip(pts, pts[1:] + pts[:1]):
        det = a[0] * b[1] - a[1] * b[0]  # x.a = 1 and x.b = 1
        verts.append(((b[1] - a[1]) / det * scale, (a[0] - b[0]) / det * scale))
    return verts


def sample_queries(count=50, seed=18):
    """(name, query): triangles, quadrilaterals, rectangles ((w+1) x w for w = 10, 100),
    tangential polygons, pentagons; about half with irrational edge lengths."""
    rng = random.Random(seed)
    polys = [("3-4-5", [(0, 0), (3, 0), (0, 4)]), ("7-0-2-5", [(0, 0), (7, 0), (2, 5)]),
             ("obtuse", [(0, 0), (9, 0), (10, 2)]), ("equilateral-ish", [(0, 0), (8, 0), (4, 7)]),
             ("square", [(0, 0), (5, 0), (5, 5), (0, 5)]), ("rect 2x1", [(0, 0), (2, 0), (2, 1), (0, 1)])]
    for w in (2, 10, 100, 1000):
        polys.append(("rect %dx%d" % (w + 1, w), [(0, 0), (w + 1, 0), (w + 1, w), (0, w)]))
    # pusher_sweep decides here (without it W_1 would not be empty): found by a search of 3000 hulls
    polys.append(("pusher_sweep decides", [(-7, -7), (6, -8), (9, 3), (8, 8), (-6, 6), (-7, 5)]))
    polys.append(("rhombus", [(0, 0), (5, 0), (8, 4), (3, 4)]))
    polys.append(("kite", [(0, 0), (4, -3), (8, 0), (4, 6)]))
    polys.append(("parallelogram", [(0, 0), (4, 0), (5, 2), (1, 2)]))
    for ts in ([Fraction(-3), Fraction(-1, 3), Fraction(1, 2), Fraction(2)],
               [Fraction(-2), Fraction(-1, 2), Fraction(1, 4), Fraction(1), Fraction(3)],
               [Fraction(-4), Fraction(-1), Fraction(0), Fraction(1, 2), Fraction(2)]):
        polys.append(("tangential %d" % len(ts), _tangential(ts, 6)))
    while len(polys) < count:
        k = len(polys) % 3
        n = 3 if k == 0 else (4 if k == 1 else 5)
        pts = [(rng.randint(-6, 6), rng.randint(-6, 6)) for _ in range(n + 1)]
        h = _hull(pts)
        if len(h) in (3, 4, 5):
            polys.append(("hull %d" % len(polys), h))
    out = [(name, {"op": "robust", "polygon": [_text(p) for p in poly]}) for name, poly in polys[:count]]
    for name, query in out:
        if name == "rect 1001x1000":
            query["max_rounds"] = 4096  # its chains die after 2000 steps
    return out


def ask_oracle(dexrot, queries):
    """The oracle's answers to the queries (one process, JSON lines)."""
    answers = certcheck.ask(dexrot, queries)
    assert len(answers) == len(queries), "the oracle gave %d answers to %d queries" % (len(answers), len(queries))
    return answers
