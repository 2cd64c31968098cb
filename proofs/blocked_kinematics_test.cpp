// blocked_kinematics_test.cpp - the kinematics behind L3.blocked_mechanics
// [push_moves_before] and [push_further_no_motion] (MODEL.md section 16), as
// exact identities in Q(px, py, qx, qy, a1, a2, b1, b2, c1, c2, kx, ky, t).
//
// A fully general grip: fixed fingers P, Q (plane = body at the reference
// pose), body line e_i through P with direction (a1, a2), e_j through Q with
// direction (b1, b2), the pushed line e_k through K with direction
// d_k = (c1, c2). The pose for the rotation R(t) (tan(theta/2) = t) is Lemma
// 1's, computed by the core's motion_translation (GripModel, as Grip does).
//
// (1) The grip centre's body point G_b(t) = pose_t^-1(G_t) turns about the
//     corner X of e_i, e_j by the body's own rotation:
//         G_b(t) - X = R(t) (G_b(0) - X).
// (2) Hence the pusher's place s_M = <G_b - K, d_k> / |d_k|^2 (the foot of G
//     on e_k) is a sinusoid in theta, and its derivative vanishes exactly
//     where X G_b is parallel to e_k:
//         (1 + t^2) d/dt <G_b, d_k> = 2 cross(G_b - X, d_k).
// The claim checks use (1)-(2) to place the turning points of s_M exactly and
// cross-check them on rational samples of the simulated motion.
#include "dexrot/proofs/grip_model.hpp"
#include "dexrot/proofs/symbolic.hpp"

#include "dexrot/angle.hpp"

#include <gtest/gtest.h>

using namespace dexrot;
using namespace dexrot::proofs;

namespace {

struct Setting {
  GripModel<Frac> grip;
  Vec2<Frac> dk;
  Point2<Frac> K;
};

Setting setting() {
  Setting s;
  s.grip = GripModel<Frac>{vec("px", "py"), vec("qx", "qy"), vec("a1", "a2"), vec("b1", "b2")};
  s.dk = vec("c1", "c2");
  s.K = vec("kx", "ky");
  return s;
}

Point2<Frac> body_grip_centre(const Setting& s, const Pose<Frac>& pose) {
  return pose.to_body(s.grip.grip_centre(pose));
}

// (1): G_b turns about X by R(t), whatever the grip.
TEST(BlockedKinematics, GripCentreTurnsAboutCornerWithTheBody) {
  Setting s = setting();
  Rotation<Frac> R = rotation_from_half_tangent(var("t"));
  Pose<Frac> pose = s.grip.pose_for(R);
  Point2<Frac> X = s.grip.corner_body();
  Vec2<Frac> v0 = body_grip_centre(s, s.grip.pose_for(rotation_from_half_tangent(Frac(0)))) - X;
  Vec2<Frac> off = (body_grip_centre(s, pose) - X) - R.apply(v0);
  EXPECT_TRUE(is_zero(off)) << "G_b(t) - X - R(t)(G_b(0) - X) = " << off;
  // Non-vacuity: the inverse rotation does not do it, and G_b really moves.
  EXPECT_FALSE(is_zero((body_grip_centre(s, pose) - X) - R.apply_inverse(v0)));
  EXPECT_FALSE(is_zero(derivative(body_grip_centre(s, pose), "t")));
}

// (2): the derivative of <G_b, d_k> along the motion is 2 cross(G_b - X, d_k) / (1 + t^2).
TEST(BlockedKinematics, PusherPlaceTurnsWhereXGIsParallelToTheEdge) {
  Setting s = setting();
  Frac t = var("t");
  Pose<Frac> pose = s.grip.pose_for(rotation_from_half_tangent(t));
  Point2<Frac> Gb = body_grip_centre(s, pose), X = s.grip.corner_body();
  Frac place = dot(Gb - s.K, s.dk);
  Frac residual = (Frac(1) + t * t) * place.derivative("t") - Frac(2) * cross(Gb - X, s.dk);
  EXPECT_TRUE(residual.is_zero()) << "residual = " << residual;
  // Non-vacuity: the other sign fails.
  EXPECT_FALSE(((Frac(1) + t * t) * place.derivative("t") + Frac(2) * cross(Gb - X, s.dk)).is_zero());
}

// The foot M of G on e_k has body parameter <G_b - K, d_k> / |d_k|^2, as
// tracking_state's s_M (edge_parameter of pose^-1(M)) with e_k through K.
TEST(BlockedKinematics, PusherPlaceIsTheProjectionOfTheBodyGripCentre) {
  Setting s = setting();
  Pose<Frac> pose = s.grip.pose_for(rotation_from_half_tangent(var("t")));
  TrackingModel<Frac> st = tracking_model(s.grip, Line2<Frac>{s.K, s.dk}, pose);
  Point2<Frac> Mb = pose.to_body(st.M);
  Frac lhs = dot(Mb - s.K, s.dk), rhs = dot(body_grip_centre(s, pose) - s.K, s.dk);
  EXPECT_TRUE((lhs - rhs).is_zero());
  EXPECT_TRUE(cross(Mb - s.K, s.dk).is_zero());  // M is on e_k
}

}  // namespace
