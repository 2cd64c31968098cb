// Tests of root_span.hpp, interval_set.hpp, step_map.hpp and survival.hpp:
// exact lengths in the Q-span of square roots, interval sets with open and
// closed ends, the Lemma 5 step map against the exact event simulation, and
// the survival sets of SPEC 2d on polygons worked out by hand. Every typed
// test runs over both rational backends.
#include "dexrot/events.hpp"
#include "dexrot/survival.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <string>
#include <vector>

namespace {

using namespace dexrot;
using namespace dexrot::test;


template <class FT>
using Span = RootSpan<FT>;

/// sqrt(q) as an element of the span (adds its class to the basis).
template <class FT>
Span<FT> root(RootBasis<FT>& b, const FT& radicand) {
  auto [c, lambda] = b.add(radicand);
  return Span<FT>::term(c, lambda);
}
template <class FT>
Span<FT> rat(const FT& x) {
  return Span<FT>(x);
}

template <class FT>
Interval<FT> iv(const Span<FT>& a, bool a_closed, const Span<FT>& b, bool b_closed) {
  return {{a, a_closed, false}, {b, b_closed, false}};
}
/// Interval with rational ends: iv(0, true, 1, false) = [0, 1).
template <class FT>
Interval<FT> iv(long long a, bool a_closed, long long b, bool b_closed) {
  return iv<FT>(rat(FT(a)), a_closed, rat(FT(b)), b_closed);
}

template <class FT>
std::string text(const Interval<FT>& I, const RootBasis<FT>& B) {
  std::string lo = I.lo.infinite ? "(-inf" : (I.lo.closed ? "[" : "(") + I.lo.x.text(B);
  std::string hi = I.hi.infinite ? "+inf)" : I.hi.x.text(B) + (I.hi.closed ? "]" : ")");
  return lo + ", " + hi;
}
template <class FT>
std::string text(const IntervalSet<FT>& s, const RootBasis<FT>& B) {
  if (s.empty()) return "{}";
  std::string out;
  for (const auto& p : s.parts) out += (out.empty() ? "" : " U ") + text(p, B);
  return out;
}

template <class T>
class RootSpanTest : public ::testing::Test {};
template <class T>
class IntervalSetTest : public ::testing::Test {};
template <class T>
class SurvivalTest : public ::testing::Test {};
template <class T>
class StepMapTest : public ::testing::Test {};
TYPED_TEST_SUITE(RootSpanTest, Fields, FieldNames);
TYPED_TEST_SUITE(IntervalSetTest, Fields, FieldNames);
TYPED_TEST_SUITE(SurvivalTest, Fields, FieldNames);
TYPED_TEST_SUITE(StepMapTest, Fields, FieldNames);

// ------------------------------------------------------------- RootBasis --

TYPED_TEST(RootSpanTest, SquareClassesOfTheBasis) {
  using FT = TypeParam;
  RootBasis<FT> b;
  EXPECT_EQ(b.size(), 1u);
  EXPECT_EQ(b.radicand(0), 1);
  // sqrt(8) = 2 sqrt(2): a new class with the square-free radicand 2.
  auto [c8, l8] = b.add(q<FT>(8));
  EXPECT_EQ(c8, 1u);
  EXPECT_EQ(l8, q<FT>(2));
  EXPECT_EQ(b.radicand(1), 2);
  // sqrt(2) lands in the same class with coefficient 1.
  auto [c2, l2] = b.add(q<FT>(2));
  EXPECT_EQ(c2, 1u);
  EXPECT_EQ(l2, q<FT>(1));
  // sqrt(2/9) = sqrt(18)/9 = 3 sqrt(2)/9 = 1/3 sqrt(2).
  auto [c29, l29] = b.add(q<FT>(2, 9));
  EXPECT_EQ(c29, 1u);
  EXPECT_EQ(l29, q<FT>(1, 3));
  // sqrt(50) = 5 sqrt(2); sqrt(1/2) = sqrt(2)/2; sqrt(9/8) = 3/(2 sqrt 2) = 3/4 sqrt(2).
  EXPECT_EQ(b.add(q<FT>(50)), std::make_pair(std::size_t(1), q<FT>(5)));
  EXPECT_EQ(b.add(q<FT>(1, 2)), std::make_pair(std::size_t(1), q<FT>(1, 2)));
  EXPECT_EQ(b.add(q<FT>(9, 8)), std::make_pair(std::size_t(1), q<FT>(3, 4)));
  // Perfect squares go to class 0 (the rationals).
  EXPECT_EQ(b.add(q<FT>(49, 4)), std::make_pair(std::size_t(0), q<FT>(7, 2)));
  EXPECT_EQ(b.add(q<FT>(18, 8)), std::make_pair(std::size_t(0), q<FT>(3, 2)));  // 9/4
  EXPECT_EQ(b.add(q<FT>(1009 * 1009)), std::make_pair(std::size_t(0), q<FT>(1009)));  // a square beyond the trial divisors
  EXPECT_EQ(b.add(q<FT>(0)), std::make_pair(std::size_t(0), q<FT>(0)));
  EXPECT_EQ(b.size(), 2u);
  // sqrt(3) is new, sqrt(6) too (6 * 2 and 6 * 3 are not squares), sqrt(12) = 2 sqrt(3).
  EXPECT_EQ(b.add(q<FT>(3)).first, 2u);
  EXPECT_EQ(b.add(q<FT>(6)).first, 3u);
  EXPECT_EQ(b.add(q<FT>(12)), std::make_pair(std::size_t(2), q<FT>(2)));
  EXPECT_EQ(b.add(q<FT>(3, 2)), std::make_pair(std::size_t(3), q<FT>(1, 2)));  // sqrt(6)/2
  EXPECT_EQ(b.size(), 4u);
  EXPECT_THROW(b.add(q<FT>(-1)), std::domain_error);
}

TYPED_TEST(RootSpanTest, LargeSquareFactorsStillMeetTheirClass) {
  using FT = TypeParam;
  using Int = typename RootBasis<FT>::Int;
  // 1031 is the first prime beyond the trial divisors (square_split): a
  // cofactor 1031^2 is a perfect square and goes, sqrt(2 * 1031^2) = 1031 sqrt 2.
  {
    RootBasis<FT> b;
    auto [c, l] = b.add(q<FT>(2 * 1031 * 1031));
    EXPECT_EQ(c, 1u);
    EXPECT_EQ(l, q<FT>(1031));
    EXPECT_EQ(b.radicand(1), 2);
  }
  // Cofactor 1031^2 * 1033 * 1039 (>= 1031^3, not a square): the square stays
  // in the radicand, and sqrt(8 * 1033 * 1039) must still land in its class.
  RootBasis<FT> b;
  const Int big = Int(2) * 1031 * 1031 * 1033 * 1039;
  auto [c, l] = b.add(FT(big));
  EXPECT_EQ(c, 1u);
  EXPECT_EQ(l, q<FT>(1));
  EXPECT_EQ(b.radicand(1), big);
  auto [c8, l8] = b.add(FT(Int(8) * 1033 * 1039));  // = 2/1031 sqrt(big)
  EXPECT_EQ(c8, 1u);
  EXPECT_EQ(l8, q<FT>(2, 1031));
  EXPECT_EQ(b.size(), 2u);
}

TYPED_TEST(RootSpanTest, CanonicalZeroAndEquality) {
  using FT = TypeParam;
  RootBasis<FT> b;
  Span<FT> r2 = root(b, q<FT>(2)), r3 = root(b, q<FT>(3)), r8 = root(b, q<FT>(8));
  Span<FT> x = r2 + r3 - r2 - r3;
  EXPECT_TRUE(x.is_zero());
  EXPECT_TRUE(x.coefficients().empty());
  EXPECT_EQ(x.sign(b), Sign::zero);
  EXPECT_EQ(x, Span<FT>());
  EXPECT_TRUE((r8 - q<FT>(2) * r2).is_zero());
  EXPECT_TRUE((q<FT>(3) * root(b, q<FT>(2, 9)) - r2).is_zero());
  EXPECT_TRUE((root(b, q<FT>(50)) - r8 - r8 - r2).is_zero());  // 5 = 2 + 2 + 1
  EXPECT_TRUE((q<FT>(0) * r3).is_zero());
  EXPECT_TRUE(Span<FT>(q<FT>(0)).is_zero());
  // Trailing classes vanish, so equality does not see the basis size.
  Span<FT> y = rat(q<FT>(5)) + r3 - r3;
  EXPECT_EQ(y.coefficients().size(), 1u);
  EXPECT_EQ(y, rat(q<FT>(5)));
  EXPECT_NE(r2, r3);
  EXPECT_NE(r2 + r3, r2);
  EXPECT_EQ(compare(b, r8, q<FT>(2) * r2), Comparison::equal);
  EXPECT_EQ(y.coefficient(7), q<FT>(0));
}

TYPED_TEST(RootSpanTest, ExactSignsOfMixedSums) {
  using FT = TypeParam;
  RootBasis<FT> b;
  Span<FT> one = rat(q<FT>(1));
  Span<FT> r2 = root(b, q<FT>(2)), r3 = root(b, q<FT>(3)), r5 = root(b, q<FT>(5)), r6 = root(b, q<FT>(6)),
           r10 = root(b, q<FT>(10)), r22 = root(b, q<FT>(22));
  // sqrt2 + sqrt3 - sqrt10 (3.146 - 3.162): (sqrt2 + sqrt3)^2 = 5 + 2 sqrt6 < 10 iff 24 < 25.
  EXPECT_EQ((r2 + r3 - r10).sign(b), Sign::negative);
  EXPECT_EQ((r10 - r2 - r3).sign(b), Sign::positive);
  // sqrt5 + sqrt6 - sqrt22 (-0.0049): 11 + 2 sqrt30 < 22 iff 120 < 121.
  EXPECT_EQ((r5 + r6 - r22).sign(b), Sign::negative);
  // 1 + sqrt2 - sqrt5: 3 + 2 sqrt2 > 5 iff 8 > 4.
  EXPECT_EQ((one + r2 - r5).sign(b), Sign::positive);
  // 1 + sqrt2 - sqrt3 - sqrt(1/2) = 1 + sqrt2/2 - sqrt3: (1 + sqrt2/2)^2 = 3/2 + sqrt2 < 3 iff 2 < 9/4.
  Span<FT> x = one + r2 - r3 - root(b, q<FT>(1, 2));
  EXPECT_EQ(x.coefficient(1), q<FT>(1, 2));
  EXPECT_EQ(x.sign(b), Sign::negative);
  // 99 - 70 sqrt2 > 0 (99^2 = 9801 = 2 * 70^2 + 1), value ~ 0.00505.
  EXPECT_EQ((rat(q<FT>(99)) - q<FT>(70) * r2).sign(b), Sign::positive);
  EXPECT_EQ((q<FT>(99) * r2 - q<FT>(70) * r2).sign(b), Sign::positive);  // one class: 29 sqrt2
  EXPECT_EQ((q<FT>(70) * r2 - rat(q<FT>(99))).sign(b), Sign::negative);
  // (sqrt10001 - sqrt10000) - 1/200 = 1/(sqrt10001 + 100) - 1/200 < 0 (~ -1.25e-7).
  Span<FT> r10001 = root(b, q<FT>(10001)), r10000 = root(b, q<FT>(10000));
  EXPECT_TRUE(r10000 == rat(q<FT>(100)));
  EXPECT_EQ((r10001 - r10000 - rat(q<FT>(1, 200))).sign(b), Sign::negative);
  EXPECT_EQ((r10001 - r10000 - rat(q<FT>(1, 201))).sign(b), Sign::positive);  // sqrt10001 + 100 < 201
  EXPECT_EQ(compare(b, r10001, rat(q<FT>(100))), Comparison::larger);
  EXPECT_EQ(compare(b, rat(q<FT>(20001, 200)), r10001), Comparison::larger);  // (100 + 1/200)^2 = 10001 + 1/40000
}

TYPED_TEST(RootSpanTest, SignsBeyondTheFirstBracketPrecision) {
  using FT = TypeParam;
  // a + b sqrt2 = (3 + 2 sqrt2)^k with a^2 - 2 b^2 = 1, so a - b sqrt2 =
  // 1/(a + b sqrt2) ~ 5.83^-k: for k = 40 about 2^-102, for k = 100 about
  // 2^-254, far below the 64-bit first bracket.
  for (int k : {40, 100}) {
    RootBasis<FT> b;
    Span<FT> r2 = root(b, q<FT>(2));
    FT a(1), c(0);
    for (int m = 0; m < k; ++m) {
      FT a2 = FT(3) * a + FT(4) * c, c2 = FT(2) * a + FT(3) * c;
      a = a2;
      c = c2;
    }
    ASSERT_EQ(a * a - FT(2) * c * c, FT(1));
    Span<FT> small = rat(a) - c * r2;  // 1/(a + b sqrt2) > 0
    EXPECT_EQ(small.sign(b), Sign::positive) << k;
    EXPECT_EQ((-small).sign(b), Sign::negative) << k;
    // a + b sqrt2 < 2a, so small > 1/(2a).
    EXPECT_EQ((small - rat(FT(FT(1) / (FT(2) * a)))).sign(b), Sign::positive) << k;
    // b sqrt2 = sqrt(a^2 - 1) > a - 1, so a + b sqrt2 > 2a - 1 and small < 1/(2a - 1).
    EXPECT_EQ((small - rat(FT(FT(1) / (FT(2) * a - FT(1))))).sign(b), Sign::negative) << k;
  }
}

TYPED_TEST(RootSpanTest, TextAndRatio) {
  using FT = TypeParam;
  RootBasis<FT> b;
  Span<FT> r7 = root(b, q<FT>(7)), r2 = root(b, q<FT>(2)), r5 = root(b, q<FT>(20));
  EXPECT_EQ(Span<FT>().text(b), "0");
  EXPECT_EQ(rat(q<FT>(3)).text(b), "3");
  EXPECT_EQ(rat(q<FT>(-3, 4)).text(b), "-3/4");
  EXPECT_EQ(r5.text(b), "2*sqrt(5)");
  EXPECT_EQ(r2.text(b), "sqrt(2)");
  EXPECT_EQ((-r2).text(b), "-sqrt(2)");
  EXPECT_EQ(root(b, q<FT>(2, 9)).text(b), "1/3*sqrt(2)");
  EXPECT_EQ((q<FT>(-1, 3) * r2).text(b), "-1/3*sqrt(2)");
  // Classes in the order they entered the basis: sqrt(7) before sqrt(2).
  EXPECT_EQ((rat(q<FT>(1, 2)) - q<FT>(3, 4) * r7 + r2).text(b), "1/2 - 3/4*sqrt(7) + sqrt(2)");
  EXPECT_EQ((r2 - rat(q<FT>(4))).text(b), "-4 + sqrt(2)");
  EXPECT_EQ((r7 + r2 - r7).text(b), "sqrt(2)");  // class 1 vanished

  auto r = ratio(q<FT>(6) * r2, r2);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, q<FT>(6));
  r = ratio(rat(q<FT>(3)) + q<FT>(6) * r2, rat(q<FT>(1)) + q<FT>(2) * r2);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, q<FT>(3));
  r = ratio(root(b, q<FT>(8)), root(b, q<FT>(1, 2)));  // 2 sqrt2 / (sqrt2 / 2)
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, q<FT>(4));
  r = ratio(Span<FT>(), r7);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(*r, q<FT>(0));
  EXPECT_FALSE(ratio(rat(q<FT>(3)) + q<FT>(6) * r2, rat(q<FT>(1)) + q<FT>(3) * r2).has_value());
  EXPECT_FALSE(ratio(rat(q<FT>(1)) + r2, r2).has_value());
  EXPECT_FALSE(ratio(r2, r7).has_value());
  EXPECT_FALSE(ratio(r2, Span<FT>()).has_value());
}

