#include "dexrot/claims/generators.hpp"

#include <CGAL/boost_mp.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
#include <array>
#include <cstdlib>
#include <iterator>

namespace dexrot::claims {

Q gen_unit_parameter(Source& src, int max_den) {
  auto q = 1 + src.range(0, max_den - 1);
  auto p = src.range(0, q);
  return Q(p, q);
}

Q gen_open_unit_parameter(Source& src, int max_den) {
  auto q = 2 + src.range(0, max_den - 2);
  auto p = 1 + src.range(0, q - 2);
  return Q(p, q);
}

Q gen_half_tangent(Source& src, int max_num, int max_den) {
  auto p = src.small_signed(max_num);
  auto q = 1 + src.range(0, max_den - 1);
  return Q(p, q);
}

Q gen_nonzero_half_tangent(Source& src, int max_num, int max_den) {
  auto p = src.small_signed(max_num - 1);
  p = p >= 0 ? p + 1 : p;  // 0 -> 1, -1 -> -1, 1 -> 2 ...
  auto q = 1 + src.range(0, max_den - 1);
  return Q(p, q);
}

static std::vector<Pt> unit_right_triangle() { return {Pt(Q(0), Q(0)), Pt(Q(1), Q(0)), Pt(Q(0), Q(1))}; }

using HullKernel = CGAL::Simple_cartesian<Q>;

/// The convex hull of pts (CGAL, counterclockwise), as the generators' points.
static std::vector<Pt> hull_of(const std::vector<HullKernel::Point_2>& pts) {
  std::vector<HullKernel::Point_2> hull;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  std::vector<Pt> out;
  for (const auto& p : hull) out.emplace_back(p.x(), p.y());
  return out;
}

std::vector<Pt> gen_hull_polygon(Source& src, int max_points, int coord) {
  using K = HullKernel;
  std::size_t m = 3 + src.pick(static_cast<std::size_t>(max_points - 2));
  std::vector<K::Point_2> pts;
  for (std::size_t a = 0; a < m; ++a) {
    Q den(1 + src.range(0, 2));  // mostly integers, sometimes halves and thirds
    Q x = Q(src.small_signed(coord)) / den, y = Q(src.small_signed(coord)) / den;
    pts.emplace_back(x, y);
  }
  // Choice 0 gives all points at the origin; spread the first three points
  // over a unit right triangle so the simplest instance is that triangle.
  pts[1] = K::Point_2(pts[1].x() + 1, pts[1].y());
  pts[2] = K::Point_2(pts[2].x(), pts[2].y() + 1);
  std::vector<Pt> out = hull_of(pts);
  if (out.size() < 3) return unit_right_triangle();
  return out;
}

namespace {
// A supporting line n . x = h with n = (1 - t^2, 2t).
struct Support {
  Q t, h;
  Vec2<Q> normal() const { return {Q(1) - t * t, Q(2) * t}; }
  Line2<Q> line() const {
    Vec2<Q> n = normal();
    Vec2<Q> dir(-n.y, n.x);
    return {(h / squared_length(n)) * n, dir};
  }
};

std::vector<Pt> vertices_of(const std::vector<Support>& s) {
  std::vector<Pt> v;
  for (std::size_t a = 0; a < s.size(); ++a)
    v.push_back(intersect(s[(a + s.size() - 1) % s.size()].line(), s[a].line()));
  return v;
}
}  // namespace

namespace {
std::vector<Support> pythagorean_supports(Source& src, int max_vertices);
}

std::vector<Pt> gen_pythagorean_polygon(Source& src, int max_vertices) {
  return vertices_of(pythagorean_supports(src, max_vertices));
}

std::vector<Pt> gen_tangential_polygon(Source& src, int max_vertices) {
  std::vector<Support> s = pythagorean_supports(src, max_vertices);
  for (auto& x : s) x.h = Q(1) + x.t * x.t;  // every support line at distance 1 from the origin
  return vertices_of(s);
}

const char* family_name(PolygonFamily f) {
  switch (f) {
    case PolygonFamily::triangle: return "triangle";
    case PolygonFamily::quadrilateral: return "quadrilateral";
    case PolygonFamily::tangential: return "tangential";
    case PolygonFamily::pythagorean: return "pythagorean";
    case PolygonFamily::rectangle: return "rectangle";
    case PolygonFamily::hull: return "hull";
    case PolygonFamily::near_square: return "near_square";
    case PolygonFamily::multi_cycle: return "multi_cycle";
    case PolygonFamily::opposite_drift: return "opposite_drift";
    case PolygonFamily::large_coordinates: return "large_coordinates";
  }
  return "?";
}

std::vector<Pt> gen_rational_polygon(Source& src, PolygonFamily* family) {
  auto f = static_cast<PolygonFamily>(src.pick(polygon_family_count));
  if (family) *family = f;
  switch (f) {
    case PolygonFamily::triangle: return gen_triangle(src, AngleKind::any, AngleKind::any);
    case PolygonFamily::quadrilateral: return gen_hull_polygon(src, 4, 6);
    case PolygonFamily::tangential: return gen_tangential_polygon(src, 6);
    case PolygonFamily::pythagorean: return gen_pythagorean_polygon(src, 7);
    case PolygonFamily::rectangle: {
      Q w(1 + src.range(0, 3)), h = src.coin() ? w : Q(1 + src.range(0, 3));
      return {Pt(Q(0), Q(0)), Pt(w, Q(0)), Pt(w, h), Pt(Q(0), h)};
    }
    case PolygonFamily::hull: break;
    case PolygonFamily::near_square: return gen_near_square(src);
    case PolygonFamily::multi_cycle: return gen_multi_cycle(src);
    case PolygonFamily::opposite_drift: return gen_opposite_drift(src);
    case PolygonFamily::large_coordinates: return gen_large_coordinates(src);
  }
  return gen_hull_polygon(src, 12, 10);
}

static std::int64_t power_of_ten(int k) {
  std::int64_t p = 1;
  for (int a = 0; a < k; ++a) p *= 10;
  return p;
}

std::vector<Pt> gen_near_square(Source& src) {
  const Q w(Q(1 + src.range(0, 8)) * Q(power_of_ten(static_cast<int>(src.range(0, 9)))));
  const Q d = w * Q(1 + src.range(0, 8), power_of_ten(1 + static_cast<int>(src.range(0, 8))));
  const bool wide = !src.coin();
  const Q x = wide ? w + d : w, y = wide ? w : w + d;
  return {Pt(Q(0), Q(0)), Pt(x, Q(0)), Pt(x, y), Pt(Q(0), y)};
}

namespace {
/// tan(7.5 k degrees) for k = 1..11, rational (denominators <= 23), increasing:
/// the half-angle tangents of directions 15 k degrees.
const std::array<Q, 11>& half_tangents() {
  static const std::array<Q, 11> t = {Q(3, 23),  Q(4, 15),  Q(7, 17),  Q(11, 19), Q(10, 13), Q(1),
                                      Q(30, 23), Q(26, 15), Q(41, 17), Q(56, 15), Q(38, 5)};
  return t;
}
/// The half-angle tangent of direction 15 k degrees, k in -11..11.
Q table_tangent(int k) {
  if (k == 0) return Q(0);
  const Q& t = half_tangents()[static_cast<std::size_t>(std::abs(k) - 1)];
  return k > 0 ? t : -t;
}

bool strictly_convex_ccw(const std::vector<Pt>& v) {
  try {
    ConvexPolygon<Q> p(v);
    return true;
  } catch (const PreconditionError&) {
    return false;
  }
}

/// Supports of `n` directions from the table, about evenly spread (index
/// round(i 23 / n) - 11 moved by 0 or 1): consecutive gaps of at most 11
/// steps (165 degrees), the wrap gap (from direction 165 to -165) is 30.
std::vector<Support> table_supports(Source& src, int n) {
  std::vector<Support> s;
  int prev = -100;
  for (int i = 0; i < n; ++i) {
    int k = (i * 23 + n / 2) / n - 11 + static_cast<int>(src.range(0, 1));
    k = std::min(k, 11);
    if (k <= prev) k = prev + 1;
    if (k > 11) break;
    prev = k;
    Q t = table_tangent(k);
    s.push_back({t, Q(1) + t * t});
  }
  return s;
}

/// Moves support `a` by the relative amount `rel` (h -> h (1 + rel)), halving
/// rel until the polygon stays strictly convex.
std::vector<Support> moved_support(std::vector<Support> s, std::size_t a, Q rel) {
  for (int tries = 0; tries < 64; ++tries, rel /= 2) {
    std::vector<Support> m = s;
    m[a].h = s[a].h * (Q(1) + rel);
    if (strictly_convex_ccw(vertices_of(m))) return m;
  }
  return s;
}
}  // namespace

std::vector<Pt> gen_support_polygon(Source& src, int min_n, int max_n, const Q& spread) {
  const int n = min_n + static_cast<int>(src.range(0, max_n - min_n));
  std::vector<Support> s = table_supports(src, n);
  if (sign_of(spread) != Sign::zero)
    for (std::size_t a = 0; a < s.size(); ++a) s = moved_support(s, a, spread * Q(src.small_signed(20), 20));
  return vertices_of(s);
}

namespace {
std::vector<Support> symmetric_supports(Source& src, int min_pairs, int max_pairs) {
  // Directions 15 k degrees, k in 1..11 (half-angle tangent t), and their
  // antipodes (half-angle tangent -1/t: the normal is -n(t) / t^2 exactly).
  const int m = min_pairs + static_cast<int>(src.range(0, max_pairs - min_pairs));
  std::vector<int> ks;
  int prev = 0;
  for (int i = 0; i < m; ++i) {
    int k = 1 + (i * 11) / m + static_cast<int>(src.range(0, 1));
    if (k <= prev) k = prev + 1;
    if (k > 11) break;
    ks.push_back(prev = k);
  }
  std::vector<Support> s;
  for (int k : ks) {
    Q t = -Q(1) / table_tangent(k);
    s.push_back({t, Q(1) + t * t});
  }
  for (int k : ks) {
    Q t = table_tangent(k);
    s.push_back({t, Q(1) + t * t});
  }
  return s;  // sorted by t: the antipodes (negative t) first
}

std::vector<Pt> near_tangential(Source& src, std::vector<Support> s) {
  const std::size_t moves = 1 + src.pick(2);
  for (std::size_t c = 0; c < moves; ++c) {
    std::size_t a = src.pick(s.size());
    Q rel = Q(1 + src.range(0, 8), power_of_ten(1 + static_cast<int>(src.range(0, 3))));
    if (src.coin()) rel = -rel;
    s = moved_support(s, a, rel);
  }
  return vertices_of(s);
}
}  // namespace

std::vector<Pt> gen_symmetric(Source& src, int min_pairs, int max_pairs, const Q& spread) {
  std::vector<Support> s = symmetric_supports(src, min_pairs, max_pairs);
  const std::size_t m = s.size() / 2;
  if (sign_of(spread) != Sign::zero)
    for (std::size_t a = 0; a < m; ++a) {  // both supports of a pair move together: still centrally symmetric
      Q rel = spread * Q(src.small_signed(20), 20);
      for (int tries = 0; tries < 64; ++tries, rel /= 2) {
        std::vector<Support> moved = s;
        moved[a].h = s[a].h * (Q(1) + rel);
        moved[a + m].h = s[a + m].h * (Q(1) + rel);
        if (strictly_convex_ccw(vertices_of(moved))) {
          s = std::move(moved);
          break;
        }
      }
    }
  return vertices_of(s);
}

std::vector<Pt> gen_near_tangential(Source& src, bool symmetric, int min_n, int max_n) {
  if (symmetric) return near_tangential(src, symmetric_supports(src, std::max(2, min_n / 2), std::max(2, max_n / 2)));
  const int n = min_n + static_cast<int>(src.range(0, max_n - min_n));
  return near_tangential(src, table_supports(src, n));
}

std::vector<Pt> gen_equiangular_octagon(Source& src, const Q& spread) {
  // Directions 45 i degrees; sides a_i along d_i = (1,0), (1,1), (0,1), (-1,1), ...
  // The axis sides are 1 + r, the diagonal ones a rational near 1/sqrt 2 (the
  // regular octagon) plus r, r in [-spread, spread]; a_6 and a_7 close the outline.
  static const std::array<Q, 7> diagonal = {Q(70, 99), Q(29, 41), Q(12, 17), Q(17, 24), Q(5, 7), Q(7, 10), Q(2, 3)};
  const std::array<Vec2<Q>, 8> d = {Vec2<Q>(Q(1), Q(0)),  Vec2<Q>(Q(1), Q(1)),   Vec2<Q>(Q(0), Q(1)),
                                    Vec2<Q>(Q(-1), Q(1)), Vec2<Q>(Q(-1), Q(0)), Vec2<Q>(Q(-1), Q(-1)),
                                    Vec2<Q>(Q(0), Q(-1)), Vec2<Q>(Q(1), Q(-1))};
  const Q diag = diagonal[src.pick(diagonal.size())];
  std::array<Q, 8> a;
  for (std::size_t i = 0; i < 6; ++i) a[i] = (i % 2 ? diag : Q(1)) + spread * Q(src.small_signed(20), 20);
  const Q Sx = a[0] + a[1] - a[3] - a[4] - a[5], Sy = a[1] + a[2] + a[3] - a[5];
  a[7] = -Sx;
  a[6] = Sx + Sy;
  if (sign_of(a[6]) != Sign::positive || sign_of(a[7]) != Sign::positive) {  // (spread too large) the regular one
    for (std::size_t i = 0; i < 8; ++i) a[i] = i % 2 ? diag : Q(1);
  }
  std::vector<Pt> v;
  Pt at(Q(0), Q(0));
  for (std::size_t i = 0; i < 8; ++i) {
    v.push_back(at);
    at = at + a[i] * d[i];
  }
  return v;
}

std::vector<Pt> gen_cut_corners(Source& src, std::vector<Pt> v, int max_cuts) {
  const std::size_t cuts = 1 + src.pick(static_cast<std::size_t>(max_cuts));
  for (std::size_t c = 0; c < cuts; ++c) {
    const std::size_t m = v.size(), a = src.pick(m);
    const Q lambda(1, 8 + src.range(0, 40));  // below 1/2: the cut stays strictly convex
    const Pt& prev = v[(a + m - 1) % m];
    const Pt& next = v[(a + 1) % m];
    Pt p = v[a] + lambda * (prev - v[a]), q = v[a] + lambda * (next - v[a]);
    v[a] = q;
    v.insert(v.begin() + static_cast<std::ptrdiff_t>(a), p);
  }
  return v;
}

std::vector<Pt> gen_multi_cycle(Source& src) {
  std::vector<Pt> quad = src.coin() ? gen_near_tangential(src, false, 4, 4) : gen_hull_polygon(src, 4, 8);
  if (quad.size() < 4) quad = gen_near_tangential(src, false, 4, 4);
  return gen_cut_corners(src, quad, 2);
}

std::vector<Pt> gen_opposite_drift(Source& src) {
  return src.one_in(4) ? gen_near_tangential(src, src.coin(), 5, 6) : gen_near_tangential(src, false, 4, 4);
}

std::vector<Pt> gen_cone(Source& src) {
  // A sharp corner B = (0, 0) (its edges along rays of slopes -s2/20 and s1/20) and
  // a far side of 2..5 edges bulging away from B: many edge lines k bound a containing
  // triangle with the two edges at B, so many reflection cycles meet at that junction
  // (T.corrected's open case: a component with several cycles). The hull keeps it convex.
  using K = HullKernel;
  const std::int64_t L = 20 + src.range(0, 40);
  const std::int64_t s1 = 2 + src.range(0, 28), s2 = 2 + src.range(0, 28);
  const std::size_t m = 3 + src.pick(4);  // far vertices
  std::vector<K::Point_2> pts{K::Point_2(Q(0), Q(0))};
  for (std::size_t k = 0; k < m; ++k) {
    Q u = Q(static_cast<long>(2 * k), static_cast<long>(m - 1)) - 1;  // -1 .. 1
    Q y = u * Q((sign_of(u) == Sign::positive ? s1 : s2) * L, 20);
    Q bump = Q(1 + src.range(0, 40), 4) * (Q(1) - u * u) * Q(L, 20) + Q(src.range(0, 4), 3);
    pts.emplace_back(Q(L) + bump, y);
  }
  std::vector<Pt> out = hull_of(pts);
  if (out.size() < 3 || !strictly_convex_ccw(out)) return {Pt(Q(0), Q(0)), Pt(Q(L), Q(-s2)), Pt(Q(L), Q(s1))};
  return out;
}

std::vector<Pt> gen_large_coordinates(Source& src) {
  using K = HullKernel;
  const std::int64_t C = power_of_ten(6 + static_cast<int>(src.range(0, 6)));
  const std::size_t m = 3 + src.pick(6);
  std::vector<K::Point_2> pts;
  for (std::size_t a = 0; a < m; ++a) pts.emplace_back(Q(src.range(-C, C)), Q(src.range(-C, C)));
  // Choice 0 puts every point at -C: spread the first three over a right triangle.
  pts[1] = K::Point_2(pts[1].x() + Q(C), pts[1].y());
  pts[2] = K::Point_2(pts[2].x(), pts[2].y() + Q(C));
  std::vector<Pt> out = hull_of(pts);
  if (out.size() < 3 || !strictly_convex_ccw(out)) return {Pt(Q(0), Q(0)), Pt(Q(C), Q(0)), Pt(Q(0), Q(C))};
  return out;
}

namespace {
std::vector<Support> pythagorean_supports(Source& src, int max_vertices) {
  // Normals by half-angle tangent t (angle 2 atan t, increasing in t). Gaps
  // between consecutive normals are < pi iff 1 + t_a t_b > 0; the wrap gap
  // from the largest back to the smallest is < pi iff 1 + t_min t_max < 0.
  Q a(1 + src.range(0, 3));
  Q t1 = -a;
  Q t2 = (Q(1) / a) * Q(src.range(0, 3), 4);           // in [0, 1/a)
  Q t3 = Q(1) / a + Q(1 + src.range(0, 3), 1 + src.range(0, 1));  // > 1/a
  std::vector<Support> s;
  for (const Q& t : {t1, t2, t3}) s.push_back({t, Q(1) + t * t});  // unit distance from the origin
  std::size_t cuts = src.pick(static_cast<std::size_t>(max_vertices - 2));
  for (std::size_t c = 0; c < cuts; ++c) {
    std::vector<Pt> v = vertices_of(s);
    std::size_t m = s.size();
    std::size_t at = src.pick(m);  // cut vertex v[at], between supports at-1 and at
    const Support& before = s[(at + m - 1) % m];
    const Support& after = s[at];
    Q frac(1 + src.range(0, 2), 4);
    Q t;
    if (at == 0)  // the wrap gap: any t beyond the largest (t_max is s[m-1])
      t = before.t + Q(1 + src.range(0, 3), 2);
    else
      t = before.t + (after.t - before.t) * frac;
    Support cut{t, Q(0)};
    Vec2<Q> n = cut.normal();
    Q top = dot(n, v[at]);
    Q next = std::max(dot(n, v[(at + m - 1) % m]), dot(n, v[(at + 1) % m]));
    Q eps = (top - next) * Q(1, 2 + src.range(0, 2));
    cut.h = top - eps;
    if (at == 0)
      s.push_back(cut);  // keeps the supports sorted by t; cyclically it sits between s[m-1] and s[0]
    else
      s.insert(s.begin() + static_cast<std::ptrdiff_t>(at), cut);
  }
  return s;
}
}  // namespace

std::vector<Pt> gen_polygon(Source& src, int max_vertices) {
  return src.coin() ? gen_pythagorean_polygon(src, max_vertices) : gen_hull_polygon(src, max_vertices + 1);
}

const char* angle_kind_name(AngleKind k) {
  switch (k) {
    case AngleKind::acute: return "acute";
    case AngleKind::right: return "right";
    case AngleKind::obtuse: return "obtuse";
    case AngleKind::any: return "any";
  }
  return "?";
}

AngleKind angle_kind(const Pt& prev, const Pt& at, const Pt& next) {
  Sign s = sign_of(dot(prev - at, next - at));
  return s == Sign::positive ? AngleKind::acute : s == Sign::zero ? AngleKind::right : AngleKind::obtuse;
}

static std::int64_t isqrt(std::int64_t v) {
  std::int64_t r = 0;
  while ((r + 1) * (r + 1) <= v) ++r;
  return r;
}

std::vector<Pt> gen_triangle(Source& src, AngleKind at_A, AngleKind at_B, AngleKind at_C) {
  // A = (0,0), B = (b,0), C = (cx, cy), cy > 0. Angle A is acute/right/obtuse
  // as cx >0/=0/<0; B as cx < b/= b/> b; C as cy^2 - cx (b - cx) >0/=0/<0.
  auto kind = [&](AngleKind k) {
    if (k != AngleKind::any) return k;
    switch (src.pick(3)) {
      case 0: return AngleKind::acute;
      case 1: return AngleKind::obtuse;
      default: return AngleKind::right;
    }
  };
  if (at_C == AngleKind::right) at_C = AngleKind::any;  // not offered
  AngleKind kA = kind(at_A), kB = kind(at_B);
  if (kA != AngleKind::acute && kB != AngleKind::acute) kB = AngleKind::acute;  // at most one non-acute angle
  bool c_free_choice = kA == AngleKind::acute && kB == AngleKind::acute;
  AngleKind kC = c_free_choice ? (at_C == AngleKind::any ? (src.coin() ? AngleKind::obtuse : AngleKind::acute) : at_C)
                               : AngleKind::acute;
  std::int64_t b = 2 + src.range(0, 8);
  std::int64_t cx = 0;
  if (kA == AngleKind::right) cx = 0;
  else if (kA == AngleKind::obtuse) cx = -1 - src.range(0, 7);
  else if (kB == AngleKind::right) cx = b;
  else if (kB == AngleKind::obtuse) cx = b + 1 + src.range(0, 7);
  else cx = 1 + src.range(0, b - 2);
  std::int64_t cy;
  std::int64_t prod = cx * (b - cx);  // > 0 only when both A and B are acute
  if (kC == AngleKind::obtuse && prod >= 2) {
    cy = 1 + src.range(0, isqrt(prod - 1) - 1);  // cy^2 <= prod - 1
  } else {
    std::int64_t lo = prod > 0 ? isqrt(prod) + 1 : 1;  // cy^2 > prod
    cy = lo + src.range(0, 8);
  }
  std::vector<Pt> tri{Pt(Q(0), Q(0)), Pt(Q(b), Q(0)), Pt(Q(cx), Q(cy))};
  // Optionally move it off the axes: a shift by a small integer vector.
  if (src.one_in(3)) {
    Vec2<Q> shift(Q(src.small_signed(5)), Q(src.small_signed(5)));
    for (auto& p : tri) p = p + shift;
  }
  return tri;
}

EdgeChoice gen_edges(Source& src, const ConvexPolygon<Q>& poly) {
  const std::size_t n = poly.size();
  EdgeChoice e;
  e.i = src.pick(n);
  std::size_t off = 1 + src.pick(n - 1);
  e.j = (e.i + off) % n;
  if (poly.edges_parallel(e.i, e.j)) {  // a strictly convex polygon has at most one edge parallel to e_i
    e.j = (e.j + 1) % n;
    if (e.j == e.i) e.j = (e.j + 1) % n;
  }
  std::vector<std::size_t> rest;
  for (std::size_t a = 0; a < n; ++a)
    if (a != e.i && a != e.j) rest.push_back(a);
  e.k = rest[src.pick(rest.size())];
  return e;
}

std::ostream& operator<<(std::ostream& os, const std::vector<Pt>& poly) {
  os << '[';
  for (std::size_t a = 0; a < poly.size(); ++a) os << (a ? ", " : "") << poly[a];
  return os << ']';
}

}  // namespace dexrot::claims
