// small_rational_test.cpp - SmallRational (small_rational.hpp) is the same
// exact field as mpq: every operation, comparison, text and parse agrees with
// mpq_rational on random values around the 64-bit boundaries, and the
// filtered orientation (interval_filter.hpp) agrees with the exact one on
// degenerate and near-degenerate inputs where double rounding fails.
#include "dexrot/small_rational.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <limits>
#include <numeric>
#include <random>
#include <string>
#include <vector>

namespace dexrot {
namespace {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();

Rational mpq_of(std::int64_t n, std::int64_t d) { return Rational(n) / Rational(d); }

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

/// Values near every boundary the fast path has: 0, +-1, 2^31, 2^32, 2^53,
/// 2^62, INT64_MAX, INT64_MIN, random 64-bit, and values beyond 64 bits.
std::int64_t pick_int(std::mt19937_64& rng) {
  static const std::vector<std::int64_t> edges = {0, 1, -1, 2, 3, (1LL << 31) - 1, 1LL << 31, 1LL << 32,
                                                  (1LL << 32) + 1, 1LL << 53, (1LL << 53) + 1, 1LL << 62,
                                                  kMax, kMax - 1, kMin, kMin + 1, -kMax, 3037000499LL,
                                                  3037000500LL, 6700417, 641};
  switch (rng() % 4) {
    case 0: return edges[rng() % edges.size()];
    case 1: return static_cast<std::int64_t>(rng() % 41) - 20;
    case 2: return static_cast<std::int64_t>(rng()) >> (rng() % 64);
    default: return static_cast<std::int64_t>(rng());
  }
}

Rational pick_rational(std::mt19937_64& rng) {
  std::int64_t n = pick_int(rng), d = pick_int(rng);
  if (d == 0) d = 1;
  Rational q = Rational(n) / Rational(d);
  if (rng() % 8 == 0) q *= Rational(pick_int(rng) | 1) * Rational(kMax);  // beyond 64 bits
  if (rng() % 8 == 0) q /= Rational(kMax - 2);
  return q;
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

TEST(SmallRational, ParsesLikeMpq) {
  for (std::string text : {"0", "-0", "+7", "007", "-3/4", "6/8", "-6/-8", "1/0", "", "-", "1/", "/2", "0.125", "-.5",
                           "12.", "999999999999999999", "9999999999999999999", "99999999999999999999", "9223372036854775808", "-9223372036854775807",
                           "-9223372036854775808", "9223372036854775807/9223372036854775806", "1/999999999999999999",
                           "123456789012345678/1234567890123456789", "0x10", " 1", "1 ", "3/+4"}) {
    std::string want, got;
    try {
      want = to_text(parse_rational<Rational>(text));
    } catch (const InputError& e) {
      want = std::string("error ") + code_name(e.code()).data() + ": " + e.what();
    }
    try {
      SmallRational x = parse_rational<SmallRational>(text);
      expect_canonical(x);
      got = to_text(x);
    } catch (const InputError& e) {
      got = std::string("error ") + code_name(e.code()).data() + ": " + e.what();
    }
    EXPECT_EQ(got, want) << '"' << text << '"';
  }
  std::string long_text(600, '1');
  EXPECT_THROW(parse_rational<SmallRational>(long_text), InputError);
}

// ---- the filtered orientation ----

Orientation exact_orientation(const Point2<SmallRational>& a, const Point2<SmallRational>& b,
                              const Point2<SmallRational>& c) {
  return orientation(Point2<Rational>{a.x.to_mpq(), a.y.to_mpq()}, Point2<Rational>{b.x.to_mpq(), b.y.to_mpq()},
                     Point2<Rational>{c.x.to_mpq(), c.y.to_mpq()});
}
Point2<SmallRational> P(const Rational& x, const Rational& y) { return {SmallRational(x), SmallRational(y)}; }
Orientation double_orientation(const Point2<SmallRational>& a, const Point2<SmallRational>& b,
                               const Point2<SmallRational>& c) {
  auto d = [](const SmallRational& v) { return v.to_mpq().convert_to<double>(); };
  double det = (d(b.x) - d(a.x)) * (d(c.y) - d(a.y)) - (d(b.y) - d(a.y)) * (d(c.x) - d(a.x));
  return sign_from_int((det > 0) - (det < 0));
}

TEST(FilteredOrientation, CollinearWithHugeAndTinyCoordinates) {
  std::mt19937_64 rng(7);
  int double_wrong = 0, cases = 0;
  for (int round = 0; round < 20000; ++round) {
    // a + s (b - a) for a rational s: exactly collinear, coordinates from
    // 2^-60 to 2^62 (integers, fractions near 2^53, big values).
    Rational scale = round % 3 == 0 ? Rational(1) / Rational(1LL << 60) : round % 3 == 1 ? Rational(1LL << 40) : Rational(1);
    Rational ax = Rational(pick_int(rng) >> 2) * scale, ay = Rational(pick_int(rng) >> 2) * scale;
    Rational dx = mpq_of(pick_int(rng) >> (rng() % 40), (rng() % 97) + 1), dy = mpq_of(pick_int(rng) >> (rng() % 40), (rng() % 89) + 1);
    Rational s = mpq_of(static_cast<std::int64_t>(rng() % 2001) - 1000, (rng() % 13) + 1);
    auto a = P(ax, ay), b = P(ax + dx, ay + dy), c = P(ax + s * dx, ay + s * dy);
    ASSERT_EQ(orientation(a, b, c), Orientation::collinear) << a << b << c;
    ASSERT_EQ(orientation(b, c, a), Orientation::collinear);
    ASSERT_EQ(orientation(c, a, b), Orientation::collinear);
    ++cases;
    double_wrong += double_orientation(a, b, c) != Orientation::collinear;
  }
  EXPECT_GT(double_wrong, cases / 10) << "the inputs should defeat plain double";
}

TEST(FilteredOrientation, NearDegenerateWhereDoubleGetsTheSignWrong) {
  // c is b moved off the line by 1/2^k (k up to 80): tiny signed offsets on
  // coordinates around 2^52, where the double determinant rounds to 0 or flips.
  std::mt19937_64 rng(11);
  int double_wrong = 0, cases = 0;
  for (int round = 0; round < 20000; ++round) {
    std::int64_t base = (std::int64_t(1) << 52) + static_cast<std::int64_t>(rng() % 1000);
    auto a = P(Rational(0), Rational(0));
    Rational bx(base), by(base + 1 + static_cast<std::int64_t>(rng() % 7));
    Rational s = mpq_of(static_cast<std::int64_t>(rng() % 5) + 2, 1);
    Rational eps = Rational(1) / Rational(std::int64_t(1) << (rng() % 62)) / Rational(1 + rng() % 1000);
    if (rng() % 2) eps = -eps;
    auto b = P(bx, by), c = P(s * bx + (round % 2 ? eps : Rational(0)), s * by + (round % 2 ? Rational(0) : eps));
    Orientation want = exact_orientation(a, b, c);
    ASSERT_NE(want, Orientation::collinear);
    ASSERT_EQ(orientation(a, b, c), want) << a << b << c;
    ASSERT_EQ(orientation(c, a, b), want);
    ASSERT_EQ(orientation(a, c, b), -want);
    ++cases;
    double_wrong += double_orientation(a, b, c) != want;
  }
  EXPECT_GT(double_wrong, cases / 10) << "the inputs should defeat plain double";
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

/// Points (x0 + t kx) / Dx, (y0 + t ky) / Dy for t = 0, 1, s: exactly
/// collinear (affine in t), with numerators up to +-top (reached exactly),
/// denominators up to top and tiny steps k, so the homogeneous entries are
/// near top^2 and double's differences cancel; every other triple moves c by
/// one unit of its last place (1 / Dy), which double cannot see. The sign
/// must be mpq's in every case.
void expect_exact_near_the_top(std::int64_t top, std::uint64_t seed) {
  std::mt19937_64 rng(seed);
  const std::int64_t dens[] = {1, 3, top, top - 1, top / 2 + 1, (top >> 10) + 1};
  int cases = 0, collinear = 0, double_wrong = 0, wide = 0;
  for (int round = 0; round < 20000; ++round) {
    auto den = [&] { return rng() % 2 ? dens[rng() % 6] : top - static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(top / 2)); };
    std::int64_t dx = den(), dy = den();
    std::int64_t kx = static_cast<std::int64_t>(rng() % 2001) - 1000, ky = static_cast<std::int64_t>(rng() % 2001) - 1000;
    std::int64_t s = static_cast<std::int64_t>(rng() % 9) + 2;  // t = 0, 1, s: the extreme numerator at t = 0 or s
    auto start = [&](std::int64_t k) {  // x0 with x0, x0 + k, x0 + s k all within +-top, often at the edge
      std::int64_t span = s * (k < 0 ? -k : k);
      switch (rng() % 3) {
        case 0: return k <= 0 ? top : -top;                   // x0 = +-top
        case 1: return k <= 0 ? -top + span : top - span;     // x0 + s k = +-top
        default: return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(top)) - top / 2;
      }
    };
    std::int64_t x0 = start(kx), y0 = start(ky);
    Rational off = round % 2 ? Rational(0) : mpq_of(rng() % 2 ? 1 : -1, dy);
    auto a = P(mpq_of(x0, dx), mpq_of(y0, dy)), b = P(mpq_of(x0 + kx, dx), mpq_of(y0 + ky, dy));
    auto c = P(mpq_of(x0 + s * kx, dx), mpq_of(y0 + s * ky, dy) + off);
    Orientation want = exact_orientation(a, b, c);
    if (round % 2) ASSERT_EQ(want, Orientation::collinear) << a << b << c;
    ASSERT_EQ(orientation(a, b, c), want) << a << b << c;
    ASSERT_EQ(orientation(b, c, a), want) << a << b << c;
    ASSERT_EQ(orientation(c, b, a), -want) << a << b << c;
    ++cases;
    collinear += want == Orientation::collinear;
    double_wrong += double_orientation(a, b, c) != want;
    wide += beyond_int128_stages(a, b, c);
  }
  EXPECT_GT(collinear, cases / 3);
  EXPECT_GT(double_wrong, cases / 10) << "the inputs should defeat plain double";
  EXPECT_GT(wide, cases / 2) << "the inputs should pass the int128 stage";
}

TEST(FilteredOrientation, ExactAtThe64BitBoundaries) {
  // Entries near 2^126: the 512-bit stage.
  expect_exact_near_the_top(kMax, 17);
}

TEST(FilteredOrientation, ExactAtThe62BitEntryBoundary) {
  // Parts up to 2^31, entries up to 2^62 (the limit of the two-word stage,
  // reached by -2^31 * 2^31) and just beyond it.
  expect_exact_near_the_top(std::int64_t(1) << 31, 23);
  expect_exact_near_the_top((std::int64_t(1) << 31) + 1, 29);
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

TEST(FilteredOrientation, OutwardStepsEncloseTheirArgument) {
  using filter_detail::widen_down;
  using filter_detail::widen_up;
  for (double r : {1.0, -1.0, 0x1p-54, -0x1p110, 3.5, -0.75}) {
    EXPECT_GT(widen_up(r), r);
    EXPECT_LT(widen_down(r), r);
    EXPECT_EQ(widen_up(widen_down(r)), r);  // exactly one double away
  }
  EXPECT_EQ(widen_up(0.0), filter_detail::zero_step);
  EXPECT_EQ(widen_up(-0.0), filter_detail::zero_step);
  EXPECT_EQ(widen_down(0.0), -filter_detail::zero_step);
  EXPECT_EQ(widen_down(-0.0), -filter_detail::zero_step);
}

}  // namespace
}  // namespace dexrot
