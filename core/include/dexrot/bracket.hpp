// bracket.hpp - rational brackets of a surd: rationals lo < |x| < hi around a
// nonzero a + b sqrt(r), as close as asked (bisection with exact comparisons),
// and the simplest rational of an interval (continued fractions: the least
// denominator). Used where an algorithm may stop anywhere short of an
// irrational event (the non-robust gait's precalculated slip, gait.hpp: it
// stops at the simplest rational of the allowed interval, so the stop's digits
// depend on the tolerance, not on the size of the event's surd) and by the
// claim checks that sample the motion on either side of an event.
#pragma once

#include "dexrot/surd.hpp"

#include <optional>
#include <type_traits>
#include <utility>

namespace dexrot {

namespace detail {

/// floor(log2 |v|) within one, for a nonzero rational (bit lengths only).
template <class FT>
long long log2_estimate(const FT& v) {
  using boost::multiprecision::msb;
  auto n = boost::multiprecision::numerator(v), d = boost::multiprecision::denominator(v);
  if (n < 0) n = -n;
  return static_cast<long long>(msb(n)) - static_cast<long long>(msb(d));
}

/// 2^e as an exact rational.
template <class FT>
FT power_of_two(long long e) {
  FT p(1), two(2);
  for (long long b = e < 0 ? -e : e; b > 0; --b) p *= two;  // |e| is at most a few thousand here
  return e < 0 ? FT(FT(1) / p) : p;
}

}  // namespace detail

namespace detail {

/// A rational q against one fixed surd m, many times (the bisections below):
/// over mpq, m's interval (interval_filter.hpp: surd_interval) is computed once
/// and decides every q outside it; a q inside it, and every other number type,
/// takes the exact compare of surd.hpp. Same answers as compare(Surd(q), m).
template <class FT>
class SurdAgainst {
 public:
  explicit SurdAgainst(const Surd<FT>& m) : m_(m) {
    if constexpr (std::is_same_v<FT, Rational>) {
      const FT &a = m.rational_part(), &b = m.coefficient(), &r = m.radicand();
      if (sign_of(a) * sign_of(b) == Sign::negative && sign_of(r) == Sign::positive)
        filtered_ = filter_detail::cancelling_interval(a, b, r, interval_);
      else
        filtered_ = filter_detail::surd_interval(a, b, r, interval_);
    }
  }
  /// smaller, equal, larger as q <, ==, > m.
  Comparison compare_rational(const FT& q) const {
    if constexpr (std::is_same_v<FT, Rational>) {
      filter_detail::FilterInterval iq;
      if (filtered_ && filter_detail::enclose_mpq(q.backend().data(), iq)) {
        if (iq.hi < interval_.lo) return Comparison::smaller;
        if (iq.lo > interval_.hi) return Comparison::larger;
      }
    }
    return compare(Surd<FT>(q), m_);
  }

