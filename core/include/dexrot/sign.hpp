// sign.hpp - typed three-way answers: Sign, Orientation, Comparison (SPEC 1,
// "Numbers": every predicate is an exact sign test).
//
// Modelled on CGAL's Sign / Orientation / Comparison_result (Kernel_23,
// enum.h): one enum of -1, 0, +1, with Orientation and Comparison as aliases
// of it, so a comparison is the sign of a difference and a left turn is a
// positive determinant, and a three-way answer is never a bare int. The
// number appears only where it is needed (JSON, arithmetic): to_int.
#pragma once

#include <ostream>

namespace dexrot {

/// The sign of an element of an ordered field. The other names are CGAL's
/// (LEFT_TURN == POSITIVE, SMALLER == NEGATIVE, ...): they are the same values.
enum class Sign : signed char {
  negative = -1,
  zero = 0,
  positive = 1,
  // Orientation of (a, b, c): the sign of det(b - a, c - a).
  right_turn = negative,
  collinear = zero,
  left_turn = positive,
  // Comparison of x with y: the sign of x - y.
  smaller = negative,
  equal = zero,
  larger = positive,
};

/// Orientation of three points (CGAL's Orientation): right_turn, collinear, left_turn.
using Orientation = Sign;
/// Three-way comparison (CGAL's Comparison_result): smaller, equal, larger.
using Comparison = Sign;

/// -1, 0 or +1.
constexpr int to_int(Sign s) { return static_cast<int>(s); }

/// The sign of an integer (a count or a difference of counts).
constexpr Sign sign_from_int(long long v) { return v > 0 ? Sign::positive : (v < 0 ? Sign::negative : Sign::zero); }

/// The opposite sign (CGAL's opposite).
constexpr Sign operator-(Sign s) { return static_cast<Sign>(-to_int(s)); }

/// The sign of a product.
constexpr Sign operator*(Sign a, Sign b) { return static_cast<Sign>(to_int(a) * to_int(b)); }

/// x compared with y through the order alone (< of an ordered FT).
template <class FT>
Comparison compare(const FT& x, const FT& y) {
  return x < y ? Comparison::smaller : (y < x ? Comparison::larger : Comparison::equal);
}

/// "negative", "zero" or "positive" (test messages; JSON writes to_int).
inline std::ostream& operator<<(std::ostream& os, Sign s) {
  switch (s) {
    case Sign::negative: return os << "negative";
    case Sign::zero: return os << "zero";
    case Sign::positive: return os << "positive";
  }
  return os << "Sign(" << to_int(s) << ")";
}

}  // namespace dexrot