// ----------------------------------------------------------- IntervalSet --

TYPED_TEST(IntervalSetTest, NormaliseMergesTouchingPieces) {
  using FT = TypeParam;
  RootBasis<FT> b;
  SetOps<FT> ops(b);
  // [0,1) U [1,2] = [0,2]
  auto s = ops.normalise({iv<FT>(0, true, 1, false), iv<FT>(1, true, 2, true)});
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0], iv<FT>(0, true, 2, true));
  // [0,1] U (1,2] = [0,2], given in the other order too
  s = ops.normalise({iv<FT>(1, false, 2, true), iv<FT>(0, true, 1, true)});
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0], iv<FT>(0, true, 2, true));
  // [0,1) U (1,2] stays two pieces: the point 1 is missing.
  s = ops.normalise({iv<FT>(0, true, 1, false), iv<FT>(1, false, 2, true)});
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_EQ(s.parts[0], iv<FT>(0, true, 1, false));
  EXPECT_EQ(s.parts[1], iv<FT>(1, false, 2, true));
  EXPECT_EQ(text(s, b), "[0, 1) U (1, 2]");
  // ... and the point closes the gap: (0,1) U [1,1] U (1,2) = (0,2)
  s = ops.normalise({iv<FT>(1, false, 2, false), iv<FT>(0, false, 1, false), iv<FT>(1, true, 1, true)});
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0], iv<FT>(0, false, 2, false));
  // A piece inside another does not shrink it; the closed end of equal ends wins.
  s = ops.normalise({iv<FT>(0, true, 5, false), iv<FT>(1, true, 2, true), iv<FT>(3, true, 5, true)});
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0], iv<FT>(0, true, 5, true));
  s = ops.normalise({iv<FT>(0, false, 1, false), iv<FT>(0, true, 3, false)});
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0], iv<FT>(0, true, 3, false));
  // Empty pieces vanish; a closed point stays.
  s = ops.normalise({iv<FT>(1, true, 0, true), iv<FT>(1, false, 1, true), iv<FT>(1, true, 1, false), iv<FT>(4, true, 4, true)});
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0], iv<FT>(4, true, 4, true));
  EXPECT_FALSE(ops.has_length(s));
  EXPECT_TRUE(ops.normalise({iv<FT>(2, false, 2, false)}).empty());
  // Half-lines: (-inf, 1) U (0, +inf) is everything; (-inf, 0) U (0, +inf) is not.
  s = ops.normalise({Interval<FT>::below(rat(q<FT>(1)), false), Interval<FT>::above(rat(q<FT>(0)), false)});
  ASSERT_EQ(s.parts.size(), 1u);
  EXPECT_EQ(s.parts[0], Interval<FT>::everything());
  s = ops.normalise({Interval<FT>::above(rat(q<FT>(0)), false), Interval<FT>::below(rat(q<FT>(0)), false)});
  ASSERT_EQ(s.parts.size(), 2u);
  EXPECT_FALSE(ops.contains(s, rat(q<FT>(0))));
  EXPECT_TRUE(ops.contains(s, rat(q<FT>(-1000))));
}

