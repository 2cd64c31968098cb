// friction.hpp - exact force closure of Coulomb point contacts (SPEC 2e) and
// the critical friction coefficient.
//
// A contact pushing along n at c with friction coefficient mu >= 0 can apply
// any force in the cone spanned by n + mu n_perp and n - mu n_perp, n_perp =
// (-n.y, n.x) (same length as n, so rational mu gives rational edges). Its
// wrenches are those of the two edges (one wrench, today's, when mu = 0), so
// frictional force closure is force_closure.hpp's positive-span test on them.
//
// The critical coefficient mu* of contacts sharing one mu: each edge wrench is
// A + mu B or A - mu B, linear in mu, so each 3x3 determinant of edge wrenches
// is a polynomial of degree <= 3 in mu. Positive spanning is decided by the
// signs of those determinants (positively_spans_by_signs), so it is constant
// between consecutive roots; force closure is monotone in mu (the cones grow),
// so mu* is 0 or one of those roots, found by bisection over the sorted
// distinct roots (real algebraic numbers of degree <= 3, kept as a
// square-free polynomial with an isolating interval, compared exactly with
// polynomial gcds and Sturm sequences). No floating point anywhere.
#pragma once

#include "dexrot/bracket.hpp"
#include "dexrot/force_closure.hpp"

#include <algorithm>
#include <array>
#include <cstddef>
#include <numeric>
#include <optional>
#include <utility>
#include <vector>

namespace dexrot {

// ------------------------------------------------------------ cones and tests

/// The two edge directions of the friction cone: push + mu n_perp, push - mu n_perp.
template <class FT>
std::array<Vec2<FT>, 2> cone_edges(const Vec2<FT>& push, const FT& mu) {
  Vec2<FT> np = perp_ccw(push);
  return {Vec2<FT>{push.x + mu * np.x, push.y + mu * np.y}, Vec2<FT>{push.x - mu * np.x, push.y - mu * np.y}};
}

/// The wrenches of contact c with coefficient mu: today's one wrench when mu = 0,
/// else the wrenches of the two cone edges (in cone_edges' order).
template <class FT>
std::vector<Wrench<FT>> friction_wrenches(const PointContact<FT>& c, const FT& mu) {
  if (sign_of(mu) == Sign::zero) return {contact_wrench(c)};
  auto e = cone_edges(c.push, mu);
  return {contact_wrench(PointContact<FT>{c.point, e[0]}), contact_wrench(PointContact<FT>{c.point, e[1]})};
}

/// Every contact's wrenches, in contact order; mu[a] belongs to contacts[a].
template <class FT>
std::vector<Wrench<FT>> friction_wrenches(const std::vector<PointContact<FT>>& contacts, const std::vector<FT>& mu) {
  std::vector<Wrench<FT>> w;
  for (std::size_t a = 0; a < contacts.size(); ++a)
    for (auto& x : friction_wrenches(contacts[a], mu[a])) w.push_back(std::move(x));
  return w;
}

/// Frictional force closure (mu per contact), exactly.
template <class FT>
bool is_force_closure(const std::vector<PointContact<FT>>& contacts, const std::vector<FT>& mu) {
  return positively_spans(friction_wrenches(contacts, mu));
}

/// Frictional force closure with one shared mu.
template <class FT>
bool is_force_closure_shared(const std::vector<PointContact<FT>>& contacts, const FT& mu) {
  return is_force_closure(contacts, std::vector<FT>(contacts.size(), mu));
}

/// v lies strictly inside the friction cone of (push, mu): v.n > 0 and
/// |v.n_perp| < mu v.n (empty when mu = 0).
template <class FT>
bool strictly_inside_cone(const Vec2<FT>& v, const Vec2<FT>& push, const FT& mu) {
  FT a = dot(v, push), b = dot(v, perp_ccw(push));
  if (sign_of(a) != Sign::positive) return false;
  FT ma = mu * a;
  return b < ma && -ma < b;
}

/// Nguyen's two-finger criterion: the segment between the contacts lies
/// strictly inside both friction cones (c2 - c1 in cone 1, c1 - c2 in cone 2).
template <class FT>
bool nguyen_two_finger(const PointContact<FT>& c1, const FT& mu1, const PointContact<FT>& c2, const FT& mu2) {
  Vec2<FT> d = c2.point - c1.point;
  return strictly_inside_cone(d, c1.push, mu1) && strictly_inside_cone(Vec2<FT>{-d.x, -d.y}, c2.push, mu2);
}

/// Positive spanning of n vectors of R^3 decided from the signs of their 3x3
/// determinants alone (det_sign(a, b, c) = sign det(w_a, w_b, w_c), any order):
/// force closure iff rank 3 and, for every independent pair a, b, the signs of
/// det(w_a, w_b, w_c) over c take both values (the same candidates y = w_a x w_b
/// as unresisted_direction, with y . w_c = det(w_a, w_b, w_c)).
template <class SignFn>
bool positively_spans_by_signs(std::size_t n, SignFn det_sign) {
  bool rank3 = false;
  for (std::size_t a = 0; a < n && !rank3; ++a)
    for (std::size_t b = a + 1; b < n && !rank3; ++b)
      for (std::size_t c = b + 1; c < n && !rank3; ++c) rank3 = det_sign(a, b, c) != Sign::zero;
  if (!rank3) return false;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) {
      bool pos = false, neg = false;
      for (std::size_t c = 0; c < n; ++c) {
        if (c == a || c == b) continue;
        Sign s = det_sign(a, b, c);
        pos |= s == Sign::positive;
        neg |= s == Sign::negative;
      }
      if (pos != neg) return false;  // independent pair with one-sided signs: y = +-(w_a x w_b) is unresisted
    }
  return true;
}

