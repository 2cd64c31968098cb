// grip_closed_form_test - the closed forms of grip_closed_form.hpp give the
// rationals of the generic Grip and tracking_state, on random grips (polygon,
// edges, fingers, scaled and shifted so that SmallRational also goes through
// mpq) and random half-angle tangents, on mpq and on SmallRational; and the
// comparison-only tests of polygon.hpp (on_edge, the wrap count of validate)
// decide as the arithmetic they replace.
#include "props.hpp"

#include "dexrot/claims/generators.hpp"
#include "dexrot/grip_closed_form.hpp"
#include "dexrot/small_rational.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <array>
#include <numeric>
#include <string>

using namespace dexrot;
using namespace dexrot::claims;

namespace {

/// A random grip with tracking edge k and a half-angle tangent, over mpq.
struct Case {
  std::vector<Pt> polygon;
  EdgeChoice e;
  Pt finger_P, finger_Q;
  Q t;
};

Case gen_case(Source& src) {
  static const std::array<Q, 6> scales = {Q(1), Q(1000000007), Q(Q(1) / 1000000000000LL),
                                          Q(Q(205891132094649LL) / 34271896307633LL),  // 3^30 / 11^13
                                          Q(-7) /* a half turn: still ccw */, Q(Q(3) / 2)};
  const Q scale = scales[src.pick(scales.size())];
  const Pt shift{Q(static_cast<long>(src.pick(2001)) - 1000) / (1 + static_cast<long>(src.pick(97))),
                 Q(static_cast<long>(src.pick(2001)) - 1000) * scale};
  Case c;
  for (const Pt& v : gen_polygon(src)) c.polygon.push_back(scale * v + shift);
  ConvexPolygon<Q> poly(c.polygon);
  c.e = gen_edges(src, poly);
  c.finger_P = poly.edge_point(c.e.i, gen_unit_parameter(src));
  c.finger_Q = poly.edge_point(c.e.j, gen_unit_parameter(src));
  c.t = src.pick(8) == 0 ? Q(Q(999999999999LL) / 1000000000001LL) : gen_half_tangent(src, 40, 40);
  return c;
}

template <class FT>
Point2<FT> to(const Pt& p) {
  return {FT(p.x), FT(p.y)};
}

/// The closed forms against the generic values on FT, for one case.
template <class FT>
void check_case(const Case& c) {
  std::vector<Point2<FT>> v;
  for (const Pt& p : c.polygon) v.push_back(to<FT>(p));
  const Grip<FT> g(ConvexPolygon<FT>(v), static_cast<long long>(c.e.i), static_cast<long long>(c.e.j), to<FT>(c.finger_P),
                   to<FT>(c.finger_Q));
  const GripConstants<FT> k = grip_constants(g);
  RC_ASSERT(k.X_b == g.corner_body());
  const Rotation<FT> R = rotation_from_half_tangent(FT(c.t));
  const ClosedFormMotion<FT> m = closed_form_motion(k, R);
  const Pose<FT> pose = g.pose_for(R);
  RC_ASSERT(m.pose.R == pose.R);
  RC_ASSERT(m.pose.u == pose.u);
  RC_ASSERT(m.G == g.grip_centre(pose));
  RC_ASSERT(m.X == g.corner(pose));
  RC_ASSERT(m.s_P == g.s_P(pose));
  RC_ASSERT(m.s_Q == g.s_Q(pose));
  const TrackingState<FT> want = tracking_state(g, c.e.k, pose);
  const TrackingState<FT> got = closed_form_tracking(tracking_constants(g, k, c.e.k), m);
  RC_ASSERT(got.G == want.G);
  RC_ASSERT(got.X == want.X);
  RC_ASSERT(got.M == want.M);
  RC_ASSERT(got.D == want.D);
  RC_ASSERT(got.s_M == want.s_M);
  RC_ASSERT(got.h2 == want.h2);
}

TEST(GripClosedForm, SameValuesAsTheGenericGripOnMpq) {
  EXPECT_TRUE(rc::check("closed forms on mpq", [] {
    ReplaySource src(dexrot::props::any_choices());
    check_case<Q>(gen_case(src));
  }));
}

TEST(GripClosedForm, SameValuesAsTheGenericGripOnSmallRational) {
  std::size_t big = 0;
  EXPECT_TRUE(rc::check("closed forms on SmallRational", [&] {
    ReplaySource src(dexrot::props::any_choices());
    const Case c = gen_case(src);
    check_case<SmallRational>(c);
    big += !SmallRational(c.polygon[0].x * c.polygon[0].y * c.t * c.t).is_small();
  }));
  EXPECT_GT(big, 0u) << "no case left the small form";
}

/// on_edge as it was: on the line, and an edge parameter in [0, 1].
bool reference_on_edge(const ConvexPolygon<Q>& poly, std::size_t i, const Pt& p) {
  if (sign_of(cross(poly.direction(i), p - poly.vertex(i))) != Sign::zero) return false;
  const Q s = poly.edge_parameter(i, p);
  return s >= 0 && s <= 1;
}

TEST(PolygonTests, OnEdgeDecidesAsTheEdgeParameter) {
  std::size_t on = 0, off_line = 0, beyond = 0;
  EXPECT_TRUE(rc::check("on_edge", [&] {
    ReplaySource src(dexrot::props::any_choices());
    const ConvexPolygon<Q> poly(gen_polygon(src));
    const std::size_t i = src.pick(poly.size());
    const Q s = Q(static_cast<long>(src.pick(33)) - 8) / 16;  // -1/2 .. 3/2, 0 and 1 included
    Pt p = poly.edge_point(i, s);
    if (src.pick(3) == 0) p = p + Q(static_cast<long>(src.pick(5)) - 2) / 7 * poly.outward_normal(src.pick(poly.size()));
    const bool want = reference_on_edge(poly, i, p);
    RC_ASSERT(poly.on_edge(i, p) == want);
    std::vector<Point2<SmallRational>> vs;
    for (const Pt& x : poly.vertices()) vs.push_back(to<SmallRational>(x));
    RC_ASSERT(ConvexPolygon<SmallRational>(vs).on_edge(i, to<SmallRational>(p)) == want);
    on += want;
    off_line += sign_of(cross(poly.direction(i), p - poly.vertex(i))) != Sign::zero;
    beyond += !want && sign_of(cross(poly.direction(i), p - poly.vertex(i))) == Sign::zero;
  }));
  EXPECT_GT(on, 0u);
  EXPECT_GT(off_line, 0u);
  EXPECT_GT(beyond, 0u);
}

/// validate's wrap count as it was (compare_arg of consecutive directions), for an outline turning left only.
std::size_t reference_wraps(const std::vector<Pt>& v) {
  std::size_t wraps = 0;
  for (std::size_t a = 0; a < v.size(); ++a) {
    const Pt& p = v[a];
    const Pt& q = v[(a + 1) % v.size()];
    const Pt& r = v[(a + 2) % v.size()];
    wraps += compare_arg(q - p, r - q) == Comparison::larger;
  }
  return wraps;
}

bool turns_left_only(const std::vector<Pt>& v) {
  for (std::size_t a = 0; a < v.size(); ++a)
    if (orientation(v[a], v[(a + 1) % v.size()], v[(a + 2) % v.size()]) != Orientation::left_turn) return false;
  return true;
}

TEST(PolygonTests, WrapCountAsCompareArg) {
  std::size_t stars = 0, convex = 0;
  EXPECT_TRUE(rc::check("validate's wraps", [&] {
    ReplaySource src(dexrot::props::any_choices());
    std::vector<Pt> v = gen_polygon(src);
    const std::size_t n = v.size(), step = 1 + src.pick(n - 1);
    if (std::gcd(step, n) != 1) return;  // w would repeat vertices (validate says so before counting)
    std::vector<Pt> w;  // the vertices visited in steps of `step`: a star when 1 < step < n - 1
    for (std::size_t a = 0, at = 0; a < n; ++a, at = (at + step) % n) w.push_back(v[at]);
    if (!turns_left_only(w)) return;  // validate throws before counting
    const std::size_t want = reference_wraps(w);
    std::string what;
    try {
      ConvexPolygon<Q> poly(w);
    } catch (const PreconditionError& e) {
      what = e.what();
    }
    if (want == 1) {
      RC_ASSERT(what.empty());
      ++convex;
    } else {
      RC_ASSERT(what.find("winds " + std::to_string(want) + " times") != std::string::npos);
      ++stars;
    }
  }));
  EXPECT_GT(stars, 0u);
  EXPECT_GT(convex, 0u);
}

}  // namespace
