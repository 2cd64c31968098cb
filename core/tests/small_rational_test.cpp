// small_rational_test.cpp - SmallRational (small_rational.hpp) is the same
// exact field as mpq: every operation, comparison, text and parse agrees with
// mpq_rational on random values around the 64-bit boundaries, and the
// filtered orientation (interval_filter.hpp) agrees with the exact one on
// degenerate and near-degenerate inputs (orientation_cases.hpp; that they
// defeat floating point is fuzz/float_orientation_test.cpp's to show).
#include "dexrot/small_rational.hpp"

#include "orientation_cases.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <utility>
#include <vector>

namespace dexrot {
namespace {

using cases::kMax;
using cases::kMin;
using cases::pick_rational;

/// The representation invariant: small exactly when numerator and
/// denominator fit (|n| <= INT64_MAX, d <= INT64_MAX), else big.
void expect_canonical(const SmallRational& x) {
  Rational q = x.to_mpq();
  bool fits = abs(boost::multiprecision::numerator(q)) <= kMax && boost::multiprecision::denominator(q) <= kMax;
  EXPECT_EQ(x.is_small(), fits) << x;
  if (x.is_small()) {
    EXPECT_GT(x.small_den(), 0);
    EXPECT_EQ(std::gcd(x.small_num() < 0 ? -x.small_num() : x.small_num(), x.small_den()), x.small_num() == 0 ? x.small_den() : 1);
  }
}

TEST(SmallRational, ConstructsAtTheBoundaries) {
  for (std::int64_t v : {std::int64_t(0), std::int64_t(1), kMax, kMin, kMin + 1, -kMax}) {
    SmallRational x(v);
    EXPECT_EQ(x.to_mpq(), Rational(v));
    expect_canonical(x);
  }
  EXPECT_FALSE(SmallRational(kMin).is_small());  // -INT64_MIN does not fit
  EXPECT_TRUE(SmallRational(kMin + 1).is_small());
  EXPECT_FALSE(SmallRational(std::numeric_limits<std::uint64_t>::max()).is_small());
  EXPECT_EQ(SmallRational(std::numeric_limits<std::uint64_t>::max()).to_mpq(),
            Rational(std::numeric_limits<std::uint64_t>::max()));
  EXPECT_EQ(SmallRational(kMax) + SmallRational(1), SmallRational(Rational(kMax) + 1));
  EXPECT_EQ((SmallRational(kMax) + SmallRational(1)) - SmallRational(1), SmallRational(kMax));
  EXPECT_TRUE(((SmallRational(kMax) + SmallRational(1)) - SmallRational(1)).is_small());  // demoted again
  EXPECT_EQ(-SmallRational(kMin), SmallRational(Rational(kMax) + 1));
  EXPECT_THROW(SmallRational(1) / SmallRational(0), std::overflow_error);
}

TEST(SmallRational, AgreesWithMpqOnRandomValues) {
  std::mt19937_64 rng(20261217);
  for (int round = 0; round < 200000; ++round) {
    Rational qa = pick_rational(rng), qb = pick_rational(rng);
    SmallRational a(qa), b(qb);
    ASSERT_EQ(a.to_mpq(), qa);
    expect_canonical(a);
    SmallRational sum = a + b, diff = a - b, prod = a * b, neg = -a;
    ASSERT_EQ(sum.to_mpq(), qa + qb) << a << " + " << b;
    ASSERT_EQ(diff.to_mpq(), qa - qb) << a << " - " << b;
    ASSERT_EQ(prod.to_mpq(), qa * qb) << a << " * " << b;
    ASSERT_EQ(neg.to_mpq(), Rational(-qa)) << a;
    expect_canonical(sum);
    expect_canonical(diff);
    expect_canonical(prod);
    if (qb != 0) {
      SmallRational quot = a / b;
      ASSERT_EQ(quot.to_mpq(), qa / qb) << a << " / " << b;
      expect_canonical(quot);
    }
    ASSERT_EQ(a < b, qa < qb) << a << " < " << b;
    ASSERT_EQ(a == b, qa == qb) << a << " == " << b;
    ASSERT_EQ(a == a, true);
    ASSERT_EQ(sign_of(a), sign_of(qa));
    ASSERT_EQ(to_text(a), to_text(qa));
    SmallRational c = a;
    c += b;
    c *= b;
    ASSERT_EQ(c.to_mpq(), (qa + qb) * qb);
  }
}

/// n/d with n, d products of small primes (and a few beyond 2^32), so that
/// sums and products share factors: the cancelling paths of add_small and
/// mul_small (gcd > 1, sums whose gcd with the denominators is > 1, in and
/// beyond 64 bits).
Rational pick_composite(std::mt19937_64& rng) {
  static const std::int64_t primes[] = {2, 3, 5, 7, 11, 13, 4294967311LL, 2147483647LL};
  auto part = [&] {
    std::int64_t v = 1;
    for (int k = static_cast<int>(rng() % 6); k > 0; --k) {
      const std::int64_t p = primes[rng() % 8];
      if (v <= kMax / p) v *= p;
    }
    return v;
  };
  const std::int64_t n = part(), d = part();
  return Rational(rng() % 2 ? n : -n) / Rational(d);
}

TEST(SmallRational, CancelsLikeMpq) {
  std::mt19937_64 rng(20261220);
  for (int round = 0; round < 200000; ++round) {
    const Rational qa = pick_composite(rng), qb = pick_composite(rng);
    const SmallRational a(qa), b(qb);
    for (const auto& [got, want] : {std::pair{a + b, Rational(qa + qb)}, std::pair{a - b, Rational(qa - qb)},
                                    std::pair{a * b, Rational(qa * qb)}, std::pair{a / b, Rational(qa / qb)}}) {
      ASSERT_EQ(got.to_mpq(), want) << a << ", " << b;
      expect_canonical(got);
    }
  }
}

TEST(SmallRational, RotationFromItsIntegers) {
  std::mt19937_64 rng(7);
  std::vector<Rational> ts = {Rational(0), Rational(1), Rational(-1), Rational(1) / 3, Rational(-5) / 7, Rational(2) / 9,
                              Rational(2147483647), Rational(2147483648LL), Rational(1) / Rational(2147483647),
                              Rational(1) / Rational(2147483648LL), Rational(kMax), Rational(kMax) * 3};
  for (int round = 0; round < 20000; ++round) {
    const std::int64_t bound = round % 2 ? 100 : (1LL << 31) + 5;
    const std::int64_t n = static_cast<std::int64_t>(rng() % (2 * bound)) - bound, d = static_cast<std::int64_t>(rng() % bound) + 1;
    ts.push_back(Rational(n) / Rational(d));
  }
  std::size_t direct = 0;
  for (const Rational& q : ts) {
    const SmallRational t(q);
    SmallRational c, s;
    direct += SmallRational::half_tangent_cos_sin(t, c, s);
    const Rotation<SmallRational> got = rotation_from_half_tangent(t);
    const Rotation<Rational> want = field_rotation_from_half_tangent(q);
    ASSERT_EQ(got.c.to_mpq(), want.c) << t;
    ASSERT_EQ(got.s.to_mpq(), want.s) << t;
    expect_canonical(got.c);
    expect_canonical(got.s);
  }
  EXPECT_GT(direct, ts.size() / 3);
  EXPECT_LT(direct, ts.size());
}

TEST(SmallRational, ParsesLikeMpq) {
  for (std::string text : {"0", "-0", "+7", "007", "-3/4", "6/8", "-6/-8", "1/0", "", "-", "1/", "/2", "0.125", "-.5",
                           "12.", "999999999999999999", "9999999999999999999", "99999999999999999999", "9223372036854775808", "-9223372036854775807",
                           "-9223372036854775808", "9223372036854775807/9223372036854775806", "1/999999999999999999",
                           "123456789012345678/1234567890123456789", "0x10", " 1", "1 ", "3/+4"}) {
    std::string want, got;
    try {
      want = to_text(parse_rational<Rational>(text));
    } catch (const PreconditionError& e) {
      want = std::string("error ") + violation_name(e.violation()).data() + ": " + e.what();
    }
    try {
      SmallRational x = parse_rational<SmallRational>(text);
      expect_canonical(x);
      got = to_text(x);
    } catch (const PreconditionError& e) {
      got = std::string("error ") + violation_name(e.violation()).data() + ": " + e.what();
    }
    EXPECT_EQ(got, want) << '"' << text << '"';
  }
  std::string long_text(600, '1');  // no limit in the core (io's reader has one: oracle_test Numbers.LengthLimit)
  EXPECT_EQ(to_text(parse_rational<SmallRational>(long_text)), to_text(parse_rational<Rational>(long_text)));
  EXPECT_EQ(to_text(parse_rational<SmallRational>(long_text)), long_text);
}

// ---- the filtered orientation ----

Orientation exact_orientation(const Point2<SmallRational>& a, const Point2<SmallRational>& b,
                              const Point2<SmallRational>& c) {
  return orientation(Point2<Rational>{a.x.to_mpq(), a.y.to_mpq()}, Point2<Rational>{b.x.to_mpq(), b.y.to_mpq()},
                     Point2<Rational>{c.x.to_mpq(), c.y.to_mpq()});
}
Point2<SmallRational> P(const Rational& x, const Rational& y) { return {SmallRational(x), SmallRational(y)}; }
Point2<SmallRational> P(const Point2<Rational>& p) { return P(p.x, p.y); }

/// The case's sign (orientation_cases.hpp) is mpq's and the filtered
/// orientation's in every order of the triple.
void expect_exact(const cases::OrientationCase& k) {
  auto a = P(k.a), b = P(k.b), c = P(k.c);
  ASSERT_EQ(exact_orientation(a, b, c), k.sign) << a << b << c;
  ASSERT_EQ(orientation(a, b, c), k.sign) << a << b << c;
  ASSERT_EQ(orientation(b, c, a), k.sign) << a << b << c;
  ASSERT_EQ(orientation(c, a, b), k.sign) << a << b << c;
  ASSERT_EQ(orientation(a, c, b), -k.sign) << a << b << c;
  ASSERT_EQ(orientation(c, b, a), -k.sign) << a << b << c;
}

TEST(FilteredOrientation, CollinearWithHugeAndTinyCoordinates) {
  for (const auto& k : cases::collinear_family().triples()) {
    ASSERT_EQ(k.sign, Orientation::collinear);
    ASSERT_NO_FATAL_FAILURE(expect_exact(k));
  }
}

TEST(FilteredOrientation, NearDegenerateOffTheLine) {
  for (const auto& k : cases::near_degenerate_family().triples()) {
    ASSERT_NE(k.sign, Orientation::collinear);
    ASSERT_NO_FATAL_FAILURE(expect_exact(k));
  }
}

TEST(FilteredOrientation, AgreesWithExactOnRandomPoints) {
  std::mt19937_64 rng(13);
  for (int round = 0; round < 100000; ++round) {
    auto a = P(pick_rational(rng), pick_rational(rng)), b = P(pick_rational(rng), pick_rational(rng));
    auto c = round % 2 ? P(pick_rational(rng), pick_rational(rng)) : P(b.x.to_mpq() * 2 - a.x.to_mpq(), b.y.to_mpq() * 2 - a.y.to_mpq());
    ASSERT_EQ(orientation(a, b, c), exact_orientation(a, b, c)) << a << b << c;
  }
}

/// True when orientation(a, b, c) passes its int128 stage (interval_filter.hpp):
/// all six coordinates small and some homogeneous entry |n| d' at least 2^41.
bool beyond_int128_stages(const Point2<SmallRational>& a, const Point2<SmallRational>& b, const Point2<SmallRational>& c) {
  bool small = true, big_entry = false;
  for (const auto* p : {&a, &b, &c}) {
    small = small && p->x.is_small() && p->y.is_small();
    if (!small) return false;
    Rational e[3] = {Rational(p->x.small_num()) * p->y.small_den(), Rational(p->y.small_num()) * p->x.small_den(),
                     Rational(p->x.small_den()) * p->y.small_den()};
    for (const auto& v : e) big_entry = big_entry || abs(v) >= Rational(std::int64_t(1) << 41);
  }
  return big_entry;
}

/// The near-the-top family (orientation_cases.hpp) is exact, half collinear
/// (odd rounds) and mostly beyond the int128 stage.
void expect_exact_near_the_top(const cases::OrientationFamily& family) {
  SCOPED_TRACE(family.name);
  int count = 0, collinear = 0, wide = 0;
  for (const auto& k : family.triples()) {
    ASSERT_NO_FATAL_FAILURE(expect_exact(k));
    ++count;
    collinear += k.sign == Orientation::collinear;
    wide += beyond_int128_stages(P(k.a), P(k.b), P(k.c));
  }
  EXPECT_GT(collinear, count / 3);
  EXPECT_GT(wide, count / 2) << "the inputs should pass the int128 stage";
}

TEST(FilteredOrientation, ExactAtThe64BitBoundaries) {
  // Entries near 2^126: the 512-bit stage.
  expect_exact_near_the_top(cases::near_the_int64_top());
}

TEST(FilteredOrientation, ExactAtThe62BitEntryBoundary) {
  // Parts up to 2^31, entries up to 2^62 (the limit of the two-word stage,
  // reached by -2^31 * 2^31) and just beyond it.
  expect_exact_near_the_top(cases::near_the_2_31_top());
  expect_exact_near_the_top(cases::beyond_the_2_31_top());
}

TEST(FilteredOrientation, ExtremeCoordinatesAgreeWithMpq) {
  // Every coordinate from a short list of extremes (+-INT64_MAX, INT64_MIN,
  // which is big, +-2^62, +-(2^53 + 1), their reciprocals and quotients by
  // INT64_MAX - 1): all sign patterns and magnitudes of the entries, and many
  // repeated points and exact collinearities.
  std::vector<Rational> v = {Rational(0), Rational(kMax), Rational(-kMax), Rational(kMin), Rational(1LL << 62),
                             Rational(-(1LL << 62)), Rational((1LL << 53) + 1), Rational(-(1LL << 53) - 1)};
  for (std::size_t i = 1, n = v.size(); i < n; ++i) {
    v.push_back(Rational(1) / v[i]);
    v.push_back(v[i] / Rational(kMax - 1));
  }
  std::mt19937_64 rng(19);
  int collinear = 0;
  for (int round = 0; round < 50000; ++round) {
    auto pick = [&] { return v[rng() % v.size()]; };
    auto a = P(pick(), pick()), b = P(pick(), pick()), c = P(pick(), pick());
    Orientation want = exact_orientation(a, b, c);
    ASSERT_EQ(orientation(a, b, c), want) << a << b << c;
    collinear += want == Orientation::collinear;
  }
  EXPECT_GT(collinear, 100);
}

}  // namespace
}  // namespace dexrot