template <class FT>
FT det3(const Wrench<FT>& a, const Wrench<FT>& b, const Wrench<FT>& c) {
  return dot3(a, cross3(b, c));
}

// ---------------------------------------------------------------- polynomials

/// A polynomial with coefficients in FT, lowest degree first, no trailing zeros
/// (the zero polynomial is empty).
template <class FT>
using Poly = std::vector<FT>;

template <class FT>
Poly<FT> trimmed(Poly<FT> p) {
  while (!p.empty() && sign_of(p.back()) == Sign::zero) p.pop_back();
  return p;
}

template <class FT>
int degree(const Poly<FT>& p) {
  return static_cast<int>(p.size()) - 1;
}

template <class FT>
FT evaluate(const Poly<FT>& p, const FT& x) {
  FT v(0);
  for (std::size_t i = p.size(); i-- > 0;) v = v * x + p[i];
  return v;
}

/// The integer type of FT's numerators (mpz_int, cpp_int).
template <class FT>
using IntOf = std::decay_t<decltype(boost::multiprecision::numerator(std::declval<FT>()))>;

/// p times the lcm of its coefficients' denominators: integer coefficients.
template <class FT>
std::vector<IntOf<FT>> integer_coefficients(const Poly<FT>& p) {
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  using Int = IntOf<FT>;
  Int l(1);
  for (const auto& c : p) l = boost::multiprecision::lcm(l, Int(denominator(c)));
  std::vector<Int> out;
  for (const auto& c : p) out.push_back(Int(Int(numerator(c)) * Int(l / Int(denominator(c)))));
  return out;
}

/// Sign of a(x) for integer coefficients a and x = n/d (d > 0): the sign of
/// sum a_i n^i d^(deg-i), in integers (no gcd per operation, unlike rational
/// Horner at a long x).
template <class FT>
Sign psign_int(const std::vector<IntOf<FT>>& a, const FT& x) {
  using Int = IntOf<FT>;
  if (a.empty()) return Sign::zero;
  const Int n(boost::multiprecision::numerator(x)), d(boost::multiprecision::denominator(x));
  Int v = a.back(), dp(1);
  for (std::size_t i = a.size() - 1; i-- > 0;) {
    dp *= d;
    v = Int(v * n) + Int(a[i] * dp);
  }
  return v > 0 ? Sign::positive : (v < 0 ? Sign::negative : Sign::zero);
}

/// Sign of p(x), exactly.
template <class FT>
Sign psign(const Poly<FT>& p, const FT& x) {
  return psign_int(integer_coefficients(p), x);
}

