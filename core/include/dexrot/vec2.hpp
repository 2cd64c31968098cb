// vec2.hpp - points, vectors and lines over an exact field (coordinate layer).
//
// The algebra is kept at the coordinate level, as in CGAL's *C2 functions:
// small templates any field type can run, including the dual numbers of
// dual.hpp. Predicates (sign tests) need an ordered FT; constructions do not.
#pragma once

#include "dexrot/field.hpp"

#include <array>
#include <ostream>

namespace dexrot {

template <class FT>
struct Vec2 {
  FT x{0}, y{0};

  Vec2() = default;
  Vec2(FT x_, FT y_) : x(std::move(x_)), y(std::move(y_)) {}

  friend Vec2 operator+(const Vec2& a, const Vec2& b) { return {a.x + b.x, a.y + b.y}; }
  friend Vec2 operator-(const Vec2& a, const Vec2& b) { return {a.x - b.x, a.y - b.y}; }
  friend Vec2 operator-(const Vec2& a) { return {-a.x, -a.y}; }
  friend Vec2 operator*(const FT& k, const Vec2& a) { return {k * a.x, k * a.y}; }
  friend Vec2 operator*(const Vec2& a, const FT& k) { return {a.x * k, a.y * k}; }
  friend Vec2 operator/(const Vec2& a, const FT& k) { return {a.x / k, a.y / k}; }
  friend bool operator==(const Vec2& a, const Vec2& b) { return a.x == b.x && a.y == b.y; }
  friend bool operator!=(const Vec2& a, const Vec2& b) { return !(a == b); }
  friend std::ostream& operator<<(std::ostream& os, const Vec2& a) {
    return os << '[' << a.x << ", " << a.y << ']';
  }
};

template <class FT>
using Point2 = Vec2<FT>;

template <class FT>
FT dot(const Vec2<FT>& a, const Vec2<FT>& b) {
  return a.x * b.x + a.y * b.y;
}

/// det(a, b) = a.x b.y - a.y b.x (the paper's det).
template <class FT>
FT cross(const Vec2<FT>& a, const Vec2<FT>& b) {
  return a.x * b.y - a.y * b.x;
}

template <class FT>
FT squared_length(const Vec2<FT>& a) {
  return dot(a, a);
}

/// a turned by +90 degrees.
template <class FT>
Vec2<FT> perp_ccw(const Vec2<FT>& a) {
  return {-a.y, a.x};
}

/// Orientation of (a, b, c): left_turn, collinear or right_turn (CGAL's orientation).
template <class FT>
Orientation orientation(const Point2<FT>& a, const Point2<FT>& b, const Point2<FT>& c) {
  return sign_of(cross(b - a, c - a));
}

/// A line through `point` with direction `dir` (dir != 0).
template <class FT>
struct Line2 {
  Point2<FT> point;
  Vec2<FT> dir;
};

/// Intersection of two non-parallel lines (Cramer). Caller guarantees
/// cross(l.dir, m.dir) != 0.
template <class FT>
Point2<FT> intersect(const Line2<FT>& l, const Line2<FT>& m) {
  FT lambda = cross(m.point - l.point, m.dir) / cross(l.dir, m.dir);
  return l.point + lambda * l.dir;
}

/// Foot of the perpendicular from p to line l.
template <class FT>
Point2<FT> foot(const Point2<FT>& p, const Line2<FT>& l) {
  FT lambda = dot(p - l.point, l.dir) / squared_length(l.dir);
  return l.point + lambda * l.dir;
}

/// Squared distance from p to line l.
template <class FT>
FT squared_distance(const Point2<FT>& p, const Line2<FT>& l) {
  return square(cross(l.dir, p - l.point)) / squared_length(l.dir);
}

/// The 3x3 determinant of the lines as rows (n.x, n.y, n . point), n =
/// perp(dir), i.e. n.x X + n.y Y = k: zero iff the lines are concurrent or
/// two are parallel (is_concurrent decides which; the foils print it).
template <class FT>
FT concurrency_determinant(const Line2<FT>& a, const Line2<FT>& b, const Line2<FT>& c) {
  auto row = [](const Line2<FT>& l) {
    Vec2<FT> n = perp_ccw(l.dir);
    return std::array<FT, 3>{n.x, n.y, dot(n, l.point)};
  };
  auto r0 = row(a), r1 = row(b), r2 = row(c);
  return r0[0] * (r1[1] * r2[2] - r1[2] * r2[1]) - r0[1] * (r1[0] * r2[2] - r1[2] * r2[0]) +
         r0[2] * (r1[0] * r2[1] - r1[1] * r2[0]);
}

/// True iff the three lines pass through one common point (none parallel to
/// another is not required: two parallel distinct lines are never concurrent).
template <class FT>
bool is_concurrent(const Line2<FT>& a, const Line2<FT>& b, const Line2<FT>& c) {
  // Concurrent iff the determinant vanishes and at least two of them meet.
  FT det = concurrency_determinant(a, b, c);
  if (sign_of(det) != Sign::zero) return false;
  bool ab = sign_of(cross(a.dir, b.dir)) != Sign::zero, ac = sign_of(cross(a.dir, c.dir)) != Sign::zero,
       bc = sign_of(cross(b.dir, c.dir)) != Sign::zero;
  if (!ab && !ac && !bc) {  // all parallel: concurrent only if identical
    return sign_of(cross(a.dir, b.point - a.point)) == Sign::zero &&
           sign_of(cross(a.dir, c.point - a.point)) == Sign::zero;
  }
  return true;
}

}  // namespace dexrot
