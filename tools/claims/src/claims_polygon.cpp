// claims_polygon.cpp - section 2.3: containing triangles (SPEC 2,
// S2.3.containing_triangle). Definitions (edge-triangle, "minimal" by
// inclusion) are those of core/include/dexrot/containing.hpp.
#include "dexrot/claims/claim_kit.hpp"

#include "dexrot/containing.hpp"
#include "dexrot/io/ops_containing.hpp"

#include <algorithm>
#include <array>
#include <string>

namespace dexrot::claims {

using io::to_json;

namespace {

// ---------------------------------------------------------------- generation

/// o, o + u, o + u + v, o + v: a parallelogram when cross(u, v) > 0.
std::vector<Pt> parallelogram(const Pt& o, const Vec2<Q>& u, const Vec2<Q>& v) { return {o, o + u, o + u + v, o + v}; }

Pt small_offset(Source& src) { return {Q(src.small_signed(3)), Q(src.small_signed(3))}; }

/// An integer vector u with u.x >= 1 (choice 0 -> (1, 0)).
Vec2<Q> base_vector(Source& src) { return {Q(1 + src.range(0, 5)), Q(src.small_signed(4))}; }

/// An integer vector v with cross(u, v) > 0 and v.x = x (u.x >= 1).
Vec2<Q> left_of(const Vec2<Q>& u, std::int64_t x, Source& src) {
  // cross(u, v) = u.x y - u.y x > 0  <=>  y > u.y x / u.x.
  Q bound = u.y * Q(x) / u.x;
  auto fl = boost::multiprecision::numerator(bound) / boost::multiprecision::denominator(bound);  // truncation
  Q y(fl);
  while (y <= bound) y += 1;  // smallest integer > bound
  return {Q(x), y + Q(src.range(0, 4))};
}

/// A rectangle: o, u and v = (p/q) perp(u), rotated by u's direction.
std::vector<Pt> gen_rectangle(Source& src) {
  Pt o = small_offset(src);
  Vec2<Q> u = base_vector(src);
  Q s(1 + src.range(0, 5), 1 + src.range(0, 2));
  return parallelogram(o, u, s * perp_ccw(u));
}

/// A parallelogram that is not a rectangle (dot(u, v) != 0).
std::vector<Pt> gen_slanted_parallelogram(Source& src) {
  Pt o = small_offset(src);
  Vec2<Q> u = base_vector(src);
  std::int64_t x = src.small_signed(5);
  Vec2<Q> v = left_of(u, x, src);
  if (sign_of(dot(u, v)) == Sign::zero) v = left_of(u, x + 1, src);  // dot changes by u.x + ... != 0 once x moves
  if (sign_of(dot(u, v)) == Sign::zero) v = v + u;                   // still perpendicular: shear it
  return parallelogram(o, u, v);
}

/// A trapezoid with exactly one pair of parallel sides: A = o, B = o + u,
/// C = o + v + (s + l) u, D = o + v + s u with cross(u, v) > 0, l > 0, l != 1.
std::vector<Pt> gen_trapezoid(Source& src) {
  Pt o = small_offset(src);
  Vec2<Q> u = base_vector(src);
  Vec2<Q> v = left_of(u, src.small_signed(4), src);
  Q l(1 + src.range(0, 6), 1 + src.range(0, 2));
  if (l == 1) l = Q(1, 2);
  Q s(src.small_signed(4), 1 + src.range(0, 2));
  return {o, o + u, o + v + (s + l) * u, o + v + s * u};
}

/// Which shape family a generated polygon was drawn from (choice 0: gen_polygon).
std::vector<Pt> gen_family_polygon(Source& src) {
  switch (src.pick(6)) {
    case 1: return gen_rectangle(src);
    case 2: return gen_slanted_parallelogram(src);
    case 3: return gen_trapezoid(src);
    case 4: return gen_hull_polygon(src, 4, 6);  // mostly general quadrilaterals
    case 5: return gen_polygon(src, 9);
    default: return gen_polygon(src);
  }
}

json containing_query(Source& src) {
  return {{"op", "containing_triangles"}, {"polygon", to_json(gen_family_polygon(src))}};
}

/// A polygon P of any family with its vertex `at` cut off by a line whose
/// normal lies strictly between those of the two edges at that vertex; the
/// query's polygon is the cut polygon P' and "uncut" is the index of the cut
/// edge in P' (removing that edge's half-plane gives P back).
json corner_cut_query(Source& src) {
  ConvexPolygon<Q> poly(gen_family_polygon(src));
  const std::size_t m = poly.size();
  std::size_t at = src.pick(m);
  std::size_t before = (at + m - 1) % m;
  Q alpha(1 + src.range(0, 3)), beta(1 + src.range(0, 3));
  Vec2<Q> n = alpha * poly.outward_normal(before) + beta * poly.outward_normal(at);
  Q top = dot(n, poly.vertex(at));
  Q next = std::max(dot(n, poly.vertex(before)), dot(n, poly.vertex(at + 1)));
  Q h = top - (top - next) * Q(1 + src.range(0, 2), 4);
  Line2<Q> cut{(h / squared_length(n)) * n, perp_ccw(n)};
  std::vector<Pt> v;
  for (std::size_t a = 0; a < m; ++a) {
    if (a == at) {
      v.push_back(intersect(poly.edge_line(before), cut));
      v.push_back(intersect(cut, poly.edge_line(at)));
    } else {
      v.push_back(poly.vertex(a));
    }
  }
  return {{"op", "containing_triangles"}, {"polygon", to_json(v)}, {"uncut", at}};
}

// ------------------------------------------------------------------ helpers

std::string shape_of(const ConvexPolygon<Q>& poly) {
  const std::size_t n = poly.size();
  if (n == 3) return "triangle";
  if (n >= 5) return "n >= 5";
  if (is_rectangle(poly)) return "rectangle";
  if (is_parallelogram(poly)) return "parallelogram (not rectangle)";
  if (poly.edges_parallel(0, 2) || poly.edges_parallel(1, 3)) return "trapezoid";
  return "other quadrilateral";
}

std::string n_tag(std::size_t n) { return n == 3 ? "n = 3" : n == 4 ? "n = 4" : "n >= 5"; }

/// The fields of the oracle answer the replay test compares.
json oracle_fields(const ConvexPolygon<Q>& poly, const std::vector<EdgeTriangle<Q>>& tris) {
  std::size_t minimal = 0;
  for (const auto& t : tris) minimal += t.minimal;
  return {{"count", tris.size()},
          {"minimal_count", minimal},
          {"parallelogram", is_parallelogram(poly)},
          {"rectangle", is_rectangle(poly)}};
}

json triangles_witness(const std::vector<EdgeTriangle<Q>>& tris) {
  json out = json::array();
  for (const auto& t : tris)
    out.push_back({{"edges", json::array({t.edges[0], t.edges[1], t.edges[2]})},
                   {"vertices", json::array({to_json(t.vertices[0]), to_json(t.vertices[1]), to_json(t.vertices[2])})},
                   {"area2", to_json(t.area2)},
                   {"minimal", t.minimal}});
  return out;
}

/// Independent check of what the core reports: every triangle is bounded
/// (area2 > 0) and contains every polygon vertex (orientation tests).
bool all_contain(const ConvexPolygon<Q>& poly, const std::vector<EdgeTriangle<Q>>& tris) {
  for (const auto& t : tris) {
    if (sign_of(t.area2) != Sign::positive) return false;
    for (const auto& p : poly.vertices())
      if (!triangle_contains(t.vertices, p)) return false;
  }
  return true;
}

// ------------------------------------------------------------------- checks

/// The degeneracies of section 2.3's statements (MODEL.md section 12): the
/// polygon's right angles and perpendicular edges, but not its parallel
/// edges. The statements are about a shape class defined by parallel edges
/// (rectangles are excepted; parallelograms are where they fail), so parallel
/// edges are the subject of the statement, not a degeneracy of the instance.
std::vector<std::string> shape_degeneracies(const ConvexPolygon<Q>& poly) {
  std::vector<std::string> d = polygon_degeneracies(poly);
  d.erase(std::remove(d.begin(), d.end(), "parallel edges"), d.end());
  return d;
}

// printed: every convex polygon except rectangles has a containing edge-triangle.
Outcome check_printed(const json& q) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  if (is_rectangle(poly)) return not_met("the polygon is a rectangle (excepted by the statement)");
  auto tris = containing_triangles(poly);
  bool holds = !tris.empty() && all_contain(poly, tris);
  Outcome o = met(holds, {{"shape", shape_of(poly)}, {"count", tris.size()}, {"triangles", triangles_witness(tris)},
                          {"oracle", oracle_fields(poly, tris)}});
  o.tags.push_back(shape_of(poly));
  mark_degeneracies(o, shape_degeneracies(poly));
  return o;
}

// corrected: a containing edge-triangle exists iff the polygon is not a parallelogram.
Outcome check_corrected(const json& q) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  auto tris = containing_triangles(poly);
  bool para = is_parallelogram(poly);
  bool holds = (tris.empty() == para) && all_contain(poly, tris);
  Outcome o = met(holds, {{"shape", shape_of(poly)}, {"parallelogram", para}, {"count", tris.size()},
                          {"triangles", triangles_witness(tris)}, {"oracle", oracle_fields(poly, tris)}});
  o.tags.push_back(para ? "parallelogram" : "not parallelogram");
  o.tags.push_back(n_tag(poly.size()));
  if (shape_of(poly) == "trapezoid") o.tags.push_back("trapezoid");
  mark_degeneracies(o, shape_degeneracies(poly));
  return o;
}

