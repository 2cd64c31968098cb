// model_consistency_test.cpp - the symbolic model is the library's computation.
//
// GripModel / tracking_model (used by the proofs) repeat the coordinate-layer
// calls of dexrot::Grip and dexrot::tracking_state, because those object-layer
// classes validate with ordered predicates a symbolic field cannot answer.
// Here the symbolic results, evaluated at concrete rationals, are compared
// with the object layer run on mpq_rational: equal digit for digit.
#include "dexrot/proofs/grip_model.hpp"
#include "dexrot/proofs/symbolic.hpp"

#include "dexrot/grip.hpp"
#include "dexrot/polygon.hpp"
#include "dexrot/tracking.hpp"

#include <gtest/gtest.h>

using namespace dexrot;
using namespace dexrot::proofs;

namespace {

struct Case {
  std::vector<Point2<Rational>> vertices;
  std::size_t i, j, k;
  Point2<Rational> P, Q;
  Rational t;
};

void check(const Case& c) {
  ConvexPolygon<Rational> poly(c.vertices);
  Grip<Rational> grip(poly, static_cast<long long>(c.i), static_cast<long long>(c.j), c.P, c.Q);
  Pose<Rational> pose = grip.pose_at(c.t);
  TrackingState<Rational> st = tracking_state(grip, c.k, pose);

  GripModel<Frac> g{vec("Px", "Py"), vec("Qx", "Qy"), vec("ix", "iy"), vec("jx", "jy")};
  Line2<Frac> ek{vec("Kx", "Ky"), vec("kx", "ky")};
  Pose<Frac> spose = g.pose_for(rotation_from_half_tangent(var("t")));
  TrackingModel<Frac> sst = tracking_model(g, ek, spose);

  Vec2<Rational> di = poly.direction(c.i), dj = poly.direction(c.j), dk = poly.direction(c.k);
  Point2<Rational> K = poly.vertex(c.k);
  Assignment at = assign({{"Px", c.P.x}, {"Py", c.P.y}, {"Qx", c.Q.x}, {"Qy", c.Q.y}, {"ix", di.x}, {"iy", di.y},
                          {"jx", dj.x}, {"jy", dj.y}, {"Kx", K.x}, {"Ky", K.y}, {"kx", dk.x}, {"ky", dk.y},
                          {"t", c.t}});
  EXPECT_EQ(eval(spose.u, at), pose.u);
  EXPECT_EQ(spose.R.c.eval(at), pose.R.c);
  EXPECT_EQ(spose.R.s.eval(at), pose.R.s);
  EXPECT_EQ(eval(sst.G, at), st.G);
  EXPECT_EQ(eval(sst.X, at), st.X);
  EXPECT_EQ(eval(sst.M, at), st.M);
  EXPECT_EQ(eval(sst.D, at), st.D);
  EXPECT_EQ(sst.h2.eval(at), st.h2);
}

TEST(ModelConsistency, TriangleMatchesObjectLayer) {
  // A = (0,0), B = (4,0), C = (1,3); P on AB (e_0), Q on CA (e_2), tracking on BC (e_1).
  check({{{0, 0}, {4, 0}, {1, 3}}, 0, 2, 1, {2, 0}, {Rational(1, 2), Rational(3, 2)}, Rational(1, 3)});
  check({{{0, 0}, {4, 0}, {1, 3}}, 0, 2, 1, {1, 0}, {Rational(1, 3), 1}, Rational(-2)});
}

TEST(ModelConsistency, QuadrilateralMatchesObjectLayer) {
  check({{{0, 0}, {5, 1}, {4, 4}, {0, 3}}, 1, 3, 2, {Rational(9, 2), Rational(5, 2)}, {0, Rational(3, 2)},
         Rational(2, 7)});
}

}  // namespace
