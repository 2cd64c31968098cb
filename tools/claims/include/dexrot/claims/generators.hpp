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

/// Near-square rectangles (w + d) x w (or w x (w + d)): w = m 10^k (m in
/// 1..9, k in 0..9, so w up to 9 10^9), d / w = r 10^-p (r in 1..9, p in
/// 1..9, down to 10^-9). Not robust (the lap translates by 2d), but the plain
/// survival iteration needs about w / d rounds to see it.
std::vector<Pt> gen_near_square(Source& src);

/// A polygon of `min_n`..`max_n` supports n . x = h, n = (1 - t^2, 2t), t
/// from a table of 23 directions 15 degrees apart (rational t, so rational
/// edge lengths), spread so no gap reaches 180 degrees; each support at
/// distance 1 + r from the origin, r in [-spread, spread] with denominator 20
/// (spread 0: tangential, the incircle the unit circle; a move that would
/// break strict convexity is halved until it does not). n >= 5 gives steps that skip edges and nodes on
/// several cycles.
std::vector<Pt> gen_support_polygon(Source& src, int min_n, int max_n, const Q& spread);

/// A centrally symmetric polygon: `min_pairs`..`max_pairs` pairs of
/// antiparallel supports (parallelograms, hexagons, octagons, ...), each pair
/// at distance 1 + r from the origin, r in [-spread, spread] (denominator 20;
/// spread 0: tangential, the unit incircle).
std::vector<Pt> gen_symmetric(Source& src, int min_pairs, int max_pairs, const Q& spread);

/// Near-tangential polygons: a tangential polygon (centrally symmetric when
/// `symmetric`) with one or two supports moved by a relative r 10^-p (r in
/// 1..9, p in 1..4, either sign; halved until the polygon stays strictly
/// convex): every consecutive even cycle of the tangential polygon is the
/// identity, so the move gives small drifts of different signs on different
/// cycles (proofs/MODEL.md section 14, "Is T.corrected true?").
std::vector<Pt> gen_near_tangential(Source& src, bool symmetric, int min_n = 5, int max_n = 8);

/// An equiangular octagon (every angle 135 degrees: lines two edges apart
/// are perpendicular, so no node skips one edge and every cycle of steps is
/// even): axis sides 1 + r, diagonal sides near 1/sqrt 2 (a rational p/q
/// with q <= 99) plus r, r in [-spread, spread], the last two closing the
/// outline (the regular proportions when they would not). Edge lengths in
/// Q(sqrt 2): drifts of irrational ratio.
std::vector<Pt> gen_equiangular_octagon(Source& src, const Q& spread);

/// Cuts 1..max_cuts corners of a strictly convex polygon: vertex v_a becomes
/// v_a + lambda (v_{a-1} - v_a), v_a + lambda (v_{a+1} - v_a), lambda in
/// [1/48, 1/8] (strictly convex again, one more edge).
std::vector<Pt> gen_cut_corners(Source& src, std::vector<Pt> v, int max_cuts);

/// The multi_cycle family (n >= 5, steps that skip edges, nodes on several
/// cycles): a quadrilateral (near-tangential or a hull) with one or two
/// corners cut. The search (tools/search/) found valid cycles in n-gons
/// mostly where three or four long edges face each other: a near-regular
/// n-gon with n >= 5 has no valid cycle at all (the pusher's foot misses e_l).
std::vector<Pt> gen_multi_cycle(Source& src);

/// The opposite_drift family, the search's best shapes for several cycles
/// with translation laps at one node: near-tangential quadrilaterals (three
/// in four; the two triangles through a node compose to a small translation)
/// and near-tangential pentagons and hexagons (half centrally symmetric).
std::vector<Pt> gen_opposite_drift(Source& src);
/// A "cone": a sharp corner and a far side of several
/// edges facing it, so that several containing triangles (the corner's two edges and a far one) meet at
/// one junction (the corrected-theorem search's family `cone`; not in
/// gen_rational_polygon, so verify's cases are unchanged).
std::vector<Pt> gen_cone(Source& src);

/// Hulls of 3..8 integer points with coordinates up to 10^k, k in 6..12.
std::vector<Pt> gen_large_coordinates(Source& src);

/// The families of general rational polygons (the theorem's claims): integer
/// triangles of every angle kind, hull quadrilaterals (edge lengths usually
/// irrational), tangential polygons, Pythagorean polygons (rational normals),
/// rectangles (half of them squares), hulls of up to 12 points (n-gons,
/// irrational lengths); then the hard cases (issue 18): near-square
/// rectangles, n-gons with nodes on several cycles (n >= 5), opposite drifts
/// at a shared node (near-tangential, centrally symmetric), large coordinates.
/// New families go at the end: a recorded choice below 6 keeps its family.
enum class PolygonFamily {
  triangle,
  quadrilateral,
  tangential,
  pythagorean,
  rectangle,
  hull,
  near_square,
  multi_cycle,
  opposite_drift,
  large_coordinates
};
inline constexpr std::size_t polygon_family_count = 10;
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
