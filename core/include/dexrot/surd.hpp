// surd.hpp - exact real quadratic numbers a + b*sqrt(r) over an exact ordered
// field FT (SPEC 1, "Numbers": a root of a quadratic with rational
// coefficients, with an exact sign test and never a tolerance).
//
//   Surd<FT>          a + b*sqrt(r), a, b, r in FT, r >= 0. Canonical form (made
//                     by the constructor and canonical()): when the value is
//                     rational, b = r = 0; otherwise r is a positive integer
//                     that is not a square, chosen from the value alone
//                     (square_split of the numerator times the denominator
//                     of b^2 r), so equal values have equal (a, b, r); r is
//                     square-free under square_split's guarantee (field.hpp). Arithmetic (+ - * /) is exact
//                     between surds of one quadratic field Q(sqrt r) (rationals
//                     mix with anything; sqrt(8) and sqrt(2) are recognised as
//                     one field); mixing two different fields throws
//                     std::domain_error. Comparison works between ANY two surds.
//   compare(x, y)     smaller, equal, larger (sign.hpp), exact, also for different radicands.
//   quadratic_roots   the real roots of A t^2 + B t + C = 0 as surds, ascending,
//                     with multiplicity and the sign of the polynomial's slope.
//   ExtendedSurd<FT>  a surd or -infinity / +infinity (a half-angle tangent
//                     t = tan(theta/2) of theta = -pi / +pi).
//   bracket(x, w)     rational lo <= x <= hi with hi - lo <= w (exact bisection).
//
// The comparison of p + q sqrt(r1) against w sqrt(r2) (different radicands):
// the sign of A = p + q sqrt(r1) comes from the one-root test; B = w sqrt(r2).
// If the signs agree or one is zero the sum's sign is plain; otherwise the
// larger magnitude wins, decided by A^2 - B^2 = (p^2 + q^2 r1 - w^2 r2) +
// 2 p q sqrt(r1), again a one-root test.
#pragma once

#include "dexrot/field.hpp"
#include "dexrot/interval_filter.hpp"

#include <optional>
#include <ostream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dexrot {

/// The square root of x when x is the square of an element of FT (a rational
/// square: numerator and denominator in lowest terms are integer squares);
/// nullopt otherwise (also for x < 0).
template <class FT>
std::optional<FT> exact_sqrt(const FT& x) {
  if (sign_of(x) == Sign::negative) return std::nullopt;
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  auto n = numerator(x);
  auto d = denominator(x);
  decltype(n) rn = boost::multiprecision::sqrt(n);
  if (rn * rn != n) return std::nullopt;
  decltype(d) rd = boost::multiprecision::sqrt(d);
  if (rd * rd != d) return std::nullopt;
  return FT(rn, rd);
}

/// Sign of A + B from the signs sa, sb of the terms; when they are opposite
/// the larger magnitude wins, decided by squares() = sign of A^2 - B^2.
template <class Squares>
Sign sign_of_sum(Sign sa, Sign sb, Squares squares) {
  if (sb == Sign::zero) return sa;
  if (sa == Sign::zero || sa == sb) return sb;
  Sign c = squares();
  return c == Sign::positive ? sa : (c == Sign::negative ? sb : Sign::zero);
}

/// Sign of a + b*sqrt(r) for r >= 0 (the one-root test).
template <class FT>
Sign sign_of_surd(const FT& a, const FT& b, const FT& r) {
  if (auto s = filtered_surd_sign(a, b, r)) return *s;  // mpq: interval filter, exact below when in doubt
  Sign sa = sign_of(a);
  Sign sb = sign_of(r) == Sign::zero ? Sign::zero : sign_of(b);
  return sign_of_sum(sa, sb, [&] { return sign_of(FT(a * a - b * b * r)); });
}

template <class FT>
class Surd {
 public:
  Surd() : a_(0), b_(0), r_(0) {}
  Surd(int v) : a_(v), b_(0), r_(0) {}  // NOLINT: constants such as Surd{0} in generic code
  Surd(const FT& v) : a_(v), b_(0), r_(0) {}  // NOLINT: rationals embed implicitly
  /// a + b*sqrt(r). Throws std::domain_error for r < 0. Normalises: a rational
  /// square r (or b = 0 or r = 0) folds into the rational part.
  Surd(const FT& a, const FT& b, const FT& r) : a_(a), b_(b), r_(r) {
    if (sign_of(r_) == Sign::negative) throw std::domain_error("Surd: negative radicand");
    normalise();
  }

