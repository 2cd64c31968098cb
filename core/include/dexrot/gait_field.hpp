// gait_field.hpp - the four-finger gait (gait.hpp) with its body-frame values
// in the multiquadratic field of the polygon's edge lengths
// (multiquadratic.hpp; SPEC 2 row A.four_finger_gait, T.gait_agrees).
//
// On a polygon whose edge lengths are irrational, a blocked step turns the body
// by the angle between two edge normals, cos = -n_j.n_k / (L_j L_k): its pose
// is irrational, and over the rationals the gait had to stop ("irrational").
// Here every value is an element of K = Q(sqrt |d_0|^2, ..., sqrt |d_{n-1}|^2,
// sqrt |Q - P|^2): the first step's blocked rotation is (Q - P) conj(n_a) over
// |Q - P| L_a, and from then on every step starts from a blocked configuration
// (the fixed fingers differ by a multiple of an edge normal), so its rotation
// is the direction n_b conj(n_a) (rational) over L_a L_b, in K. Contact points
// are moved by these rotations and by translations solved from them (Lemma 1),
// so they stay in K; the events of each step are roots of quadratics over K,
// compared exactly (Surd<K>, whose signs are signs in K). The world-frame
// rotation of every blocked step keeps a rational direction (printed as today).
#pragma once

#include "dexrot/gait.hpp"
#include "dexrot/multiquadratic.hpp"

#include <memory>
#include <vector>

namespace dexrot {

/// The field of a gait: the squared edge lengths and |Q - P|^2.
template <class FT>
std::shared_ptr<const MultiquadraticBasis<FT>> gait_field(const ConvexPolygon<FT>& poly, const Point2<FT>& P,
                                                           const Point2<FT>& Q) {
  std::vector<FT> squares;
  for (std::size_t e = 0; e < poly.size(); ++e) squares.push_back(squared_length(poly.direction(e)));
  squares.push_back(squared_length(Q - P));
  return std::make_shared<const MultiquadraticBasis<FT>>(squares);
}

/// True when that field is Q (every edge length and |Q - P| rational): then
/// the rational gait never meets an irrational blocked pose.
template <class FT>
bool gait_field_is_rational(const ConvexPolygon<FT>& poly, const Point2<FT>& P, const Point2<FT>& Q) {
  return gait_field(poly, P, Q)->size() == 0;
}

template <class FT>
Point2<Multiquadratic<FT>> lift_point(const std::shared_ptr<const MultiquadraticBasis<FT>>& basis, const Point2<FT>& p) {
  return {Multiquadratic<FT>(basis, p.x), Multiquadratic<FT>(basis, p.y)};
}

/// run_gait over the field of the polygon, P and Q (same arguments, same
/// errors). Slip mode stays rational (its stops are rationals): use run_gait.
template <class FT>
GaitResult<Multiquadratic<FT>> run_gait_in_field(const ConvexPolygon<FT>& poly, const std::vector<std::size_t>& sequence,
                                                 const Point2<FT>& P, const Point2<FT>& Q, const AngleValue<FT>& request,
                                                 GaitMode mode, std::size_t max_steps) {
  using MQ = Multiquadratic<FT>;
  if (mode == GaitMode::slip) throw std::logic_error("run_gait_in_field: slip mode runs over the rationals (run_gait)");
  auto basis = gait_field(poly, P, Q);
  std::vector<Point2<MQ>> vertices;
  for (const auto& v : poly.vertices()) vertices.push_back(lift_point(basis, v));
  ConvexPolygon<MQ> lifted(std::move(vertices), unvalidated);  // poly is validated; lifting keeps every sign
  AngleValue<MQ> req{lift_point(basis, request.z), request.turns};
  return run_gait(lifted, sequence, lift_point(basis, P), lift_point(basis, Q), req, mode, max_steps);
}

/// Slip mode's stop-short rule needs rationals; run_gait_in_field never runs slip mode.
template <class FT>
Multiquadratic<FT> simplest_short_of(const Surd<Multiquadratic<FT>>&, int) {
  throw std::logic_error("simplest_short_of: slip mode runs over the rationals");
}

}  // namespace dexrot