std::size_t minimal_count(const std::vector<EdgeTriangle<Q>>& tris) {
  std::size_t k = 0;
  for (const auto& t : tris) k += t.minimal;
  return k;
}

/// A triangle's vertices in a canonical (sorted) order, to compare triangles.
std::array<Pt, 3> sorted_vertices(const EdgeTriangle<Q>& t) {
  std::array<Pt, 3> v = t.vertices;
  std::sort(v.begin(), v.end(), [](const Pt& a, const Pt& b) { return a.x < b.x || (a.x == b.x && a.y < b.y); });
  return v;
}

// more_edges_*: P' = P with one corner cut (one more edge). Every edge line of
// P is an edge line of P' (the cut only shortens the two edges at the corner)
// and the positive-span test depends only on the normals, so every
// edge-triangle of P is one of P' (checked: the same vertex set). `strict`:
// the paper's "the larger the number of edges, the larger the number of
// minimal containing triangles" read as a strict increase; otherwise as
// "never fewer". Minimal is by inclusion (containing.hpp), so the minimal
// count is the count; both are reported.
std::size_t least_area_count(const std::vector<EdgeTriangle<Q>>& tris) {
  return static_cast<std::size_t>(std::count_if(tris.begin(), tris.end(), [](const EdgeTriangle<Q>& t) { return t.least_area; }));
}