TYPED_TEST(IntervalSetTest, NormaliseOrdersIrrationalEnds) {
  using FT = TypeParam;
  RootBasis<FT> b;
  Span<FT> r2 = root(b, q<FT>(2)), r3 = root(b, q<FT>(3)), r10 = root(b, q<FT>(10));
  SetOps<FT> ops(b);
  // [sqrt10, 4] U [0, sqrt2] U (sqrt2 + sqrt3, sqrt10): sqrt2 + sqrt3 < sqrt10, so the
  // last two touch at sqrt10 (closed there) and merge.
  auto s = ops.normalise({iv<FT>(r10, true, rat(q<FT>(4)), true), iv<FT>(rat(q<FT>(0)), true, r2, true),
                          iv<FT>(r2 + r3, false, r10, false)});
  EXPECT_EQ(text(s, b), "[0, sqrt(2)] U (sqrt(2) + sqrt(3), 4]");
  // (sqrt10, sqrt2 + sqrt3) is empty: its ends are in the wrong order.
  EXPECT_TRUE(ops.single(iv<FT>(r10, false, r2 + r3, true)).empty());
}

TYPED_TEST(IntervalSetTest, IntersectAndContains) {
  using FT = TypeParam;
  RootBasis<FT> b;
  SetOps<FT> ops(b);
  auto s = ops.normalise({iv<FT>(0, true, 2, true), iv<FT>(3, true, 5, true)});
  auto t = ops.intersect(s, iv<FT>(1, false, 4, false));
  EXPECT_EQ(text(t, b), "(1, 2] U [3, 4)");
  // Touching closed ends meet in a point; an open end removes it.
  t = ops.intersect(ops.single(iv<FT>(0, true, 1, true)), iv<FT>(1, true, 2, true));
  ASSERT_EQ(t.parts.size(), 1u);
  EXPECT_EQ(t.parts[0], iv<FT>(1, true, 1, true));
  EXPECT_FALSE(ops.has_length(t));
  EXPECT_TRUE(ops.intersect(ops.single(iv<FT>(0, true, 1, false)), iv<FT>(1, true, 2, true)).empty());
  // Set with set.
  auto u = ops.normalise({iv<FT>(1, true, 3, false), iv<FT>(4, false, 6, true)});
  EXPECT_EQ(text(ops.intersect(s, u), b), "[1, 2] U (4, 5]");
  EXPECT_EQ(text(ops.unite(s, u), b), "[0, 6]");
  // contains at the ends, with irrational ends: (3 sqrt2 - sqrt10, 4), 3 sqrt2 - sqrt10 = 1.080363...
  Span<FT> r2 = root(b, q<FT>(2)), r10 = root(b, q<FT>(10));
  auto w = ops.single(iv<FT>(q<FT>(3) * r2 - r10, false, rat(q<FT>(4)), false));
  EXPECT_FALSE(ops.contains(w, rat(q<FT>(10803, 10000))));
  EXPECT_TRUE(ops.contains(w, rat(q<FT>(10804, 10000))));
  EXPECT_FALSE(ops.contains(w, q<FT>(3) * r2 - r10));
  EXPECT_FALSE(ops.contains(w, rat(q<FT>(4))));
  EXPECT_TRUE(ops.contains(w, q<FT>(3) * r2 - r10 + rat(q<FT>(1, 1000000))));
}

