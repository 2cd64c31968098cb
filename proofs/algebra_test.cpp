// algebra_test.cpp - the symbolic algebra itself: normal forms, exact division,
// cancellation, derivatives, evaluation. The proofs are only as good as this.
#include "dexrot/proofs/symbolic.hpp"

#include "dexrot/angle.hpp"

#include <gtest/gtest.h>

using namespace dexrot;
using namespace dexrot::proofs;

namespace {

Poly P(std::string_view name) { return Poly::variable(name); }

TEST(Poly, RingNormalForm) {
  Poly x = P("x"), y = P("y");
  EXPECT_EQ((x + y) * (x - y), x * x - y * y);
  EXPECT_EQ((x + 1) * (x + 1) * (x + 1), x * x * x + Poly(3) * x * x + Poly(3) * x + 1);
  EXPECT_TRUE((x * y - y * x).is_zero());
  EXPECT_NE(x * y, y * y);
  EXPECT_EQ((x + Rational(1, 2)) - x, Poly(Rational(1, 2)));
  EXPECT_EQ((x * y * y).str(), "x*y^2");
  EXPECT_EQ((Poly(3) * x - Poly(Rational(1, 2)) * y * y + 7).str(), "3*x - 1/2*y^2 + 7");
}

TEST(Poly, ExactDivision) {
  Poly x = P("x"), y = P("y"), z = P("z");
  Poly f = x * x + y * z - 3, g = x - Poly(2) * y + z * z;
  auto q = (f * g).divide_exact(g);
  ASSERT_TRUE(q.has_value());
  EXPECT_EQ(*q, f);
  EXPECT_FALSE((f * g + 1).divide_exact(g).has_value());
  EXPECT_FALSE((f * g + z).divide_exact(g).has_value());
  EXPECT_FALSE(f.divide_exact(x * x + 1).has_value());
}

TEST(Poly, DerivativeAndEval) {
  Poly x = P("x"), y = P("y");
  Poly f = x * x * y + Poly(5) * y;
  EXPECT_EQ(f.derivative(variable_index("x")), Poly(2) * x * y);
  EXPECT_EQ(f.derivative(variable_index("y")), x * x + 5);
  EXPECT_EQ(f.eval(assign({{"x", Rational(1, 2)}, {"y", Rational(3)}})), Rational(3, 4) + 15);
}

TEST(Frac, FieldOperationsAndCancellation) {
  Frac x = var("x"), y = var("y");
  Frac a = Frac(1) / (x + 1), b = Frac(1) / (x - 1);
  EXPECT_EQ(a + b, Frac(2) * x / (x * x - 1));
  EXPECT_EQ((x * x - 1) / (x - 1), x + 1);
  EXPECT_TRUE(((x * x - 1) / (x - 1)).denominator_factors().empty());  // cancelled exactly
  EXPECT_EQ((x / y) * (y / x), Frac(1));
  EXPECT_TRUE(((x / y) * (y / x)).denominator_factors().empty());
  EXPECT_EQ(Frac(1) / (Frac(1) / x), x);
  EXPECT_TRUE((a - a).is_zero());
  EXPECT_NE(a, b);
  EXPECT_THROW(x / (y - y), std::domain_error);
}

TEST(Frac, RotationIsOrthogonal) {
  Frac t = var("t");
  auto R = rotation_from_half_tangent(t);
  EXPECT_EQ(R.c * R.c + R.s * R.s, Frac(1));
  EXPECT_TRUE((R.c * R.c + R.s * R.s).denominator_factors().empty());
  auto R2 = R * R.inverse();
  EXPECT_EQ(R2.c, Frac(1));
  EXPECT_TRUE(R2.s.is_zero());
}

TEST(Frac, QuotientRuleAgreesWithDualNumbers) {
  Frac t = var("t"), x = var("x");
  Frac f = (t * t * x + 1) / ((t - x) * (t + 1)) + x / (t * t + 1);
  // Same expression on Dual<Frac> with t + eps.
  Dual<Frac> td(t, Frac(1)), xd(x);
  Dual<Frac> fd = (td * td * xd + 1) / ((td - xd) * (td + 1)) + xd / (td * td + 1);
  EXPECT_EQ(fd.a, f);
  EXPECT_EQ(fd.b, f.derivative("t"));
  // And by hand: d/dt x/(t^2+1) = -2 t x / (t^2+1)^2.
  Frac g = x / (t * t + 1);
  EXPECT_EQ(g.derivative("t"), Frac(-2) * t * x / ((t * t + 1) * (t * t + 1)));
}

TEST(Frac, EvalMatchesRationalArithmetic) {
  Frac t = var("t");
  auto R = rotation_from_half_tangent(t);
  auto Rq = rotation_from_half_tangent(Rational(1, 3));
  auto at = assign({{"t", Rational(1, 3)}});
  EXPECT_EQ(R.c.eval(at), Rq.c);
  EXPECT_EQ(R.s.eval(at), Rq.s);
}

}  // namespace
