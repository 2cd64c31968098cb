// angle.hpp - exact rotations and exact angle values (SPEC 1, "Pose").
//
// A rotation is exact when its cosine and sine are rational: from a half-angle
// tangent t, cos = (1-t^2)/(1+t^2), sin = 2t/(1+t^2). A finished angle that
// need not have a rational half-angle tangent is an AngleValue: a nonzero
// Gaussian rational z (rotation by arg z) plus a whole number of turns.
#pragma once

#include "dexrot/vec2.hpp"

#include <cstdint>
#include <type_traits>

namespace dexrot {

/// A rotation matrix [[c, -s], [s, c]] with c^2 + s^2 = 1, counterclockwise by
/// theta when s > 0.
template <class FT>
struct Rotation {
  FT c{1}, s{0};

  Vec2<FT> apply(const Vec2<FT>& v) const { return {c * v.x - s * v.y, s * v.x + c * v.y}; }
  Vec2<FT> apply_inverse(const Vec2<FT>& v) const { return {c * v.x + s * v.y, -s * v.x + c * v.y}; }
  Rotation inverse() const { return {c, -s}; }
  friend Rotation operator*(const Rotation& a, const Rotation& b) {
    return {a.c * b.c - a.s * b.s, a.s * b.c + a.c * b.s};
  }
  friend bool operator==(const Rotation& a, const Rotation& b) { return a.c == b.c && a.s == b.s; }
};

/// The rotation by theta with tan(theta/2) = t (SPEC 1), by field operations.
template <class FT>
Rotation<FT> field_rotation_from_half_tangent(const FT& t) {
  FT d = FT(1) + t * t;
  return {(FT(1) - t * t) / d, (FT(2) * t) / d};
}

/// The same rotation; a number type may specialize it with a faster exact
/// way (SmallRational does, small_rational.hpp).
template <class FT>
Rotation<FT> rotation_from_half_tangent(const FT& t) {
  return field_rotation_from_half_tangent(t);
}

/// Which half of the circle arg(z) lies in: 0 for [0, pi), 1 for [pi, 2 pi).
template <class FT>
int half_of(const Vec2<FT>& z) {
  Sign sy = sign_of(z.y);
  return (sy == Sign::positive || (sy == Sign::zero && sign_of(z.x) == Sign::positive)) ? 0 : 1;
}

/// Compares arg(a) with arg(b), both taken in [0, 2 pi): smaller, equal, larger.
template <class FT>
Comparison compare_arg(const Vec2<FT>& a, const Vec2<FT>& b) {
  int ha = half_of(a), hb = half_of(b);
  if (ha != hb) return compare(ha, hb);
  return -sign_of(cross(a, b));  // cross(a,b) > 0: b is ahead of a
}

/// The primitive integer vector with the direction of z != 0: z times the
/// positive rational that makes both components coprime integers (lcm of the
/// denominators over gcd of the numerators). Only arg z matters to an angle,
/// so angles keep their z primitive: a sum of m angles then has components of
/// at most the sum of the factors' digits, whatever the scale of the input.
template <class FT>
Vec2<FT> primitive_direction(const Vec2<FT>& z) {
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  using Int = std::decay_t<decltype(numerator(z.x))>;
  if (sign_of(z.x) == Sign::zero || sign_of(z.y) == Sign::zero)
    return {FT(to_int(sign_of(z.x))), FT(to_int(sign_of(z.y)))};
  Int dx = denominator(z.x), dy = denominator(z.y);
  Int l = dx / boost::multiprecision::gcd(dx, dy) * dy;
  Int x = numerator(z.x) * (l / dx), y = numerator(z.y) * (l / dy);
  Int g = boost::multiprecision::gcd(Int(boost::multiprecision::abs(x)), Int(boost::multiprecision::abs(y)));
  return {FT(Int(x / g)), FT(Int(y / g))};
}

/// An exact angle: turns * 2 pi + arg(z), arg(z) in [0, 2 pi), z != 0. The
/// operations below return z as a primitive integer vector (primitive_direction).
template <class FT>
struct AngleValue {
  Vec2<FT> z{FT(1), FT(0)};
  std::int64_t turns = 0;

  static AngleValue zero() { return {}; }

  /// The angle of a rational rotation given by its half-angle tangent; lies in (-pi, pi).
  static AngleValue from_half_tangent(const FT& t) {
    return {primitive_direction(Vec2<FT>(FT(1) - t * t, FT(2) * t)), sign_of(t) == Sign::negative ? -1 : 0};
  }

  /// The angle in [0, 2 pi) of direction z (z != 0).
  static AngleValue from_direction(const Vec2<FT>& dir) { return {primitive_direction(dir), 0}; }

  /// The same angle with z primitive.
  AngleValue reduced() const { return {primitive_direction(z), turns}; }

  friend AngleValue operator+(const AngleValue& a, const AngleValue& b) {
    Vec2<FT> z = primitive_direction(Vec2<FT>{a.z.x * b.z.x - a.z.y * b.z.y, a.z.x * b.z.y + a.z.y * b.z.x});
    // arg(a) + arg(b) >= 2 pi exactly when the product's argument wrapped below arg(a).
    std::int64_t carry = compare_arg(z, a.z) == Comparison::smaller ? 1 : 0;
    return {z, a.turns + b.turns + carry};
  }

  friend AngleValue operator-(const AngleValue& a) {
    // -(k 2pi + phi) = (-k-1) 2pi + (2pi - phi), or -k 2pi when phi = 0.
    Vec2<FT> zc = primitive_direction(Vec2<FT>{a.z.x, -a.z.y});
    bool phi_zero = sign_of(a.z.y) == Sign::zero && sign_of(a.z.x) == Sign::positive;
    return {zc, phi_zero ? -a.turns : -a.turns - 1};
  }

  friend AngleValue operator-(const AngleValue& a, const AngleValue& b) { return a + (-b); }

  /// smaller, equal, larger as a <, ==, > b.
  friend Comparison compare(const AngleValue& a, const AngleValue& b) {
    if (a.turns != b.turns) return dexrot::compare(a.turns, b.turns);
    return compare_arg(a.z, b.z);
  }
  friend bool operator==(const AngleValue& a, const AngleValue& b) { return compare(a, b) == Comparison::equal; }
  friend bool operator<(const AngleValue& a, const AngleValue& b) { return compare(a, b) == Comparison::smaller; }
  friend bool operator<=(const AngleValue& a, const AngleValue& b) { return compare(a, b) != Comparison::larger; }
};

}  // namespace dexrot
