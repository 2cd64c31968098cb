// containing.hpp - the edge triangles of section 2.3 (SPEC 2, S2.3.containing_triangle).
//
// The paper: "for any convex polygon, except for rectangles, by extending three
// of the polygonal edges, we obtain a minimal triangle which contains the
// polygon". Here, exactly:
//
//  * Edge-triangle. For edges a < b < c of a strictly convex ccw polygon, let
//    H_e = {x : n_e . x <= n_e . v_e} be the closed inner half-plane of edge
//    e's line (the polygon is the intersection of all H_e). The three lines
//    bound a triangle containing the polygon iff T = H_a ∩ H_b ∩ H_c is a
//    bounded triangle, iff the outward normals n_a, n_b, n_c positively span
//    the plane: no two parallel and every ccw angular gap n_a -> n_b -> n_c ->
//    n_a is < pi. Since the indices run ccw and the normals wind once, the gap
//    n_x -> n_y (indices x before y cyclically) lies in (0, 2 pi), and it is
//    < pi iff cross(n_x, n_y) > 0. So the test is three exact cross products.
//    (Conversely, three edge lines whose bounded triangle contains the polygon
//    must bound it by their inner half-planes, since the polygon touches each
//    line from its inner side; so this lists every containing triangle made of
//    three edge lines.) T ⊇ polygon because every H_e does.
//  * Vertices: [a∩b, b∩c, c∩a], counterclockwise; area2 = twice the area
//    = cross(V1 - V0, V2 - V0) > 0 (rational).
//  * "Minimal" (the paper does not define it): we read it by INCLUSION. A
//    containing edge-triangle T is minimal iff no other containing
//    edge-triangle T' (different triple, hence a different triangle: distinct
//    edges of a strictly convex polygon have distinct lines) satisfies T' ⊆ T.
//    T' ⊆ T iff the three vertices of T' lie in H_a, H_b and H_c of T.
//    Fact (proved here, checked by properties/containing_test.cpp, and
//    computed, not assumed, by containing_triangles): EVERY containing
//    edge-triangle is minimal, even among all containing triangles. If a
//    triangle T' with polygon ⊆ T' ⊆ T, then T' ⊆ H_a and T' contains the
//    edge e_a (a segment of positive length on line a), so line a meets T' in
//    a face of positive length: a side of T'. Likewise b and c; so T' = T.
//    Hence minimal == true for every listed triangle and "the number of
//    minimal containing triangles" is the number of edge-triangles. The other
//    reading, least area, is reported too (`least_area`, ties all flagged).
//
// Parallelograms (rectangles included) have no edge-triangle at all: their
// four normals come in two antiparallel pairs and any three contain a pair.
// Every other strictly convex polygon has at least one (SPEC 2, checked by the
// claims, not assumed here).
#pragma once

#include "dexrot/polygon.hpp"

#include <algorithm>
#include <array>
#include <vector>

