// grip_closed_form.hpp - the values of Grip (grip.hpp) and tracking_state
// (tracking.hpp) at a rotation R = (c, s), in closed form from constants of
// the grip: the same rationals with about a third of the field operations
// (issue 21; what the oracle's motion and track answer with).
//
// Why they are the same values. At the pose with rotation R the body points
// of the contacts, P_b = R^T (P - u) and Q_b = R^T (Q - u), lie on the lines
// of e_i and e_j, which meet at the corner X_b: P_b = X_b + alpha d_i and
// Q_b = X_b + beta d_j, and Q_b - P_b = R^T w with w = Q - P. With
// K = det(d_i, d_j) != 0 (the grip's edges are not parallel) and
// det(d, R^T w) = c det(d, w) - s (d . w), Cramer gives
//     alpha = det(d_j, R^T w) / K = c a_i - s b_i,  a_i = det(d_j, w) / K,  b_i = (d_j . w) / K,
//     beta  = det(d_i, R^T w) / K = c a_j - s b_j,  a_j = det(d_i, w) / K,  b_j = (d_i . w) / K,
// so s_P = sigma_i + alpha and s_Q = sigma_j + beta (sigma: X_b's edge
// parameters). The grip centre's body point is G_b = P_b + lambda n_i with
// (G_b - Q_b) . d_j = 0; n_i . d_j = -K and (R^T w) . d_j = c (d_j . w) +
// s det(d_j, w) give lambda = -(c b_i + s a_i). In the plane, with
// a = R n_i and R d_i = perp(a): G = P + lambda a, X = P + R (X_b - P_b) =
// P - alpha perp(a), u = X - R X_b. At the reference pose (R = I, u = 0,
// alpha = a_i) P_b = P, so X_b = P - a_i d_i. X_b = v_i + sigma_i d_i lies on
// line e_j, det(d_j, X_b - v_j) = 0, so sigma_i = det(d_j, v_i - v_j) / K;
// likewise sigma_j = det(d_i, v_i - v_j) / K.
//
// Tracking edge e_k (d = d_k, n = n_k, L = |d_k|^2): G_b = X_b + alpha d_i +
// lambda n_i; with e1 = (d_i . d_k) / L, e2 = det(d_i, d_k) / L (so
// n_i . d_k = -e2 L, d_i . n_k = e2 L, n_i . n_k = e1 L):
//     s_M = (G_b - v_k) . d_k / L = sigma_k + alpha e1 - lambda e2,
//     D = G + mu R n_k,  mu = (X_b - G_b) . n_k / L = -(alpha e2 + lambda e1),
//     M = G + nu R n_k,  nu = (v_k - G_b) . n_k / L = nu_0 + mu,
// sigma_k = (X_b - v_k) . d_k / L and nu_0 = h / L with h = (v_k - X_b) . n_k
// = det(d_k, X_b - v_k) (D is the foot of X on the force line through G along
// R n_k, M the foot of G on e_k, which lies on that force line too); h2, the
// squared distance of X_b from line e_k, is h^2 / L = h nu_0.
#pragma once

#include "dexrot/tracking.hpp"

namespace dexrot {

/// What the closed forms need of a validated grip (the header comment's names).
template <class FT>
struct GripConstants {
  Vec2<FT> n_i, d_i;        ///< e_i's outward normal and direction (body)
  Point2<FT> P, X_b;        ///< the finger on e_i (plane) and the corner (body)
  FT a_i, b_i, a_j, b_j;    ///< alpha = c a_i - s b_i, beta = c a_j - s b_j
  FT sigma_i, sigma_j;      ///< X_b's edge parameters on e_i, e_j
};

/// The constants of a validated grip.
template <class FT>
GripConstants<FT> grip_constants(const Grip<FT>& g) {
  const auto& poly = g.polygon();
  GripConstants<FT> k;
  k.d_i = poly.direction(g.i());
  k.n_i = {k.d_i.y, -k.d_i.x};
  const Vec2<FT> d_j = poly.direction(g.j()), w = g.Q() - g.P();
  const FT K = cross(k.d_i, d_j);
  k.a_i = cross(d_j, w) / K;
  k.b_i = dot(d_j, w) / K;
  k.a_j = cross(k.d_i, w) / K;
  k.b_j = dot(k.d_i, w) / K;
  k.P = g.P();
  k.X_b = g.P() - k.a_i * k.d_i;
  const Vec2<FT> v = poly.vertex(g.i()) - poly.vertex(g.j());
  k.sigma_i = cross(d_j, v) / K;
  k.sigma_j = cross(k.d_i, v) / K;
  return k;
}

/// The pose with rotation R and its motion fields (Grip::pose_for,
/// grip_centre, corner, s_P, s_Q), plus alpha and lambda for tracking.
template <class FT>
struct ClosedFormMotion {
  Pose<FT> pose;
  Point2<FT> G, X;
  FT s_P, s_Q;
  FT alpha, lambda;
};

template <class FT>
ClosedFormMotion<FT> closed_form_motion(const GripConstants<FT>& k, const Rotation<FT>& R) {
  const FT &c = R.c, &s = R.s;
  const Vec2<FT> a = R.apply(k.n_i);
  ClosedFormMotion<FT> m;
  m.alpha = c * k.a_i - s * k.b_i;
  m.lambda = -(c * k.b_i + s * k.a_i);
  m.s_P = k.sigma_i + m.alpha;
  m.s_Q = k.sigma_j + (c * k.a_j - s * k.b_j);
  m.G = k.P + m.lambda * a;
  m.X = {k.P.x + m.alpha * a.y, k.P.y - m.alpha * a.x};  // P - alpha perp(a)
  m.pose = {R, m.X - R.apply(k.X_b)};
  return m;
}

/// What the closed forms of tracking need of edge e_k (the header comment's names).
template <class FT>
struct TrackingConstants {
  std::size_t k = 0;
  Vec2<FT> n_k;
  FT e1, e2, sigma_k, nu_0;
  FT h2;  ///< TrackingState::h2 (a constant of the grip and k)
};

/// The constants of tracking edge k (k != i, j) of the grip with constants gk.
template <class FT>
TrackingConstants<FT> tracking_constants(const Grip<FT>& g, const GripConstants<FT>& gk, std::size_t k) {
  const auto& poly = g.polygon();
  TrackingConstants<FT> t;
  t.k = k;
  const Vec2<FT> d = poly.direction(k), r = gk.X_b - poly.vertex(k);
  const FT L = squared_length(d);
  t.n_k = {d.y, -d.x};
  t.e1 = dot(gk.d_i, d) / L;
  t.e2 = cross(gk.d_i, d) / L;
  t.sigma_k = dot(r, d) / L;
  const FT h = cross(d, r);  // = (v_k - X_b) . n_k
  t.nu_0 = h / L;
  t.h2 = h * t.nu_0;  // squared_distance(X_b, line e_k) = h^2 / L
  return t;
}

/// tracking_state(grip, k, m.pose) from the closed-form motion m.
template <class FT>
TrackingState<FT> closed_form_tracking(const TrackingConstants<FT>& t, const ClosedFormMotion<FT>& m) {
  const Vec2<FT> b = m.pose.R.apply(t.n_k);
  const FT mu = -(m.alpha * t.e2 + m.lambda * t.e1);
  TrackingState<FT> st;
  st.G = m.G;
  st.X = m.X;
  st.M = m.G + (t.nu_0 + mu) * b;
  st.D = m.G + mu * b;
  st.s_M = t.sigma_k + m.alpha * t.e1 - m.lambda * t.e2;
  st.h2 = t.h2;
  return st;
}

}  // namespace dexrot
