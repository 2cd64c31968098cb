// Tests of closed_walks.hpp (T.corrected [post_fixed], [simple_cycle]): the
// one-round operator F against survive()'s rounds, post-fixed sets on
// polygons worked out by hand (survival_test.cpp derives their W_inf), the
// lap invariants of identity, reflection and translation laps, and closed
// walks (simple and not). Every typed test runs over both rational backends.
#include "dexrot/closed_walks.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

namespace {

using namespace dexrot;
using namespace dexrot::test;

template <class FT>
Interval<FT> iv(long long a, bool a_closed, long long b, bool b_closed) {
  return {{RootSpan<FT>(FT(a)), a_closed, false}, {RootSpan<FT>(FT(b)), b_closed, false}};
}

template <class T>
class ClosedWalksTest : public ::testing::Test {};
TYPED_TEST_SUITE(ClosedWalksTest, Fields, FieldNames);

// survive() iterates W_{m+1} = F(W_m): survival_round reproduces every round.
TYPED_TEST(ClosedWalksTest, T_corrected_post_fixed_RoundIsSurvivalStep) {
  using FT = TypeParam;
  for (const auto& P : {poly<FT>({{0, 0}, {3, 0}, {0, 4}}), poly<FT>({{0, 0}, {2, 0}, {2, 1}, {0, 1}}),
                        poly<FT>({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), poly<FT>({{0, 0}, {4, 0}, {1, 3}})}) {
    StepGraph<FT> g(P);
    SurvivalResult<FT> res = survive(g);
    for (std::size_t m = 0; m + 1 < res.W.size(); ++m) EXPECT_EQ(survival_round(g, res.W[m]), res.W[m + 1]) << m;
  }
}

// 3-4-5 triangle: W_inf (1, 3) around the touch point is post-fixed, W_0
// (whose vertex ends die) is not; the certificate's orbit is post-fixed and
// lies in W_inf (coinduction).
TYPED_TEST(ClosedWalksTest, T_corrected_post_fixed_TriangleWinfIsPostFixed) {
  using FT = TypeParam;
  StepGraph<FT> g(poly<FT>({{0, 0}, {3, 0}, {0, 4}}));
  SurvivalResult<FT> res = survive(g);
  ASSERT_EQ(res.verdict, RobustVerdict::robust);
  EXPECT_TRUE(is_post_fixed(g, res.W.back()));
  EXPECT_TRUE(has_length(g, res.W.back()));
  EXPECT_FALSE(is_post_fixed(g, res.W.front()));
  ASSERT_TRUE(res.cycle && res.cycle->positive_length);
  const auto& c = *res.cycle;
  ClosedWalk<FT> w{c.start, c.links, c.lap, c.domain, c.invariant, true};
  auto K = walk_orbit(g, w);
  EXPECT_TRUE(is_post_fixed(g, K));
  SetOps<FT> ops = g.ops();
  for (std::size_t a = 0; a < K.size(); ++a) EXPECT_TRUE(ops.subset(K[a], res.W.back()[a])) << a;
  // One node's set shifted off the touch point is not post-fixed: (1, 3) -> (2, 4) on (0, 1, 2).
  auto shifted = K;
  const std::size_t a = *g.index({0, 1, 2});
  shifted[a] = ops.single(iv<FT>(2, false, 4, false));
  EXPECT_FALSE(is_post_fixed(g, shifted));
}

// The 2x1 rectangle empties at round 3: no W_m with positive length is post-fixed.
TYPED_TEST(ClosedWalksTest, T_corrected_post_fixed_RectangleHasNone) {
  using FT = TypeParam;
  StepGraph<FT> g(poly<FT>({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
  SurvivalResult<FT> res = survive(g);
  ASSERT_EQ(res.verdict, RobustVerdict::not_robust);
  for (std::size_t m = 0; m + 1 < res.W.size(); ++m) {
    EXPECT_TRUE(has_length(g, res.W[m])) << m;
    EXPECT_FALSE(is_post_fixed(g, res.W[m])) << m;
  }
  EXPECT_TRUE(is_post_fixed(g, res.W.back()));  // the empty family, trivially
  EXPECT_FALSE(has_length(g, res.W.back()));
  bool complete = false;
  EXPECT_FALSE(find_walk_certificate(g, 8, 1000000, &complete).has_value());
  EXPECT_TRUE(complete);
}

TYPED_TEST(ClosedWalksTest, T_corrected_simple_cycle_LapInvariants) {
  using FT = TypeParam;
  RootBasis<FT> B;
  IntervalOps<FT> ops(B);
  const Interval<FT> D = iv<FT>(1, false, 4, false);
  EXPECT_EQ(lap_invariant(ops, Isometry<FT>{Sign::positive, {}}, D), D);
  EXPECT_EQ(lap_kind(Isometry<FT>{Sign::positive, {}}), LapKind::identity);
  EXPECT_EQ(lap_invariant(ops, Isometry<FT>{Sign::negative, RootSpan<FT>(FT(4))}, D), iv<FT>(1, false, 3, false));
  EXPECT_EQ(lap_kind(Isometry<FT>{Sign::negative, RootSpan<FT>(FT(4))}), LapKind::reflection);
  // A centre outside the domain: x -> 10 - x on (1, 4) has no invariant point.
  EXPECT_TRUE(ops.is_empty(lap_invariant(ops, Isometry<FT>{Sign::negative, RootSpan<FT>(FT(10))}, D)));
  EXPECT_TRUE(ops.is_empty(lap_invariant(ops, Isometry<FT>{Sign::positive, RootSpan<FT>(FT(1, 1000))}, D)));
  EXPECT_EQ(lap_kind(Isometry<FT>{Sign::positive, RootSpan<FT>(FT(1, 1000))}), LapKind::translation);
}

// The triangle's node graph is two disjoint 3-cycles (out-degree 1): every
// simple cycle is one of them, a reflection; the square's 4-cycles are identities.
TYPED_TEST(ClosedWalksTest, T_corrected_simple_cycle_Enumeration) {
  using FT = TypeParam;
  {
    StepGraph<FT> g(poly<FT>({{0, 0}, {3, 0}, {0, 4}}));
    std::size_t cycles = 0, certifying = 0;
    bool complete = for_each_closed_walk(g, WalkSearch<FT>{}, [&](const ClosedWalk<FT>& w) {
      ++cycles;
      EXPECT_EQ(w.kind(), LapKind::reflection);
      EXPECT_EQ(w.links.size(), 3u);
      certifying += w.positive_length;
      return false;
    });
    EXPECT_TRUE(complete);
    EXPECT_EQ(cycles, 2u);
    EXPECT_EQ(certifying, 2u);
    bool walk_complete = false;
    auto w = find_walk_certificate(g, 6, 100000, &walk_complete);
    ASSERT_TRUE(w.has_value());
    EXPECT_EQ(w->links.size(), 3u);
    EXPECT_EQ(w->invariant, iv<FT>(1, false, 3, false));
  }
  {
    StepGraph<FT> g(poly<FT>({{0, 0}, {1, 0}, {1, 1}, {0, 1}}));
    std::size_t identities = 0;
    for_each_closed_walk(g, WalkSearch<FT>{}, [&](const ClosedWalk<FT>& w) {
      identities += w.kind() == LapKind::identity && w.links.size() == 4;
      return false;
    });
    EXPECT_GE(identities, 2u);  // counterclockwise and clockwise around
  }
}

// MODEL.md section 14, Theorem B's hypothesis: the strongly connected
// components of the positive-length links. A triangle's two 3-cycles are
// node-disjoint; the quadrilateral below has two containing triangles sharing
// a pair of edges (two reflection 3-cycles through shared nodes and their
// 6-cycle): a component with several cycles; the 2 x 1 rectangle's two
// 4-cycles (one per sense) are disjoint.
TYPED_TEST(ClosedWalksTest, T_corrected_simple_cycle_CycleStructure) {
  using FT = TypeParam;
  CycleStructure tri = cycle_structure(StepGraph<FT>(poly<FT>({{0, 0}, {3, 0}, {0, 4}})));
  EXPECT_TRUE(tri.node_disjoint);
  EXPECT_EQ(tri.cyclic_components, 2u);
  EXPECT_EQ(tri.rich_components, 0u);
  CycleStructure quad = cycle_structure(StepGraph<FT>(poly<FT>({{0, 0}, {6, 0}, {1, 9}, {-6, 4}})));
  EXPECT_FALSE(quad.node_disjoint);
  EXPECT_EQ(quad.rich_components, 2u);
  CycleStructure rect = cycle_structure(StepGraph<FT>(poly<FT>({{0, 0}, {2, 0}, {2, 1}, {0, 1}})));
  EXPECT_TRUE(rect.node_disjoint);
  EXPECT_GE(rect.cyclic_components, 1u);
}

// Theorem A's construction: the orbit of a point of W_inf that always steps
// into W_inf repeats a state; on the 3-4-5 triangle (W_inf = (1, 3) on e1 of
// (0, 1, 2), a reflection lap about 2) the start 3/2 returns after two laps
// (6 steps, identity lap) and the centre 2 after one (a reflection fixing it).
// closed_walk recomputes the lap of a given walk.
TYPED_TEST(ClosedWalksTest, T_corrected_closed_walk_OrbitRepeats) {
  using FT = TypeParam;
  StepGraph<FT> g(poly<FT>({{0, 0}, {3, 0}, {0, 4}}));
  auto res = survive(g);
  ASSERT_EQ(res.verdict, RobustVerdict::robust);
  ASSERT_TRUE(res.fixpoint);
  auto a = g.index({0, 1, 2});
  ASSERT_TRUE(a.has_value());
  std::size_t steps = 0;
  auto w = orbit_walk(g, res.W.back(), *a, RootSpan<FT>(FT(3, 2)), 100, &steps);
  ASSERT_TRUE(w.has_value());
  EXPECT_EQ(w->links.size(), 6u);
  EXPECT_EQ(steps, 6u);
  EXPECT_EQ(w->kind(), LapKind::identity);
  EXPECT_TRUE(w->positive_length);
  auto c = orbit_walk(g, res.W.back(), *a, RootSpan<FT>(FT(2)), 100);
  ASSERT_TRUE(c.has_value());
  EXPECT_EQ(c->links.size(), 3u);
  EXPECT_EQ(c->kind(), LapKind::reflection);
  EXPECT_EQ(c->invariant, iv<FT>(1, false, 3, false));
  ClosedWalk<FT> again = closed_walk(g, c->start, c->links);
  EXPECT_EQ(again.lap, c->lap);
  EXPECT_EQ(again.domain, c->domain);
  // A point outside W_inf (here 1, its end) has no step into W_inf for ever: no walk.
  EXPECT_FALSE(orbit_walk(g, res.W.back(), *a, RootSpan<FT>(FT(1)), 100).has_value());
  // The rectangle is not robust: its W_inf is empty, so no start has an orbit.
  StepGraph<FT> r(poly<FT>({{0, 0}, {2, 0}, {2, 1}, {0, 1}}));
  auto rr = survive(r);
  EXPECT_EQ(rr.verdict, RobustVerdict::not_robust);
}

}  // namespace
