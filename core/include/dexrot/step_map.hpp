// step_map.hpp - the Lemma 5 step as an exact map (SPEC 2c T.step_map, 2d).
//
// State. A blocked configuration of the triple T = (i, j, k) (Definition 1)
// is fixed by its middle finger V on e_j: the finger on e_i sits at the foot
// of V on e_i, the one on e_k at the foot W of V on e_k, and G = V. We measure
// V by its arc length sigma = s |d_j| from v_j (s its edge parameter).
//
// The step T -> T' = (j, k, l) keeps the fingers F1 (at V, on e_j) and F2 (at
// W, on e_k) fixed in the plane and pushes on e_l. Let X be the corner of the
// lines e_j, e_k and phi the angle at X of the wedge that holds the polygon
// (phi < pi). The triangle X F1 F2 keeps |F1F2| = d and its angle phi at X
// (X, F1, F2 are body/plane points of one rigid motion), so by the law of
// sines its circumcircle has the fixed diameter d / sin phi. At the start
// F1F2 is perpendicular to e_k (right angle at F2), so |X F1| = d / sin phi;
// at the block F1F2 is perpendicular to e_j (right angle at F1, G = F2), so
// |X F2| = d / sin phi. Hence
//
//   |X V'| = |X V| = a            (the step preserves the distance to X),
//
// V' the body point of e_k under F2 at the block. In arc length this is an
// isometry sigma' = +-sigma + c with c a rational combination of |d_j| and
// |d_k| (root_span.hpp). During the step, in the body frame: F1 slides
// monotonically from V to the foot of V' on e_j, F2 from W to V', and the grip
// centre G moves on the circle of radius a about X, from V to V' through the
// wedge (XG is a diameter of circle(X, F1, F2), of length a). The pusher sits
// at the foot of G on e_l; over that arc its edge parameter is extreme at the
// ends or where the arc's direction from X is +-d_l.
//
// A step is VALID from sigma when every condition holds (each an interval in
// sigma, all exact):
//   in_r2              V in r2(T) (the start is the blocked configuration of T);
//   positive_distance  a > 0 (d > 0: the two fixed fingers are distinct points);
//   pusher_start       the foot of V on e_l lies on the closed e_l;
//   pusher_sweep       where the arc passes the direction +d_l (-d_l) from X,
//                      s_l(X) + a/|d_l| <= 1 (s_l(X) - a/|d_l| >= 0);
//   lands_in_r2        V' in r2(T'): the end is the blocked configuration of T'
//                      (F1's end foot lies on e_j, the pusher's end on e_l).
// in_r2 and lands_in_r2 keep F1, F2 on their edges throughout (monotone, and
// edges are convex); pusher_start, pusher_sweep and lands_in_r2 keep the
// pusher on e_l. Lemma 5's own conditions (the distance in Delta_Omega) are
// exactly in_r2, positive_distance and lands_in_r2 (the distance to a line is
// injective along a non-parallel line); pusher_start and pusher_sweep are
// hypotheses Lemma 5 does not state. The map and the conditions are checked
// against the event simulation (events.hpp) by the claim T.step_map.
// The step turns the body by the angle between -n_j and n_k (|angle| = phi).
#pragma once

#include "dexrot/decide.hpp"
#include "dexrot/interval_set.hpp"

#include <array>
#include <string_view>

namespace dexrot {

/// The edge lengths of a polygon in one RootBasis.
template <class FT>
class EdgeLengths {
 public:
  explicit EdgeLengths(const ConvexPolygon<FT>& poly) {
    for (std::size_t e = 0; e < poly.size(); ++e) {
      auto [c, lambda] = basis_.add(squared_length(poly.direction(e)));
      L_.push_back(RootSpan<FT>::term(c, lambda));
    }
  }
  const RootBasis<FT>& basis() const { return basis_; }
  const RootSpan<FT>& length(std::size_t e) const { return L_.at(e); }
  /// True when every edge length is a rational multiple of one root (then
  /// every arc-length position is a rational multiple of it too).
  bool one_class() const {
    for (const auto& L : L_)
      if (L.coefficients().size() != L_.front().coefficients().size()) return false;
    return true;
  }

