// small_rational.hpp - SmallRational, the oracle's fast exact field (field.hpp).
//
// Hybrid storage: a value is either small, a reduced fraction n/d of 64-bit
// integers (d > 0, gcd(n, d) = 1, |n| <= INT64_MAX so negation never
// overflows), or big, an mpq_rational on the heap, used exactly when the
// value does not fit the small form (so each value has one representation).
// Small operands are combined in __int128 (Knuth, TAOCP 4.5.1: add with the
// gcd of the denominators, multiply with cross-cancelled factors), which
// cannot overflow; a result that does not fit 64 bits, and every operation
// with a big operand, is recomputed in mpq and demoted back when it fits.
// Every operation is therefore exact and gives the same rational as mpq.
#pragma once

#include "dexrot/field.hpp"

#include <gmp.h>

#include <compare>
#include <cstdint>
#include <limits>
#include <memory>
#include <ostream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <type_traits>

namespace dexrot {

class SmallRational {
 public:
  SmallRational() noexcept = default;
  template <class I>
    requires std::is_integral_v<I>
  SmallRational(I v) {  // NOLINT: implicit, like the other backends
    if constexpr (std::is_signed_v<I>) {
      if (v != std::numeric_limits<std::int64_t>::min() || sizeof(I) < 8) {
        n_ = static_cast<std::int64_t>(v);
        return;
      }
      assign(Rational(static_cast<long>(v)));
    } else {
      if (static_cast<std::uint64_t>(v) <= static_cast<std::uint64_t>(max)) {
        n_ = static_cast<std::int64_t>(v);
        return;
      }
      assign(Rational(static_cast<unsigned long>(v)));
    }
  }
  explicit SmallRational(const Rational& q) { assign(Rational(q)); }
  explicit SmallRational(Rational&& q) { assign(std::move(q)); }

  SmallRational(const SmallRational& o) : n_(o.n_), d_(o.d_), big_(o.big_ ? new Rational(*o.big_) : nullptr) {}
  SmallRational(SmallRational&&) noexcept = default;
  SmallRational& operator=(const SmallRational& o) {
    if (this != &o) {
      n_ = o.n_;
      d_ = o.d_;
      big_.reset(o.big_ ? new Rational(*o.big_) : nullptr);
    }
    return *this;
  }
  SmallRational& operator=(SmallRational&&) noexcept = default;

  /// True iff the value is held as two 64-bit integers.
  bool is_small() const { return !big_; }
  /// The same value as mpq.
  Rational to_mpq() const {
    if (big_) return *big_;
    Rational q;
    mpq_set_si(q.backend().data(), n_, static_cast<unsigned long>(d_));
    return q;
  }
  /// Small form only: numerator and denominator.
  std::int64_t small_num() const { return n_; }
  std::int64_t small_den() const { return d_; }
  const Rational* big() const { return big_.get(); }

  /// Lowest terms "p/q", or "p" when q = 1 (to_text of field.hpp).
  std::string text() const {
    if (big_) return to_text(*big_);
    return d_ == 1 ? std::to_string(n_) : std::to_string(n_) + "/" + std::to_string(d_);
  }

