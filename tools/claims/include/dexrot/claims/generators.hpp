// generators.hpp - random instances as deterministic functions of a Source.
//
// Polygons are built valid by construction (a convex hull, or corner cutting
// of a triangle), never by rejecting random point sets, so shrinking keeps
// them valid. Choice 0 everywhere gives the simplest instance.
#pragma once

#include "dexrot/claims/source.hpp"
#include "dexrot/polygon.hpp"

#include <ostream>
#include <vector>

namespace dexrot::claims {

using Q = Rational;
using Pt = Point2<Q>;

/// A rational p/q with q in [1, max_den], p in [0, q]: an edge parameter in [0, 1].
Q gen_unit_parameter(Source& src, int max_den = 12);
/// A rational strictly inside (0, 1).
Q gen_open_unit_parameter(Source& src, int max_den = 12);
/// A half-angle tangent p/q, |p| <= max_num, q in [1, max_den] (choice 0 -> 0).
Q gen_half_tangent(Source& src, int max_num = 12, int max_den = 12);
/// A nonzero half-angle tangent.
Q gen_nonzero_half_tangent(Source& src, int max_num = 12, int max_den = 12);

/// Strictly convex ccw polygon: hull (CGAL) of 3..max_points points with small
/// rational coordinates; falls back to the unit right triangle when the points
/// are (nearly) all collinear.
std::vector<Pt> gen_hull_polygon(Source& src, int max_points = 8, int coord = 10);

/// Strictly convex ccw polygon whose edge normals all have rational length:
/// a triangle with normals (1 - t^2, 2t) circumscribing the unit circle, with
/// up to max_vertices - 3 corners cut by lines of such normals.
std::vector<Pt> gen_pythagorean_polygon(Source& src, int max_vertices = 7);

/// Either family.
std::vector<Pt> gen_polygon(Source& src, int max_vertices = 7);

/// A tangential polygon (an incircle: every edge line at distance 1 from the
/// origin) with rational vertices and rational edge lengths: the normals of
/// gen_pythagorean_polygon, all supports moved onto the unit circle.
std::vector<Pt> gen_tangential_polygon(Source& src, int max_vertices = 6);

/// The families of general rational polygons (the theorem's claims): integer
/// triangles of every angle kind, hull quadrilaterals (edge lengths usually
/// irrational), tangential polygons, Pythagorean polygons (rational normals),
/// rectangles (half of them squares), hulls of up to 12 points (n-gons,
/// irrational lengths).
enum class PolygonFamily { triangle, quadrilateral, tangential, pythagorean, rectangle, hull };
const char* family_name(PolygonFamily f);
std::vector<Pt> gen_rational_polygon(Source& src, PolygonFamily* family = nullptr);

enum class AngleKind { acute, right, obtuse, any };
const char* angle_kind_name(AngleKind k);

/// Triangle A, B, C (ccw, edges e0 = AB, e1 = BC, e2 = CA) with the requested
/// kind of angle at A and at B. The angle at C is whatever follows unless
/// `at_C` asks for acute or obtuse (then A and B must allow it).
std::vector<Pt> gen_triangle(Source& src, AngleKind at_A, AngleKind at_B, AngleKind at_C = AngleKind::any);

AngleKind angle_kind(const Pt& prev, const Pt& at, const Pt& next);

/// Edge indices for a grip: i != j not parallel, k distinct from both (n >= 3).
struct EdgeChoice {
  std::size_t i = 0, j = 0, k = 0;
};
EdgeChoice gen_edges(Source& src, const ConvexPolygon<Q>& poly);

std::ostream& operator<<(std::ostream& os, const std::vector<Pt>& poly);

}  // namespace dexrot::claims
