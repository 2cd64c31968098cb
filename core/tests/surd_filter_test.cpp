// The interval filter of surd signs and comparisons (interval_filter.hpp,
// used by surd.hpp for mpq): every answer it gives is the exact one. The
// reference is the same Surd over cpp_rational, which is never filtered
// (the generic path), so a wrong outward step or a wrong range condition
// shows as a disagreement. The cases aim at the filter's edges: radicands of
// hundreds of bits (scaled by 4^k), magnitudes near its limits 2^+-500,
// near-equal values (x against x + 2^-e), equal values in two forms, zeros.
#include "dexrot/bracket.hpp"
#include "dexrot/surd.hpp"

#include <gtest/gtest.h>

#include <random>

using namespace dexrot;

namespace {

using Q = Rational;
using C = CppRational;

C to_cpp(const Q& q) { return C(q.str()); }

Surd<C> to_cpp(const Surd<Q>& s) { return Surd<C>(to_cpp(s.rational_part()), to_cpp(s.coefficient()), to_cpp(s.radicand())); }

/// A random rational of about `bits` bits of numerator and denominator, times 2^shift.
Q random_rational(std::mt19937_64& rng, int bits, int shift) {
  auto big = [&](int b) {
    boost::multiprecision::mpz_int v = 0;
    for (int i = 0; i < b; i += 30) v = (v << 30) + (rng() & ((1u << 30) - 1));
    return v;
  };
  Q v(big(bits) + 1, big(bits) + 1);
  if (rng() & 1) v = -v;
  if (shift > 0) v *= Q(boost::multiprecision::mpz_int(1) << shift);
  if (shift < 0) v /= Q(boost::multiprecision::mpz_int(1) << -shift);
  return v;
}

Surd<Q> random_surd(std::mt19937_64& rng) {
  const int bits = 1 + static_cast<int>(rng() % 400);
  const int shifts[] = {0, 0, 0, 40, -40, 480, -480, 499, -499, 520, -520, 900};
  auto shift = [&] { return shifts[rng() % std::size(shifts)]; };
  Q a = rng() % 5 == 0 ? Q(0) : random_rational(rng, bits, shift());
  Q b = rng() % 5 == 0 ? Q(0) : random_rational(rng, bits, shift());
  Q r = random_rational(rng, bits, shift());
  if (r < 0) r = -r;
  return Surd<Q>(a, b, r);
}

}  // namespace

TEST(SurdFilter, SignsAndComparisonsAreTheExactOnes) {
  std::mt19937_64 rng(20261220);
  int decided = 0;
  for (int n = 0; n < 4000; ++n) {
    Surd<Q> x = random_surd(rng), y = random_surd(rng);
    // Near-equal and equal partners: y = x + 2^-e, y = x in another form.
    switch (n % 4) {
      case 1: y = x + Surd<Q>(Q(1) / Q(boost::multiprecision::mpz_int(1) << (rng() % 200))); break;
      case 2: y = x * Surd<Q>(Q(4)) / Surd<Q>(Q(4)); break;
      default: break;
    }
    const Surd<C> xc = to_cpp(x), yc = to_cpp(y);
    ASSERT_EQ(x.sign(), xc.sign()) << x;
    ASSERT_EQ(compare(x, y), compare(xc, yc)) << x << " vs " << y;
    if (filtered_surd_compare(x.rational_part(), x.coefficient(), x.radicand(), y.rational_part(), y.coefficient(),
                              y.radicand()))
      ++decided;
  }
  // The filter must decide many of them (else it is not doing its work). It
  // leaves the equal pairs (n % 4 == 2), the near-equal ones below about
  // 2^-50 relative, and entries beyond 2^+-500 (shifts 520, 900): about a
  // fifth of the 4000 are left for it (measured 814).
  EXPECT_GT(decided, 600);
}

TEST(SurdFilter, HugeRadicandsAreScaledNotRefused) {
  // 7 sqrt(2^600 * 3) against 7 * 2^300 sqrt(3) + 2^280: radicand of 600 bits.
  const Q big = Q(boost::multiprecision::mpz_int(1) << 600) * 3;
  const Q root = Q(boost::multiprecision::mpz_int(1) << 300);
  ASSERT_TRUE(filtered_surd_sign(Q(-1), Q(7), big).has_value());
  EXPECT_EQ(*filtered_surd_sign(Q(-1), Q(7), big), Sign::positive);
  auto c = filtered_surd_compare(Q(0), Q(7), big, Q(boost::multiprecision::mpz_int(1) << 280), Q(7 * root), Q(3));
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(*c, Comparison::smaller);
  // Out of range (2^900): no answer from the filter, the exact one from compare.
  const Q huge = Q(boost::multiprecision::mpz_int(1) << 900);
  EXPECT_FALSE(filtered_surd_sign(huge, Q(1), Q(2)).has_value());
  EXPECT_EQ(Surd<Q>(huge, Q(-1), Q(2)).sign(), Sign::positive);
  // Equal values: never decided by the filter, equal by the exact test.
  EXPECT_FALSE(filtered_surd_compare(Q(1), Q(2), Q(3), Q(1), Q(2), Q(3)).has_value());
  EXPECT_EQ(compare(Surd<Q>(Q(1), Q(2), Q(3)), Surd<Q>(Q(1), Q(2), Q(3))), Comparison::equal);
}

TEST(SurdFilter, BracketsAndSimplestStopsAreTheExactOnes) {
  // bracket.hpp decides its bisections against one surd through SurdAgainst
  // (the surd's interval computed once): brackets and the simplest rational
  // short of x must be cpp_rational's (never filtered), bit for bit, also for
  // rationals (exact ties of the bisection) and surds with cancellation.
  std::mt19937_64 rng(1219);
  for (int n = 0; n < 300; ++n) {
    Surd<Q> x = random_surd(rng);
    if (n % 5 == 1) x = Surd<Q>(random_rational(rng, 20, 0));  // a rational: the bisection can hit it exactly
    if (n % 5 == 2) {  // a + b sqrt(r) with a close to -b sqrt(r): |x| far below its terms
      const Q r = Q(2 + rng() % 1000);
      const auto [lo, hi] = bracket_magnitude(Surd<Q>(Q(0), Q(1), r), 80);
      x = Surd<Q>(-lo, Q(1), r);
    }
    if (x.sign() == Sign::zero) continue;
    const Surd<C> xc = to_cpp(x);
    for (int bits : {8, 32, 60}) {  // 60: the bisection ends inside the interval of x (about 2^-52 wide)
      const auto [lo, hi] = bracket_magnitude(x, bits);
      const auto [loc, hic] = bracket_magnitude(xc, bits);
      ASSERT_EQ(to_cpp(lo), loc) << x << " bits " << bits;
      ASSERT_EQ(to_cpp(hi), hic) << x << " bits " << bits;
      ASSERT_EQ(to_cpp(simplest_short_of(x, bits)), simplest_short_of(xc, bits)) << x;
    }
  }
}