 private:
  RootBasis<FT> basis_;
  std::vector<RootSpan<FT>> L_;
};

enum class StepCondition { in_r2, positive_distance, pusher_start, pusher_sweep, lands_in_r2 };
inline constexpr std::array<StepCondition, 5> all_step_conditions = {
    StepCondition::in_r2, StepCondition::positive_distance, StepCondition::pusher_start, StepCondition::pusher_sweep,
    StepCondition::lands_in_r2};

constexpr std::string_view condition_name(StepCondition c) {
  switch (c) {
    case StepCondition::in_r2: return "in_r2";
    case StepCondition::positive_distance: return "positive_distance";
    case StepCondition::pusher_start: return "pusher_start";
    case StepCondition::pusher_sweep: return "pusher_sweep";
    case StepCondition::lands_in_r2: return "lands_in_r2";
  }
  return "unknown";
}

/// The signed rotation of a step with fixed edges (j, k): the direction z of
/// the rotation taking -n_j to n_k (arg z in (-pi, pi), never 0 or pi for
/// non-parallel edges), and its sense.
template <class FT>
struct StepRotation {
  Vec2<FT> z;
  Sign sense = Sign::positive;  ///< positive ccw, negative cw
  /// The signed exact angle in (-pi, pi).
  AngleValue<FT> angle() const {
    if (sense == Sign::positive) return AngleValue<FT>::from_direction(z);
    return -AngleValue<FT>::from_direction(Vec2<FT>(z.x, FT(-z.y)));
  }
};

template <class FT>
StepRotation<FT> step_rotation(const ConvexPolygon<FT>& poly, std::size_t j, std::size_t k) {
  Vec2<FT> a = -poly.outward_normal(j), b = poly.outward_normal(k);
  Vec2<FT> z{dot(a, b), cross(a, b)};  // b * conj(a)
  return {z, sign_of(z.y) == Sign::positive ? Sign::positive : Sign::negative};
}

/// One Lemma 5 step T -> T': its map on arc length and its conditions.
template <class FT>
struct StepLink {
  EdgeTriple from, to;
  Isometry<FT> map;                                    ///< sigma on e_{from.j} -> sigma' on e_{to.j}
  std::array<Interval<FT>, 5> condition;               ///< by StepCondition, in sigma
  Interval<FT> domain;                                 ///< their intersection
  IntervalSet<FT> lemma5_domain;                       ///< in_r2, positive_distance, lands_in_r2 only
  StepRotation<FT> rotation;
  Point2<FT> X;                                        ///< corner of lines e_j, e_k (body)
  Sign side_j = Sign::positive, side_k = Sign::positive;  ///< positive when the edge lies at s >= s(X) on its line
  FT sX_j, sX_k;                                       ///< edge parameters of X on e_j, e_k

