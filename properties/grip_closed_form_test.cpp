// grip_closed_form_test - the closed forms of grip_closed_form.hpp give the
// rationals of the generic Grip and tracking_state, on random grips (polygon,
// edges, fingers, scaled and shifted so that SmallRational also goes through
// mpq) and random half-angle tangents, on mpq and on SmallRational.
#include "props.hpp"

#include "dexrot/claims/generators.hpp"
#include "dexrot/grip_closed_form.hpp"
#include "dexrot/small_rational.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <array>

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

}  // namespace
