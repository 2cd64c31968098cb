// step_map_test.cpp - the Lemma 5 step map (T.step_map, SPEC 2c / 2d) as exact
// identities in Q(x0, y0, p, tau, a, t), run through the core.
//
// Setting (body frame = plane frame at the start, the reference pose):
//   X = (x0, y0)                       the corner of body lines j and k;
//   u_j = R(p) (1, 0)                  unit direction of line j (p = tan of half its angle);
//   u_k = R(tau) u_j                   unit direction of line k: the wedge angle phi at X,
//                                      tau = tan(phi/2), cos phi = (1 - tau^2)/(1 + tau^2),
//                                      sin phi = 2 tau/(1 + tau^2);
//   V = X + a u_j                      the middle finger (on line j, |XV| = a);
//   W = foot(V, line k)                (= X + a cos(phi) u_k, checked below).
// The polygon lies in the wedge from ray u_j counterclockwise to ray u_k, so
// (SPEC 1, counterclockwise polygon) its edge directions on these lines are
// d_j = +u_j and d_k = -u_k and the outward normals n = (d.y, -d.x) are
// n_j = -perp(u_j), n_k = perp(u_k) (perp = rotation by +90 degrees).
// Fingers F1 = V (on line j) and F2 = W (on line k) are fixed in the plane; the
// pose for a rotation R is Lemma 1's, computed by GripModel::pose_for, which
// calls the core's motion_translation exactly as Grip::pose_for does
// (GripModel's e_i = our line j through F1, its e_j = our line k through F2).
//
// Sense of the step (step_rotation in step_map.hpp: the rotation carrying
// -n_j to n_k). Here -n_j = perp(u_j) and n_k = perp(u_k) = R(phi) perp(u_j),
// so that rotation is R(+phi) = rotation_from_half_tangent(tau). Geometrically:
// the plane direction of F1F2 is fixed; in the body it is n_k at the start
// (F1F2 perpendicular to line k) and must be -n_j at the block (F1F2
// perpendicular to line j), so R (-n_j) = n_k. StepMapSense below tries both
// signs: R(+phi) satisfies the identities, R(-phi) does not.
//
// Every "== 0" is an identity of rational functions (numerator the zero
// polynomial), valid wherever the core's computation is defined (tau != 0,
// i.e. non-parallel lines, and 1 + tau^2, 1 + p^2 != 0). No floating point.
#include "dexrot/proofs/grip_model.hpp"
#include "dexrot/proofs/symbolic.hpp"

#include "dexrot/angle.hpp"
#include "dexrot/grip.hpp"
#include "dexrot/pose.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <vector>

using namespace dexrot;
using namespace dexrot::proofs;

namespace {

Vec2<Frac> perp(const Vec2<Frac>& v) { return {-v.y, v.x}; }

struct StepSetting {
  Frac a, tau;
  Rotation<Frac> Rphi;   ///< rotation by the wedge angle phi (tan(phi/2) = tau)
  Point2<Frac> X;        ///< corner (body = plane at the start)
  Vec2<Frac> uj, uk;     ///< unit directions of lines j, k from X into the wedge
  Vec2<Frac> dj, dk;     ///< edge directions (ccw polygon in the wedge)
  Vec2<Frac> nj, nk;     ///< outward normals (SPEC: n = (d.y, -d.x))
  Point2<Frac> V, W;     ///< start: middle finger on j, its foot on k
  GripModel<Frac> grip;  ///< F1 = V on line j, F2 = W on line k