  friend SmallRational operator-(const SmallRational& a) {
    if (a.big_) return SmallRational(Rational(-*a.big_));
    return raw(-a.n_, a.d_);
  }
  friend SmallRational operator+(const SmallRational& a, const SmallRational& b) {
    if (!a.big_ && !b.big_) {
      if (a.d_ == 1 && b.d_ == 1) return from_int128(static_cast<__int128>(a.n_) + b.n_, 1, a, b, op_add);
      return add_small(a.n_, a.d_, b.n_, b.d_, a, b, op_add);
    }
    return in_mpq(a, b, op_add);
  }
  friend SmallRational operator-(const SmallRational& a, const SmallRational& b) {
    if (!a.big_ && !b.big_) {
      if (a.d_ == 1 && b.d_ == 1) return from_int128(static_cast<__int128>(a.n_) - b.n_, 1, a, b, op_sub);
      return add_small(a.n_, a.d_, -b.n_, b.d_, a, b, op_sub);
    }
    return in_mpq(a, b, op_sub);
  }
  friend SmallRational operator*(const SmallRational& a, const SmallRational& b) {
    if (!a.big_ && !b.big_) return mul_small(a.n_, a.d_, b.n_, b.d_, a, b, op_mul);
    return in_mpq(a, b, op_mul);
  }
  friend SmallRational operator/(const SmallRational& a, const SmallRational& b) {
    if (b.is_zero()) throw std::overflow_error("Division by zero.");  // as mpq_rational
    if (!a.big_ && !b.big_) {
      // a * (1/b): 1/b = sign(n_b) d_b / |n_b|, in lowest terms already.
      std::int64_t bn = b.n_ < 0 ? -b.d_ : b.d_, bd = b.n_ < 0 ? -b.n_ : b.n_;
      return mul_small(a.n_, a.d_, bn, bd, a, b, op_div);
    }
    return in_mpq(a, b, op_div);
  }
  SmallRational& operator+=(const SmallRational& b) { return *this = *this + b; }
  SmallRational& operator-=(const SmallRational& b) { return *this = *this - b; }
  SmallRational& operator*=(const SmallRational& b) { return *this = *this * b; }
  SmallRational& operator/=(const SmallRational& b) { return *this = *this / b; }

  friend bool operator==(const SmallRational& a, const SmallRational& b) {
    if (!a.big_ && !b.big_) return a.n_ == b.n_ && a.d_ == b.d_;
    if (a.big_ && b.big_) return *a.big_ == *b.big_;
    return false;  // one representation per value: small never equals big
  }
  friend std::strong_ordering operator<=>(const SmallRational& a, const SmallRational& b) {
    int c;
    if (!a.big_ && !b.big_) {
      if (a.d_ == b.d_) return a.n_ <=> b.n_;
      __int128 l = static_cast<__int128>(a.n_) * b.d_, r = static_cast<__int128>(b.n_) * a.d_;
      c = (l > r) - (l < r);
    } else {
      c = mpq_cmp(a.to_mpq().backend().data(), b.to_mpq().backend().data());
    }
    return c < 0 ? std::strong_ordering::less : c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal;
  }

  /// c = (1 - t^2)/(1 + t^2) and s = 2t/(1 + t^2) (angle.hpp) for a small
  /// t = n/d, from the integers: with w = n^2 + d^2, c = (d^2 - n^2)/w and
  /// s = 2nd/w. As gcd(n, d) = 1, gcd(d^2 - n^2, w) and gcd(2nd, w) divide 2,
  /// and they are 2 exactly when n and d are both odd (w even): one halving
  /// gives lowest terms. False (c, s untouched) when t is big or |n| or d is
  /// 2^31 or more.
  static bool half_tangent_cos_sin(const SmallRational& t, SmallRational& c, SmallRational& s) {
    if (t.big_ || magnitude(t.n_) >= (1LL << 31) || t.d_ >= (1LL << 31)) return false;  // then n^2 + d^2 < 2^63
    std::int64_t n2 = t.n_ * t.n_, d2 = t.d_ * t.d_, w = n2 + d2, sn = 2 * t.n_ * t.d_, cn = d2 - n2;
    if ((t.n_ & t.d_ & 1) != 0) {
      w /= 2;
      sn /= 2;
      cn /= 2;
    }
    c = raw(cn, w);
    s = raw(sn, w);
    return true;
  }

  /// negative, zero or positive.
  Sign sign() const { return sign_from_int(big_ ? mpq_sgn(big_->backend().data()) : n_); }
  bool is_zero() const { return !big_ && n_ == 0; }

  friend std::ostream& operator<<(std::ostream& os, const SmallRational& x) { return os << x.text(); }

 private:
  static constexpr std::int64_t max = std::numeric_limits<std::int64_t>::max();
  enum Op { op_add, op_sub, op_mul, op_div };

  static SmallRational raw(std::int64_t n, std::int64_t d) {
    SmallRational r;
    r.n_ = n;
    r.d_ = d;
    return r;
  }
  static bool fits(__int128 v) { return v >= -static_cast<__int128>(max) && v <= max; }

