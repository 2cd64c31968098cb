// grip_model.hpp - the grip of Lemma 1 / Lemma 2 at the coordinate layer, for any FT.
//
// dexrot::Grip and dexrot::tracking_state validate their input with ordered
// predicates (on_edge, edges_parallel), which a symbolic Frac cannot answer.
// This struct makes exactly the same coordinate-layer calls as Grip::pose_for,
// Grip::corner, Grip::grip_centre and tracking_state (motion_translation,
// intersect, foot, squared_distance, Pose), with the body lines given directly:
//   e_i = line through P with direction di, e_j = line through Q with direction dj,
//   e_k = line through K with direction dk,
// at the reference pose (identity). A line through P is a fully general line
// containing P, so this loses no generality over Grip's "P on edge e_i". The
// outward normal of a direction d is SPEC's n = (d.y, -d.x); its sign does not
// matter to any statement here (a line is the same with either normal).
#pragma once

#include "dexrot/grip.hpp"
#include "dexrot/pose.hpp"
#include "dexrot/vec2.hpp"

namespace dexrot::proofs {

template <class FT>
Vec2<FT> normal_of(const Vec2<FT>& d) {
  return {d.y, -d.x};
}

template <class FT>
struct GripModel {
  Point2<FT> P, Q;  ///< fixed fingers (plane = body at the reference pose)
  Vec2<FT> di, dj;  ///< directions of body lines e_i (through P) and e_j (through Q)

  Line2<FT> line_i() const { return {P, di}; }
  Line2<FT> line_j() const { return {Q, dj}; }

  /// As Grip::pose_for: c_i = n_i . (a point of e_i).
  Pose<FT> pose_for(const Rotation<FT>& R) const {
    Vec2<FT> ni = normal_of(di), nj = normal_of(dj);
    return {R, motion_translation(ni, dot(ni, P), nj, dot(nj, Q), P, Q, R)};
  }
  /// As Grip::corner_body / corner.
  Point2<FT> corner_body() const { return intersect(line_i(), line_j()); }
  Point2<FT> corner(const Pose<FT>& pose) const { return pose.to_plane(corner_body()); }
  /// As Grip::force_line_P / force_line_Q / grip_centre.
  Line2<FT> force_line_P(const Pose<FT>& pose) const { return {P, pose.direction_to_plane(normal_of(di))}; }
  Line2<FT> force_line_Q(const Pose<FT>& pose) const { return {Q, pose.direction_to_plane(normal_of(dj))}; }
  Point2<FT> grip_centre(const Pose<FT>& pose) const { return intersect(force_line_P(pose), force_line_Q(pose)); }
};

/// Lemma 2's points at one pose, computed as tracking_state does.
template <class FT>
struct TrackingModel {
  Point2<FT> G, X, M, D;
  FT h2;
};

template <class FT>
TrackingModel<FT> tracking_model(const GripModel<FT>& grip, const Line2<FT>& ek, const Pose<FT>& pose) {
  TrackingModel<FT> st;
  st.G = grip.grip_centre(pose);
  st.X = grip.corner(pose);
  st.M = foot(st.G, pose.line_to_plane(ek));
  st.D = foot(st.X, Line2<FT>{st.G, pose.direction_to_plane(normal_of(ek.dir))});
  st.h2 = squared_distance(grip.corner_body(), ek);
  return st;
}

}  // namespace dexrot::proofs