/// `area`: "minimal" read as least area among the containing edge-triangles.
Outcome check_more_edges(const json& q, bool strict, bool area = false) {
  ConvexPolygon<Q> cut = io::polygon_field<Q>(q);
  long long k = io::index_field(q, "uncut");
  cut.check_index(k, "uncut");
  const std::size_t n = cut.size(), e = static_cast<std::size_t>(k);
  if (n < 4) return not_met("removing an edge of a triangle leaves no polygon");
  std::size_t before = (e + n - 1) % n, after = (e + 1) % n;
  if (sign_of(cross(cut.outward_normal(before), cut.outward_normal(after))) != Sign::positive)
    return not_met("the neighbours of the uncut edge do not meet beyond it: removing it leaves an unbounded region");
  // P = P' without the half-plane of edge e: v_e and v_{e+1} become the corner of lines e-1 and e+1.
  std::vector<Pt> v;
  for (std::size_t a = 0; a < n; ++a) {
    if (a == e) v.push_back(intersect(cut.edge_line(before), cut.edge_line(after)));
    else if (a != after) v.push_back(cut.vertex(a));
  }
  ConvexPolygon<Q> poly(v);
  auto tris = containing_triangles(poly), tris_cut = containing_triangles(cut);
  std::vector<std::array<Pt, 3>> kept;
  for (const auto& t : tris_cut) kept.push_back(sorted_vertices(t));
  bool all_kept = true;
  for (const auto& t : tris) all_kept = all_kept && std::find(kept.begin(), kept.end(), sorted_vertices(t)) != kept.end();
  std::size_t k0 = area ? least_area_count(tris) : minimal_count(tris),
              k1 = area ? least_area_count(tris_cut) : minimal_count(tris_cut);
  bool holds = strict ? k1 > k0 : (k1 >= k0 && (area || all_kept));
  Outcome o = met(holds, {{"uncut_polygon", to_json(v)},
                          {"minimal_count", k0},
                          {"count", tris.size()},
                          {"minimal_count_cut", k1},
                          {"count_cut", tris_cut.size()},
                          {"old_triangles_kept", all_kept},
                          {"triangles", triangles_witness(tris)},
                          {"triangles_cut", triangles_witness(tris_cut)},
                          {"oracle", oracle_fields(cut, tris_cut)}});
  o.tags.push_back(shape_of(poly));
  o.tags.push_back(k1 > k0 ? "more minimal" : k1 == k0 ? "as many minimal" : "fewer minimal");
  // Both polygons: a cut that creates a right angle is as degenerate as one that starts with it.
  std::vector<std::string> deg = shape_degeneracies(poly), deg_cut = shape_degeneracies(cut);
  deg.insert(deg.end(), deg_cut.begin(), deg_cut.end());
  mark_degeneracies(o, deg);
  return o;
}

}  // namespace