template <class FT>
Poly<FT> derivative(const Poly<FT>& p) {
  Poly<FT> d;
  for (std::size_t i = 1; i < p.size(); ++i) d.push_back(p[i] * FT(static_cast<long>(i)));
  return trimmed(d);
}

template <class FT>
Poly<FT> monic(Poly<FT> p) {
  if (p.empty()) return p;
  FT lead = p.back();
  for (auto& c : p) c /= lead;
  return p;
}

/// Quotient and remainder of a / b (b nonzero).
template <class FT>
std::pair<Poly<FT>, Poly<FT>> divide(Poly<FT> a, const Poly<FT>& b) {
  a = trimmed(std::move(a));
  if (degree(a) < degree(b)) return {Poly<FT>{}, a};
  Poly<FT> q(a.size() - b.size() + 1, FT(0));
  while (!a.empty() && degree(a) >= degree(b)) {
    std::size_t shift = a.size() - b.size();
    FT f = a.back() / b.back();
    q[shift] = f;
    for (std::size_t i = 0; i < b.size(); ++i) a[i + shift] -= f * b[i];
    a.pop_back();  // its leading coefficient is now exactly zero
    a = trimmed(std::move(a));
  }
  return {trimmed(q), a};
}

/// Monic gcd (the zero polynomial when both are zero).
template <class FT>
Poly<FT> poly_gcd(Poly<FT> a, Poly<FT> b) {
  a = trimmed(std::move(a));
  b = trimmed(std::move(b));
  while (!b.empty()) {
    Poly<FT> r = divide(a, b).second;
    a = std::move(b);
    b = std::move(r);
  }
  return monic(a);
}

/// The monic square-free part p / gcd(p, p').
template <class FT>
Poly<FT> square_free(const Poly<FT>& p) {
  if (degree(p) < 1) return monic(p);
  return monic(divide(p, poly_gcd(p, derivative(p))).first);
}

/// The Sturm sequence of p.
template <class FT>
std::vector<Poly<FT>> sturm_sequence(const Poly<FT>& p) {
  std::vector<Poly<FT>> s{trimmed(p)};
  Poly<FT> d = derivative(s[0]);
  if (d.empty()) return s;
  s.push_back(d);
  while (true) {
    Poly<FT> r = divide(s[s.size() - 2], s.back()).second;
    if (r.empty()) break;
    for (auto& c : r) c = -c;
    s.push_back(std::move(r));
  }
  return s;
}

template <class FT>
int sign_changes(const std::vector<Poly<FT>>& sturm, const FT& x) {
  int changes = 0;
  Sign last = Sign::zero;
  for (const auto& p : sturm) {
    Sign s = psign(p, x);
    if (s == Sign::zero) continue;
    if (last != Sign::zero && s != last) ++changes;
    last = s;
  }
  return changes;
}

/// Distinct roots of square-free p in the open (a, b), neither a root of p.
template <class FT>
int roots_between(const std::vector<Poly<FT>>& sturm, const FT& a, const FT& b) {
  return sign_changes(sturm, a) - sign_changes(sturm, b);
}

// ------------------------------------------------------- real algebraic roots

/// A real root: either exact (lo == hi is the root) or the one root of the
/// square-free `poly` in the open interval (lo, hi), with poly(lo), poly(hi) of
/// opposite strict signs.
template <class FT>
struct RealRoot {
  Poly<FT> poly;
  FT lo, hi;
  bool exact = false;
  Sign sign_lo = Sign::zero;  ///< sign of poly at lo when known (zero: not yet computed)
  std::vector<IntOf<FT>> ipoly;  ///< poly with integer coefficients, when computed

  /// Sign of poly at x.
  Sign eval_sign(const FT& x) {
    if (ipoly.empty()) ipoly = integer_coefficients(poly);
    return psign_int(ipoly, x);
  }

  static RealRoot rational(const FT& x) { return {Poly<FT>{-x, FT(1)}, x, x, true}; }

