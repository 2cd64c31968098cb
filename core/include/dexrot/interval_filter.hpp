// interval_filter.hpp - the filtered orientation predicate for SmallRational
// (the one floating-point file of core/, exempted by name in
// tools/check_layers.sh: it decides signs only, never a value).
//
// The sign of det(b - a, c - a) is decided, as CGAL's Epeck filter does, in
// three stages, each exact or falling through:
//  1. all six coordinates small integers below 2^62 in magnitude: the
//     determinant in __int128 (differences < 2^63, products < 2^126);
//  2. all six small fractions with |n|, d <= 2^53 (exact doubles): interval
//     arithmetic in Boost.Interval with directed rounding (rounded_arith_opp:
//     the FPU rounds upward inside the guard, lower bounds are negated upper
//     bounds). Each coordinate's interval is n / d rounded both ways, so it
//     contains the exact value; every interval operation keeps containment, so
//     an interval not containing 0 has the exact sign;
//  3. otherwise, or when the interval contains 0: the exact SmallRational
//     determinant.
#pragma once

#include "dexrot/small_rational.hpp"
#include "dexrot/vec2.hpp"

#include <boost/numeric/interval.hpp>

#include <cstdint>

namespace dexrot {

namespace filter_detail {

namespace bi = boost::numeric::interval_lib;
// The guard sets the rounding direction once per predicate; the operations
// themselves leave it alone (save_state_nothing).
using Interval = boost::numeric::interval<
    double, bi::policies<bi::save_state_nothing<bi::rounded_arith_opp<double>>, bi::checking_no_nan<double>>>;
using RoundingGuard = bi::save_state<bi::rounded_arith_opp<double>>;

inline constexpr std::int64_t exact_double_limit = std::int64_t(1) << 53;
inline constexpr std::int64_t int128_limit = std::int64_t(1) << 62;

inline bool small_integer(const SmallRational& x) {
  return x.is_small() && x.small_den() == 1 && x.small_num() < int128_limit && x.small_num() > -int128_limit;
}
inline bool exact_double_fraction(const SmallRational& x) {
  return x.is_small() && x.small_den() <= exact_double_limit && x.small_num() <= exact_double_limit &&
         x.small_num() >= -exact_double_limit;
}
/// An interval containing x (precondition: exact_double_fraction(x), guard held).
inline Interval enclose(const SmallRational& x) {
  return Interval(static_cast<double>(x.small_num())) / Interval(static_cast<double>(x.small_den()));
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
    int s = 0;
    {
      RoundingGuard guard;
      Interval ax = enclose(a.x), ay = enclose(a.y);
      Interval det = (enclose(b.x) - ax) * (enclose(c.y) - ay) - (enclose(b.y) - ay) * (enclose(c.x) - ax);
      if (det.lower() > 0)
        s = 1;
      else if (det.upper() < 0)
        s = -1;
    }
    if (s != 0) return s;
  }
  return sign_of(cross(b - a, c - a));
}

}  // namespace dexrot