 private:
  const Surd<FT>& m_;
  bool filtered_ = false;
  filter_detail::FilterInterval interval_{0.0, 0.0};
};

/// The brackets of bracket_magnitude for two precisions bits <= fine from one
/// bisection: the coarse one is the state after `bits` halvings, finished as
/// bracket_magnitude finishes it, so each equals bracket_magnitude's own.
template <class FT>
std::pair<std::pair<FT, FT>, std::pair<FT, FT>> bracket_magnitudes(const Surd<FT>& x, int bits, int fine) {
  const Surd<FT> m = x.sign() == Sign::negative ? -x : x;
  // Dyadic ends (a power of two, then bisection), so the bracket's size is its
  // precision, not the size of x's coefficients. The start is within a few
  // bits of |x|, from bit lengths: |a + b sqrt r| is about max(|a|, |b| sqrt r)
  // when both terms have one sign, else |a^2 - b^2 r| / (|a| + |b| sqrt r).
  const FT& a = m.rational_part();
  const FT b2r = m.coefficient() * m.coefficient() * m.radicand();
  long long e = 0;
  if (sign_of(b2r) == Sign::zero) e = detail::log2_estimate(a);
  else if (sign_of(a) == Sign::zero) e = detail::log2_estimate(b2r) / 2;
  else {
    long long ea = detail::log2_estimate(a), eb = detail::log2_estimate(b2r) / 2, big = ea > eb ? ea : eb;
    e = sign_of(a) == sign_of(m.coefficient()) ? big : detail::log2_estimate(FT(a * a - b2r)) - big;
  }
  const SurdAgainst<FT> against(m);
  FT lo(0), hi = detail::power_of_two<FT>(e - 4);
  while (against.compare_rational(hi) != Comparison::larger) hi *= 2;
  while (against.compare_rational(FT(hi / 2)) == Comparison::larger) hi /= 2;  // now |x| < hi <= 2 |x|
  auto finish = [&against](FT l, FT h) {
    if (against.compare_rational(h) == Comparison::equal) h += h - l;
    if (sign_of(l) == Sign::zero) l = h / 4;
    while (against.compare_rational(l) != Comparison::smaller) l /= 2;
    return std::make_pair(l, h);
  };
  std::pair<FT, FT> coarse;
  for (int n = 0; n <= fine; ++n) {
    FT mid = (lo + hi) / 2;
    if (against.compare_rational(mid) == Comparison::smaller) lo = mid;
    else hi = mid;
    if (n == bits) coarse = finish(lo, hi);
  }
  return {coarse, finish(lo, hi)};
}

}  // namespace detail

/// Rationals 0 < lo < |x| < hi with hi - lo <= |x| 2^-bits, for x != 0.
template <class FT>
std::pair<FT, FT> bracket_magnitude(const Surd<FT>& x, int bits) {
  return detail::bracket_magnitudes(x, -1, bits).second;  // no coarse snapshot
}

/// The rational strictly between 0 and x (x != 0), within |x| 2^-bits of x.
template <class FT>
FT rational_short_of(const Surd<FT>& x, int bits) {
  FT lo = bracket_magnitude(x, bits).first;
  return x.sign() == Sign::negative ? FT(-lo) : lo;
}

/// The rational just beyond x (same sign, farther from 0), within |x| 2^-bits.
template <class FT>
FT rational_beyond(const Surd<FT>& x, int bits) {
  FT hi = bracket_magnitude(x, bits).second;
  return x.sign() == Sign::negative ? FT(-hi) : hi;
}

/// floor(x) for x >= 0.
template <class FT>
FT floor_nonnegative(const FT& x) {
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  return FT(numerator(x) / denominator(x));
}

/// The rational with the least denominator in the open (lo, hi), 0 <= lo < hi
/// (hi empty: infinity); among those the least numerator (Stern-Brocot).
template <class FT>
FT simplest_between(FT lo, std::optional<FT> hi) {
  // Continued fractions: lo < x < hi (hi empty = infinity).
  FT n = floor_nonnegative(lo) + FT(1);
  if (!hi || n < *hi) return n;
  FT f = floor_nonnegative(lo);  // lo, hi in [f, f + 1]
  std::optional<FT> inv_hi_lo;     // 1/(lo - f): infinity when lo == f
  if (f < lo) inv_hi_lo = FT(1) / (lo - f);
  return f + FT(1) / simplest_between(FT(1) / (*hi - f), inv_hi_lo);
}

/// The simplest rational (least denominator) strictly between 0 and x, within
/// |x| 2^-bits of x (x != 0 irrational or rational): the simplest of the open
/// interval (lo, lo') of two lower brackets of |x|, lo' the finer one.
template <class FT>
FT simplest_short_of(const Surd<FT>& x, int bits) {
  const auto [coarse, fine] = detail::bracket_magnitudes(x, bits, bits + 8);
  const FT& lo = coarse.first;
  const FT& lo_fine = fine.first;
  const FT s = lo < lo_fine ? simplest_between(lo, std::optional<FT>(lo_fine)) : lo;
  return x.sign() == Sign::negative ? FT(-s) : s;
}

}  // namespace dexrot
