// corollary11_test.cpp - Corollary 1.1 (C1.1.instant_centre) as an exact identity:
// the velocity of the body point that sits at G is zero, at every pose.
//
// Fully general, nine symbolic variables (as lemma1_test's L1Concyclic): fixed
// fingers P = (Px, Py), Q = (Qx, Qy), body lines e_i through P with direction
// (ix, iy) and e_j through Q with direction (jx, jy), rotation R(t).
//
// The core's motion_translation runs on Dual<Frac> (dual.hpp over the symbolic
// field): feeding t + eps gives R(t), u(t) and their exact t-derivatives
// R'(t), u'(t). The body point g that is at G at pose t is g = R^T (G - u); its
// plane velocity is R'(t) g + u'(t). Second, independent route: the quotient
// rule on Frac (Frac::derivative) applied to the plain Frac computation.
#include "dexrot/proofs/grip_model.hpp"
#include "dexrot/proofs/symbolic.hpp"

#include "dexrot/angle.hpp"
#include "dexrot/dual.hpp"

#include <gtest/gtest.h>

using namespace dexrot;
using namespace dexrot::proofs;

namespace {

using DF = Dual<Frac>;

GripModel<Frac> general_grip() {
  return {vec("Px", "Py"), vec("Qx", "Qy"), vec("ix", "iy"), vec("jx", "jy")};
}

GripModel<DF> lift(const GripModel<Frac>& g) {
  return {proofs::lift(g.P), proofs::lift(g.Q), proofs::lift(g.di), proofs::lift(g.dj)};
}

// The matrix [[c, -s], [s, c]] applied to v (also for the derivative matrix,
// which is not a rotation; Rotation::apply is just the matrix product).
Vec2<Frac> apply(const Frac& c, const Frac& s, const Vec2<Frac>& v) { return Rotation<Frac>{c, s}.apply(v); }

TEST(C11InstantCentre, VelocityAtGIsZeroDualNumbers) {
  GripModel<Frac> g = general_grip();
  Frac t = var("t");
  GripModel<DF> gd = lift(g);
  Rotation<DF> Rd = rotation_from_half_tangent(DF(t, Frac(1)));  // t + eps
  Pose<DF> pose_d = gd.pose_for(Rd);

  // Value parts are the plain pose at t.
  Pose<Frac> pose = g.pose_for(rotation_from_half_tangent(t));
  ASSERT_EQ(Rd.c.a, pose.R.c);
  ASSERT_EQ(Rd.s.a, pose.R.s);
  ASSERT_EQ(value_part(pose_d.u), pose.u);

  Point2<Frac> G = g.grip_centre(pose);
  Point2<Frac> g_body = pose.to_body(G);
  Vec2<Frac> velocity = apply(Rd.c.b, Rd.s.b, g_body) + derivative_part(pose_d.u);
  EXPECT_TRUE(is_zero(velocity)) << "velocity at G = " << velocity;

  // Not vacuous: the body point at X moves (its velocity is a nonzero rational function).
  Point2<Frac> x_body = g.corner_body();
  Vec2<Frac> vX = apply(Rd.c.b, Rd.s.b, x_body) + derivative_part(pose_d.u);
  EXPECT_FALSE(is_zero(vX));
  // Rigid motion: the velocity at X is the angular velocity times perp(X - G),
  // with angular velocity d theta/dt = 2/(1 + t^2).
  Point2<Frac> X = g.corner(pose);
  EXPECT_EQ(vX, (Frac(2) / (Frac(1) + t * t)) * perp_ccw(X - G));
}

TEST(C11InstantCentre, VelocityAtGIsZeroQuotientRule) {
  GripModel<Frac> g = general_grip();
  Frac t = var("t");
  Pose<Frac> pose = g.pose_for(rotation_from_half_tangent(t));
  Vec2<Frac> du = derivative(pose.u, "t");
  Frac dc = pose.R.c.derivative("t"), ds = pose.R.s.derivative("t");
  Point2<Frac> g_body = pose.to_body(g.grip_centre(pose));
  EXPECT_TRUE(is_zero(apply(dc, ds, g_body) + du));
}

}  // namespace
