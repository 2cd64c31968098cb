// dual.hpp - dual numbers a + b eps, eps^2 = 0, over an exact field.
//
// Running a field-only computation on Dual<FT> with input t0 + eps returns the
// value and its exact derivative in t at t0 (forward-mode differentiation with
// no rounding). Corollary 1.1 (the instantaneous centre) is checked this way.
// Division needs a nonzero real part; Dual is not ordered, so only the
// coordinate-layer constructions accept it.
#pragma once

#include "dexrot/field.hpp"

#include <ostream>

namespace dexrot {

template <class FT>
struct Dual {
  FT a{0}, b{0};  ///< value and derivative

  Dual() = default;
  Dual(int v) : a(v), b(0) {}  // NOLINT: constants such as FT(1) in generic code
  Dual(FT v, FT d = FT(0)) : a(std::move(v)), b(std::move(d)) {}

  friend Dual operator+(const Dual& x, const Dual& y) { return {x.a + y.a, x.b + y.b}; }
  friend Dual operator-(const Dual& x, const Dual& y) { return {x.a - y.a, x.b - y.b}; }
  friend Dual operator-(const Dual& x) { return {-x.a, -x.b}; }
  friend Dual operator*(const Dual& x, const Dual& y) { return {x.a * y.a, x.a * y.b + x.b * y.a}; }
  friend Dual operator/(const Dual& x, const Dual& y) {
    return {x.a / y.a, (x.b * y.a - x.a * y.b) / (y.a * y.a)};
  }
  friend bool operator==(const Dual& x, const Dual& y) { return x.a == y.a && x.b == y.b; }
  friend std::ostream& operator<<(std::ostream& os, const Dual& x) { return os << x.a << " + " << x.b << " eps"; }
};

}  // namespace dexrot
