"""Exact sums of square roots of rationals: c0 + c1 sqrt(r1) + ... + cm sqrt(rm).

Standard library only (fractions, math.isqrt). A Root is a dict from a radicand
(an integer > 1, or 1 for the rational part) to a nonzero Fraction. Radicands
are registered once per process in REGISTRY: every new radicand is reduced by
trial division of small square factors, and compared with each registered one
(r and s are in the same square class iff r*s is a perfect square). So no two
registered radicands are in the same square class and none is a square; square
roots of rationals in pairwise distinct square classes are linearly independent
over Q (Besicovitch 1940), hence the representation is canonical and x == 0 is
a coefficient test. The sign of a nonzero x is decided by bracketing each
sqrt(r) between isqrt(r 4^p) / 2^p and (isqrt(r 4^p) + 1) / 2^p, doubling p
until the bracket of the sum excludes 0 (it must, x being nonzero).

Only additions and rational multiples are needed (the survival sets only add
edge lengths), so there is no product of two Roots.
"""
from fractions import Fraction
from math import isqrt


def _square_split(m):
    """(s, f) with m = s^2 f, small square factors pulled out of f."""
    s, f, p = 1, m, 2
    while p <= 1000 and p * p <= f:
        while f % (p * p) == 0:
            f //= p * p
            s *= p
        p += 1 if p == 2 else 2
    t = isqrt(f)
    if t * t == f:
        return s * t, 1
    return s, f


class _Registry:
    def __init__(self):
        self.radicands = []
        self._approx = {}

    def sqrt(self, q):
        """sqrt(q) for a rational q >= 0 as (coefficient, radicand)."""
        q = Fraction(q)
        if q < 0:
            raise ValueError("square root of a negative number")
        if q == 0:
            return Fraction(0), 1
        m = q.numerator * q.denominator  # sqrt(p/d) = sqrt(p d) / d
        s, f = _square_split(m)
        lam = Fraction(s, q.denominator)
        if f == 1:
            return lam, 1
        for r in self.radicands:
            t = isqrt(f * r)
            if t * t == f * r:  # same square class: sqrt(f) = t / r sqrt(r)
                return lam * Fraction(t, r), r
        self.radicands.append(f)
        return lam, f

    def approx(self, r, p):
        key = (r, p)
        a = self._approx.get(key)
        if a is None:
            a = isqrt(r << (2 * p))
            self._approx[key] = a
        return a


REGISTRY = _Registry()


class Root:
    """An exact element of Q(sqrt r1, ..., sqrt rm), kept as a canonical sum."""
    __slots__ = ("c",)

    def __init__(self, c=None):
        self.c = c if c is not None else {}

    @staticmethod
    def rational(q):
        q = Fraction(q)
        return Root({1: q} if q else {})

    @staticmethod
    def sqrt(q):
        lam, r = REGISTRY.sqrt(q)
        return Root({r: lam} if lam else {})

    def __add__(self, o):
        c = dict(self.c)
        for r, v in o.c.items():
            w = c.get(r, 0) + v
            if w:
                c[r] = w
            else:
                c.pop(r, None)
        return Root(c)

    def __neg__(self):
        return Root({r: -v for r, v in self.c.items()})

    def __sub__(self, o):
        c = dict(self.c)
        for r, v in o.c.items():
            w = c.get(r, 0) - v
            if w:
                c[r] = w
            else:
                c.pop(r, None)
        return Root(c)

    def scale(self, q):
        q = Fraction(q)
        if not q:
            return Root()
        return Root({r: v * q for r, v in self.c.items()})

    def is_zero(self):
        return not self.c

    def __eq__(self, o):
        return isinstance(o, Root) and self.c == o.c

    def __hash__(self):
        return hash(frozenset(self.c.items()))

    def sign(self):
        """-1, 0 or +1, exactly."""
        if not self.c:
            return 0
        if len(self.c) == 1 and 1 in self.c:
            return 1 if self.c[1] > 0 else -1
        if len(self.c) == 1:
            return 1 if next(iter(self.c.values())) > 0 else -1
        p = 32
        while True:
            lo = hi = Fraction(0)
            scale = 1 << p
            for r, v in self.c.items():
                if r == 1:
                    lo += v
                    hi += v
                    continue
                a = REGISTRY.approx(r, p)
                lo_t, hi_t = v * Fraction(a, scale), v * Fraction(a + 1, scale)
                if v < 0:
                    lo_t, hi_t = hi_t, lo_t
                lo += lo_t
                hi += hi_t
            if lo > 0:
                return 1
            if hi < 0:
                return -1
            p *= 2

    def text(self):
        """The oracle's notation: "3", "2*sqrt(5)", "1/2 - 3/4*sqrt(7) + sqrt(2)"."""
        if not self.c:
            return "0"
        out = ""
        for r in sorted(self.c, key=lambda r: (r != 1, REGISTRY.radicands.index(r) if r != 1 else 0)):
            v = self.c[r]
            mag = abs(v)
            mag_t = str(mag.numerator) if mag.denominator == 1 else "%d/%d" % (mag.numerator, mag.denominator)
            term = mag_t if r == 1 else ("sqrt(%d)" % r if mag == 1 else "%s*sqrt(%d)" % (mag_t, r))
            if not out:
                out = ("-" if v < 0 else "") + term
            else:
                out += (" - " if v < 0 else " + ") + term
        return out

    __repr__ = text


def parse_rational(s):
    """"3", "-3/4", "0.125": exactly."""
    s = s.strip()
    if not s:
        raise ValueError("empty number")
    return Fraction(s)


def parse_root(s):
    """Parses the oracle's notation: terms q, sqrt(r), q*sqrt(r) joined by ' + ' / ' - '."""
    if not isinstance(s, str):
        raise ValueError("expected a number as text, got %r" % (s,))
    t = s.replace(" ", "")
    if not t:
        raise ValueError("empty number")
    terms, i, sign = [], 0, 1
    if t[0] in "+-":
        sign = -1 if t[0] == "-" else 1
        i = 1
    start = i
    while i <= len(t):
        if i == len(t) or (t[i] in "+-" and i > start and t[i - 1] not in "eE/"):
            terms.append((sign, t[start:i]))
            if i < len(t):
                sign = -1 if t[i] == "-" else 1
            start = i + 1
        i += 1
    x = Root()
    for sg, term in terms:
        if not term:
            raise ValueError("malformed number %r" % s)
        if "sqrt(" in term:
            coef, _, rest = term.partition("sqrt(")
            if not rest.endswith(")"):
                raise ValueError("malformed number %r" % s)
            if coef:
                if not coef.endswith("*"):
                    raise ValueError("malformed number %r" % s)
                q = parse_rational(coef[:-1])
            else:
                q = Fraction(1)
            r = int(rest[:-1])
            if r <= 0:
                raise ValueError("malformed radicand in %r" % s)
            x = x + Root.sqrt(r).scale(q * sg)
        else:
            x = x + Root.rational(parse_rational(term) * sg)
    return x