  Sign sign_at_lo() {
    if (sign_lo == Sign::zero) sign_lo = eval_sign(lo);
    return sign_lo;
  }
  /// Shrinks the open interval at v (strictly inside), where poly has sign sv.
  void split(const FT& v, Sign sv) {
    if (sv == Sign::zero) {
      lo = hi = v;
      exact = true;
    } else if (sv == sign_at_lo()) {
      lo = v;
    } else {
      hi = v;
    }
  }
  /// Halves the interval (or finds the root exactly at its midpoint).
  void refine() {
    if (exact) return;
    FT m = (lo + hi) / FT(2);
    split(m, eval_sign(m));
  }
  void refine_to(const FT& width) {
    while (!exact && width < hi - lo) refine();
  }
};

/// smaller, equal, larger as x <, =, > y, exactly (refines both).
template <class FT>
Comparison compare(RealRoot<FT>& x, RealRoot<FT>& y) {
  std::optional<Poly<FT>> g;  // gcd of the two polynomials, once needed
  for (int round = 0;; ++round) {
    if (x.exact && y.exact) return dexrot::compare(x.lo, y.lo);
    if (x.hi < y.lo || (x.hi == y.lo && !(x.exact && y.exact))) return Comparison::smaller;
    if (y.hi < x.lo || (y.hi == x.lo && !(x.exact && y.exact))) return Comparison::larger;
    // The intervals overlap.
    if (x.exact != y.exact) {
      RealRoot<FT>& open = x.exact ? y : x;
      const FT v = x.exact ? x.lo : y.lo;  // strictly inside open's interval
      Sign s = open.eval_sign(v);
      if (s == Sign::zero) return Comparison::equal;  // open's only root in its interval
      open.split(v, s);
      continue;
    }
    if (round >= 8) {  // distinct roots usually separate within a few halvings
      if (!g) g = poly_gcd(x.poly, y.poly);
      if (degree(*g) >= 1) {
        FT lo = std::max(x.lo, y.lo), hi = std::min(x.hi, y.hi);
        // g divides both, so it has no root at lo or hi (each is an end of
        // one of the intervals); it has at most one root in the overlap.
        if (psign(*g, lo) * psign(*g, hi) == Sign::negative) return Comparison::equal;
      }
    }
    x.refine();
    y.refine();
  }
}

/// Sign of q at the root, exactly.
template <class FT>
Sign sign_at(const Poly<FT>& q_in, RealRoot<FT> r) {
  Poly<FT> q = trimmed(q_in);
  if (q.empty()) return Sign::zero;
  if (r.exact) return psign(q, r.lo);
  Poly<FT> g = poly_gcd(r.poly, q);
  if (degree(g) >= 1 && psign(g, r.lo) * psign(g, r.hi) == Sign::negative) return Sign::zero;
  auto sturm = sturm_sequence(square_free(q));
  while (true) {
    if (psign(q, r.lo) != Sign::zero && psign(q, r.hi) != Sign::zero && roots_between(sturm, r.lo, r.hi) == 0)
      return psign(q, FT((r.lo + r.hi) / FT(2)));
    r.refine();
    if (r.exact) return psign(q, r.lo);
  }
}

/// The roots of square-free p in the open (a, b) (p(a), p(b) nonzero), p's
/// Sturm sequence given.
template <class FT>
void isolate_roots(const Poly<FT>& p, const std::vector<Poly<FT>>& sturm, const FT& a, const FT& b,
                   std::vector<RealRoot<FT>>& out);

/// The roots of square-free p in the open (a, b) (p(a), p(b) nonzero).
template <class FT>
void isolate_roots(Poly<FT> p, const FT& a, const FT& b, std::vector<RealRoot<FT>>& out) {
  p = monic(trimmed(std::move(p)));
  if (degree(p) < 1) return;
  if (degree(p) == 1) {
    FT x = -p[0];
    if (a < x && x < b) out.push_back(RealRoot<FT>::rational(x));
    return;
  }
  isolate_roots(p, sturm_sequence(p), a, b, out);
}

