// interval_filter.hpp - the orientation predicate for SmallRational, and the
// signs and comparisons of surds a + b sqrt(r) over mpq (surd.hpp; at the end,
// with their own range conditions) (the one
// floating-point file of core/, exempted by name in tools/check_layers.sh; its
// outward steps are tested in fuzz/float_orientation_test: it decides signs
// only, never a value).
//
// A point (xn/xd, yn/yd) (xd, yd > 0) has the homogeneous coordinates
// (X, Y, W) = (xn yd, yn xd, xd yd), W > 0. det(b - a, c - a) is the 3x3
// determinant with rows (x, y, 1); scaling row i by W_i > 0 scales it by
// W_a W_b W_c > 0, so its sign is that of D = det[(X, Y, W)_a; _b; _c]
// = W_a (X_b Y_c - X_c Y_b) - W_b (X_a Y_c - X_c Y_a) + W_c (X_a Y_b - X_b Y_a).
// The sign is decided in stages, each exact or falling through:
//  1. all six coordinates integers below 2^62 in magnitude: det(b - a, c - a)
//     in __int128 (differences < 2^63, products < 2^126);
//  2. all nine entries X, Y, W (64-bit products, overflow-checked) below
//     2^62 in magnitude: D exactly in two __int128 words (sign_192 below;
//     |minors| <= 2^125, |D| < 2^189);
//  3. all six fractions with |n|, d <= 2^53: the interval filter below;
//  4. otherwise, or when the filter contains 0: D in a fixed 512-bit integer
//     (entries < 2^126, minors < 2^253, |D| < 2^381), no heap allocation.
// A coordinate held as mpq (big) goes to the generic exact determinant.
//
// Why the interval filter is an enclosure (stage 3). n and d are exact
// doubles (<= 2^53), so n / d is one IEEE operation. After every +, -, * and /
// (never fused: each rounded result passes through bit_cast in widen_* before
// any further arithmetic, so -ffp-contract cannot form an FMA across it; for
// clang, which honours it, FP_CONTRACT is also off in them) the lower bound is
// moved one double down and the upper one up. In any IEEE rounding mode (so also if
// someone changed it) the result r of one operation is one of the two doubles
// bracketing the exact value v, so v lies in [prev(r), next(r)], provided no
// overflow and no underflow. Neither can happen: magnitudes stay below 2^111
// (inputs <= 2^53, differences <= 2^55, products <= 2^110); an exact 0 is
// widened to +-2^-400 (a coarser, still valid, outward step), and every
// nonzero value is at least 2^-54 (inputs), 2^-107 (differences of such),
// 2^-800 (products) and 2^-852 (the final difference), far above the least
// normal 2^-1022, so subnormals, flush-to-zero and denormals-are-zero never
// matter. An interval not containing 0 therefore has the exact sign.
// (Boost.Interval's rounded_arith_opp, which switches the FPU to upward
// rounding, was tried first and gave wrong signs under g++ -O2 without
// -frounding-math, which a header-only core cannot impose.) x86-64 SSE2
// arithmetic is assumed (no x87 double rounding: FLT_EVAL_METHOD 0, checked).
#pragma once

#include "dexrot/small_rational.hpp"
#include "dexrot/vec2.hpp"

#include <boost/multiprecision/cpp_int.hpp>

#include <bit>
#include <cfloat>
#include <cmath>
#include <cstdint>
#include <optional>

// No contraction of a * b + c into an FMA in the filter's operations (clang
// honours the pragma per block; g++ ignores it, where the bit_cast barrier of
// the header comment is what prevents fusion).
#ifdef __clang__
#define DEXROT_NO_FP_CONTRACT _Pragma("STDC FP_CONTRACT OFF")
#else
#define DEXROT_NO_FP_CONTRACT
#endif

static_assert(FLT_EVAL_METHOD == 0, "interval_filter.hpp assumes double arithmetic in double (no x87)");

