// lemma2_test.cpp - Lemma 2 (L2.circle) as exact identities.
//
// Fully general, thirteen symbolic variables besides t, no normalisation:
// fixed fingers P = (Px, Py), Q = (Qx, Qy); body lines e_i through P with
// direction (ix, iy), e_j through Q with direction (jx, jy), and the tracking
// edge line e_k through K = (Kx, Ky) with direction (kx, ky); rotation R(t).
// G, X, M, D, h2 are computed as the core's tracking_state computes them
// (GripModel / tracking_model, same coordinate-layer calls).
//
// Proved: D has zero t-derivative (D is one point for all poses), D(t) = D(t')
// for two independent symbolic rotation parameters t, t', and
// |D - M|^2 = dist(X_body, line e_k)^2: M moves on the circle of centre D and
// radius h (h_A for a triangle).
#include "dexrot/proofs/grip_model.hpp"
#include "dexrot/proofs/symbolic.hpp"

#include "dexrot/angle.hpp"

#include <gtest/gtest.h>

using namespace dexrot;
using namespace dexrot::proofs;

namespace {

GripModel<Frac> general_grip() {
  return {vec("Px", "Py"), vec("Qx", "Qy"), vec("ix", "iy"), vec("jx", "jy")};
}
Line2<Frac> general_ek() { return {vec("Kx", "Ky"), vec("kx", "ky")}; }

TrackingModel<Frac> state_at(const Frac& t) {
  GripModel<Frac> g = general_grip();
  return tracking_model(g, general_ek(), g.pose_for(rotation_from_half_tangent(t)));
}

TEST(L2Circle, DIsFixedDerivative) {
  TrackingModel<Frac> st = state_at(var("t"));
  EXPECT_TRUE(is_zero(derivative(st.D, "t"))) << "dD/dt = " << derivative(st.D, "t");
  // D does not depend on t at all: its value is free of t.
  EXPECT_EQ(st.D.x.numerator().degree_in(variable_index("t")), 0u);
  EXPECT_EQ(st.D.x.denominator().degree_in(variable_index("t")), 0u);
}

TEST(L2Circle, DIsFixedTwoRotations) {
  TrackingModel<Frac> a = state_at(var("t")), b = state_at(var("t2"));
  EXPECT_EQ(a.D, b.D);
}

TEST(L2Circle, MOnCircleOfRadiusH) {
  TrackingModel<Frac> st = state_at(var("t"));
  EXPECT_EQ(squared_length(st.D - st.M), st.h2);
  // Controls: M really moves, and the circle is not degenerate.
  EXPECT_FALSE(is_zero(derivative(st.M, "t")));
  EXPECT_FALSE(st.h2.is_zero());
}

// The tracking finger's force line through G meets circle(X, P, G, Q) again
// at D: D is on the circle with diameter XG (right angle at D), and on the
// line through G along R n_k.
TEST(L2Circle, DOnCircleAndForceLine) {
  GripModel<Frac> g = general_grip();
  Line2<Frac> ek = general_ek();
  auto pose = g.pose_for(rotation_from_half_tangent(var("t")));
  TrackingModel<Frac> st = tracking_model(g, ek, pose);
  EXPECT_TRUE(dot(st.D - st.X, st.D - st.G).is_zero());
  EXPECT_TRUE(cross(pose.direction_to_plane(normal_of(ek.dir)), st.D - st.G).is_zero());
  // M is on the force line too (the three force lines meet at G).
  EXPECT_TRUE(cross(pose.direction_to_plane(normal_of(ek.dir)), st.M - st.G).is_zero());
}

}  // namespace