  const FT& rational_part() const { return a_; }
  const FT& coefficient() const { return b_; }
  /// 0 for a rational value, else a non-square positive element of FT.
  const FT& radicand() const { return r_; }
  bool is_rational() const { return sign_of(b_) == Sign::zero; }
  /// The value when it is rational.
  std::optional<FT> rational() const {
    if (is_rational()) return a_;
    return std::nullopt;
  }

  Sign sign() const { return sign_of_surd(a_, b_, r_); }
  Surd conjugate() const { return raw(a_, FT(-b_), r_); }

  friend Surd operator-(const Surd& x) { return raw(FT(-x.a_), FT(-x.b_), x.r_); }
  friend Surd operator+(const Surd& x, const Surd& y) {
    FT r, bx, by;
    common_field(x, y, r, bx, by);
    return raw(FT(x.a_ + y.a_), FT(bx + by), r);
  }
  friend Surd operator-(const Surd& x, const Surd& y) { return x + (-y); }
  friend Surd operator*(const Surd& x, const Surd& y) {
    FT r, bx, by;
    common_field(x, y, r, bx, by);
    return raw(FT(x.a_ * y.a_ + bx * by * r), FT(x.a_ * by + bx * y.a_), r);
  }
  friend Surd operator/(const Surd& x, const Surd& y) {
    // y != 0 in canonical form (r not a square) gives a^2 - b^2 r != 0.
    FT norm = y.a_ * y.a_ - y.b_ * y.b_ * y.r_;
    if (sign_of(norm) == Sign::zero) throw std::domain_error("Surd: division by zero");
    Surd q = x * y.conjugate();
    return raw(FT(q.a_ / norm), FT(q.b_ / norm), q.r_);
  }
  Surd& operator+=(const Surd& y) { return *this = *this + y; }
  Surd& operator-=(const Surd& y) { return *this = *this - y; }
  Surd& operator*=(const Surd& y) { return *this = *this * y; }
  Surd& operator/=(const Surd& y) { return *this = *this / y; }

  /// smaller, equal, larger as x <, ==, > y. Exact for any two radicands.
  friend Comparison compare(const Surd& x, const Surd& y) {
    if (auto c = filtered_surd_compare(x.a_, x.b_, x.r_, y.a_, y.b_, y.r_)) return *c;  // mpq: disjoint intervals
    // sign of p + q sqrt(r1) + w sqrt(r2)
    const FT p = x.a_ - y.a_;
    const FT& q = x.b_;
    const FT& r1 = x.r_;
    const FT w = -y.b_;
    const FT& r2 = y.r_;
    Sign sA = sign_of_surd(p, q, r1);
    Sign sB = sign_of(w) * sign_of(r2);
    // |A| vs |B|: A^2 - B^2 = (p^2 + q^2 r1 - w^2 r2) + 2 p q sqrt(r1)
    return sign_of_sum(sA, sB, [&] { return sign_of_surd(FT(p * p + q * q * r1 - w * w * r2), FT(2 * p * q), r1); });
  }
  friend bool operator==(const Surd& x, const Surd& y) { return compare(x, y) == Comparison::equal; }
  friend bool operator!=(const Surd& x, const Surd& y) { return compare(x, y) != Comparison::equal; }
  friend bool operator<(const Surd& x, const Surd& y) { return compare(x, y) == Comparison::smaller; }
  friend bool operator<=(const Surd& x, const Surd& y) { return compare(x, y) != Comparison::larger; }
  friend bool operator>(const Surd& x, const Surd& y) { return compare(x, y) == Comparison::larger; }
  friend bool operator>=(const Surd& x, const Surd& y) { return compare(x, y) != Comparison::smaller; }

  /// "a", or "a + b*sqrt(r)" with lowest-terms rationals.
  std::string text() const {
    if (is_rational()) return to_text(a_);
    Surd c = canonical();
    return to_text(c.a_) + " + " + to_text(c.b_) + "*sqrt(" + to_text(c.r_) + ")";
  }
  friend std::ostream& operator<<(std::ostream& os, const Surd& x) { return os << x.text(); }

 private:
  static Surd raw(FT a, FT b, FT r) {  // no square test: r is already canonical
    Surd s;
    s.a_ = std::move(a);
    s.b_ = std::move(b);
    s.r_ = std::move(r);
    if (sign_of(s.b_) == Sign::zero || sign_of(s.r_) == Sign::zero) {
      s.b_ = 0;
      s.r_ = 0;
    }
    return s;
  }

