// decimal.hpp - exact to decimal, for drawing only (draw.cpp's ROUNDING note):
// fixed-point text of a rational by integer division, and rationals near a
// square root or a surd by integer square roots. No float or double.
#pragma once

#include "dexrot/surd.hpp"
#include "dexrot/vec2.hpp"

#include <string>

namespace dexrot::tool::drawing {

using Q = Rational;
using V = Vec2<Q>;
using Int = decltype(boost::multiprecision::numerator(Q()));

/// 10^k.
Int pow10(int k);
/// floor(a / b) for b > 0 (Boost's integer division truncates towards zero).
Int floor_div(const Int& a, const Int& b);
/// floor(x).
Int floor_of(const Q& x);
/// floor(sqrt(x)) for x >= 0: the exact integer square root of floor(x).
Int isqrt_floor(const Q& x);
/// scaled / 10^digits as fixed-point text, trailing zeros dropped.
std::string fixed_text(const Int& scaled, int digits);
/// x rounded to `digits` decimals (round half up), as text.
std::string decimal(const Q& x, int digits = 2);
/// A rational within 10^-digits of sqrt(x) (x >= 0), below it.
Q approx_sqrt(const Q& x, int digits = 6);
/// A rational within about eps of the surd a + b sqrt(r) (presentation only).
Q approx_surd(const Surd<Q>& v, const Q& eps);
/// An approximately unit vector along d != 0 (presentation only).
V unit_approx(const V& d);

}  // namespace dexrot::tool::drawing
