// tracking.hpp - the tracking finger on a third edge e_k (Lemma 2) and the
// pusher's torque (Corollary 2.1).
//
// The tracking finger sits at M, the foot of the perpendicular from G to e_k,
// so the three force lines meet at G. D is the second intersection of the
// circle with diameter XG (Lemma 1's circle through X, P, G, Q) with the
// tracking force line; since XG is a diameter, D is the foot of X on it.
#pragma once

#include "dexrot/grip.hpp"

namespace dexrot {

/// Everything Lemma 2 speaks of, at one pose.
template <class FT>
struct TrackingState {
  Point2<FT> G, X, M, D;
  FT s_M;  ///< body edge parameter of M on e_k
  FT h2;   ///< dist(X_body, line e_k)^2 (h_A^2 for a triangle)
};

/// Plane line of body edge e_k at a pose.
template <class FT>
Line2<FT> edge_line_at(const ConvexPolygon<FT>& poly, std::size_t k, const Pose<FT>& pose) {
  return pose.line_to_plane(poly.edge_line(k));
}

/// M: the tracking foot, the foot of the perpendicular from G to e_k (plane).
template <class FT>
Point2<FT> tracking_foot(const Grip<FT>& grip, std::size_t k, const Pose<FT>& pose) {
  return foot(grip.grip_centre(pose), edge_line_at(grip.polygon(), k, pose));
}

/// The tracking finger's force line: through G, perpendicular to e_k.
template <class FT>
Line2<FT> tracking_force_line(const Grip<FT>& grip, std::size_t k, const Pose<FT>& pose) {
  return {grip.grip_centre(pose), pose.direction_to_plane(grip.polygon().outward_normal(k))};
}

/// Lemma 2's D: the second intersection of circle(X, P, G, Q) with the tracking
/// force line (= foot of X on that line, since XG is a diameter).
template <class FT>
Point2<FT> lemma2_centre(const Grip<FT>& grip, std::size_t k, const Pose<FT>& pose) {
  return foot(grip.corner(pose), tracking_force_line(grip, k, pose));
}

template <class FT>
void check_tracking_edge(const Grip<FT>& grip, long long k) {
  grip.polygon().check_index(k, "k");
  if (static_cast<std::size_t>(k) == grip.i() || static_cast<std::size_t>(k) == grip.j())
    throw PreconditionError(Violation::bad_index, "the tracking edge k must differ from i and j");
}

template <class FT>
TrackingState<FT> tracking_state(const Grip<FT>& grip, std::size_t k, const Pose<FT>& pose) {
  const auto& poly = grip.polygon();
  TrackingState<FT> st;
  st.G = grip.grip_centre(pose);
  st.X = grip.corner(pose);
  st.M = foot(st.G, edge_line_at(poly, k, pose));
  st.D = foot(st.X, Line2<FT>{st.G, pose.direction_to_plane(poly.outward_normal(k))});
  st.s_M = poly.edge_parameter(k, pose.to_body(st.M));
  st.h2 = squared_distance(grip.corner_body(), poly.edge_line(k));
  return st;
}

/// Corollary 2.1: torque about G of a pusher at body point C on e_k pushing
/// along the inward normal. Its sign is the sense of the motion (+ ccw).
/// Constraint forces at P and Q pass through G and have no torque about it.
template <class FT>
FT pusher_torque(const Grip<FT>& grip, std::size_t k, const Point2<FT>& C_body, const Pose<FT>& pose) {
  Point2<FT> C = pose.to_plane(C_body);
  Vec2<FT> force = -pose.direction_to_plane(grip.polygon().outward_normal(k));
  return cross(C - grip.grip_centre(pose), force);
}

/// Corollary 2.1's rest condition: the pusher's force line passes through G.
template <class FT>
bool force_lines_concurrent(const Grip<FT>& grip, std::size_t k, const Point2<FT>& C_body, const Pose<FT>& pose) {
  Line2<FT> f3{pose.to_plane(C_body), pose.direction_to_plane(grip.polygon().outward_normal(k))};
  return is_concurrent(grip.force_line_P(pose), grip.force_line_Q(pose), f3);
}

}  // namespace dexrot
