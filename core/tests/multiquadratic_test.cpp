// multiquadratic_test.cpp - the multiquadratic field of edge lengths
// (multiquadratic.hpp): its coprime basis, the field axioms on random
// elements, exact signs of near-cancellations (against Surd's one-root test),
// square roots, and the directions and rotations the gait takes from it; both
// backends.
#include "dexrot/multiquadratic.hpp"

#include "test_support.hpp"

#include <random>

namespace dexrot {
namespace {

using test::FieldNames;
using test::Fields;
using test::q;

template <class FT>
class MultiquadraticTest : public ::testing::Test {
 protected:
  using MQ = Multiquadratic<FT>;
  using Basis = MultiquadraticBasis<FT>;
  // sqrt 2, sqrt 3, sqrt 5 from squares whose square-free parts share factors.
  std::shared_ptr<const Basis> basis =
      std::make_shared<const Basis>(std::vector<FT>{FT(2), FT(6), FT(8), FT(12), q<FT>(5, 3), FT(9)});

  MQ root(long long v) const { return *MQ::sqrt_of(basis, FT(v)); }
  MQ rat(long long n, long long d = 1) const { return MQ(basis, q<FT>(n, d)); }

  /// A random element: a small rational coefficient on each of the 8 masks, some zero.
  MQ random_element(std::mt19937& gen) const {
    std::uniform_int_distribution<int> num(-9, 9), den(1, 7), keep(0, 2);
    MQ x = rat(0);
    for (std::uint64_t m = 0; m < 8; ++m)
      if (keep(gen) != 0) x = x + MQ::term(basis, m, q<FT>(num(gen), den(gen)));
    return x;
  }
};
TYPED_TEST_SUITE(MultiquadraticTest, Fields, FieldNames);

TYPED_TEST(MultiquadraticTest, CoprimeBasisFromSharedFactors) {
  using FT = TypeParam;
  ASSERT_EQ(this->basis->size(), 3u);
  EXPECT_EQ(this->basis->generator(0), 2);
  EXPECT_EQ(this->basis->generator(1), 3);
  EXPECT_EQ(this->basis->generator(2), 5);
  auto r6 = this->basis->reduce(FT(6));
  ASSERT_TRUE(r6);
  EXPECT_EQ(r6->first, 3u);  // sqrt(2) sqrt(3)
  EXPECT_EQ(r6->second, FT(1));
  auto r8 = this->basis->reduce(q<FT>(8, 9));  // sqrt(8/9) = 2/3 sqrt(2)
  ASSERT_TRUE(r8);
  EXPECT_EQ(r8->first, 1u);
  EXPECT_EQ(r8->second, q<FT>(2, 3));
  EXPECT_FALSE(this->basis->reduce(FT(7)));  // outside the span
  EXPECT_EQ(this->root(30).text(), "sqrt(30)");
  EXPECT_EQ((this->root(2) * this->root(6)).text(), "2*sqrt(3)");
  EXPECT_EQ((this->rat(1, 2) - this->root(12)).text(), "1/2 - 2*sqrt(3)");
}

TYPED_TEST(MultiquadraticTest, FieldAxiomsOnRandomElements) {
  using MQ = typename TestFixture::MQ;
  std::mt19937 gen(20261219);
  int inverses = 0;
  for (int n = 0; n < 60; ++n) {
    MQ a = this->random_element(gen), b = this->random_element(gen), c = this->random_element(gen);
    EXPECT_EQ((a + b) + c, a + (b + c));
    EXPECT_EQ(a + b, b + a);
    EXPECT_EQ(a * b, b * a);
    EXPECT_EQ((a * b) * c, a * (b * c));
    EXPECT_EQ(a * (b + c), a * b + a * c);
    EXPECT_TRUE((a - a).is_zero());
    if (!a.is_zero()) {
      EXPECT_EQ(a * a.inverse(), this->rat(1));
      EXPECT_EQ((b / a) * a, b);
      ++inverses;
    }
    // The order agrees with the field: a < b iff b - a > 0, and adding c keeps it.
    EXPECT_EQ(a < b, (b - a).sign() == Sign::positive);
    EXPECT_EQ(a < b, a + c < b + c);
    if (a.sign() != Sign::zero) EXPECT_EQ((a * a).sign(), Sign::positive);
  }
  EXPECT_GE(inverses, 50);  // the random elements were mostly nonzero
}

TYPED_TEST(MultiquadraticTest, SignsOfNearCancellations) {
  using FT = TypeParam;
  using MQ = typename TestFixture::MQ;
  // Convergents of sqrt 2: p/q - sqrt 2 alternates in sign, |.| < 1/q^2.
  const long long conv[][2] = {{3, 2}, {7, 5}, {17, 12}, {41, 29}, {99, 70}, {577, 408}, {665857, 470832}};
  for (const auto& c : conv) {
    MQ d = this->rat(c[0], c[1]) - this->root(2);
    EXPECT_EQ(d.sign(), c[0] * c[0] > 2 * c[1] * c[1] ? Sign::positive : Sign::negative) << c[0] << "/" << c[1];
  }
  // sqrt 2 + sqrt 3 = 3.14626436994197...: rationals within 10^-9 on either side.
  MQ s = this->root(2) + this->root(3);
  EXPECT_EQ((s - this->rat(314626437, 100000000)).sign(), Sign::negative);
  EXPECT_EQ((s - this->rat(3146264369, 1000000000)).sign(), Sign::positive);
  // sqrt 2 sqrt 3 - sqrt 6 is exactly 0; sqrt 30 - sqrt 2 sqrt 15 too.
  EXPECT_TRUE((this->root(2) * this->root(3) - this->root(6)).is_zero());
  EXPECT_TRUE((this->root(30) - this->root(2) * this->root(15)).is_zero());
  // Against Surd's independent one-root test, on random a + b sqrt(r) with r in {2, 3, 6}.
  std::mt19937 gen(7);
  std::uniform_int_distribution<int> num(-2000, 2000), den(1, 1500);
  for (int n = 0; n < 200; ++n) {
    const long long r = n % 3 == 0 ? 2 : n % 3 == 1 ? 3 : 6;
    FT a = q<FT>(num(gen), den(gen)), b = q<FT>(num(gen), den(gen));
    MQ x = MQ(this->basis, a) + MQ(this->basis, b) * this->root(r);
    EXPECT_EQ(x.sign(), Surd<FT>(a, b, FT(r)).sign());
  }
}

TYPED_TEST(MultiquadraticTest, SquareRoots) {
  using MQ = typename TestFixture::MQ;
  // (sqrt 2 + sqrt 3)^2 = 5 + 2 sqrt 6; (1 - sqrt 10)^2 = 11 - 2 sqrt 10.
  auto a = exact_sqrt(MQ(this->rat(5) + this->rat(2) * this->root(6)));
  ASSERT_TRUE(a);
  EXPECT_EQ(*a, this->root(2) + this->root(3));
  auto b = exact_sqrt(MQ(this->rat(11) - this->rat(2) * this->root(10)));
  ASSERT_TRUE(b);
  EXPECT_EQ(*b, this->root(10) - this->rat(1));  // the non-negative root
  EXPECT_FALSE(exact_sqrt(this->root(2)));                      // 2^(1/4) is not in the field
  EXPECT_FALSE(exact_sqrt(MQ(this->rat(7))));                   // sqrt 7 is not either
  EXPECT_FALSE(exact_sqrt(MQ(this->rat(0) - this->root(3))));   // negative
  EXPECT_EQ(*exact_sqrt(MQ(this->rat(3, 4))), this->rat(1, 2) * this->root(3));
}

TYPED_TEST(MultiquadraticTest, DirectionsAndRotations) {
  using FT = TypeParam;
  using MQ = typename TestFixture::MQ;
  // z = sqrt 3 (-2, 4): rational direction (-1, 2), rotation (-1, 2)/sqrt 5.
  Vec2<MQ> z{MQ(this->rat(-2) * this->root(3)), MQ(this->rat(4) * this->root(3))};
  auto w = rational_direction(z);
  ASSERT_TRUE(w);
  EXPECT_EQ(*w, Vec2<FT>(FT(-1), FT(2)));
  auto R = unit_rotation(z);
  ASSERT_TRUE(R);
  EXPECT_EQ(R->c * R->c + R->s * R->s, this->rat(1));
  EXPECT_EQ(R->c.text(), "-1/5*sqrt(5)");
  EXPECT_EQ(R->s.text(), "2/5*sqrt(5)");
  // A direction that is not rational: (1 + sqrt 2, 1) stays (cot, 1).
  Vec2<MQ> u{MQ(this->rat(1) + this->root(2)), this->rat(1)};
  EXPECT_FALSE(rational_direction(u));
  EXPECT_EQ(primitive_direction(Vec2<MQ>(MQ(this->rat(2) * u.x), this->rat(2))), u);
  EXPECT_FALSE(unit_rotation(u));  // |u|^2 = 4 + 2 sqrt 2 is no square in the field
  // Angles over the field add as over Q: (1, 1) + (1, 1) = (0, 1).
  AngleValue<MQ> a{Vec2<MQ>(this->root(2), this->root(2)), 0};
  AngleValue<MQ> sum = a + a;
  EXPECT_EQ(sum.z, Vec2<MQ>(this->rat(0), this->rat(1)));
  EXPECT_EQ(sum.turns, 0);
}

TEST(MultiquadraticFields, MixingTwoFieldsThrows) {
  using MQ = Multiquadratic<Rational>;
  auto b1 = std::make_shared<const MultiquadraticBasis<Rational>>(std::vector<Rational>{Rational(2)});
  auto b2 = std::make_shared<const MultiquadraticBasis<Rational>>(std::vector<Rational>{Rational(3)});
  MQ x = *MQ::sqrt_of(b1, Rational(2)), y = *MQ::sqrt_of(b2, Rational(3));
  EXPECT_THROW((void)(x + y), std::domain_error);
  EXPECT_THROW((void)MQ(b1, Rational(0)).inverse(), std::domain_error);
  EXPECT_EQ((x + MQ(Rational(1))).text(), "1 + sqrt(2)");  // a plain rational mixes with any field
}

}  // namespace
}  // namespace dexrot