  /// a = |X V| for V at sigma.
  RootSpan<FT> corner_distance(const RootSpan<FT>& sigma, const EdgeLengths<FT>& len) const {
    RootSpan<FT> x = sigma - sX_j * len.length(from.j);
    return side_j == Sign::positive ? x : -x;
  }
};

namespace detail {

/// {s : 0 <= f0 + f1 s <= 1} as an interval of rationals scaled by L (arc length).
template <class FT>
Interval<FT> foot_condition(const FT& f0, const FT& f1, const RootSpan<FT>& L) {
  if (sign_of(f1) == Sign::zero) {
    bool ok = sign_of(f0) != Sign::negative && sign_of(FT(f0 - 1)) != Sign::positive;
    if (ok) return Interval<FT>::everything();
    return Interval<FT>::closed(RootSpan<FT>(FT(1)), RootSpan<FT>(FT(0)));  // empty
  }
  FT a = -f0 / f1, b = (FT(1) - f0) / f1;
  if (b < a) std::swap(a, b);
  return Interval<FT>::closed(a * L, b * L);
}

/// Side of an edge on its line relative to a point of parameter sX outside the open edge.
template <class FT>
Sign edge_side(const FT& sX) {
  return sign_of(sX) != Sign::positive ? Sign::positive : Sign::negative;
}

/// Direction w strictly inside the wedge from u to v (cross(u, v) != 0).
template <class FT>
bool strictly_between(const Vec2<FT>& u, const Vec2<FT>& w, const Vec2<FT>& v) {
  Sign o = sign_of(cross(u, v));
  return sign_of(cross(u, w)) == o && sign_of(cross(w, v)) == o;
}

}  // namespace detail

/// The step from the blocked configurations of `from` = (i, j, k) to those of
/// `to` = (j, k, l). Both need regions (r2 intervals given) and e_j, e_k must
/// not be parallel.
template <class FT>
StepLink<FT> make_step(const ConvexPolygon<FT>& poly, const EdgeLengths<FT>& len, const EdgeTriple& from,
                       const ParameterInterval<FT>& r2_from, const EdgeTriple& to, const ParameterInterval<FT>& r2_to) {
  const std::size_t j = from.j, k = from.k, l = to.k;
  StepLink<FT> s;
  s.from = from;
  s.to = to;
  s.X = intersect(poly.edge_line(j), poly.edge_line(k));
  s.sX_j = poly.edge_parameter(j, s.X);
  s.sX_k = poly.edge_parameter(k, s.X);
  s.side_j = detail::edge_side(s.sX_j);
  s.side_k = detail::edge_side(s.sX_k);
  const RootSpan<FT>&Lj = len.length(j), &Lk = len.length(k), &Ll = len.length(l);
  const RootSpan<FT> Xj = s.sX_j * Lj, Xk = s.sX_k * Lk;  // X in arc length on lines j, k
  // sigma' = Xk + side_k a,  a = side_j (sigma - Xj).
  s.map.slope = s.side_j * s.side_k;
  s.map.offset = Xk - (s.map.slope == Sign::positive ? Xj : -Xj);
  using C = StepCondition;
  auto& cond = s.condition;
  cond[int(C::in_r2)] = Interval<FT>::closed(r2_from.lo * Lj, r2_from.hi * Lj);
  cond[int(C::positive_distance)] =
      s.side_j == Sign::positive ? Interval<FT>::above(Xj, false) : Interval<FT>::below(Xj, false);
  {  // foot of V = v_j + s d_j on e_l: f0 + f1 s
    Vec2<FT> dl = poly.direction(l);
    FT len2 = squared_length(dl);
    FT f0 = dot(poly.vertex(j) - poly.vertex(l), dl) / len2, f1 = dot(poly.direction(j), dl) / len2;
    // s = sigma / L_j: the condition on s scaled by L_j.
    cond[int(C::pusher_start)] = detail::foot_condition(f0, f1, Lj);
  }
  {  // a <= bound for each direction +-d_l strictly inside the wedge.
    IntervalOps<FT> ops(len.basis());
    Interval<FT> sweep = Interval<FT>::everything();
    Vec2<FT> uj = FT(to_int(s.side_j)) * poly.direction(j), uk = FT(to_int(s.side_k)) * poly.direction(k),
             dl = poly.direction(l);
    FT sXl = poly.edge_parameter(l, s.X);
    auto cap = [&](const RootSpan<FT>& bound) {  // a <= bound, a = side_j (sigma - Xj)
      Interval<FT> I =
          s.side_j == Sign::positive ? Interval<FT>::below(Xj + bound, true) : Interval<FT>::above(Xj - bound, true);
      sweep = ops.intersect(sweep, I);
    };
    if (detail::strictly_between(uj, dl, uk)) cap((FT(1) - sXl) * Ll);
    if (detail::strictly_between(uj, Vec2<FT>(-dl), uk)) cap(sXl * Ll);
    cond[int(C::pusher_sweep)] = sweep;
  }
  {
    IntervalOps<FT> ops(len.basis());
    Interval<FT> land = Interval<FT>::closed(r2_to.lo * Lk, r2_to.hi * Lk);
    cond[int(C::lands_in_r2)] = ops.image(land, s.map.inverse());
    Interval<FT> d = Interval<FT>::everything();
    for (const auto& c : cond) d = ops.intersect(d, c);
    s.domain = d;
    SetOps<FT> sets(len.basis());
    s.lemma5_domain = sets.single(ops.intersect(ops.intersect(cond[int(C::in_r2)], cond[int(C::positive_distance)]),
                                                cond[int(C::lands_in_r2)]));
  }
  s.rotation = step_rotation(poly, j, k);
  return s;
}

/// The first condition (in StepCondition order) that sigma violates, or nullopt if the step is valid.
template <class FT>
std::optional<StepCondition> failed_condition(const StepLink<FT>& s, const RootSpan<FT>& sigma,
                                              const RootBasis<FT>& basis) {
  IntervalOps<FT> ops(basis);
  for (StepCondition c : all_step_conditions)
    if (!ops.contains(s.condition[int(c)], sigma)) return c;
  return std::nullopt;
}

}  // namespace dexrot