  /// Binary gcd of two 64-bit magnitudes (gcd(0, b) = b). A 1 on either side
  /// (an integer's denominator) answers at once; the loop (Stein's, as in
  /// Lemire's "faster binary gcd") takes |a - b| and min(a, b) without a
  /// branch, so its steps do not wait on mispredicted swaps.
  static std::uint64_t gcd(std::uint64_t a, std::uint64_t b) {
    if (a == 0) return b;
    if (b == 0) return a;
    if (a == 1 || b == 1) return 1;
    const int shift = __builtin_ctzll(a | b);
    a >>= __builtin_ctzll(a);
    b >>= __builtin_ctzll(b);
    while (a != b) {  // both odd
      const std::uint64_t lo = a < b ? a : b, diff = a < b ? b - a : a - b;  // diff even, nonzero
      a = lo;
      b = diff >> __builtin_ctzll(diff);
    }
    return a << shift;
  }
  static std::uint64_t magnitude(std::int64_t v) { return v < 0 ? 0 - static_cast<std::uint64_t>(v) : v; }

  /// n/d reduced (d > 0); the mpq recomputation when it does not fit.
  static SmallRational from_int128(__int128 n, __int128 d, const SmallRational& a, const SmallRational& b, Op op) {
    if (fits(n) && d <= max) return raw(static_cast<std::int64_t>(n), static_cast<std::int64_t>(d));
    return in_mpq(a, b, op);
  }
  /// a op b computed in mpq (an operand big, or a result beyond 64 bits).
  [[gnu::noinline, gnu::cold]] static SmallRational in_mpq(const SmallRational& a, const SmallRational& b, Op op) {
    Rational qa = a.to_mpq(), qb = b.to_mpq();
    switch (op) {
      case op_add: return SmallRational(Rational(qa + qb));
      case op_sub: return SmallRational(Rational(qa - qb));
      case op_mul: return SmallRational(Rational(qa * qb));
      case op_div: break;
    }
    return SmallRational(Rational(qa / qb));
  }

  /// n1/d1 + n2/d2 in lowest terms (Knuth 4.5.1): with g = gcd(d1, d2),
  /// t = n1 (d2/g) + n2 (d1/g) and g2 = gcd(t, g), the sum is (t/g2) / ((d1/g)(d2/g2)).
  /// gcd(t, g) = gcd(|t| mod g, g), and the divisions by g2 != 1 are done in
  /// 64 bits when |t| fits (no __int128 library division on the common path).
  static SmallRational add_small(std::int64_t n1, std::int64_t d1, std::int64_t n2, std::int64_t d2,
                                 const SmallRational& a, const SmallRational& b, Op op) {
    const std::uint64_t g = gcd(d1, d2);
    if (g == 1) {
      __int128 t = static_cast<__int128>(n1) * d2 + static_cast<__int128>(n2) * d1;
      return from_int128(t, static_cast<__int128>(d1) * d2, a, b, op);
    }
    const std::int64_t d1g = static_cast<std::int64_t>(static_cast<std::uint64_t>(d1) / g);
    __int128 t = static_cast<__int128>(n1) * static_cast<std::int64_t>(static_cast<std::uint64_t>(d2) / g) +
                 static_cast<__int128>(n2) * d1g;
    if (t == 0) return SmallRational();
    const unsigned __int128 mt = t < 0 ? -static_cast<unsigned __int128>(t) : static_cast<unsigned __int128>(t);
    const bool t64 = mt <= static_cast<std::uint64_t>(max);
    const std::uint64_t g2 = gcd(t64 ? static_cast<std::uint64_t>(mt) % g : static_cast<std::uint64_t>(mt % g), g);
    if (g2 != 1) {
      if (t64) t = static_cast<std::int64_t>(t) / static_cast<std::int64_t>(g2);
      else t /= static_cast<std::int64_t>(g2);
      d2 = static_cast<std::int64_t>(static_cast<std::uint64_t>(d2) / g2);
    }
    return from_int128(t, static_cast<__int128>(d1g) * d2, a, b, op);
  }

