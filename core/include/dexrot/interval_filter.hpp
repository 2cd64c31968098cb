// interval_filter.hpp - the filtered orientation predicate for SmallRational
// (the one floating-point file of core/, exempted by name in
// tools/check_layers.sh: it decides signs only, never a value).
//
// The sign of det(b - a, c - a) is decided, as CGAL's Epeck filter does, in
// three stages, each exact or falling through:
//  1. all six coordinates small integers below 2^62 in magnitude: the
//     determinant in __int128 (differences < 2^63, products < 2^126);
//  2. all six small fractions with |n|, d <= 2^53 (exact doubles): interval
//     arithmetic with outward rounding. Each operation is computed in the
//     default round-to-nearest mode, whose result lies within half an ulp of
//     the exact one, and each bound is then moved one ulp outwards (next_down /
//     next_up on the bit pattern), so every interval contains the exact value
//     and an interval not containing 0 has the exact sign. (Boost.Interval's
//     rounded_arith_opp, which switches the FPU to upward rounding, was tried
//     first and gave wrong signs on the degenerate tests of
//     small_rational_test.cpp under g++ -O2: without -frounding-math, which a
//     header-only core cannot impose, g++ assumes round-to-nearest throughout.)
//     A non-finite bound (overflow) leaves the decision to stage 3;
//  3. otherwise, or when the interval contains 0: the exact SmallRational
//     determinant.
#pragma once

#include "dexrot/small_rational.hpp"
#include "dexrot/vec2.hpp"

#include <bit>
#include <cstdint>
#include <limits>

namespace dexrot {

namespace filter_detail {

/// The next double below / above a finite x (the bounds of an outward
/// rounding; +-0 step to the smallest subnormal of the other side).
inline double next_up(double x) {
  if (x == 0) return std::numeric_limits<double>::denorm_min();
  auto bits = std::bit_cast<std::uint64_t>(x);
  return std::bit_cast<double>(x > 0 ? bits + 1 : bits - 1);
}
inline double next_down(double x) { return -next_up(-x); }

/// A closed interval [lo, hi] of doubles containing one exact value.
struct FilterInterval {
  double lo, hi;
  friend FilterInterval operator-(const FilterInterval& a, const FilterInterval& b) {
    return {next_down(a.lo - b.hi), next_up(a.hi - b.lo)};
  }
  friend FilterInterval operator*(const FilterInterval& a, const FilterInterval& b) {
    double p[4] = {a.lo * b.lo, a.lo * b.hi, a.hi * b.lo, a.hi * b.hi};
    double lo = p[0], hi = p[0];
    for (double v : p) {
      lo = v < lo ? v : lo;
      hi = v > hi ? v : hi;
    }
    return {next_down(lo), next_up(hi)};
  }
  bool finite() const { return lo - lo == 0 && hi - hi == 0; }  // false for inf and nan
};

inline constexpr std::int64_t exact_double_limit = std::int64_t(1) << 53;
inline constexpr std::int64_t int128_limit = std::int64_t(1) << 62;

inline bool small_integer(const SmallRational& x) {
  return x.is_small() && x.small_den() == 1 && x.small_num() < int128_limit && x.small_num() > -int128_limit;
}
inline bool exact_double_fraction(const SmallRational& x) {
  return x.is_small() && x.small_den() <= exact_double_limit && x.small_num() <= exact_double_limit &&
         x.small_num() >= -exact_double_limit;
}
/// An interval containing x (precondition: exact_double_fraction(x), so n
/// and d are exact doubles and n / d is one rounding away from x).
inline FilterInterval enclose(const SmallRational& x) {
  double n = static_cast<double>(x.small_num());
  if (x.small_den() == 1) return {n, n};
  double q = n / static_cast<double>(x.small_den());
  return {next_down(q), next_up(q)};
}

}  // namespace filter_detail

/// Orientation of (a, b, c) on SmallRational: +1 left turn, 0 collinear, -1
/// right turn; the same answer as the generic orientation (vec2.hpp).
inline int orientation(const Point2<SmallRational>& a, const Point2<SmallRational>& b,
                       const Point2<SmallRational>& c) {
  using namespace filter_detail;
  if (small_integer(a.x) && small_integer(a.y) && small_integer(b.x) && small_integer(b.y) && small_integer(c.x) &&
      small_integer(c.y)) {
    __int128 ux = static_cast<__int128>(b.x.small_num()) - a.x.small_num();
    __int128 uy = static_cast<__int128>(b.y.small_num()) - a.y.small_num();
    __int128 vx = static_cast<__int128>(c.x.small_num()) - a.x.small_num();
    __int128 vy = static_cast<__int128>(c.y.small_num()) - a.y.small_num();
    __int128 l = ux * vy, r = uy * vx;
    return (l > r) - (l < r);
  }
  if (exact_double_fraction(a.x) && exact_double_fraction(a.y) && exact_double_fraction(b.x) &&
      exact_double_fraction(b.y) && exact_double_fraction(c.x) && exact_double_fraction(c.y)) {
    FilterInterval ax = enclose(a.x), ay = enclose(a.y);
    FilterInterval det = (enclose(b.x) - ax) * (enclose(c.y) - ay) - (enclose(b.y) - ay) * (enclose(c.x) - ax);
    if (det.finite()) {
      if (det.lo > 0) return 1;
      if (det.hi < 0) return -1;
    }
  }
  return sign_of(cross(b - a, c - a));
}

}  // namespace dexrot
