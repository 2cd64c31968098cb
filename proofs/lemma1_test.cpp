// lemma1_test.cpp - Lemma 1 as exact identities in Q(t, ...), run through the core.
//
// Every test below is a proof: the quantities are rational functions of
// symbolic variables computed by the core's own templates with FT = Frac, and
// "== 0" means the numerator is the zero polynomial. Where a statement needs a
// nonzero denominator (det(q1, q2) != 0, non-parallel edge lines, ...) the
// identity holds wherever the core's computation is defined; the rotation is
// R(t), t = tan(theta/2), so every angle in (-pi, pi) is covered.
#include "dexrot/proofs/grip_model.hpp"
#include "dexrot/proofs/symbolic.hpp"

#include "dexrot/angle.hpp"
#include "dexrot/grip.hpp"

#include <gtest/gtest.h>

#include <array>
#include <optional>
#include <tuple>
#include <iostream>

using namespace dexrot;
using namespace dexrot::proofs;

namespace {

// ---- (a) the corrected Lemma 1 formula -------------------------------------

// Origin at A, q1 = Q = (a, b), q2 = P = (c, d), R = R(t): all five symbolic.
// The moved line AB passes through u with direction R q2, the moved line AC
// through u with direction R q1.
TEST(L1Corrected, KeepsBothContactsOriginAtA) {
  Frac t = var("t");
  Vec2<Frac> q1 = vec("a", "b"), q2 = vec("c", "d"), A{};
  auto R = rotation_from_half_tangent(t);
  Vec2<Frac> u = corrected_translation(A, q2, q1, R);
  EXPECT_TRUE(cross(R.apply(q2), q2 - u).is_zero());
  EXPECT_TRUE(cross(R.apply(q1), q1 - u).is_zero());
}

// The same with A = (xA, yA) symbolic too (P = A + q2, Q = A + q1): the
// moved lines pass through the image R A + u of A.
TEST(L1Corrected, KeepsBothContactsGeneralA) {
  Frac t = var("t");
  Vec2<Frac> A = vec("xA", "yA"), q1 = vec("a", "b"), q2 = vec("c", "d");
  Point2<Frac> P = A + q2, Q = A + q1;
  auto R = rotation_from_half_tangent(t);
  Pose<Frac> pose{R, corrected_translation(A, P, Q, R)};
  Point2<Frac> A_moved = pose.to_plane(A);
  EXPECT_TRUE(cross(R.apply(q2), P - A_moved).is_zero());
  EXPECT_TRUE(cross(R.apply(q1), Q - A_moved).is_zero());
}

// corrected_translation == motion_translation (the library's u): e_i is the
// line through A with direction q2 (it holds P), e_j through A with direction
// q1 (it holds Q); n_i = (q2.y, -q2.x) is perpendicular to q2 and
// c_i = n_i . A (= 0 when A is the origin). A is symbolic here.
TEST(L1Corrected, EqualsMotionTranslation) {
  Frac t = var("t");
  Vec2<Frac> A = vec("xA", "yA"), q1 = vec("a", "b"), q2 = vec("c", "d");
  Point2<Frac> P = A + q2, Q = A + q1;
  auto R = rotation_from_half_tangent(t);
  Vec2<Frac> ni = normal_of(q2), nj = normal_of(q1);
  ASSERT_TRUE(dot(ni, q2).is_zero());
  Vec2<Frac> u_motion = motion_translation(ni, dot(ni, A), nj, dot(nj, A), P, Q, R);
  Vec2<Frac> u_corrected = corrected_translation(A, P, Q, R);
  EXPECT_EQ(u_motion, u_corrected);
  // And literally at the origin, c_i = c_j = 0.
  Vec2<Frac> O{};
  EXPECT_EQ(motion_translation(ni, Frac(0), nj, Frac(0), q2, q1, R), corrected_translation(O, q2, q1, R));
}

// The corrected formula with A = X (the corner of a general grip, see (c))
// is the library's u for any two non-parallel body lines: nine variables.
TEST(L1Corrected, EqualsMotionTranslationGeneralGrip) {
  GripModel<Frac> g{vec("Px", "Py"), vec("Qx", "Qy"), vec("ix", "iy"), vec("jx", "jy")};
  auto R = rotation_from_half_tangent(var("t"));
  EXPECT_EQ(corrected_translation(g.corner_body(), g.P, g.Q, R), g.pose_for(R).u);
}

// ---- (b) the printed Lemma 1 formula is not an identity -------------------

// The residual det(R q2, q2 - u_printed) (P's distance from its moved line,
// times |q2|) for a rotation matrix R, origin at A.
Frac printed_residual_P(const Vec2<Frac>& q1, const Vec2<Frac>& q2, const Rotation<Frac>& R) {
  Vec2<Frac> u = printed_translation(Vec2<Frac>{}, q2, q1, R);
  return cross(R.apply(q2), q2 - u);
}

void report_residual(const char* which, const Frac& r) {
  Poly t = Poly::variable("t"), a = Poly::variable("a"), b = Poly::variable("b"), c = Poly::variable("c"),
       d = Poly::variable("d");
  std::vector<Poly> known = {t * t + 1, a * d - b * c, a * a + b * b, c * c + d * d};
  std::cout << "  printed Lemma 1 formula, " << which << ":\n"
            << "    det(R q2, q2 - u_printed) numerator   = " << factored(r.numerator(), known) << "\n"
            << "    det(R q2, q2 - u_printed) denominator = " << factored(r.denominator(), known) << "\n";
}

TEST(L1Printed, ResidualIsNonzeroWithCcwRotation) {
  Frac t = var("t");
  Vec2<Frac> q1 = vec("a", "b"), q2 = vec("c", "d");
  auto R = rotation_from_half_tangent(t);
  Frac r = printed_residual_P(q1, q2, R);
  EXPECT_FALSE(r.is_zero());
  report_residual("R = [[cos, -sin], [sin, cos]] (SPEC, counterclockwise)", r);
  // Closed form, proved here: with D = det(q2, q1), det(Rv, v) = -sin |v|^2 and
  // det(R q2, q1) = cos D - sin q1.q2, the residual is
  //   sin/D * [ sin (|q2|^4 + |q1|^2 q1.q2) - D (|q2|^2 + cos |q1|^2) ],
  // a nonzero rational function: as a polynomial in (a, b, c, d) it vanishes
  // identically only at sin = 0 (theta = 0). The corrected formula's residual
  // is 0 for the same inputs (test a).
  Frac D = cross(q2, q1);
  Frac closed = R.s / D *
                (R.s * (square(squared_length(q2)) + squared_length(q1) * dot(q1, q2)) -
                 D * (squared_length(q2) + R.c * squared_length(q1)));
  EXPECT_EQ(r, closed);
  std::cout << "    = sin/det(q2,q1) * [ sin*(|q2|^4 + |q1|^2 q1.q2) - det(q2,q1)*(|q2|^2 + cos*|q1|^2) ]\n";
}

TEST(L1Printed, ResidualIsNonzeroWithPrintedMatrix) {
  Frac t = var("t");
  Vec2<Frac> q1 = vec("a", "b"), q2 = vec("c", "d");
  auto R = rotation_from_half_tangent(t);
  Rotation<Frac> R_printed{R.c, -R.s};  // [[cos, sin], [-sin, cos]]
  Frac r = printed_residual_P(q1, q2, R_printed);
  EXPECT_FALSE(r.is_zero());
  report_residual("R = [[cos, sin], [-sin, cos]] (the printed matrix)", r);
  // It is the ccw residual with t -> -t, i.e. sin -> -sin in the closed form.
  Frac r_ccw = printed_residual_P(q1, q2, rotation_from_half_tangent(-t));
  EXPECT_EQ(r, r_ccw);
  Frac D = cross(q2, q1);
  Frac closed = -R.s / D *
                (-R.s * (square(squared_length(q2)) + squared_length(q1) * dot(q1, q2)) -
                 D * (squared_length(q2) + R.c * squared_length(q1)));
  EXPECT_EQ(r, closed);
  std::cout << "    = -sin/det(q2,q1) * [ -sin*(|q2|^4 + |q1|^2 q1.q2) - det(q2,q1)*(|q2|^2 + cos*|q1|^2) ]"
               "\n      (cos, sin = the entries of the printed matrix)\n";
}

// The smallest integer instance: entries of q1, q2 in -2..2 with
// det(q1, q2) != 0, t in {1, -1, 2, 1/2}; smallest sum of |entries| first,
// then fewest negative entries, then t in that order, then enumeration order. Evaluated with FT = Rational through the same core
// template, and cross-checked against the symbolic residual.
struct Instance {
  std::array<int, 4> abcd;
  Rational t;
};

void smallest_counterexample(bool printed_matrix) {
  const std::array<Rational, 4> ts = {Rational(1), Rational(-1), Rational(2), Rational(1, 2)};
  std::optional<Instance> best;
  std::tuple<int, int, std::size_t> best_key{1 << 30, 0, 0};
  for (int a = -2; a <= 2; ++a)
    for (int b = -2; b <= 2; ++b)
      for (int c = -2; c <= 2; ++c)
        for (int d = -2; d <= 2; ++d) {
          Vec2<Rational> q1{a, b}, q2{c, d};
          if (cross(q1, q2) == 0) continue;
          int cost = std::abs(a) + std::abs(b) + std::abs(c) + std::abs(d);
          int negatives = (a < 0) + (b < 0) + (c < 0) + (d < 0);
          for (std::size_t k = 0; k < ts.size(); ++k) {
            auto R = rotation_from_half_tangent(ts[k]);
            if (printed_matrix) R = Rotation<Rational>{R.c, Rational(-R.s)};
            Vec2<Rational> u = printed_translation(Vec2<Rational>{}, q2, q1, R);
            bool fails = cross(R.apply(q2), q2 - u) != 0;
            std::tuple<int, int, std::size_t> key{cost, negatives, k};
            if (fails && key < best_key) {
              best_key = key;
              best = Instance{{a, b, c, d}, ts[k]};
            }
          }
        }
  ASSERT_TRUE(best.has_value());
  auto [abcd, tv] = *best;
  auto [a, b, c, d] = abcd;
  Vec2<Rational> q1{a, b}, q2{c, d};
  auto R = rotation_from_half_tangent(tv);
  if (printed_matrix) R = Rotation<Rational>{R.c, Rational(-R.s)};
  Vec2<Rational> u = printed_translation(Vec2<Rational>{}, q2, q1, R);
  Vec2<Rational> uc = corrected_translation(Vec2<Rational>{}, q2, q1, R);
  Rational rP = cross(R.apply(q2), q2 - u), rQ = cross(R.apply(q1), q1 - u);
  EXPECT_NE(rP, 0);
  EXPECT_EQ(cross(R.apply(q2), q2 - uc), 0);
  EXPECT_EQ(cross(R.apply(q1), q1 - uc), 0);
  // The symbolic residual at this point equals the numeric one.
  Frac t = var("t");
  auto Rs = rotation_from_half_tangent(t);
  if (printed_matrix) Rs = Rotation<Frac>{Rs.c, -Rs.s};
  Frac rs = printed_residual_P(vec("a", "b"), vec("c", "d"), Rs);
  EXPECT_EQ(rs.eval(assign({{"t", tv}, {"a", Rational(a)}, {"b", Rational(b)}, {"c", Rational(c)}, {"d", Rational(d)}})), rP);
  auto V = [](const Vec2<Rational>& v) { return "(" + to_text(v.x) + ", " + to_text(v.y) + ")"; };
  std::cout << "  smallest counterexample, " << (printed_matrix ? "printed matrix" : "ccw rotation") << ": A = (0, 0), Q = q1 = "
            << V(q1) << ", P = q2 = " << V(q2) << ", t = " << to_text(tv) << " (cos = " << to_text(R.c)
            << ", sin = " << to_text(printed_matrix ? Rational(-R.s) : R.s) << ")\n"
            << "    u_printed = " << V(u) << ": det(R q2, q2 - u) = " << to_text(rP) << ", det(R q1, q1 - u) = " << to_text(rQ)
            << "\n    u_corrected = " << V(uc) << ": both 0\n";
}

TEST(L1Printed, SmallestIntegerCounterexampleCcw) { smallest_counterexample(false); }
TEST(L1Printed, SmallestIntegerCounterexamplePrintedMatrix) { smallest_counterexample(true); }

// ---- (c) the general motion and concyclicity ---------------------------------

// Fully general: P = (Px, Py), Q = (Qx, Qy), body line e_i through P with
// direction (ix, iy), e_j through Q with direction (jx, jy), rotation R(t):
// nine symbolic variables, no normalisation.
GripModel<Frac> general_grip() {
  return {vec("Px", "Py"), vec("Qx", "Qy"), vec("ix", "iy"), vec("jx", "jy")};
}

// L1.unique_motion's u really keeps the contacts (motion_translation solves its system).
TEST(L1Motion, KeepsBothContacts) {
  GripModel<Frac> g = general_grip();
  auto pose = g.pose_for(rotation_from_half_tangent(var("t")));
  Line2<Frac> ei = pose.line_to_plane(g.line_i()), ej = pose.line_to_plane(g.line_j());
  EXPECT_TRUE(cross(ei.dir, g.P - ei.point).is_zero());
  EXPECT_TRUE(cross(ej.dir, g.Q - ej.point).is_zero());
}

// L1.concyclic: angle XPG and angle XQG are right at every pose, so P and Q
// lie on the circle with diameter XG (Thales).
TEST(L1Concyclic, RightAnglesAtPAndQ) {
  GripModel<Frac> g = general_grip();
  auto pose = g.pose_for(rotation_from_half_tangent(var("t")));
  Point2<Frac> X = g.corner(pose), G = g.grip_centre(pose);
  EXPECT_TRUE(dot(g.P - X, g.P - G).is_zero());
  EXPECT_TRUE(dot(g.Q - X, g.Q - G).is_zero());
  // Controls (the identities are not vacuous): X and G move, and X != G.
  EXPECT_FALSE(is_zero(derivative(X, "t")));
  EXPECT_FALSE(is_zero(derivative(G, "t")));
  EXPECT_FALSE(dot(g.P - X, g.Q - G).is_zero());
}

// "X and G rotate on the circle": the circle with diameter XG is the same at
// every pose: its centre (X + G)/2 and squared diameter |X - G|^2 have zero
// t-derivative, identically in the nine variables.
TEST(L1Concyclic, CircleIsFixed) {
  GripModel<Frac> g = general_grip();
  auto pose = g.pose_for(rotation_from_half_tangent(var("t")));
  Point2<Frac> X = g.corner(pose), G = g.grip_centre(pose);
  EXPECT_TRUE(is_zero(derivative(X + G, "t")));
  EXPECT_TRUE(squared_length(X - G).derivative("t").is_zero());
}

}  // namespace