namespace dexrot {

namespace filter_detail {

/// The outward step for an exact 0 (see the header comment).
inline constexpr double zero_step = 0x1p-400;

/// The next double above a finite r, or zero_step for r = +-0 (branchless:
/// the bit pattern moves one away from 0 for r > 0, one towards it for r < 0).
[[gnu::always_inline]] inline double widen_up(double r) {
  // Unsigned, so the step wraps instead of overflowing (for -0 the bit
  // pattern is INT64_MIN; its neighbour is discarded below anyway).
  auto bits = std::bit_cast<std::uint64_t>(r);
  double next = std::bit_cast<double>(bits + 1 - ((bits >> 63) << 1));
  return (bits << 1) == 0 ? zero_step : next;  // +0 and -0
}
[[gnu::always_inline]] inline double widen_down(double r) { return -widen_up(-r); }

/// A closed interval [lo, hi] of doubles containing one exact value.
struct FilterInterval {
  double lo, hi;
  [[gnu::always_inline]] friend FilterInterval operator+(const FilterInterval& a, const FilterInterval& b) {
    DEXROT_NO_FP_CONTRACT
    return {widen_down(a.lo + b.lo), widen_up(a.hi + b.hi)};
  }
  [[gnu::always_inline]] friend FilterInterval operator-(const FilterInterval& a, const FilterInterval& b) {
    DEXROT_NO_FP_CONTRACT
    return {widen_down(a.lo - b.hi), widen_up(a.hi - b.lo)};
  }
  [[gnu::always_inline]] friend FilterInterval operator*(const FilterInterval& a, const FilterInterval& b) {
    DEXROT_NO_FP_CONTRACT
    double p0 = a.lo * b.lo, p1 = a.lo * b.hi, p2 = a.hi * b.lo, p3 = a.hi * b.hi;
    double lo = p0 < p1 ? p0 : p1, hi = p0 < p1 ? p1 : p0;
    double lo2 = p2 < p3 ? p2 : p3, hi2 = p2 < p3 ? p3 : p2;
    return {widen_down(lo < lo2 ? lo : lo2), widen_up(hi < hi2 ? hi2 : hi)};
  }
};
#undef DEXROT_NO_FP_CONTRACT

inline constexpr std::int64_t exact_double_limit = std::int64_t(1) << 53;
inline constexpr std::int64_t int128_limit = std::int64_t(1) << 62;

inline bool small_integer(const SmallRational& x) {
  return x.small_den() == 1 && x.small_num() < int128_limit && x.small_num() > -int128_limit;
}
inline bool exact_double_fraction(const SmallRational& x) {
  return x.small_den() <= exact_double_limit && x.small_num() <= exact_double_limit &&
         x.small_num() >= -exact_double_limit;
}
/// An interval containing x (precondition: exact_double_fraction(x), so n
/// and d are exact doubles and n / d is one rounding away from x).
[[gnu::always_inline]] inline FilterInterval enclose(const SmallRational& x) {
  double n = static_cast<double>(x.small_num());
  if (x.small_den() == 1) return {n, n};
  double q = n / static_cast<double>(x.small_den());
  return {widen_down(q), widen_up(q)};
}

/// A point's homogeneous coordinates (header comment), exact.
struct Homogeneous {
  __int128 X, Y, W;
};
inline Homogeneous homogeneous(const Point2<SmallRational>& p) {
  return {static_cast<__int128>(p.x.small_num()) * p.y.small_den(),
          static_cast<__int128>(p.y.small_num()) * p.x.small_den(),
          static_cast<__int128>(p.x.small_den()) * p.y.small_den()};
}

/// Stage 2's entries in 64 bits; false unless all three are below 2^62.
struct Homogeneous64 {
  std::int64_t X, Y, W;
};
inline bool homogeneous_below_2_62(const Point2<SmallRational>& p, Homogeneous64& h) {
  constexpr std::uint64_t limit = std::uint64_t(1) << 62;
  bool overflow = __builtin_mul_overflow(p.x.small_num(), p.y.small_den(), &h.X);
  overflow |= __builtin_mul_overflow(p.y.small_num(), p.x.small_den(), &h.Y);
  overflow |= __builtin_mul_overflow(p.x.small_den(), p.y.small_den(), &h.W);
  return !overflow && static_cast<std::uint64_t>(h.X) + limit < 2 * limit &&
         static_cast<std::uint64_t>(h.Y) + limit < 2 * limit && static_cast<std::uint64_t>(h.W) < limit;
}

/// Stage 2: the sign of D for entries below 2^62. Each term W m (m a minor,
/// |m| <= 2^125) is split at 2^64: m = m_hi 2^64 + m_lo (m_hi = m >> 64 in
/// [-2^61, 2^61], 0 <= m_lo < 2^64), W m_lo = l_hi 2^64 + l_lo; then
/// D = S_hi 2^64 + S_lo with S_hi = sum(+-(W m_hi + l_hi)) (|S_hi| < 2^126)
/// and S_lo = sum(+-l_lo) (|S_lo| < 2^66), all exact in __int128; moving
/// S_lo's floor(S_lo / 2^64) into S_hi leaves 0 <= S_lo < 2^64, so D's sign
/// is S_hi's, or S_lo's when S_hi = 0.
inline Sign sign_192(const Homogeneous64& a, const Homogeneous64& b, const Homogeneous64& c) {
  __int128 hi = 0, lo = 0;
  auto term = [&](std::int64_t w, const Homogeneous64& p, const Homogeneous64& q, bool negative) {
    __int128 m = static_cast<__int128>(p.X) * q.Y - static_cast<__int128>(q.X) * p.Y;
    auto m_lo = static_cast<std::uint64_t>(m);
    auto m_hi = static_cast<std::int64_t>(m >> 64);
    unsigned __int128 l = static_cast<unsigned __int128>(static_cast<std::uint64_t>(w)) * m_lo;
    __int128 t_hi = static_cast<__int128>(w) * m_hi + static_cast<std::int64_t>(l >> 64);
    __int128 t_lo = static_cast<std::uint64_t>(l);
    hi += negative ? -t_hi : t_hi;
    lo += negative ? -t_lo : t_lo;
  };
  term(a.W, b, c, false);
  term(b.W, a, c, true);
  term(c.W, a, b, false);
  hi += lo >> 64;  // arithmetic shift: the floor
  lo = static_cast<std::uint64_t>(lo);
  return hi != 0 ? (hi > 0 ? Sign::positive : Sign::negative) : (lo != 0 ? Sign::positive : Sign::zero);
}

/// Stage 4: the sign of D in 512 bits (unchecked is safe: |D| < 2^381).
using Int512 = boost::multiprecision::number<
    boost::multiprecision::cpp_int_backend<512, 512, boost::multiprecision::signed_magnitude,
                                           boost::multiprecision::unchecked, void>,
    boost::multiprecision::et_off>;
[[gnu::noinline]] inline Sign sign_512(const Point2<SmallRational>& pa, const Point2<SmallRational>& pb,
                                      const Point2<SmallRational>& pc) {
  Homogeneous a = homogeneous(pa), b = homogeneous(pb), c = homogeneous(pc);
  auto minor = [](const Homogeneous& p, const Homogeneous& q) {
    return Int512(p.X) * Int512(q.Y) - Int512(q.X) * Int512(p.Y);
  };
  Int512 d = Int512(a.W) * minor(b, c) - Int512(b.W) * minor(a, c) + Int512(c.W) * minor(a, b);
  return sign_from_int(d.sign());
}

/// An interval containing sqrt(v) for every v >= 0 of x (sqrt is correctly
/// rounded in IEEE, so one outward step each side suffices).
inline FilterInterval sqrt_of(const FilterInterval& x) {
  double lo = x.lo > 0 ? std::sqrt(x.lo) : 0.0;
  return {lo > 0 ? widen_down(lo) : 0.0, widen_up(std::sqrt(x.hi > 0 ? x.hi : 0.0))};
}

/// Surd signs (surd.hpp) for mpq. floor(log2 |q|) within one, from bit lengths.
inline long log2_size(const mpq_t q) {
  return static_cast<long>(mpz_sizeinbase(mpq_numref(q), 2)) - static_cast<long>(mpz_sizeinbase(mpq_denref(q), 2));
}

/// An interval containing the rational q when it is 0 or of magnitude within
/// (2^-501, 2^501); false otherwise. mpq_get_d is within one ulp (GMP
/// truncates towards zero), so [prev(d), next(d)] holds q.
inline bool enclose_mpq(const mpq_t q, FilterInterval& out) {
  if (mpq_sgn(q) == 0) {
    out = {0.0, 0.0};
    return true;
  }
  long bits = log2_size(q);
  if (bits > 500 || bits < -500) return false;
  double d = mpq_get_d(q);
  out = {widen_down(d), widen_up(d)};
  return true;
}

/// An interval containing a + b sqrt(r) (r >= 0), or false when an entry is
/// out of range. A radicand far from 1 (canonical radicands are integers, often
/// of hundreds of bits) is scaled exactly first: b sqrt(r) = (b 2^k) sqrt(r 4^-k).
/// Then |a|, |b'|, r' lie in (2^-501, 2^501) (or are 0), sqrt(r') in
/// (2^-251, 2^251), so every value lies in (2^-752, 2^752) or is an exact 0
/// of a difference of doubles (granularity at least 2^-804): no overflow, no
/// subnormal (the conditions of the header comment).
inline bool surd_interval(const Rational& a, const Rational& b, const Rational& r, FilterInterval& out) {
  FilterInterval ia, ib, ir;
  if (!enclose_mpq(a.backend().data(), ia)) return false;
  const mpq_t& rq = r.backend().data();
  const long rbits = mpq_sgn(rq) == 0 ? 0 : log2_size(rq);
  if (rbits > 400 || rbits < -400) {
    const long k = rbits / 2;
    mpq_t bs, rs;
    mpq_init(bs);
    mpq_init(rs);
    if (k > 0) {
      mpq_mul_2exp(bs, b.backend().data(), static_cast<mp_bitcnt_t>(k));
      mpq_div_2exp(rs, rq, static_cast<mp_bitcnt_t>(2 * k));
    } else {
      mpq_div_2exp(bs, b.backend().data(), static_cast<mp_bitcnt_t>(-k));
      mpq_mul_2exp(rs, rq, static_cast<mp_bitcnt_t>(-2 * k));
    }
    const bool ok = enclose_mpq(bs, ib) && enclose_mpq(rs, ir);
    mpq_clear(bs);
    mpq_clear(rs);
    if (!ok) return false;
  } else if (!enclose_mpq(b.backend().data(), ib) || !enclose_mpq(rq, ir)) {
    return false;
  }
  out = ia + ib * sqrt_of(ir);
  return true;
}

/// a + b sqrt(r) with a, b of opposite signs (a root of a quadratic near 0:
/// the two terms cancel, and their intervals would lose the bits that
/// cancel): (a^2 - b^2 r) / (a - b sqrt(r)), the numerator exact, the
/// denominator without cancellation. False when a value leaves the range
/// of surd_interval or the quotient leaves the normal doubles.
inline bool cancelling_interval(const Rational& a, const Rational& b, const Rational& r, FilterInterval& out) {
  const Rational num = a * a - b * b * r;
  FilterInterval n, d;
  if (!enclose_mpq(num.backend().data(), n) || !surd_interval(a, Rational(-b), r, d)) return false;
  if (!(d.lo > 0 || d.hi < 0)) return false;
  const double q[4] = {n.lo / d.lo, n.lo / d.hi, n.hi / d.lo, n.hi / d.hi};
  double lo = q[0], hi = q[0];
  for (double v : q) {
    if (!(std::fabs(v) < 0x1p1000) || (v != 0 && std::fabs(v) < 0x1p-1000)) return false;
    lo = v < lo ? v : lo;
    hi = v > hi ? v : hi;
  }
  out = {widen_down(lo), widen_up(hi)};  // each quotient correctly rounded
  return true;
}

}  // namespace filter_detail

/// The sign of a + b sqrt(r) (r >= 0) for mpq, when the interval filter is
/// sure of it; nullopt sends the caller to the exact test (surd.hpp). Any
/// other number type: never filtered (the template below).
inline std::optional<Sign> filtered_surd_sign(const Rational& a, const Rational& b, const Rational& r) {
  filter_detail::FilterInterval v;
  if (!filter_detail::surd_interval(a, b, r, v)) return std::nullopt;
  if (v.lo > 0) return Sign::positive;
  if (v.hi < 0) return Sign::negative;
  return std::nullopt;
}
template <class FT>
std::optional<Sign> filtered_surd_sign(const FT&, const FT&, const FT&) {
  return std::nullopt;
}

/// x = a1 + b1 sqrt(r1) against y = a2 + b2 sqrt(r2) for mpq when the two
/// intervals are disjoint; nullopt otherwise (then the exact comparison).
inline std::optional<Comparison> filtered_surd_compare(const Rational& a1, const Rational& b1, const Rational& r1,
                                                      const Rational& a2, const Rational& b2, const Rational& r2) {
  filter_detail::FilterInterval x, y;
  if (!filter_detail::surd_interval(a1, b1, r1, x) || !filter_detail::surd_interval(a2, b2, r2, y)) return std::nullopt;
  if (x.hi < y.lo) return Comparison::smaller;
  if (y.hi < x.lo) return Comparison::larger;
  return std::nullopt;
}
template <class FT>
std::optional<Comparison> filtered_surd_compare(const FT&, const FT&, const FT&, const FT&, const FT&, const FT&) {
  return std::nullopt;
}

/// Orientation of (a, b, c) on SmallRational: left_turn, collinear or
/// right_turn; the same answer as the generic orientation (vec2.hpp).
inline Orientation orientation(const Point2<SmallRational>& a, const Point2<SmallRational>& b,
                       const Point2<SmallRational>& c) {
  using namespace filter_detail;
  if (!(a.x.is_small() && a.y.is_small() && b.x.is_small() && b.y.is_small() && c.x.is_small() && c.y.is_small()))
    return sign_of(cross(b - a, c - a));
  if (small_integer(a.x) && small_integer(a.y) && small_integer(b.x) && small_integer(b.y) && small_integer(c.x) &&
      small_integer(c.y)) {
    __int128 ux = static_cast<__int128>(b.x.small_num()) - a.x.small_num();
    __int128 uy = static_cast<__int128>(b.y.small_num()) - a.y.small_num();
    __int128 vx = static_cast<__int128>(c.x.small_num()) - a.x.small_num();
    __int128 vy = static_cast<__int128>(c.y.small_num()) - a.y.small_num();
    __int128 l = ux * vy, r = uy * vx;
    return l > r ? Orientation::left_turn : (l < r ? Orientation::right_turn : Orientation::collinear);
  }
  Homogeneous64 ha, hb, hc;
  if (homogeneous_below_2_62(a, ha) & homogeneous_below_2_62(b, hb) & homogeneous_below_2_62(c, hc))
    return sign_192(ha, hb, hc);
  if (exact_double_fraction(a.x) && exact_double_fraction(a.y) && exact_double_fraction(b.x) &&
      exact_double_fraction(b.y) && exact_double_fraction(c.x) && exact_double_fraction(c.y)) {
    FilterInterval ax = enclose(a.x), ay = enclose(a.y);
    FilterInterval det = (enclose(b.x) - ax) * (enclose(c.y) - ay) - (enclose(b.y) - ay) * (enclose(c.x) - ax);
    if (det.lo > 0) return Orientation::left_turn;
    if (det.hi < 0) return Orientation::right_turn;
  }
  return sign_512(a, b, c);
}

}  // namespace dexrot