namespace dexrot {

template <class FT>
struct EdgeTriangle {
  std::array<std::size_t, 3> edges{};         ///< a < b < c
  std::array<Point2<FT>, 3> vertices;         ///< [a∩b, b∩c, c∩a], counterclockwise
  FT area2{0};                                ///< twice the area (> 0)
  bool minimal = false;                       ///< no other containing edge-triangle lies inside it (always true, see above)
  bool least_area = false;                    ///< its area is the least of all (ties all flagged)
};

/// True iff the outward normals of edges a, b, c (taken in this cyclic ccw
/// order, e.g. a < b < c) positively span the plane, i.e. the three edge
/// lines bound a triangle containing the polygon.
template <class FT>
bool normals_positively_span(const ConvexPolygon<FT>& poly, std::size_t a, std::size_t b, std::size_t c) {
  Vec2<FT> na = poly.outward_normal(a), nb = poly.outward_normal(b), nc = poly.outward_normal(c);
  return sign_of(cross(na, nb)) == Sign::positive && sign_of(cross(nb, nc)) == Sign::positive &&
         sign_of(cross(nc, na)) == Sign::positive;
}

/// True iff p lies in the closed inner half-plane H_e of edge e's line.
template <class FT>
bool in_edge_halfplane(const ConvexPolygon<FT>& poly, std::size_t e, const Point2<FT>& p) {
  return sign_of(cross(poly.direction(e), p - poly.vertex(e))) != Sign::negative;
}

/// True iff p lies in the closed triangle with ccw vertices t (exact orientation tests).
template <class FT>
bool triangle_contains(const std::array<Point2<FT>, 3>& t, const Point2<FT>& p) {
  return orientation(t[0], t[1], p) != Orientation::right_turn &&
         orientation(t[1], t[2], p) != Orientation::right_turn && orientation(t[2], t[0], p) != Orientation::right_turn;
}

/// The edge-triangle of edges a < b < c (precondition: normals_positively_span),
/// with minimal / least_area left false.
template <class FT>
EdgeTriangle<FT> edge_triangle(const ConvexPolygon<FT>& poly, std::size_t a, std::size_t b, std::size_t c) {
  EdgeTriangle<FT> t;
  t.edges = {a, b, c};
  t.vertices = {intersect(poly.edge_line(a), poly.edge_line(b)), intersect(poly.edge_line(b), poly.edge_line(c)),
                intersect(poly.edge_line(c), poly.edge_line(a))};
  t.area2 = cross(t.vertices[1] - t.vertices[0], t.vertices[2] - t.vertices[0]);
  return t;
}

/// Every containing edge-triangle, in lexicographic order of (a, b, c), with
/// `minimal` (by inclusion) and `least_area` set. O(n^3) triples plus O(m^2)
/// inclusion checks for m triangles: meant for small polygons.
template <class FT>
std::vector<EdgeTriangle<FT>> containing_triangles(const ConvexPolygon<FT>& poly) {
  const std::size_t n = poly.size();
  std::vector<EdgeTriangle<FT>> out;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b)
      for (std::size_t c = b + 1; c < n; ++c)
        if (normals_positively_span(poly, a, b, c)) out.push_back(edge_triangle(poly, a, b, c));
  const std::size_t m = out.size();
  if (m == 0) return out;
  // inside[t * n + e]: triangle t lies in H_e (all three vertices do).
  std::vector<char> inside(m * n, 0);
  for (std::size_t t = 0; t < m; ++t)
    for (std::size_t e = 0; e < n; ++e) {
      bool in = true;
      for (const auto& v : out[t].vertices) in = in && in_edge_halfplane(poly, e, v);
      inside[t * n + e] = in;
    }
  for (std::size_t t = 0; t < m; ++t) {
    const auto& [a, b, c] = out[t].edges;
    bool minimal = true;
    for (std::size_t s = 0; s < m && minimal; ++s)
      if (s != t && inside[s * n + a] && inside[s * n + b] && inside[s * n + c]) minimal = false;
    out[t].minimal = minimal;
  }
  FT least = out[0].area2;
  for (const auto& t : out) least = std::min(least, t.area2);
  for (auto& t : out) t.least_area = t.area2 == least;
  return out;
}

/// True iff the polygon is a parallelogram: four vertices, both pairs of
/// opposite edges parallel (exact).
template <class FT>
bool is_parallelogram(const ConvexPolygon<FT>& poly) {
  return poly.size() == 4 && poly.edges_parallel(0, 2) && poly.edges_parallel(1, 3);
}

/// True iff the polygon is a rectangle: a parallelogram with a right angle (exact).
template <class FT>
bool is_rectangle(const ConvexPolygon<FT>& poly) {
  return is_parallelogram(poly) && sign_of(dot(poly.direction(0), poly.direction(1))) == Sign::zero;
}

}  // namespace dexrot
