// grip.hpp - two fixed fingers and the one-degree-of-freedom motion they allow
// (Lemma 1, Corollary 1.1).
//
// Fixed fingers P (on e_i) and Q (on e_j) are plane points. For a rotation R
// the translation u that keeps P on line R e_i + u and Q on line R e_j + u
// solves the 2x2 system
//     (R n_i) . u = (R n_i) . P - n_i . v_i
//     (R n_j) . u = (R n_j) . Q - n_j . v_j
// whose determinant det(R n_i, R n_j) = det(n_i, n_j) is nonzero exactly when
// e_i and e_j are not parallel: the motion is unique (L1.unique_motion).
#pragma once

#include "dexrot/polygon.hpp"
#include "dexrot/pose.hpp"

namespace dexrot {

// ---- coordinate layer (field operations only; runs on dual numbers too) ----

/// Lemma 1: the unique translation for rotation R keeping P on the body line
/// {x : n_i . x = c_i} and Q on {x : n_j . x = c_j}.
template <class FT>
Vec2<FT> motion_translation(const Vec2<FT>& n_i, const FT& c_i, const Vec2<FT>& n_j, const FT& c_j,
                            const Point2<FT>& P, const Point2<FT>& Q, const Rotation<FT>& R) {
  Vec2<FT> a = R.apply(n_i), b = R.apply(n_j);
  FT r1 = dot(a, P) - c_i, r2 = dot(b, Q) - c_j;
  FT det = cross(a, b);
  return {(r1 * b.y - r2 * a.y) / det, (a.x * r2 - b.x * r1) / det};
}

/// The translation printed in Lemma 1, read literally: origin at A (= X),
/// q1 = Q - A, q2 = P - A, u' = -det(R q2, q2)/det(q2, q1) q2 + det(R q1, q1)/det(q1, q2) q1,
/// returned as the translation of the original frame (u = u' + A - R A).
template <class FT>
Vec2<FT> printed_translation(const Point2<FT>& A, const Point2<FT>& P, const Point2<FT>& Q,
                             const Rotation<FT>& R) {
  Vec2<FT> q1 = Q - A, q2 = P - A;
  Vec2<FT> u0 = (-(cross(R.apply(q2), q2) / cross(q2, q1))) * q2 + (cross(R.apply(q1), q1) / cross(q1, q2)) * q1;
  return u0 + A - R.apply(A);
}

/// The corrected Lemma 1 formula (proofs/MODEL.md): with the same origin and names,
/// u' = det(R q1, q1)/det(q1, q2) R q2 + det(R q2, q2)/det(q2, q1) R q1.
template <class FT>
Vec2<FT> corrected_translation(const Point2<FT>& A, const Point2<FT>& P, const Point2<FT>& Q,
                               const Rotation<FT>& R) {
  Vec2<FT> q1 = Q - A, q2 = P - A;
  Vec2<FT> Rq1 = R.apply(q1), Rq2 = R.apply(q2);
  Vec2<FT> u0 = (cross(Rq1, q1) / cross(q1, q2)) * Rq2 + (cross(Rq2, q2) / cross(q2, q1)) * Rq1;
  return u0 + A - R.apply(A);
}

// ---- object layer ----

/// Two fixed fingers: P on closed edge e_i and Q on closed edge e_j of the
/// polygon at the reference pose, e_i not parallel to e_j.
template <class FT>
class Grip {
 public:
  /// Throws bad_index (index out of range or i == j), parallel_edges, not_on_edge.
  Grip(ConvexPolygon<FT> poly, long long i, long long j, Point2<FT> P, Point2<FT> Q)
      : poly_(std::move(poly)), P_(std::move(P)), Q_(std::move(Q)) {
    poly_.check_index(i, "i");
    poly_.check_index(j, "j");
    if (i == j) throw PreconditionError(Violation::bad_index, "the fixed fingers need two different edges (i == j)");
    i_ = static_cast<std::size_t>(i);
    j_ = static_cast<std::size_t>(j);
    if (poly_.edges_parallel(i_, j_))
      throw PreconditionError(Violation::parallel_edges, "edges " + std::to_string(i) + " and " + std::to_string(j) +
                                                             " are parallel: no grip centre");
    if (!poly_.on_edge(i_, P_)) throw PreconditionError(Violation::not_on_edge, "P is not on the closed edge e_i");
    if (!poly_.on_edge(j_, Q_)) throw PreconditionError(Violation::not_on_edge, "Q is not on the closed edge e_j");
  }

  /// Unchecked, as ConvexPolygon(vertices, unvalidated): a rounded copy of a
  /// grip already validated exactly (P, Q may be off their rounded edges).
  Grip(ConvexPolygon<FT> poly, std::size_t i, std::size_t j, Point2<FT> P, Point2<FT> Q, Unvalidated)
      : poly_(std::move(poly)), i_(i), j_(j), P_(std::move(P)), Q_(std::move(Q)) {}

  const ConvexPolygon<FT>& polygon() const { return poly_; }
  std::size_t i() const { return i_; }
  std::size_t j() const { return j_; }
  const Point2<FT>& P() const { return P_; }
  const Point2<FT>& Q() const { return Q_; }

  /// Lemma 1: the pose with rotation R that keeps both contacts.
  Pose<FT> pose_for(const Rotation<FT>& R) const {
    const auto& p = poly_;
    Vec2<FT> ni = p.outward_normal(i_), nj = p.outward_normal(j_);
    return {R, motion_translation(ni, dot(ni, p.vertex(i_)), nj, dot(nj, p.vertex(j_)), P_, Q_, R)};
  }
  Pose<FT> pose_at(const FT& t) const { return pose_for(rotation_from_half_tangent(t)); }

  /// X in the body frame: the intersection of lines e_i and e_j.
  Point2<FT> corner_body() const { return intersect(poly_.edge_line(i_), poly_.edge_line(j_)); }
  /// X in the plane at a pose.
  Point2<FT> corner(const Pose<FT>& pose) const { return pose.to_plane(corner_body()); }

  /// Force line of the fixed finger on e_i (through P, along the plane normal).
  Line2<FT> force_line_P(const Pose<FT>& pose) const { return {P_, pose.direction_to_plane(poly_.outward_normal(i_))}; }
  Line2<FT> force_line_Q(const Pose<FT>& pose) const { return {Q_, pose.direction_to_plane(poly_.outward_normal(j_))}; }

  /// The grip centre G: intersection of the force lines at P and Q (plane).
  Point2<FT> grip_centre(const Pose<FT>& pose) const { return intersect(force_line_P(pose), force_line_Q(pose)); }

  /// Body edge parameters of the contacts at a pose.
  FT s_P(const Pose<FT>& pose) const { return poly_.edge_parameter(i_, pose.to_body(P_)); }
  FT s_Q(const Pose<FT>& pose) const { return poly_.edge_parameter(j_, pose.to_body(Q_)); }

 private:
  ConvexPolygon<FT> poly_;
  std::size_t i_ = 0, j_ = 0;
  Point2<FT> P_, Q_;
};

}  // namespace dexrot
