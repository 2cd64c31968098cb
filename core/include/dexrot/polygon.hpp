// polygon.hpp - validated strictly convex counterclockwise polygons (SPEC 1).
//
// Edge e_i runs from v_i to v_{i+1 mod n}; d_i = v_{i+1} - v_i; the outward
// normal is n_i = (d_i.y, -d_i.x). The body frame is the input frame.
#pragma once

#include "dexrot/angle.hpp"

#include <algorithm>
#include <string>
#include <vector>

namespace dexrot {

/// Tag of the constructors that skip validation (ConvexPolygon, Grip); see there.
struct Unvalidated {};
inline constexpr Unvalidated unvalidated{};

template <class FT>
class ConvexPolygon {
 public:
  /// Validates and stores. Throws PreconditionError: degenerate (fewer than
  /// three vertices, a repeated vertex, three consecutive collinear vertices),
  /// not_ccw (a strictly convex clockwise polygon) or not_convex (anything
  /// else: a reflex vertex, a self-intersecting or multiply-winding outline).
  explicit ConvexPolygon(std::vector<Point2<FT>> vertices) : v_(std::move(vertices)) { validate(); }
  /// Takes the vertices as given, unchecked: only for a copy over another
  /// number type of a polygon already validated exactly (the floating-point
  /// foil, fuzz/float_kernel.hpp, runs these templates on a rounded copy,
  /// whose strict orientation tests rounding may break). Every input is validated.
  ConvexPolygon(std::vector<Point2<FT>> vertices, Unvalidated) : v_(std::move(vertices)) {}

  std::size_t size() const { return v_.size(); }
  const std::vector<Point2<FT>>& vertices() const { return v_; }
  const Point2<FT>& vertex(std::size_t i) const { return v_[i % v_.size()]; }
  Vec2<FT> direction(std::size_t i) const { return vertex(i + 1) - vertex(i); }
  Vec2<FT> outward_normal(std::size_t i) const {
    Vec2<FT> d = direction(i);
    return {d.y, -d.x};
  }
  Line2<FT> edge_line(std::size_t i) const { return {vertex(i), direction(i)}; }

  /// Edge parameter of a body point on line e_i: 0 at v_i, 1 at v_{i+1}.
  FT edge_parameter(std::size_t i, const Point2<FT>& p) const {
    Vec2<FT> d = direction(i);
    return dot(p - vertex(i), d) / squared_length(d);
  }

  /// The body point of edge parameter s on e_i.
  Point2<FT> edge_point(std::size_t i, const FT& s) const { return vertex(i) + s * direction(i); }

  /// True iff p lies on the closed edge e_i: on its line, with an edge
  /// parameter s in [0, 1]. Comparisons only: on the line, p - v_i =
  /// s (v_{i+1} - v_i), so each coordinate of p lies between those of v_i and
  /// v_{i+1} exactly when 0 <= s <= 1 (a coordinate in which the edge does not
  /// move is equal at all three; some coordinate moves, as v_i != v_{i+1}).
  bool on_edge(std::size_t i, const Point2<FT>& p) const {
    if (orientation(vertex(i), vertex(i + 1), p) != Orientation::collinear) return false;
    auto between = [](const FT& x, const FT& a, const FT& b) { return a <= b ? a <= x && x <= b : b <= x && x <= a; };
    return between(p.x, vertex(i).x, vertex(i + 1).x) && between(p.y, vertex(i).y, vertex(i + 1).y);
  }

  bool edges_parallel(std::size_t i, std::size_t j) const {
    return sign_of(cross(direction(i), direction(j))) == Sign::zero;
  }

  /// Throws bad_index unless 0 <= i < n.
  void check_index(long long i, const char* name) const {
    if (i < 0 || static_cast<std::size_t>(i) >= v_.size())
      throw PreconditionError(Violation::bad_index, std::string("edge index ") + name + " = " + std::to_string(i) +
                                                        " is outside 0.." + std::to_string(v_.size() - 1));
  }

 private:
  void validate() const {
    const std::size_t n = v_.size();
    if (n < 3)
      throw PreconditionError(Violation::degenerate, "a polygon needs at least 3 vertices, got " + std::to_string(n));
    for (std::size_t a = 0; a < n; ++a)  // consecutive repeats: O(n)
      if (vertex(a) == vertex(a + 1))
        throw PreconditionError(Violation::degenerate, "vertices " + std::to_string(a) + " and " +
                                                           std::to_string((a + 1) % n) + " coincide");
    int left = 0, right = 0;
    for (std::size_t a = 0; a < n; ++a) {
      Orientation o = orientation(vertex(a), vertex(a + 1), vertex(a + 2));
      if (o == Orientation::collinear)
        throw PreconditionError(Violation::degenerate, "vertices " + std::to_string(a) + ", " +
                                                           std::to_string((a + 1) % n) + ", " +
                                                           std::to_string((a + 2) % n) + " are collinear");
      (o == Orientation::left_turn ? left : right) += 1;
    }
    if (left != 0 && right != 0) {
      check_distinct();
      throw PreconditionError(Violation::not_convex, "the polygon turns both left and right: it is not convex");
    }
    // All turns agree; the edge directions must also wind exactly once, else
    // the outline is a star (self-intersecting).
    std::size_t wraps = 0;
    for (std::size_t a = 0; a < n; ++a) {
      if (left > 0) {
        wraps += edge_half(a) > edge_half(a + 1);  // see edge_half
        continue;
      }
      if (compare_arg(direction(a), direction(a + 1)) == Comparison::smaller) ++wraps;
    }
    if (wraps != 1) check_distinct();
    if (wraps != 1)
      throw PreconditionError(Violation::not_convex, "the outline winds " + std::to_string(wraps) +
                                                         " times: it is self-intersecting, not convex");
    if (right > 0)
      throw PreconditionError(Violation::not_ccw,
                              "the polygon is convex but clockwise; list its vertices counterclockwise");
  }

  /// half_of(direction(a)) from comparisons of the vertices. After a left
  /// turn at v_{a+1}, arg d_{a+1} < arg d_a (in [0, 2 pi)) exactly when the
  /// half drops: within one half, det(d_a, d_{a+1}) > 0 says the angle grows
  /// (compare_arg).
  int edge_half(std::size_t a) const {
    const Point2<FT>&p = vertex(a), &q = vertex(a + 1);
    return q.y > p.y || (q.y == p.y && q.x > p.x) ? 0 : 1;
  }

  /// A repeated (non-consecutive) vertex is reported as degenerate. Only
  /// outlines that already failed the convexity tests can have one (a strictly
  /// convex outline winding once has distinct vertices), so the O(n log n)
  /// sort runs only on rejected input.
  void check_distinct() const {
    std::vector<std::size_t> order(v_.size());
    for (std::size_t a = 0; a < order.size(); ++a) order[a] = a;
    auto less = [&](std::size_t a, std::size_t b) { return v_[a].x < v_[b].x || (v_[a].x == v_[b].x && v_[a].y < v_[b].y); };
    std::sort(order.begin(), order.end(), less);
    for (std::size_t a = 0; a + 1 < order.size(); ++a)
      if (v_[order[a]] == v_[order[a + 1]])
        throw PreconditionError(Violation::degenerate, "vertices " + std::to_string(std::min(order[a], order[a + 1])) +
                                                           " and " + std::to_string(std::max(order[a], order[a + 1])) +
                                                           " coincide");
  }

  std::vector<Point2<FT>> v_;
};

}  // namespace dexrot