  void normalise() {
    if (sign_of(b_) == Sign::zero || sign_of(r_) == Sign::zero) {
      b_ = 0;
      r_ = 0;
      return;
    }
    // Over a field that is not Q (multiquadratic.hpp) the surd stays as given:
    // its sign and comparisons are exact all the same (sign_of_surd).
    if constexpr (RationalField<FT>) canonicalise();
  }

  void canonicalise() {
    // The canonical form: y = b sqrt(r) is determined by the value (x = a + y
    // with a, y^2 rational, y irrational), so q = y^2 = b^2 r is too. With
    // q = n/d in lowest terms, sqrt(q) = sqrt(n d)/d, and square_split(n d) =
    // core * root^2 gives y = sign(b) (root/d) sqrt(core). Every step is a
    // function of q, so equal values get equal (a, b, r) (the theorem behind
    // "unique"); r = core is square-free under square_split's guarantee.
    using boost::multiprecision::denominator;
    using boost::multiprecision::numerator;
    FT q = b_ * b_ * r_;
    auto d = denominator(q);
    auto split = square_split(decltype(d)(numerator(q) * d));
    FT scale(split.root, d);
    if (sign_of(b_) == Sign::negative) scale = -scale;
    if (split.core == 1) {  // r is a rational square: y = scale is rational
      a_ = a_ + scale;
      b_ = 0;
      r_ = 0;
      return;
    }
    b_ = scale;
    r_ = FT(split.core);
  }

 public:
  /// The same value in canonical form (the constructor's form). Arithmetic
  /// results keep an operand's radicand, which is canonical for the value only
  /// when that radicand is square-free: print canonical(), not the raw parts.
  Surd canonical() const { return is_rational() ? *this : Surd(a_, b_, r_); }

 private:
  /// Writes x and y as elements of one field Q(sqrt r): x.b_ sqrt(x.r_) = bx
  /// sqrt(r), y.b_ sqrt(y.r_) = by sqrt(r).
  static void common_field(const Surd& x, const Surd& y, FT& r, FT& bx, FT& by) {
    if (x.is_rational()) {
      r = y.r_, bx = 0, by = y.b_;
    } else if (y.is_rational() || y.r_ == x.r_) {
      r = x.r_, bx = x.b_, by = y.b_;
    } else if (auto m = exact_sqrt(FT(y.r_ / x.r_))) {
      r = x.r_, bx = x.b_, by = y.b_ * *m;  // sqrt(y.r) = m sqrt(x.r)
    } else {
      throw std::domain_error("Surd: arithmetic between sqrt(" + to_text(x.r_) + ") and sqrt(" +
                              to_text(y.r_) + "), which span different quadratic fields");
    }
  }

  FT a_, b_, r_;
};

/// Rational lo <= x <= hi with hi - lo <= width (width > 0), by exact
/// bisection of sqrt(r); lo = hi = x when x is rational.
template <class FT>
std::pair<FT, FT> bracket(const Surd<FT>& x, const FT& width) {
  if (x.is_rational()) return {x.rational_part(), x.rational_part()};
  const FT& r = x.radicand();
  FT b = x.coefficient();
  FT abs_b = sign_of(b) == Sign::negative ? FT(-b) : b;
  FT lo(0), hi = r < FT(1) ? FT(1) : r;  // 0 <= sqrt(r) <= max(1, r)
  while (FT((hi - lo) * abs_b) > width) {
    FT mid = (lo + hi) / 2;
    if (FT(mid * mid) < r)
      lo = mid;
    else
      hi = mid;
  }
  FT e1 = x.rational_part() + b * lo, e2 = x.rational_part() + b * hi;
  if (e2 < e1) std::swap(e1, e2);
  return {e1, e2};
}

/// One real root of a quadratic (or linear) polynomial.
template <class FT>
struct QuadraticRoot {
  Surd<FT> value;
  int multiplicity = 1;  ///< 1 or 2
  Sign slope = Sign::zero;  ///< sign of the polynomial's derivative at the root (zero for a repeated root)
};

/// The real roots of A t^2 + B t + C, ascending.
template <class FT>
struct QuadraticRoots {
  bool identically_zero = false;  ///< A = B = C = 0: every t is a root (roots is empty)
  std::vector<QuadraticRoot<FT>> roots;
};