TYPED_TEST(IntervalSetTest, IsometriesMoveEndsWithTheirClosedness) {
  using FT = TypeParam;
  RootBasis<FT> b;
  Span<FT> r2 = root(b, q<FT>(2));
  SetOps<FT> ops(b);
  Isometry<FT> refl{Sign::negative, rat(q<FT>(4))};  // x -> 4 - x
  // [0, 1) -> (3, 4]: the lower end becomes open, the upper closed.
  Interval<FT> I = IntervalOps<FT>(b).image(iv<FT>(0, true, 1, false), refl);
  EXPECT_EQ(I, iv<FT>(3, false, 4, true));
  auto s = ops.image(ops.normalise({iv<FT>(0, true, 1, false), iv<FT>(2, false, 3, true)}), refl);
  EXPECT_EQ(text(s, b), "[1, 2) U (3, 4]");
  // Half-lines swap sides.
  Interval<FT> h = IntervalOps<FT>(b).image(Interval<FT>::above(rat(q<FT>(1)), false), refl);
  EXPECT_TRUE(h.lo.infinite);
  EXPECT_FALSE(h.hi.infinite);
  EXPECT_EQ(h.hi.x, rat(q<FT>(3)));
  EXPECT_FALSE(h.hi.closed);
  // A translation keeps closedness.
  Isometry<FT> tr{Sign::positive, r2};
  EXPECT_EQ(text(ops.image(ops.single(iv<FT>(0, true, 1, false)), tr), b), "[sqrt(2), 1 + sqrt(2))");
  // Composition and inverse.
  Isometry<FT> f = then(refl, tr);  // x -> 4 - x + sqrt2
  EXPECT_EQ(f.slope, Sign::negative);
  EXPECT_EQ(f.offset, rat(q<FT>(4)) + r2);
  EXPECT_EQ(f(rat(q<FT>(1))), rat(q<FT>(3)) + r2);
  EXPECT_EQ(then(f, f.inverse()), (Isometry<FT>{Sign::positive, {}}));
  EXPECT_EQ(then(tr, tr.inverse()), (Isometry<FT>{Sign::positive, {}}));
  EXPECT_EQ(refl.inverse(), refl);
  EXPECT_EQ(tr.inverse().offset, -r2);
  Isometry<FT> g = then(tr, refl);  // x -> 4 - (x + sqrt2)
  EXPECT_EQ(g.offset, rat(q<FT>(4)) - r2);
}

