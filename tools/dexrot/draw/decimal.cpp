// decimal.cpp - exact rationals to decimals for drawing (see decimal.hpp).
#include "decimal.hpp"

namespace dexrot::tool::drawing {

Int pow10(int k) {
  Int p(1);
  for (int a = 0; a < k; ++a) p *= 10;
  return p;
}

/// floor(a / b) for b > 0 (Boost's integer division truncates towards zero).
Int floor_div(const Int& a, const Int& b) {
  Int q = a / b;
  if (a % b != 0 && a < 0) q -= 1;
  return q;
}

Int floor_of(const Q& x) { return floor_div(boost::multiprecision::numerator(x), boost::multiprecision::denominator(x)); }

/// floor(sqrt(x)) for x >= 0: the exact integer square root of floor(x).
Int isqrt_floor(const Q& x) {
  if (sign_of(x) != Sign::positive) return Int(0);
  return boost::multiprecision::sqrt(floor_of(x));
}

/// The fixed-point decimal text of round(x * 10^digits) / 10^digits, trailing zeros dropped.
std::string fixed_text(const Int& scaled, int digits) {
  bool negative = scaled < 0;
  std::string s = (negative ? Int(-scaled) : scaled).str();
  if (static_cast<int>(s.size()) <= digits) s = std::string(digits + 1 - s.size(), '0') + s;
  std::string whole = s.substr(0, s.size() - digits), frac = s.substr(s.size() - digits);
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  std::string out = whole + (frac.empty() ? "" : "." + frac);
  return (negative && out != "0") ? "-" + out : out;
}

/// x rounded half up to `digits` decimals.
std::string decimal(const Q& x, int digits) {
  Q scaled = x * Q(pow10(digits));
  return fixed_text(floor_of(scaled + Q(1, 2)), digits);
}

/// A rational within 10^-digits of sqrt(x) (x >= 0), below it.
Q approx_sqrt(const Q& x, int digits) {
  Int s = pow10(digits);
  return Q(isqrt_floor(x * Q(s * s)), s);
}

/// A rational within about eps of the surd a + b sqrt(r) (presentation only).
Q approx_surd(const Surd<Q>& v, const Q& eps) {
  if (v.is_rational()) return v.rational_part();
  const Q& b = v.coefficient();
  Q part = Q(isqrt_floor(b * b * v.radicand() / (eps * eps))) * eps;
  return v.rational_part() + (sign_of(b) == Sign::negative ? Q(-part) : part);
}

/// An approximately unit vector along d != 0 (presentation only).
V unit_approx(const V& d) {
  Q ax = abs(d.x), ay = abs(d.y);
  Q m = ax < ay ? ay : ax;
  if (sign_of(m) == Sign::zero) return {Q(0), Q(0)};
  V e = d / m;  // largest component +-1: |e|^2 in [1, 2]
  return e / approx_sqrt(squared_length(e), 9);
}

}  // namespace dexrot::tool::drawing