std::vector<Claim> polygon_claims() {
  // The claims' queries use the op; make sure the registry has it wherever the
  // claims are (replaying a corpus entry asks the oracle). Idempotent.
  using E = Expectation;
  std::vector<Claim> c;
  c.push_back({"S2.3.containing_triangle", "printed",
               "every convex polygon except rectangles has three edge lines bounding a triangle that contains it",
               "containing_triangles", E::fails, containing_query, check_printed,
               {"triangle", "trapezoid", "other quadrilateral", "n >= 5"}});
  c.back().found = Found::fails;
  c.back().headline = "the printed sentence, 'minimal' read as inclusion-minimal (automatic)";
  c.push_back({"S2.3.containing_triangle", "corrected",
               "a convex polygon has three edge lines bounding a triangle that contains it iff it is not a parallelogram",
               "containing_triangles", E::holds, containing_query, check_corrected,
               {"parallelogram", "not parallelogram", "n = 3", "n = 4", "n >= 5", "trapezoid"}});
  c.push_back({"S2.3.containing_triangle", "more_edges_more_triangles",
               "cutting one corner off a convex polygon (one more edge) strictly increases the number of "
               "(inclusion-)minimal containing edge-triangles",
               "containing_triangles", E::to_find_out, corner_cut_query,
               [](const json& q) { return check_more_edges(q, true); },
               {"parallelogram (not rectangle)", "rectangle", "triangle", "n >= 5"}});
  c.back().found = Found::fails;
  c.push_back({"S2.3.containing_triangle", "more_edges_not_fewer",
               "cutting one corner off a convex polygon never decreases the number of (inclusion-)minimal containing "
               "edge-triangles (every edge-triangle of the polygon is one of the cut polygon)",
               "containing_triangles", E::holds, corner_cut_query,
               [](const json& q) { return check_more_edges(q, false); },
               {"parallelogram (not rectangle)", "rectangle", "triangle", "n >= 5", "more minimal"}});
  c.push_back({"S2.3.containing_triangle", "least_area_more_edges_more",
               "'minimal' read as least area among the containing edge-triangles: cutting one corner strictly "
               "increases their number",
               "containing_triangles", E::to_find_out, corner_cut_query,
               [](const json& q) { return check_more_edges(q, true, true); }, {"n >= 5"}});
  c.back().found = Found::fails;
  c.push_back({"S2.3.containing_triangle", "least_area_not_fewer",
               "'minimal' read as least area: cutting one corner never decreases their number", "containing_triangles",
               E::to_find_out, corner_cut_query, [](const json& q) { return check_more_edges(q, false, true); },
               {"n >= 5"}});
  c.back().found = Found::fails;
  for (auto& x : c) x.assesses_degeneracy = true;
  return c;
}

}  // namespace dexrot::claims