  /// (n1/d1) (n2/d2) in lowest terms: cancel gcd(n1, d2) and gcd(n2, d1) first
  /// (no division when a gcd is 1).
  static SmallRational mul_small(std::int64_t n1, std::int64_t d1, std::int64_t n2, std::int64_t d2,
                                 const SmallRational& a, const SmallRational& b, Op op) {
    if (n1 == 0 || n2 == 0) return SmallRational();
    if (d1 == 1 && d2 == 1) {
      std::int64_t p;
      if (!__builtin_mul_overflow(n1, n2, &p) && p != std::numeric_limits<std::int64_t>::min()) return raw(p, 1);
      return from_int128(static_cast<__int128>(n1) * n2, 1, a, b, op);
    }
    cancel(n1, d2);
    cancel(n2, d1);
    return from_int128(static_cast<__int128>(n1) * n2, static_cast<__int128>(d1) * d2, a, b, op);
  }
  /// Divides n and d (> 0) by gcd(n, d).
  static void cancel(std::int64_t& n, std::int64_t& d) {
    const std::uint64_t g = gcd(magnitude(n), d);
    if (g == 1) return;
    n /= static_cast<std::int64_t>(g);
    d = static_cast<std::int64_t>(static_cast<std::uint64_t>(d) / g);
  }

  /// Takes an mpq value: small when it fits, else big.
  void assign(Rational&& q) {
    const mpq_t& m = q.backend().data();
    if (mpz_fits_slong_p(mpq_numref(m)) && mpz_fits_slong_p(mpq_denref(m)) &&
        mpz_cmp_si(mpq_numref(m), -max) >= 0) {
      n_ = mpz_get_si(mpq_numref(m));
      d_ = mpz_get_si(mpq_denref(m));
      big_.reset();
    } else {
      big_.reset(new Rational(std::move(q)));
    }
  }

  std::int64_t n_ = 0, d_ = 1;
  std::unique_ptr<Rational> big_;
};

static_assert(sizeof(long) == 8, "SmallRational moves values through GMP's long functions");

/// sign_of (field.hpp) without a comparison against a stored zero.
inline Sign sign_of(const SmallRational& x) { return x.sign(); }

template <>
inline std::string to_text<SmallRational>(const SmallRational& x) {
  return x.text();
}

/// parse_rational (field.hpp) for SmallRational: "[+-]digits" and
/// "[+-]digits/digits" with at most 18 digits per part are read directly
/// (exact in 64 bits); everything else, including every error, goes through
/// the mpq reader, so values and error messages are those of mpq.
template <>
inline SmallRational parse_rational<SmallRational>(std::string_view text) {
  auto read = [&](std::size_t from, std::size_t& end, std::int64_t& out) {
    end = from;
    std::uint64_t v = 0;  // up to 19 digits: below 10^19 < 2^64, no overflow
    while (end < text.size() && text[end] >= '0' && text[end] <= '9' && end - from < 19)
      v = v * 10 + static_cast<std::uint64_t>(text[end++] - '0');
    out = static_cast<std::int64_t>(v % 1000000000000000000ULL);  // only used when <= 18 digits
    return end > from && end - from <= 18;
  };
  std::size_t pos = (!text.empty() && (text[0] == '-' || text[0] == '+')) ? 1 : 0;
  std::size_t e1 = 0, e2 = 0;
  std::int64_t n = 0, d = 1;
  bool ok = read(pos, e1, n);
  if (ok && e1 != text.size()) ok = text[e1] == '/' && read(e1 + 1, e2, d) && e2 == text.size() && d != 0;
  if (!ok) return SmallRational(parse_rational<Rational>(text));
  if (pos == 1 && text[0] == '-') n = -n;
  return SmallRational(n) / SmallRational(d);
}

}  // namespace dexrot

// The filtered orientation on SmallRational (every user of the type gets it).
#include "dexrot/interval_filter.hpp"

// The rotation of a half-angle tangent from its integers (every user gets it too).
#include "dexrot/angle.hpp"

namespace dexrot {

template <>
inline Rotation<SmallRational> rotation_from_half_tangent<SmallRational>(const SmallRational& t) {
  Rotation<SmallRational> r;
  if (SmallRational::half_tangent_cos_sin(t, r.c, r.s)) return r;
  return field_rotation_from_half_tangent(t);
}

}  // namespace dexrot