TYPED_TEST(IntervalSetTest, Subset) {
  using FT = TypeParam;
  RootBasis<FT> b;
  SetOps<FT> ops(b);
  auto half_open = ops.single(iv<FT>(0, true, 2, false));
  EXPECT_FALSE(ops.subset(ops.single(iv<FT>(1, true, 2, true)), half_open));  // 2 is missing
  EXPECT_TRUE(ops.subset(ops.single(iv<FT>(1, true, 2, false)), half_open));
  EXPECT_TRUE(ops.subset(ops.single(iv<FT>(0, true, 0, true)), half_open));
  auto two = ops.normalise({iv<FT>(0, true, 1, true), iv<FT>(2, true, 3, true)});
  auto hull = ops.single(iv<FT>(0, true, 3, true));
  EXPECT_TRUE(ops.subset(two, hull));
  EXPECT_FALSE(ops.subset(hull, two));
  EXPECT_TRUE(ops.subset(IntervalSet<FT>(), two));
  EXPECT_TRUE(ops.subset(two, two));
}

// -------------------------------------------------------------- survival --

template <class FT>
struct Solved {
  StepGraph<FT> g;
  SurvivalResult<FT> res;
  explicit Solved(const ConvexPolygon<FT>& p) : g(p), res(survive(g)) {}
  std::size_t node(std::size_t i, std::size_t j, std::size_t k) const {
    auto a = g.index({i, j, k});
    if (!a) throw std::logic_error("no such node");
    return *a;
  }
  std::string winf(std::size_t a) const { return text(res.last(a), g.basis()); }
};

