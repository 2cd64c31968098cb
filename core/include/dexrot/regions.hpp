// regions.hpp - candidate blocking regions and distances (Definitions 1 and 2;
// SPEC 2 rows D1.regions, D2.distances; oracle op `regions`).
//
// For distinct edges e_i, e_j, e_k:
//   r2 = {V on closed e_j : foot(V, line e_i) on closed e_i and foot(V, line e_k) on closed e_k}.
// With V = v_j + s d_j, the foot parameter on e_m (m = i, k) is
//   f_m(s) = (v_j - v_m).d_m/|d_m|^2 + s (d_j.d_m)/|d_m|^2,
// affine in s, so r2 is an interval [lo, hi] of parameters on e_j: the
// intersection of [0, 1] with {s : 0 <= f_i(s) <= 1} and {s : 0 <= f_k(s) <= 1}.
// When e_j is perpendicular to e_m, f_m is constant and its condition keeps
// all of [0, 1] or nothing. (Parallel e_j || e_m needs no special case: the
// slope is then +-|d_j|/|d_m|.)
// r2 "exists" iff hi > lo (positive length). V1 = the end nearer v_j
// (parameter lo), V2 = the other end; U1, U2 are their feet on e_i (r1),
// W1, W2 their feet on e_k (r3): U1V1 is perpendicular to e_i and V1W1 to e_k
// by construction, which is Definition 1's condition.
// Definition 2 / D2: Delta_{r1,r2} = {dist(V, e_i) : V in r2}. The polygon
// lies on one side of line e_i, so dist(V, e_i) is affine along r2 and its
// range is the closed interval between the endpoint values; we keep squares:
// delta12 = [|U1V1|^2, |U2V2|^2], delta23 = [|V1W1|^2, |V2W2|^2] (endpoints in
// that order, which need not be ascending).
#pragma once

#include "dexrot/polygon.hpp"

#include <array>
#include <utility>
#include <optional>
#include <string>

namespace dexrot {

/// A closed interval [lo, hi] of edge parameters, lo <= hi.
template <class FT>
struct ParameterInterval {
  FT lo, hi;
};

template <class FT>
struct BlockingRegions {
  std::size_t i = 0, j = 0, k = 0;
  ParameterInterval<FT> r2;                 ///< parameters of V1, V2 on e_j (lo < hi)
  std::array<FT, 2> r1_params, r3_params;   ///< parameters of U1, U2 on e_i and of W1, W2 on e_k
  Point2<FT> U1, U2, V1, V2, W1, W2;        ///< body frame
  std::array<FT, 2> delta12;                ///< |U1V1|^2, |U2V2|^2
  std::array<FT, 2> delta23;                ///< |V1W1|^2, |V2W2|^2
};

namespace detail {

/// Throws bad_index unless i, j, k are valid and pairwise distinct.
template <class FT>
void check_region_indices(const ConvexPolygon<FT>& poly, long long i, long long j, long long k) {
  poly.check_index(i, "i");
  poly.check_index(j, "j");
  poly.check_index(k, "k");
  if (i == j || j == k || i == k)
    throw PreconditionError(Violation::bad_index, "the edges i, j, k must be distinct (got " + std::to_string(i) +
                                                      ", " + std::to_string(j) + ", " + std::to_string(k) + ")");
}

/// Intersects [lo, hi] with {s : 0 <= f0 + s f1 <= 1}; returns false when empty.
template <class FT>
bool clip_by_foot(FT& lo, FT& hi, const FT& f0, const FT& f1) {
  Sign s1 = sign_of(f1);
  if (s1 == Sign::zero) return sign_of(f0) != Sign::negative && sign_of(FT(f0 - 1)) != Sign::positive;
  FT a = -f0 / f1, b = (FT(1) - f0) / f1;  // f = 0 at a, f = 1 at b
  if (s1 == Sign::negative) std::swap(a, b);
  if (lo < a) lo = a;
  if (b < hi) hi = b;
  return !(hi < lo);
}

}  // namespace detail

/// The closed parameter interval of r2 on e_j (possibly a single point), or
/// std::nullopt when r2 is empty. Throws bad_index.
template <class FT>
std::optional<ParameterInterval<FT>> r2_interval(const ConvexPolygon<FT>& poly, long long i, long long j, long long k) {
  detail::check_region_indices(poly, i, j, k);
  const std::size_t ej = static_cast<std::size_t>(j);
  FT lo(0), hi(1);
  for (long long m : {i, k}) {
    const std::size_t em = static_cast<std::size_t>(m);
    Vec2<FT> dm = poly.direction(em);
    FT len2 = squared_length(dm);
    FT f0 = dot(poly.vertex(ej) - poly.vertex(em), dm) / len2;
    FT f1 = dot(poly.direction(ej), dm) / len2;
    if (!detail::clip_by_foot(lo, hi, f0, f1)) return std::nullopt;
  }
  return ParameterInterval<FT>{lo, hi};
}

/// Definitions 1 and 2 for (e_i, e_j, e_k): the regions when r2 has positive
/// length, std::nullopt otherwise (the oracle's `exists: false`). Throws bad_index.
template <class FT>
std::optional<BlockingRegions<FT>> blocking_regions(const ConvexPolygon<FT>& poly, long long i, long long j,
                                                    long long k) {
  auto iv = r2_interval(poly, i, j, k);
  if (!iv || !(iv->lo < iv->hi)) return std::nullopt;
  BlockingRegions<FT> out;
  out.i = static_cast<std::size_t>(i);
  out.j = static_cast<std::size_t>(j);
  out.k = static_cast<std::size_t>(k);
  out.r2 = *iv;
  out.V1 = poly.edge_point(out.j, iv->lo);
  out.V2 = poly.edge_point(out.j, iv->hi);
  Line2<FT> li = poly.edge_line(out.i), lk = poly.edge_line(out.k);
  out.U1 = foot(out.V1, li);
  out.U2 = foot(out.V2, li);
  out.W1 = foot(out.V1, lk);
  out.W2 = foot(out.V2, lk);
  out.r1_params = {poly.edge_parameter(out.i, out.U1), poly.edge_parameter(out.i, out.U2)};
  out.r3_params = {poly.edge_parameter(out.k, out.W1), poly.edge_parameter(out.k, out.W2)};
  out.delta12 = {squared_length(out.V1 - out.U1), squared_length(out.V2 - out.U2)};
  out.delta23 = {squared_length(out.W1 - out.V1), squared_length(out.W2 - out.V2)};
  return out;
}

/// True iff d2 lies in the closed interval between range[0] and range[1]
/// (either order). For squared distances this is the distance test of
/// Definition 2 (distances are non-negative, so squaring keeps the order).
template <class FT>
bool in_distance_range(const std::array<FT, 2>& range, const FT& d2) {
  const bool ascending = !(range[1] < range[0]);
  const FT& a = ascending ? range[0] : range[1];
  const FT& b = ascending ? range[1] : range[0];
  return !(d2 < a) && !(b < d2);
}

}  // namespace dexrot
