// friction_test.cpp - Coulomb contacts, Nguyen's two-finger criterion, and the
// critical friction coefficient (core/include/dexrot/friction.hpp), on both
// backends. Textbook cases: a square grasped by two or three point contacts
// with friction, checked below, at and above the boundary coefficient.
#include "dexrot/friction.hpp"

#include "test_support.hpp"

namespace dexrot {
namespace {

using test::pt;
using test::q;

template <class FT>
class Friction : public ::testing::Test {};
TYPED_TEST_SUITE(Friction, test::Fields, test::FieldNames);

template <class FT>
PointContact<FT> contact(long long x, long long y, long long dx, long long dy, long long den = 1) {
  return {Point2<FT>{q<FT>(x, den), q<FT>(y, den)}, Vec2<FT>{FT(dx), FT(dy)}};
}

/// The square [0, 2]^2: a finger at (0, 1/2) on the left edge pushing right,
/// one at (2, 3/2) on the right edge pushing left. The segment between them
/// has slope 1/2 against both normals: force closure iff mu > 1/2 (Nguyen).
template <class FT>
std::vector<PointContact<FT>> offset_pair() {
  return {contact<FT>(0, 1, 1, 0, 2), {Point2<FT>{FT(2), q<FT>(3, 2)}, Vec2<FT>{FT(-1), FT(0)}}};
}

/// Force closure is false just below mu* and true just above it, and at mu*
/// itself as decided (false when mu* > 0: force closure is an open condition).
template <class FT>
void expect_switch(const std::vector<PointContact<FT>>& c, const CriticalFriction<FT>& r) {
  RealRoot<FT> m = r.mu_star;
  m.refine_to(q<FT>(1, 1 << 20));
  const FT eps = q<FT>(1, 1 << 20);
  if (m.exact) {
    if (sign_of(m.lo) == Sign::positive) EXPECT_FALSE(is_force_closure_shared(c, FT(m.lo - eps)));
    EXPECT_EQ(is_force_closure_shared(c, m.lo), r.force_closure_at_mu_star);
    EXPECT_TRUE(is_force_closure_shared(c, FT(m.lo + eps)));
  } else {
    EXPECT_FALSE(is_force_closure_shared(c, m.lo));
    EXPECT_TRUE(is_force_closure_shared(c, m.hi));
  }
  if (sign_of(m.hi) == Sign::positive) EXPECT_FALSE(r.force_closure_at_mu_star);
}

TYPED_TEST(Friction, ConeEdgesAreRationalAndSymmetric) {
  using FT = TypeParam;
  auto e = cone_edges(Vec2<FT>{FT(0), FT(2)}, q<FT>(1, 2));
  EXPECT_EQ(e[0].x, FT(-1));
  EXPECT_EQ(e[0].y, FT(2));
  EXPECT_EQ(e[1].x, FT(1));
  EXPECT_EQ(e[1].y, FT(2));
  EXPECT_EQ(friction_wrenches(contact<FT>(1, 0, 0, 2), FT(0)).size(), 1u);
  EXPECT_EQ(friction_wrenches(contact<FT>(1, 0, 0, 2), q<FT>(1, 3)).size(), 2u);
}

TYPED_TEST(Friction, SquareTwoFingersBothSidesOfTheBoundary) {
  using FT = TypeParam;
  auto c = offset_pair<FT>();
  const FT half = q<FT>(1, 2), eps = q<FT>(1, 1000000);
  EXPECT_FALSE(is_force_closure_shared(c, FT(0)));
  EXPECT_FALSE(is_force_closure_shared(c, FT(half - eps)));
  EXPECT_FALSE(is_force_closure_shared(c, half));  // the boundary itself: the segment is on the cone's edge
  EXPECT_TRUE(is_force_closure_shared(c, FT(half + eps)));
  EXPECT_TRUE(is_force_closure_shared(c, FT(7)));
  // Per-contact coefficients: both must exceed 1/2.
  EXPECT_TRUE(is_force_closure(c, {FT(1), FT(half + eps)}));
  EXPECT_FALSE(is_force_closure(c, {FT(1), half}));
  EXPECT_FALSE(is_force_closure(c, {FT(half), FT(100)}));
  for (const FT& mu : {FT(0), FT(half - eps), half, FT(half + eps), FT(3)})
    EXPECT_EQ(is_force_closure_shared(c, mu), nguyen_two_finger(c[0], mu, c[1], mu));
}

TYPED_TEST(Friction, SquareTwoFingersCriticalCoefficientIsExact) {
  using FT = TypeParam;
  auto r = critical_friction(offset_pair<FT>());
  ASSERT_EQ(r.kind, CriticalFriction<FT>::Kind::rational);
  EXPECT_EQ(r.mu_star.lo, q<FT>(1, 2));
  expect_switch(offset_pair<FT>(), r);
  EXPECT_FALSE(r.force_closure_at_mu_star);
  EXPECT_TRUE(is_force_closure_shared(offset_pair<FT>(), r.upper));
}

TYPED_TEST(Friction, OpposedFingersNeedAnyPositiveFriction) {
  using FT = TypeParam;
  // Collinear opposed fingers on the square: frictionless they do not resist a
  // sideways force, any mu > 0 does (mu* = 0, not force closure at 0).
  std::vector<PointContact<FT>> c{contact<FT>(0, 1, 1, 0), contact<FT>(2, 1, -1, 0)};
  EXPECT_FALSE(is_force_closure_shared(c, FT(0)));
  EXPECT_TRUE(is_force_closure_shared(c, q<FT>(1, 1000)));
  auto r = critical_friction(c);
  ASSERT_EQ(r.kind, CriticalFriction<FT>::Kind::rational);
  EXPECT_EQ(r.mu_star.lo, FT(0));
  EXPECT_FALSE(r.force_closure_at_mu_star);
}

TYPED_TEST(Friction, FrictionlessFourFingersAreClosureAtZero) {
  using FT = TypeParam;
  // The frictionless four-finger square grip of ORACLE.md: mu* = 0, closure at 0.
  std::vector<PointContact<FT>> c{contact<FT>(0, 1, 2, 0, 2), {Point2<FT>{FT(2), q<FT>(3, 2)}, Vec2<FT>{FT(-2), FT(0)}},
                                  contact<FT>(1, 0, 0, 2, 2), {Point2<FT>{q<FT>(3, 2), FT(2)}, Vec2<FT>{FT(0), FT(-2)}}};
  ASSERT_TRUE(is_force_closure(c));
  EXPECT_EQ(is_force_closure_shared(c, FT(0)), is_force_closure(c));
  auto r = critical_friction(c);
  EXPECT_EQ(r.kind, CriticalFriction<FT>::Kind::rational);
  EXPECT_EQ(r.mu_star.lo, FT(0));
  EXPECT_TRUE(r.force_closure_at_mu_star);
}

TYPED_TEST(Friction, SameSideFingersAreNeverClosure) {
  using FT = TypeParam;
  // Two fingers on the bottom edge of the square both push up: nothing pulls down.
  std::vector<PointContact<FT>> c{contact<FT>(0, 0, 0, 1), contact<FT>(2, 0, 0, 1)};
  auto r = critical_friction(c);
  EXPECT_EQ(r.kind, CriticalFriction<FT>::Kind::none);
  EXPECT_FALSE(is_force_closure_shared(c, FT(1000)));
  EXPECT_EQ(critical_friction(std::vector<PointContact<FT>>{}).kind, CriticalFriction<FT>::Kind::none);
}

TYPED_TEST(Friction, ThreeFingersOnTheSquare) {
  using FT = TypeParam;
  // Left finger at (0, 1), bottom at (1/2, 0), right at (2, 3/2): one-sided in
  // y without friction; mu* from the exact search, checked on both sides.
  std::vector<PointContact<FT>> c{contact<FT>(0, 1, 1, 0), contact<FT>(1, 0, 0, 1, 2),
                                  {Point2<FT>{FT(2), q<FT>(3, 2)}, Vec2<FT>{FT(-1), FT(0)}}};
  auto r = critical_friction(c);
  ASSERT_NE(r.kind, CriticalFriction<FT>::Kind::none);
  expect_switch(c, r);
}

/// The triangle (0,0), (4,0), (1,3) with contacts (2, 0), (7/2, 1/2), (1/3, 1)
/// on e_0, e_1, e_2: its mu* is irrational. At every root of every determinant
/// polynomial (irrational ones decided from signs alone) force closure is
/// what monotonicity says: true above mu*, false below, as at mu* itself.
TYPED_TEST(Friction, AlgebraicCriticalCoefficientAndTheSignTestAtRoots) {
  using FT = TypeParam;
  std::vector<PointContact<FT>> c{{Point2<FT>{FT(2), FT(0)}, Vec2<FT>{FT(0), FT(4)}},
                                  {Point2<FT>{q<FT>(7, 2), q<FT>(1, 2)}, Vec2<FT>{FT(-3), FT(-3)}},
                                  {Point2<FT>{q<FT>(1, 3), FT(1)}, Vec2<FT>{FT(3), FT(-1)}}};
  auto r = critical_friction(c);
  ASSERT_EQ(r.kind, CriticalFriction<FT>::Kind::algebraic);
  expect_switch(c, r);
  EXPECT_FALSE(force_closure_at_root(c, r.mu_star));
  auto w = linear_wrenches(c);
  std::vector<RealRoot<FT>> roots;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b)
      for (std::size_t d = b + 1; d < w.size(); ++d) {
        Poly<FT> p = det_polynomial(w[a], w[b], w[d]);
        while (!p.empty() && sign_of(p[0]) == Sign::zero) p.erase(p.begin());
        if (degree(p) >= 1) isolate_roots(square_free(p), FT(0), r.upper, roots);
      }
  int irrational = 0, above = 0, below = 0;
  for (auto& root : roots) {
    RealRoot<FT> star = r.mu_star;
    Comparison cmp = compare(root, star);
    bool fc = force_closure_at_root(c, root);
    EXPECT_EQ(fc, cmp == Comparison::larger || (cmp == Comparison::equal && r.force_closure_at_mu_star));
    irrational += !root.exact;
    above += cmp == Comparison::larger;
    below += cmp == Comparison::smaller;
  }
  EXPECT_GT(irrational, 2);
  EXPECT_GT(above, 0);
  EXPECT_GT(below, 0);
}

// ---------------------------------------------------------------- polynomials

TYPED_TEST(Friction, PolynomialGcdSturmAndRationalRoots) {
  using FT = TypeParam;
  Poly<FT> x2m2{FT(-2), FT(0), FT(1)};                        // x^2 - 2
  Poly<FT> cubic{q<FT>(2, 3), FT(-2), q<FT>(-1, 3), FT(1)};   // (x - 1/3)(x^2 - 2)
  EXPECT_EQ(poly_gcd(cubic, x2m2), x2m2);
  auto s = sturm_sequence(cubic);
  EXPECT_EQ(roots_between(s, FT(-10), FT(10)), 3);
  EXPECT_EQ(roots_between(s, FT(0), FT(1)), 1);
  std::vector<RealRoot<FT>> roots;
  isolate_roots(cubic, FT(0), FT(10), roots);
  ASSERT_EQ(roots.size(), 2u);
  for (auto& r : roots) settle_rational(r);
  int exact = 0;
  for (auto& r : roots) {
    if (r.exact) {
      EXPECT_EQ(r.lo, q<FT>(1, 3));
      ++exact;
    } else {
      EXPECT_LT(r.lo * r.lo, FT(2));
      EXPECT_GT(r.hi * r.hi, FT(2));
      RealRoot<FT> sqrt2{x2m2, FT(1), FT(2), false};
      EXPECT_EQ(compare(r, sqrt2), Comparison::equal);
      EXPECT_EQ(sign_at(Poly<FT>{FT(-3), FT(2)}, sqrt2), Sign::negative);  // 2 sqrt2 - 3 < 0
      EXPECT_EQ(sign_at(Poly<FT>{FT(-2), FT(0), FT(1)}, sqrt2), Sign::zero);
      EXPECT_EQ(sign_at(Poly<FT>{FT(-1), FT(-1), FT(1)}, sqrt2), Sign::negative);  // 2 - sqrt2 - 1 < 0
      EXPECT_EQ(sign_at(Poly<FT>{FT(-10), FT(-2), FT(5), FT(1)}, sqrt2), Sign::zero);  // (x^2 - 2)(x + 5)
    }
  }
  EXPECT_EQ(exact, 1);
  EXPECT_EQ(simplest_between(q<FT>(1, 3), std::optional<FT>(q<FT>(1, 2))), q<FT>(2, 5));
  EXPECT_EQ(simplest_between(FT(0), std::optional<FT>(q<FT>(1, 100))), q<FT>(1, 101));
  EXPECT_EQ(square_free(Poly<FT>{FT(1), FT(-2), FT(1)}), (Poly<FT>{FT(-1), FT(1)}));
  // The shortcuts of settle_rational: proved irrational, or not proved.
  EXPECT_TRUE(no_rational_root<FT>(integer_coefficients(x2m2)));
  EXPECT_FALSE(no_rational_root<FT>(integer_coefficients(Poly<FT>{FT(-9), FT(0), FT(4)})));  // (2x - 3)(2x + 3)
  EXPECT_TRUE(no_rational_root<FT>(integer_coefficients(Poly<FT>{FT(-2), FT(0), FT(0), FT(1)})));  // x^3 - 2
  EXPECT_FALSE(no_rational_root<FT>(integer_coefficients(cubic)));
  EXPECT_FALSE(no_rational_root<FT>(integer_coefficients(Poly<FT>{q<FT>(3, 2), FT(-2), q<FT>(-5, 2), FT(1)})));  // (x - 1/2)(x - 3)(x + 1)
  RealRoot<FT> half{Poly<FT>{q<FT>(3, 2), FT(-2), q<FT>(-5, 2), FT(1)}, FT(0), FT(1), false};
  settle_rational(half);
  EXPECT_TRUE(half.exact);
  EXPECT_EQ(half.lo, q<FT>(1, 2));
  RealRoot<FT> cbrt2{Poly<FT>{FT(-2), FT(0), FT(0), FT(1)}, FT(1), FT(2), false};
  settle_rational(cbrt2);
  EXPECT_FALSE(cbrt2.exact);
}

TYPED_TEST(Friction, SignsDecidePositiveSpanLikeTheWrenchTest) {
  using FT = TypeParam;
  std::vector<std::vector<PointContact<FT>>> sets = {
      offset_pair<FT>(),
      {contact<FT>(0, 1, 1, 0), contact<FT>(2, 1, -1, 0), contact<FT>(1, 0, 0, 1)},
      {contact<FT>(0, 1, 1, 0), contact<FT>(2, 1, -1, 0), contact<FT>(1, 0, 0, 1), contact<FT>(1, 2, 0, -1)}};
  for (const auto& c : sets)
    for (const FT& mu : {FT(0), q<FT>(1, 3), q<FT>(1, 2), FT(2)}) {
      auto w = friction_wrenches(c, std::vector<FT>(c.size(), mu));
      bool by_signs = positively_spans_by_signs(w.size(), [&](std::size_t a, std::size_t b, std::size_t d) {
        return sign_of(det3(w[a], w[b], w[d]));
      });
      EXPECT_EQ(by_signs, positively_spans(w));
      EXPECT_EQ(force_closure_at_root(c, RealRoot<FT>::rational(mu)), positively_spans(w));
    }
}

}  // namespace
}  // namespace dexrot