// The 3-4-5 right triangle A(0,0), B(3,0), C(0,4): e0 = AB (3), e1 = BC (5),
// e2 = CA (4). Every step keeps the distance to the corner of its fixed
// edges, so the lap (0,1,2) -> (1,2,0) -> (2,0,1) -> (0,1,2) is, in arc
// length sigma on BC from B:
//   corner C: sigma' = L1 - sigma on CA from C     (5 - sigma)
//   corner A: sigma'' = L2 - sigma' on AB from A   (sigma - 1)
//   corner B: sigma''' = L0 - sigma'' on BC from B (4 - sigma)
// i.e. sigma -> (L0 + L1 - L2) - sigma = 4 - sigma, a reflection about 2 =
// the incircle's touch point (tangent length from B: s - |CA| = 6 - 4).
// The lap is valid for sigma in (1, 4): lands_in_r2 of the first step needs
// sigma' <= 4, i.e. sigma >= 1, but sigma = 1 gives sigma' = 4 = the vertex A,
// where the second step's distance to its corner A is 0 (positive_distance,
// open); sigma = 4 gives sigma'' = 3 = B, the corner of the third step.
// The invariant set is (1, 4) cap lap((1, 4)) = (1, 4) cap (0, 3) = (1, 3),
// open at both ends: sigma = 3 maps to 1 after a lap, and 1 fails the next.
TYPED_TEST(SurvivalTest, RightTriangle345) {
  using FT = TypeParam;
  Solved<FT> s(poly<FT>({{0, 0}, {3, 0}, {0, 4}}));
  const auto& g = s.g;
  const auto& res = s.res;
  const auto& B = g.basis();
  EXPECT_EQ(B.size(), 1u);
  EXPECT_TRUE(g.lengths().one_class());
  EXPECT_EQ(g.nodes().size(), 6u);
  EXPECT_EQ(g.links().size(), 6u);
  EXPECT_EQ(res.verdict, RobustVerdict::robust);
  EXPECT_TRUE(res.fixpoint);
  EXPECT_FALSE(res.empty_round.has_value());
  EXPECT_EQ(res.W.size(), res.rounds + 1);
  EXPECT_EQ(res.W[res.rounds], res.W[res.rounds - 1]);
  const std::size_t a = s.node(0, 1, 2);
  EXPECT_EQ(a, 0u);
  ASSERT_EQ(res.last(a).parts.size(), 1u);
  EXPECT_EQ(res.last(a).parts[0], iv<FT>(1, false, 3, false));
  // The same interval, reflected, on every node: tangent lengths from each vertex.
  EXPECT_EQ(s.winf(s.node(2, 1, 0)), "(1, 3)");
  EXPECT_EQ(s.winf(s.node(1, 2, 0)), "(2, 4)");  // on CA from C (tangent length 3 from A: 4 - 2 .. 4 - 0 open)
  EXPECT_EQ(s.winf(s.node(0, 2, 1)), "(2, 4)");
  EXPECT_EQ(s.winf(s.node(2, 0, 1)), "(0, 2)");
  EXPECT_EQ(s.winf(s.node(1, 0, 2)), "(0, 2)");
  // The incircle touch point on BC survives; the vertex ends do not.
  auto ops = g.ops();
  EXPECT_TRUE(ops.contains(res.last(a), rat(q<FT>(2))));
  EXPECT_FALSE(ops.contains(res.last(a), rat(q<FT>(1))));
  // Each link map, by hand.
  const auto& L0 = g.links()[g.nodes()[a].out.at(0)];
  EXPECT_EQ(L0.to, (EdgeTriple{1, 2, 0}));
  EXPECT_EQ(L0.map, (Isometry<FT>{Sign::negative, rat(q<FT>(5))}));
  EXPECT_EQ(L0.X, Point2<FT>(FT(0), FT(4)));  // corner C
  EXPECT_EQ(L0.rotation.sense, Sign::negative);

  ASSERT_TRUE(res.cycle.has_value());
  const auto& c = *res.cycle;
  EXPECT_TRUE(res.cycle_search_complete);
  EXPECT_TRUE(c.positive_length);
  EXPECT_EQ(c.start, a);
  ASSERT_EQ(c.links.size(), 3u);
  Isometry<FT> lap{Sign::positive, {}};
  for (std::size_t li : c.links) lap = then(lap, g.links()[li].map);
  EXPECT_EQ(c.lap, lap);
  const Span<FT> L = g.lengths().length(0) + g.lengths().length(1) - g.lengths().length(2);
  EXPECT_EQ(c.lap, (Isometry<FT>{Sign::negative, L}));
  EXPECT_EQ(c.lap, (Isometry<FT>{Sign::negative, rat(q<FT>(4))}));
  EXPECT_EQ(c.domain, iv<FT>(1, false, 4, false));
  EXPECT_EQ(c.invariant, iv<FT>(1, false, 3, false));
  EXPECT_EQ(IntervalOps<FT>(B).image(c.invariant, c.lap), c.invariant);
  // Three clockwise steps by the three angles: one lap turns the body by -pi.
  EXPECT_EQ(c.lap_rotation, (AngleValue<FT>{Vec2<FT>(FT(-1), FT(0)), -1}));
}