/// Roots of A t^2 + B t + C = 0 with A, B, C in FT: A = 0 gives the linear
/// case (one root, or none when B = 0 != C); a negative discriminant gives
/// none; a zero discriminant one root of multiplicity 2. The "root at
/// infinity" of a polynomial whose leading coefficient vanishes is not listed
/// here (callers that work projectively test A = 0 themselves).
template <class FT>
QuadraticRoots<FT> quadratic_roots(const FT& A, const FT& B, const FT& C) {
  QuadraticRoots<FT> out;
  if (sign_of(A) == Sign::zero) {
    if (sign_of(B) == Sign::zero) {
      out.identically_zero = sign_of(C) == Sign::zero;
      return out;
    }
    out.roots.push_back({Surd<FT>(FT(-C / B)), 1, sign_of(B)});
    return out;
  }
  FT D = B * B - 4 * A * C;
  Sign sd = sign_of(D);
  if (sd == Sign::negative) return out;
  FT centre = -B / (2 * A);
  if (sd == Sign::zero) {
    out.roots.push_back({Surd<FT>(centre), 2, Sign::zero});
    return out;
  }
  // t = (-B + sigma sqrt(D)) / (2A) has slope 2 A t + B = sigma sqrt(D).
  FT h = FT(1) / (2 * A);
  QuadraticRoot<FT> minus{Surd<FT>(centre, FT(-h), D), 1, Sign::negative};
  QuadraticRoot<FT> plus{Surd<FT>(centre, h, D), 1, Sign::positive};
  if (sign_of(A) == Sign::positive) {
    out.roots.push_back(minus);
    out.roots.push_back(plus);
  } else {
    out.roots.push_back(plus);
    out.roots.push_back(minus);
  }
  return out;
}

/// A surd or one of the two infinities; ordered -inf < every surd < +inf.
/// Used for the half-angle tangent t = tan(theta/2) on theta in [-pi, pi]:
/// t = +inf is theta = pi, t = -inf is theta = -pi, and t is increasing in theta.
template <class FT>
struct ExtendedSurd {
  enum class Kind { minus_infinity, finite, plus_infinity };
  Kind kind = Kind::finite;
  Surd<FT> value;  ///< meaningful when kind == finite

  ExtendedSurd() = default;
  ExtendedSurd(Surd<FT> v) : kind(Kind::finite), value(std::move(v)) {}  // NOLINT
  static ExtendedSurd plus_infinity() { return ExtendedSurd(Kind::plus_infinity); }
  static ExtendedSurd minus_infinity() { return ExtendedSurd(Kind::minus_infinity); }
  /// +inf for a positive sign, -inf for a negative one.
  static ExtendedSurd infinity(Sign sign) { return sign == Sign::positive ? plus_infinity() : minus_infinity(); }

  bool is_finite() const { return kind == Kind::finite; }
  bool is_infinite() const { return kind != Kind::finite; }
  Sign sign() const {
    if (kind == Kind::plus_infinity) return Sign::positive;
    if (kind == Kind::minus_infinity) return Sign::negative;
    return value.sign();
  }

  friend ExtendedSurd operator-(const ExtendedSurd& x) {
    if (x.kind == Kind::plus_infinity) return minus_infinity();
    if (x.kind == Kind::minus_infinity) return plus_infinity();
    return ExtendedSurd(-x.value);
  }
  friend Comparison compare(const ExtendedSurd& x, const ExtendedSurd& y) {
    auto rank = [](Kind k) { return k == Kind::minus_infinity ? -1 : (k == Kind::plus_infinity ? 1 : 0); };
    int rx = rank(x.kind), ry = rank(y.kind);
    if (rx != ry) return dexrot::compare(rx, ry);
    if (rx != 0) return Comparison::equal;
    return compare(x.value, y.value);
  }
  friend bool operator==(const ExtendedSurd& x, const ExtendedSurd& y) { return compare(x, y) == Comparison::equal; }
  friend bool operator!=(const ExtendedSurd& x, const ExtendedSurd& y) { return compare(x, y) != Comparison::equal; }
  friend bool operator<(const ExtendedSurd& x, const ExtendedSurd& y) { return compare(x, y) == Comparison::smaller; }

  std::string text() const {
    if (kind == Kind::plus_infinity) return "+inf";
    if (kind == Kind::minus_infinity) return "-inf";
    return value.text();
  }
  friend std::ostream& operator<<(std::ostream& os, const ExtendedSurd& x) { return os << x.text(); }

 private:
  explicit ExtendedSurd(Kind k) : kind(k) {}
};

}  // namespace dexrot