  Line2<Frac> line_j() const { return {X, dj}; }
  Line2<Frac> line_k() const { return {X, dk}; }
  const Point2<Frac>& F1() const { return grip.P; }
  const Point2<Frac>& F2() const { return grip.Q; }
  Pose<Frac> pose_for(const Rotation<Frac>& R) const { return grip.pose_for(R); }
};

StepSetting setting() {
  StepSetting s;
  s.a = var("a");
  s.tau = var("tau");
  s.Rphi = rotation_from_half_tangent(s.tau);
  s.X = vec("x0", "y0");
  s.uj = rotation_from_half_tangent(var("p")).apply(Vec2<Frac>{Frac(1), Frac(0)});
  s.uk = s.Rphi.apply(s.uj);
  s.dj = s.uj;
  s.dk = -s.uk;
  s.nj = normal_of(s.dj);
  s.nk = normal_of(s.dk);
  s.V = s.X + s.a * s.uj;
  s.W = foot(s.V, s.line_k());
  s.grip = GripModel<Frac>{s.V, s.W, s.dj, s.dk};
  return s;
}

std::vector<Poly> known_factors() {
  Poly p = Poly::variable("p"), tau = Poly::variable("tau");
  return {tau * tau + Poly(1), p * p + Poly(1), tau - Poly(1), tau + Poly(1)};
}

std::string show(const Frac& f) {
  auto known = known_factors();
  return "(" + factored(f.numerator(), known) + ") / (" + factored(f.denominator(), known) + ")";
}

// The setting is what it claims to be, and the pose really is Lemma 1's
// motion_translation with the body lines given through X (c = n . X).
TEST(StepMapSetting, StartIsBlockedConfigurationAndPoseIsLemma1) {
  StepSetting s = setting();
  // Unit directions, angle phi between them, outward normals as stated.
  EXPECT_TRUE((squared_length(s.uj) - Frac(1)).is_zero());
  EXPECT_TRUE((squared_length(s.uk) - Frac(1)).is_zero());
  EXPECT_TRUE((dot(s.uj, s.uk) - s.Rphi.c).is_zero());
  EXPECT_TRUE((cross(s.uj, s.uk) - s.Rphi.s).is_zero());
  EXPECT_TRUE(is_zero(s.nj + perp(s.uj)));
  EXPECT_TRUE(is_zero(s.nk - perp(s.uk)));
  // W = X + a cos(phi) u_k, and V W is perpendicular to line k (start blocked for (i, j, k)).
  Vec2<Frac> w_off = s.W - (s.X + (s.a * s.Rphi.c) * s.uk);
  EXPECT_TRUE(is_zero(w_off)) << "W - (X + a cos(phi) u_k) = " << w_off;
  EXPECT_TRUE(dot(s.W - s.V, s.uk).is_zero());
  // At the identity, G = V (the grip centre sits at the middle finger).
  Pose<Frac> id = s.pose_for(rotation_from_half_tangent(Frac(0)));
  EXPECT_TRUE(is_zero(s.grip.grip_centre(id) - s.V));
  // GripModel's pose = motion_translation with the lines through X.
  auto R = rotation_from_half_tangent(var("t"));
  Vec2<Frac> u = motion_translation(s.nj, dot(s.nj, s.X), s.nk, dot(s.nk, s.X), s.F1(), s.F2(), R);
  EXPECT_TRUE(is_zero(s.pose_for(R).u - u));
}

// Lemma 5 / T.step_map (1): at the pose of R = R(phi), the body point under F2,
// V' = pose^-1(F2), lies on body line k and |V' - X| = |V - X| = a: the step
// preserves the distance to the corner, which is the arc-length isometry
// sigma' = +-sigma + c of step_map.hpp. In fact V' = X + a u_k exactly (V' is on
// the ray of the wedge, the same side of X as the edge: the sign in make_step).
TEST(StepMapIdentity, DistanceToCornerIsPreserved) {
  StepSetting s = setting();
  Pose<Frac> pose = s.pose_for(s.Rphi);
  Point2<Frac> Vp = pose.to_body(s.F2());
  Frac on_k = cross(s.dk, Vp - s.X);
  EXPECT_TRUE(on_k.is_zero()) << "cross(d_k, V' - X) = " << show(on_k);
  Frac r = squared_length(Vp - s.X) - s.a * s.a;
  EXPECT_TRUE(r.is_zero()) << "|V' - X|^2 - a^2 = " << show(r);
  Vec2<Frac> off = Vp - (s.X + s.a * s.uk);
  EXPECT_TRUE(is_zero(off)) << "V' - (X + a u_k) = " << off;
}

// Lemma 5 / T.step_map (2): at the pose of R(phi) the configuration is blocked
// for (j, k, l): the plane force line of F1 (normal of line j at F1) passes
// through F2, i.e. G = F2, and the body point under F1 is the foot of V' on
// line j (F1 slid from V towards X, to X + a cos(phi) u_j).
TEST(StepMapIdentity, EndIsBlocked) {
  StepSetting s = setting();
  Pose<Frac> pose = s.pose_for(s.Rphi);
  Frac blocked = cross(s.Rphi.apply(s.nj), s.F2() - s.F1());
  EXPECT_TRUE(blocked.is_zero()) << "cross(R n_j, F2 - F1) = " << show(blocked);
  Vec2<Frac> G = s.grip.grip_centre(pose);
  EXPECT_TRUE(is_zero(G - s.F2())) << "G - F2 = " << (G - s.F2());
  Point2<Frac> Vp = pose.to_body(s.F2()), F1_body = pose.to_body(s.F1());
  Vec2<Frac> off = F1_body - foot(Vp, s.line_j());
  EXPECT_TRUE(is_zero(off)) << "pose^-1(F1) - foot(V', line j) = " << off;
  EXPECT_TRUE(is_zero(F1_body - (s.X + (s.a * s.Rphi.c) * s.uj)));
  // Both contacts are still on their body lines (Lemma 1).
  EXPECT_TRUE(cross(s.dj, F1_body - s.X).is_zero());
  EXPECT_TRUE(cross(s.dk, Vp - s.X).is_zero());
}

// Lemma 5 / T.step_map (3): along the whole motion (rotation R(t), t symbolic)
// the grip centre's body point G_body = pose_t^-1(G_t), G_t the intersection of
// the plane force lines at F1 and F2, stays at distance a from X: G moves on the
// circle of radius a about X (XG is a diameter of circle(X, F1, F2), whose
// diameter |F1F2| / sin phi = a is fixed). Used for the pusher_sweep condition.
// Its ends: G_body = V at t = 0 (StepMapSetting) and G_body = V' at t = tau.
TEST(StepMapIdentity, GripCentreOnCircleOfRadiusA) {
  StepSetting s = setting();
  Pose<Frac> pose = s.pose_for(rotation_from_half_tangent(var("t")));
  Point2<Frac> G = s.grip.grip_centre(pose);
  Point2<Frac> Gb = pose.to_body(G);
  Frac r = squared_length(Gb - s.X) - s.a * s.a;
  EXPECT_TRUE(r.is_zero()) << "|G_body - X|^2 - a^2 = " << show(r);
  // Control: G_body really moves with t.
  EXPECT_FALSE(is_zero(derivative(Gb, "t")));
  // End of the arc: at t = tau, G_body = V' = X + a u_k.
  Pose<Frac> end = s.pose_for(s.Rphi);
  EXPECT_TRUE(is_zero(end.to_body(s.grip.grip_centre(end)) - (s.X + s.a * s.uk)));
}

// Lemma 5 / T.step_map (4), non-vacuity: the distance identity of (1) is not
// satisfied by the wrong radius a cos(phi) (= |XW|, the start distance of F2):
// the residual |V' - X|^2 - (a cos phi)^2 is nonzero; it is a^2 sin^2 phi.
TEST(StepMapNonVacuity, WrongRadiusFails) {
  StepSetting s = setting();
  Pose<Frac> pose = s.pose_for(s.Rphi);
  Point2<Frac> Vp = pose.to_body(s.F2());
  Frac ac = s.a * s.Rphi.c;
  Frac r = squared_length(Vp - s.X) - ac * ac;
  EXPECT_FALSE(r.is_zero());
  EXPECT_TRUE((r - s.a * s.a * s.Rphi.s * s.Rphi.s).is_zero()) << "residual = " << show(r);
  std::cout << "  |V' - X|^2 - (a cos phi)^2 = " << show(r) << "  (= a^2 sin^2 phi, nonzero)\n";
}

// The sense of the step (step_rotation): R(+phi) (carrying -n_j to n_k) is the
// rotation that ends blocked; R(-phi) does not end blocked and does not
// preserve the distance to X.
TEST(StepMapSense, RotationCarriesMinusNjToNk) {
  StepSetting s = setting();
  // R(+phi) carries -n_j to n_k; R(-phi) does not.
  EXPECT_TRUE(is_zero(s.Rphi.apply(-s.nj) - s.nk));
  Rotation<Frac> Rm = rotation_from_half_tangent(-s.tau);
  EXPECT_FALSE(is_zero(Rm.apply(-s.nj) - s.nk));
  // The step_rotation formula z = (dot(-n_j, n_k), cross(-n_j, n_k)) is (cos phi, sin phi).
  Vec2<Frac> z{dot(-s.nj, s.nk), cross(-s.nj, s.nk)};
  EXPECT_TRUE(is_zero(z - Vec2<Frac>{s.Rphi.c, s.Rphi.s}));
  // The wrong sense fails both identities.
  Pose<Frac> pose = s.pose_for(Rm);
  Point2<Frac> Vp = pose.to_body(s.F2());
  Frac dist = squared_length(Vp - s.X) - s.a * s.a;
  Frac blocked = cross(Rm.apply(s.nj), s.F2() - s.F1());
  EXPECT_FALSE(dist.is_zero());
  EXPECT_FALSE(blocked.is_zero());
  std::cout << "  R(-phi): |V' - X|^2 - a^2 = " << show(dist) << "\n"
            << "  R(-phi): cross(R n_j, F2 - F1) = " << show(blocked) << "\n";
}

}  // namespace