template <class FT>
void isolate_roots(const Poly<FT>& p, const std::vector<Poly<FT>>& sturm, const FT& a, const FT& b,
                   std::vector<RealRoot<FT>>& out) {
  int n = roots_between(sturm, a, b);
  if (n == 0) return;
  if (n == 1) {
    out.push_back({p, a, b, false});
    return;
  }
  FT m = (a + b) / FT(2);
  if (psign(p, m) == Sign::zero) {  // a rational root: record it and deflate
    out.push_back(RealRoot<FT>::rational(m));
    isolate_roots(divide(p, Poly<FT>{-m, FT(1)}).first, a, b, out);
    return;
  }
  isolate_roots(p, sturm, a, m, out);
  isolate_roots(p, sturm, m, b, out);
}

// floor_nonnegative and simplest_between (the continued-fraction choice) live in bracket.hpp.

/// The simplest rational in r's open interval (either sign).
template <class FT>
FT simplest_in(const RealRoot<FT>& r) {
  if (sign_of(r.lo) == Sign::negative && sign_of(r.hi) == Sign::positive) return FT(0);
  if (sign_of(r.hi) != Sign::positive) return FT(-simplest_between(FT(-r.hi), std::optional<FT>(FT(-r.lo))));
  return simplest_between(r.lo, std::optional<FT>(r.hi));
}

/// True when the integer polynomial a (degree 2 or 3) provably has no rational
/// root: degree 2, a non-square discriminant; degree 3, no root modulo some
/// small prime not dividing the leading coefficient (a rational root p/q gives
/// the root p q^-1 mod l). False means "not proved", not "rational".
template <class FT>
bool no_rational_root(const std::vector<IntOf<FT>>& a) {
  using Int = IntOf<FT>;
  if (a.size() == 3) {
    Int disc = Int(a[1] * a[1]) - Int(Int(4) * Int(a[2] * a[0]));
    if (disc < 0) return true;
    Int root = boost::multiprecision::sqrt(disc);
    return root * root != disc;
  }
  if (a.size() != 4) return false;
  static const int primes[] = {2, 3, 5, 7, 11, 13, 17, 19, 23, 29, 31, 37, 41, 43, 47, 53, 59, 61, 67, 71,
                               73, 79, 83, 89, 97, 101, 103, 107, 109, 113, 127, 131, 137, 139, 149, 151, 157, 163};
  for (int l : primes) {
    long long m[4];
    for (int i = 0; i < 4; ++i) {
      Int x = a[static_cast<std::size_t>(i)] % Int(l);
      m[i] = x.template convert_to<long long>();
      if (m[i] < 0) m[i] += l;
    }
    if (m[3] == 0) continue;  // l divides the leading coefficient
    bool root = false;
    for (long long x = 0; x < l && !root; ++x) root = ((m[3] * x + m[2]) % l * x % l * x + m[1] * x + m[0]) % l == 0;
    if (!root) return true;
  }
  return false;
}

/// Makes r exact when its value is rational. A rational root p/q (lowest
/// terms) of an integer polynomial has q dividing the leading coefficient L;
/// two fractions with denominators <= |L| differ by at least 1/L^2, so once the
/// interval is narrower the simplest fraction in it is the only candidate.
/// Shortcuts: a degree-2 or -3 polynomial proved to have no rational root
/// (no_rational_root) leaves r as it is; the simplest fraction is tried along
/// the way, so a rational root with a short denominator is found early.
template <class FT>
void settle_rational(RealRoot<FT>& r) {
  if (r.exact) return;
  auto a = integer_coefficients(r.poly);
  if (no_rational_root<FT>(a)) return;
  FT lead = FT(a.back());
  if (sign_of(lead) == Sign::negative) lead = -lead;
  FT width = FT(1) / (lead * lead);
  for (int step = 0; !r.exact && !(r.hi - r.lo < width); ++step) {
    if (step % 16 == 0) {
      FT s = simplest_in(r);
      if (r.eval_sign(s) == Sign::zero) {
        r = RealRoot<FT>::rational(s);
        return;
      }
    }
    r.refine();
  }
  if (r.exact) return;
  FT s = simplest_in(r);
  if (r.eval_sign(s) == Sign::zero) r = RealRoot<FT>::rational(s);
}

// ------------------------------------------------ the critical coefficient mu*