// The unit square: every step turns by -pi/2 (or +pi/2) and keeps the
// distance to a vertex, so four steps around bring sigma back: the lap is the
// identity and W_inf is the open edge (the vertices have distance 0).
TYPED_TEST(SurvivalTest, UnitSquareIdentityLap) {
  using FT = TypeParam;
  Solved<FT> s(poly<FT>({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  const auto& res = s.res;
  EXPECT_EQ(s.g.basis().size(), 1u);
  EXPECT_EQ(s.g.nodes().size(), 24u);
  EXPECT_EQ(s.g.links().size(), 32u);
  EXPECT_EQ(res.verdict, RobustVerdict::robust);
  EXPECT_TRUE(res.fixpoint);
  EXPECT_EQ(s.winf(s.node(0, 1, 2)), "(0, 1)");
  // Triples whose fixed edges are opposite (parallel) have no step at all.
  EXPECT_TRUE(s.g.nodes()[s.node(0, 1, 3)].out.empty());
  EXPECT_EQ(s.winf(s.node(0, 1, 3)), "{}");
  ASSERT_TRUE(res.cycle.has_value());
  const auto& c = *res.cycle;
  EXPECT_TRUE(c.positive_length);
  EXPECT_EQ(c.lap.slope, Sign::positive);
  EXPECT_TRUE(c.lap.offset.is_zero());
  EXPECT_EQ(c.links.size(), 4u);
  EXPECT_EQ(c.invariant, c.domain);
  EXPECT_EQ(c.invariant, iv<FT>(0, false, 1, false));
  EXPECT_EQ(c.lap_rotation, (AngleValue<FT>{Vec2<FT>(FT(1), FT(0)), -1}));  // -2 pi
}

// The 2x1 rectangle: no robust rotation. The survival sets empty at round 3,
// so the longest chain of blocked steps has 2 steps.
TYPED_TEST(SurvivalTest, RectangleTwoByOneIsNotRobust) {
  using FT = TypeParam;
  Solved<FT> s(poly<FT>({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
  const auto& g = s.g;
  const auto& res = s.res;
  EXPECT_EQ(res.verdict, RobustVerdict::not_robust);
  ASSERT_TRUE(res.empty_round.has_value());
  EXPECT_EQ(*res.empty_round, 3u);
  EXPECT_FALSE(res.fixpoint);
  EXPECT_EQ(res.rounds, 3u);
  EXPECT_FALSE(res.cycle && res.cycle->positive_length);
  EXPECT_TRUE(res.cycle_search_complete);
  bool some_nonempty = false;
  for (const auto& w : res.W[2]) some_nonempty = some_nonempty || !w.empty();
  EXPECT_TRUE(some_nonempty);
  for (const auto& w : res.W[3]) EXPECT_TRUE(w.empty());
  // W_1 of (0,1,2) on the short edge e1 (from (2,0) to (2,1)): [0, 1).
  EXPECT_EQ(text(res.W[1][s.node(0, 1, 2)], g.basis()), "[0, 1)");
  auto chain = longest_chain(g, res);
  ASSERT_TRUE(chain.has_value());
  ASSERT_EQ(chain->links.size(), 2u);
  ASSERT_EQ(chain->positions.size(), 3u);
  // Each step is valid at its position and maps it to the next.
  std::size_t node = chain->start;
  for (std::size_t m = 0; m < chain->links.size(); ++m) {
    const auto& L = g.links()[chain->links[m]];
    EXPECT_EQ(g.index(L.from), node);
    EXPECT_FALSE(failed_condition(L, chain->positions[m], g.basis()).has_value()) << m;
    EXPECT_EQ(L.map(chain->positions[m]), chain->positions[m + 1]);
    node = g.target(chain->links[m]);
  }
  // ... and no step leaves the last position.
  for (std::size_t li : g.nodes()[node].out)
    EXPECT_TRUE(failed_condition(g.links()[li], chain->positions.back(), g.basis()).has_value());
}

// A triangle with irrational edge lengths: A(0,0), B(4,0), C(1,3), |AB| = 4,
// |BC| = 3 sqrt2, |CA| = sqrt10. The same hand derivation as for the 3-4-5
// triangle gives the lap sigma -> (L0 + L1 - L2) - sigma about the touch
// point of the incircle, and W_inf(0,1,2) = (L1 - L2, L0) = (3 sqrt2 - sqrt10, 4)
// (L1 - L2 = 1.0804 > 0 and L0 = 4 < L1 = 4.2426: the lap domain is
// (L1 - L2, L1) and its reflection (L0 - L2, L0)).
TYPED_TEST(SurvivalTest, IrrationalTriangleDecidedExactly) {
  using FT = TypeParam;
  Solved<FT> s(poly<FT>({{0, 0}, {4, 0}, {1, 3}}));
  const auto& g = s.g;
  const auto& res = s.res;
  const auto& B = g.basis();
  ASSERT_EQ(B.size(), 3u);
  EXPECT_EQ(B.radicand(1), 2);
  EXPECT_EQ(B.radicand(2), 10);
  EXPECT_FALSE(g.lengths().one_class());
  EXPECT_EQ(g.lengths().length(0).text(B), "4");
  EXPECT_EQ(g.lengths().length(1).text(B), "3*sqrt(2)");
  EXPECT_EQ(g.lengths().length(2).text(B), "sqrt(10)");
  EXPECT_EQ(res.verdict, RobustVerdict::robust);
  EXPECT_TRUE(res.fixpoint);
  const std::size_t a = s.node(0, 1, 2);
  ASSERT_EQ(res.last(a).parts.size(), 1u);
  const auto& w = res.last(a).parts[0];
  EXPECT_EQ(w.lo.x.text(B), "3*sqrt(2) - sqrt(10)");
  EXPECT_EQ(w.hi.x.text(B), "4");
  EXPECT_FALSE(w.lo.closed);
  EXPECT_FALSE(w.hi.closed);
  EXPECT_EQ(w.lo.x, g.lengths().length(1) - g.lengths().length(2));
  EXPECT_EQ(w.hi.x, g.lengths().length(0));
  EXPECT_EQ(s.winf(a), "(3*sqrt(2) - sqrt(10), 4)");
  EXPECT_EQ(s.winf(s.node(1, 2, 0)), "(-4 + 3*sqrt(2), sqrt(10))");
  EXPECT_EQ(s.winf(s.node(2, 0, 1)), "(0, 4 - 3*sqrt(2) + sqrt(10))");
  const Span<FT> touch = q<FT>(1, 2) * (g.lengths().length(0) + g.lengths().length(1) - g.lengths().length(2));
  EXPECT_TRUE(g.ops().contains(res.last(a), touch));
  ASSERT_TRUE(res.cycle.has_value());
  EXPECT_TRUE(res.cycle->positive_length);
  EXPECT_EQ(res.cycle->lap.slope, Sign::negative);
  EXPECT_EQ(res.cycle->lap.offset.text(B), "4 + 3*sqrt(2) - sqrt(10)");
  EXPECT_EQ(text(res.cycle->invariant, B), "(3*sqrt(2) - sqrt(10), 4)");
  EXPECT_EQ(text(res.cycle->domain, B), "(3*sqrt(2) - sqrt(10), 3*sqrt(2))");
  EXPECT_EQ(res.cycle->lap_rotation, (AngleValue<FT>{Vec2<FT>(FT(-1), FT(0)), -1}));
}

/// Verdict, rounds and every node's W_inf as text.
template <class FT>
std::vector<std::string> summary(std::initializer_list<std::pair<long long, long long>> vs) {
  Solved<FT> s(poly<FT>(vs));
  std::vector<std::string> out{std::string(verdict_name(s.res.verdict)), std::to_string(s.res.rounds)};
  for (std::size_t a = 0; a < s.g.nodes().size(); ++a) out.push_back(s.winf(a));
  if (s.res.cycle) out.push_back(text(s.res.cycle->invariant, s.g.basis()) + " lap " + s.res.cycle->lap.offset.text(s.g.basis()));
  return out;
}

TEST(SurvivalBackends, IdenticalVerdictsAndTexts) {
  for (auto vs : {std::initializer_list<std::pair<long long, long long>>{{0, 0}, {3, 0}, {0, 4}},
                  std::initializer_list<std::pair<long long, long long>>{{0, 0}, {1, 0}, {1, 1}, {0, 1}},
                  std::initializer_list<std::pair<long long, long long>>{{0, 0}, {2, 0}, {2, 1}, {0, 1}},
                  std::initializer_list<std::pair<long long, long long>>{{0, 0}, {4, 0}, {1, 3}},
                  std::initializer_list<std::pair<long long, long long>>{{0, 0}, {5, 1}, {6, 4}, {2, 6}, {-1, 3}}}) {
    auto a = summary<Rational>(vs);
    auto b = summary<CppRational>(vs);
    EXPECT_EQ(a, b);
  }
}

// ------------------------------------------- step_map vs the simulation --

struct Agreement {
  std::size_t checked = 0, valid = 0, invalid = 0;
};

/// For every link and 13 rational positions s in its node's r2: the step's
/// conditions hold iff the exact event simulation (events.hpp) of the grip on
/// (j, k) at the blocked configuration, tracking e_l, reaches the block; and
/// then the map, and the sense, agree with the simulation.
template <class FT>
Agreement check_against_simulation(const ConvexPolygon<FT>& P) {
  StepGraph<FT> g(P);
  Agreement agr;
  for (std::size_t li = 0; li < g.links().size(); ++li) {
    const StepLink<FT>& L = g.links()[li];
    const std::size_t a = *g.index(L.from);
    const auto& r2 = g.nodes()[a].r2;
    for (int m = 0; m <= 12; ++m) {
      const FT s = r2.lo + (r2.hi - r2.lo) * q<FT>(m, 12);
      const Span<FT> sigma = g.arc(a, s);
      const auto fail = failed_condition(L, sigma, g.basis());
      const Point2<FT> V = P.edge_point(L.from.j, s);
      const Point2<FT> W = foot(V, P.edge_line(L.from.k));
      bool reached = false;
      std::optional<TrackingEvent<FT>> ev;
      std::optional<Grip<FT>> grip;
      std::optional<Sense> sense;
      const std::string where = "link " + std::to_string(li) + " (" + std::to_string(L.from.i) +
                                std::to_string(L.from.j) + std::to_string(L.from.k) + ")->(" +
                                std::to_string(L.to.i) + std::to_string(L.to.j) + std::to_string(L.to.k) +
                                ") s = " + to_text(s);
      if (!(V == W)) {
        try {
          grip.emplace(P, (long long)L.from.j, (long long)L.from.k, V, W);
          sense = sense_towards(*grip, EventKind::blocked_j);
          if (sense) {
            ev = first_event(*grip, L.to.k, *sense);
            reached = reaches(*ev, EventKind::blocked_j);
          }
        } catch (const PreconditionError& e) {
          EXPECT_EQ(e.violation(), Violation::not_on_edge) << where << ": " << e.what();
        }
      }
      ++agr.checked;
      EXPECT_EQ(!fail.has_value(), reached)
          << where << ": failed condition " << (fail ? condition_name(*fail) : "none") << ", simulation "
          << (ev ? event_name(ev->kind) : "none");
      if (fail || !reached) {
        ++agr.invalid;
        continue;
      }
      ++agr.valid;
      EXPECT_EQ(sense_sign(*sense), L.rotation.sense) << where;
      auto pose = blocked_pose(*grip, *ev);
      if (!pose) {
        ADD_FAILURE() << where << ": the blocked rotation is irrational";
        continue;
      }
      const FT s_end = P.edge_parameter(L.to.j, pose->to_body(W));
      const auto mapped = ratio(L.map(sigma), g.lengths().length(L.to.j));
      if (!mapped) {
        ADD_FAILURE() << where << ": the mapped position is not a rational multiple of the edge length";
        continue;
      }
      EXPECT_EQ(s_end, *mapped) << where << ": simulation " << to_text(s_end) << ", map " << to_text(*mapped);
    }
  }
  return agr;
}

TYPED_TEST(StepMapTest, RightTriangleAgreesWithSimulation) {
  using FT = TypeParam;
  auto agr = check_against_simulation(poly<FT>({{0, 0}, {3, 0}, {0, 4}}));
  EXPECT_EQ(agr.checked, 6u * 13u);
  EXPECT_GT(agr.valid, 0u);
  EXPECT_GT(agr.invalid, 0u);
}

TYPED_TEST(StepMapTest, RectangleAgreesWithSimulation) {
  using FT = TypeParam;
  auto agr = check_against_simulation(poly<FT>({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
  EXPECT_EQ(agr.checked, 32u * 13u);
  EXPECT_GT(agr.valid, 0u);
  EXPECT_GT(agr.invalid, 0u);
}

TYPED_TEST(StepMapTest, UnitSquareAgreesWithSimulation) {
  using FT = TypeParam;
  auto agr = check_against_simulation(poly<FT>({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
  EXPECT_EQ(agr.checked, 32u * 13u);
  EXPECT_GT(agr.valid, 0u);
}

}  // namespace
