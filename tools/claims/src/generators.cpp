#include "dexrot/claims/generators.hpp"

#include <CGAL/boost_mp.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/convex_hull_2.h>

#include <algorithm>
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

std::vector<Pt> gen_hull_polygon(Source& src, int max_points, int coord) {
  using K = CGAL::Simple_cartesian<Q>;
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
  std::vector<K::Point_2> hull;
  CGAL::convex_hull_2(pts.begin(), pts.end(), std::back_inserter(hull));
  if (hull.size() < 3) return unit_right_triangle();
  std::vector<Pt> out;
  for (const auto& p : hull) out.emplace_back(p.x(), p.y());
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
  }
  return "?";
}

std::vector<Pt> gen_rational_polygon(Source& src, PolygonFamily* family) {
  auto f = static_cast<PolygonFamily>(src.pick(6));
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
  }
  return gen_hull_polygon(src, 12, 10);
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