/// The edge wrenches of contacts sharing mu, as A + mu B (2 per contact: the
/// edges push + mu n_perp and push - mu n_perp).
template <class FT>
std::vector<std::array<Wrench<FT>, 2>> linear_wrenches(const std::vector<PointContact<FT>>& contacts) {
  std::vector<std::array<Wrench<FT>, 2>> w;
  for (const auto& c : contacts) {
    Wrench<FT> A = contact_wrench(c);
    Wrench<FT> B = contact_wrench(PointContact<FT>{c.point, perp_ccw(c.push)});
    w.push_back({A, B});
    w.push_back({A, Wrench<FT>{-B[0], -B[1], -B[2]}});
  }
  return w;
}

/// det(A1 + mu B1, A2 + mu B2, A3 + mu B3) as a polynomial in mu.
template <class FT>
Poly<FT> det_polynomial(const std::array<Wrench<FT>, 2>& x, const std::array<Wrench<FT>, 2>& y,
                        const std::array<Wrench<FT>, 2>& z) {
  Poly<FT> p(4, FT(0));
  for (int mask = 0; mask < 8; ++mask) {
    int bits = (mask & 1) + ((mask >> 1) & 1) + ((mask >> 2) & 1);
    p[static_cast<std::size_t>(bits)] += det3(x[mask & 1], y[(mask >> 1) & 1], z[(mask >> 2) & 1]);
  }
  return trimmed(p);
}

template <class FT>
struct CriticalFriction {
  enum class Kind { none, rational, algebraic };
  Kind kind = Kind::none;
  RealRoot<FT> mu_star;               ///< exact when rational
  bool force_closure_at_mu_star = false;
  std::size_t candidates = 0;        ///< distinct positive roots of the determinant polynomials
  FT upper;                          ///< above every candidate (force closure there iff mu* exists)
};

/// The permutation sign of sorting (a, b, c) times the index of the sorted triple.
inline std::pair<Sign, std::array<std::size_t, 3>> sorted_triple(std::size_t a, std::size_t b, std::size_t c) {
  std::array<std::size_t, 3> t{a, b, c};
  Sign s = Sign::positive;
  if (t[0] > t[1]) std::swap(t[0], t[1]), s = -s;
  if (t[1] > t[2]) std::swap(t[1], t[2]), s = -s;
  if (t[0] > t[1]) std::swap(t[0], t[1]), s = -s;
  return {s, t};
}

/// Force closure of the shared-mu contacts at a real root mu, decided from the
/// exact signs of the determinant polynomials there (no evaluation at a float).
template <class FT>
bool force_closure_at_root(const std::vector<PointContact<FT>>& contacts, const RealRoot<FT>& mu) {
  auto w = linear_wrenches(contacts);
  std::size_t n = w.size();
  if (mu.exact) {
    std::vector<Wrench<FT>> at;
    for (const auto& x : w) at.push_back({x[0][0] + mu.lo * x[1][0], x[0][1] + mu.lo * x[1][1], x[0][2] + mu.lo * x[1][2]});
    return positively_spans(at);
  }
  std::vector<Sign> sign(n * n * n, Sign::zero);
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c) sign[(a * n + b) * n + c] = sign_at(det_polynomial(w[a], w[b], w[c]), mu);
  return positively_spans_by_signs(n, [&](std::size_t a, std::size_t b, std::size_t c) {
    if (a == b || b == c || a == c) return Sign::zero;
    auto [s, t] = sorted_triple(a, b, c);
    return s * sign[(t[0] * n + t[1]) * n + t[2]];
  });
}

/// mu* of contacts sharing one mu: the infimum of the mu >= 0 giving force
/// closure ("none" when no mu does), exactly, and force closure at mu* itself.
template <class FT>
CriticalFriction<FT> critical_friction(const std::vector<PointContact<FT>>& contacts) {
  CriticalFriction<FT> out;
  auto w = linear_wrenches(contacts);
  // The distinct square-free monic determinant polynomials, without the factor mu.
  std::vector<Poly<FT>> polys;
  FT upper(1);
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b)
      for (std::size_t c = b + 1; c < w.size(); ++c) {
        Poly<FT> p = det_polynomial(w[a], w[b], w[c]);
        while (!p.empty() && sign_of(p[0]) == Sign::zero) p.erase(p.begin());
        if (degree(p) < 1) continue;
        p = square_free(p);
        if (std::find(polys.begin(), polys.end(), p) != polys.end()) continue;
        FT bound(0);  // Cauchy: every root has |x| < 1 + max |p_i| (p monic)
        for (std::size_t i = 0; i + 1 < p.size(); ++i)
          bound = std::max(bound, sign_of(p[i]) == Sign::negative ? FT(-p[i]) : p[i]);
        upper = std::max(upper, FT(bound + FT(1)));
        polys.push_back(std::move(p));
      }
  out.upper = upper;
  auto fc = [&](const FT& mu) { return is_force_closure_shared(contacts, mu); };
  if (fc(FT(0))) {
    out.kind = CriticalFriction<FT>::Kind::rational;
    out.mu_star = RealRoot<FT>::rational(FT(0));
    out.force_closure_at_mu_star = true;
    return out;
  }
  if (!fc(upper)) return out;  // constant above every root, and false there: never
  std::vector<RealRoot<FT>> roots;
  for (const auto& p : polys) isolate_roots(p, FT(0), upper, roots);
  std::vector<std::size_t> order(roots.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(),
            [&](std::size_t x, std::size_t y) { return compare(roots[x], roots[y]) == Comparison::smaller; });
  std::vector<RealRoot<FT>> distinct;
  for (std::size_t i : order)
    if (distinct.empty() || compare(distinct.back(), roots[i]) != Comparison::equal) distinct.push_back(roots[i]);
  out.candidates = distinct.size();
  // Gap g (0..m) is the open interval between root g-1 (or 0) and root g (or
  // infinity); force closure is constant on it and monotone in g; gap m is true.
  auto sample = [&](std::size_t g) -> FT {
    if (g == distinct.size()) return upper;
    RealRoot<FT> left = g == 0 ? RealRoot<FT>::rational(FT(0)) : distinct[g - 1];
    RealRoot<FT>& right = distinct[g];
    while (!(left.hi < right.lo)) {
      left.refine();
      right.refine();
    }
    if (g > 0) distinct[g - 1] = left;
    // The simplest rational of the gap: short numbers for the wrench test.
    return simplest_between(left.hi, std::optional<FT>(right.lo));
  };
  std::size_t lo = 0, hi = distinct.size();  // the first true gap is in [lo, hi]
  while (lo < hi) {
    std::size_t mid = (lo + hi) / 2;
    if (fc(sample(mid))) hi = mid;
    else lo = mid + 1;
  }
  if (lo == 0) {
    out.kind = CriticalFriction<FT>::Kind::rational;
    out.mu_star = RealRoot<FT>::rational(FT(0));
    out.force_closure_at_mu_star = false;  // fc(0) was false
    return out;
  }
  out.mu_star = distinct[lo - 1];
  settle_rational(out.mu_star);
  out.kind = out.mu_star.exact ? CriticalFriction<FT>::Kind::rational : CriticalFriction<FT>::Kind::algebraic;
  out.force_closure_at_mu_star = force_closure_at_root(contacts, out.mu_star);
  return out;
}

/// The polynomial of an algebraic mu* with integer coefficients (lowest first,
/// content 1, positive leading coefficient).
template <class FT>
Poly<FT> integer_polynomial(const Poly<FT>& p) {
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  using Int = std::decay_t<decltype(numerator(std::declval<FT>()))>;
  Int l(1), g(0);
  for (const auto& c : p) l = boost::multiprecision::lcm(l, Int(denominator(c)));
  Poly<FT> out;
  for (const auto& c : p) out.push_back(c * FT(l));
  for (const auto& c : out) g = boost::multiprecision::gcd(g, Int(numerator(c)));
  if (g < 0) g = -g;
  if (g != 0)
    for (auto& c : out) c /= FT(g);
  if (!out.empty() && sign_of(out.back()) == Sign::negative)
    for (auto& c : out) c = -c;
  return out;
}

}  // namespace dexrot
