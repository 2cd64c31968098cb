// Tests of survival_phase.hpp and long_chain.hpp: the survival rounds
// accelerated across laps (the phase lemma) agree with the plain iteration
// round by round, decide the near-square rectangles the plain iteration gives
// up on, answer finite horizons and single starts, and write longest chains
// of any length compactly. Typed tests run over both rational backends.
#include "dexrot/long_chain.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>
#include <string>
#include <vector>

namespace {

using namespace dexrot;
using namespace dexrot::test;

template <class T>
class PhaseTest : public ::testing::Test {};
TYPED_TEST_SUITE(PhaseTest, Fields, FieldNames);

template <class FT>
ConvexPolygon<FT> rectangle(const FT& w, const FT& h) {
  return ConvexPolygon<FT>({{FT(0), FT(0)}, {w, FT(0)}, {w, h}, {FT(0), h}});
}

template <class FT>
SurvivalResult<FT> plain(const StepGraph<FT>& g) {
  SurvivalLimits lim;
  lim.accelerate = false;
  lim.max_rounds = 20000;
  return survive(g, lim);
}

/// The links of a compact chain, written out.
template <class FT>
std::vector<std::size_t> unrolled(const CompactChain<FT>& c) {
  std::vector<std::size_t> links;
  for (const auto& s : c.segments)
    for (std::size_t r = 0; r < s.repeat; ++r) links.insert(links.end(), s.links.begin(), s.links.end());
  return links;
}

/// Accelerated == plain: the same verdict, rounds and W_m at every round, and
/// the same longest chain (links and rotation). Returns whether a phase was used.
template <class FT>
bool expect_same_as_plain(const ConvexPolygon<FT>& poly, const std::string& what) {
  StepGraph<FT> g(poly);
  SurvivalResult<FT> fast = survive(g), slow = plain(g);
  EXPECT_EQ(fast.verdict, slow.verdict) << what;
  EXPECT_EQ(fast.rounds, slow.rounds) << what;
  EXPECT_EQ(fast.empty_round, slow.empty_round) << what;
  EXPECT_EQ(fast.fixpoint, slow.fixpoint) << what;
  for (std::size_t m = 0; m <= slow.rounds; ++m) {
    std::optional<SurvivalState<FT>> s = survival_state(g, fast, m);
    EXPECT_TRUE(s && *s == slow.W[m]) << what << ": W_" << m << " differs";
    if (!s || *s != slow.W[m]) break;
  }
  auto lp = longest_chain(g, slow);
  auto lc = compact_longest_chain(g, fast);
  EXPECT_EQ(lp.has_value(), lc.has_value()) << what;
  if (lp && lc) {
    EXPECT_EQ(unrolled(*lc), lp->links) << what;
    EXPECT_EQ(lc->steps, lp->links.size()) << what;
    EXPECT_TRUE(lc->rotation == lp->rotation) << what;
    EXPECT_EQ(lc->start, lp->start) << what;
    EXPECT_EQ(lc->sigma, lp->positions.front()) << what;
  }
  return !fast.phases.empty();
}

TYPED_TEST(PhaseTest, NearSquareRectanglesAgreeWithThePlainIteration) {
  using FT = TypeParam;
  int accelerated = 0;
  for (long long w : {3, 10, 37, 100, 257})
    for (long long d : {1, 2, 3, 7})
      accelerated += expect_same_as_plain(rectangle(FT(w + d), FT(w)), std::to_string(w + d) + " x " + std::to_string(w));
  EXPECT_GE(accelerated, 12);  // the hypothesis the test is about: most of them took a phase
}

/// Near-rectangular trapezoids (0,0), (w,0), (w+a,h), (-b,h) with |h - w| <= 3:
/// the differential test on a second family (some take a phase, most die first).
TEST(PhaseDifferential, TrapezoidsAgreeWithThePlainIteration) {
  std::mt19937 rng(7);
  int tried = 0, accelerated = 0;
  for (int it = 0; it < 40; ++it) {
    const long long w = 5 + rng() % 60, h = w - 3 + rng() % 7, a = rng() % 3, b = rng() % 3;
    ConvexPolygon<Rational> poly({{Rational(0), Rational(0)}, {Rational(w), Rational(0)}, {Rational(w + a), Rational(h)},
                                  {Rational(-b), Rational(h)}});
    ++tried;
    accelerated += expect_same_as_plain(poly, "trapezoid #" + std::to_string(it));
  }
  EXPECT_GE(accelerated, 3);  // 4 with this seed
  std::cout << "[ counts ] trapezoids " << tried << ", with a phase " << accelerated << "\n";
}

/// Convex hulls of random lattice points (n = 3..6): the phase lemma never changes an answer
/// (they rarely need a phase: most die or reach their fixpoint within a few rounds).
TEST(PhaseDifferential, RandomHullsAgreeWithThePlainIteration) {
  std::mt19937 rng(20261219);
  int tried = 0, accelerated = 0, robust = 0;
  for (int it = 0; it < 120; ++it) {
    std::vector<std::pair<long long, long long>> pts;
    for (int i = 0; i < 10; ++i) pts.push_back({(long long)(rng() % 41) - 20, (long long)(rng() % 41) - 20});
    std::sort(pts.begin(), pts.end());
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    auto cr = [](auto o, auto a, auto b) {
      return (a.first - o.first) * (b.second - o.second) - (a.second - o.second) * (b.first - o.first);
    };
    std::vector<std::pair<long long, long long>> H(2 * pts.size());
    std::size_t k = 0;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      while (k >= 2 && cr(H[k - 2], H[k - 1], pts[i]) <= 0) --k;
      H[k++] = pts[i];
    }
    for (std::size_t i = pts.size() - 1, t = k + 1; i-- > 0;) {
      while (k >= t && cr(H[k - 2], H[k - 1], pts[i]) <= 0) --k;
      H[k++] = pts[i];
    }
    H.resize(k - 1);
    if (H.size() < 3 || H.size() > 6) continue;
    std::vector<Point2<Rational>> v;
    for (auto [x, y] : H) v.push_back({Rational(x), Rational(y)});
    ConvexPolygon<Rational> poly(v);
    ++tried;
    accelerated += expect_same_as_plain(poly, "hull #" + std::to_string(it));
    robust += survive(StepGraph<Rational>(poly)).verdict == RobustVerdict::robust;
  }
  EXPECT_GE(tried, 80);
  EXPECT_GE(robust, 5);
  std::cout << "[ counts ] hulls " << tried << ", with a phase " << accelerated << ", robust " << robust << "\n";
}

/// (w + d) x w: not robust, W empty at round 2 ceil(w / d) + 1, a longest chain of 2 ceil(w / d) steps,
/// whatever the ratio; a handful of rounds computed and a chain of a few segments.
TYPED_TEST(PhaseTest, HugeNearSquareRectanglesAreDecidedCheaply) {
  using FT = TypeParam;
  struct Case {
    const char *w, *d, *steps;
  };
  for (Case c : {Case{"1000", "1", "2000"}, Case{"1000000", "1", "2000000"}, Case{"1000000000", "1", "2000000000"},
                 Case{"1000000000", "7", "285714286"}, Case{"1000000000000", "1", "2000000000000"},
                 Case{"999999999999", "1000", "2000000000"}}) {
    const FT w(c.w), d(c.d);
    StepGraph<FT> g(rectangle(FT(w + d), w));
    SurvivalResult<FT> res = survive(g);
    ASSERT_EQ(res.verdict, RobustVerdict::not_robust) << c.w;
    const std::size_t steps = std::stoull(c.steps);
    EXPECT_EQ(*res.empty_round, steps + 1) << c.w;
    EXPECT_LT(res.explicit_rounds, 400u) << c.w;
    auto lc = compact_longest_chain(g, res);
    ASSERT_TRUE(lc) << c.w;
    EXPECT_EQ(lc->steps, steps) << c.w;
    EXPECT_LE(lc->segments.size(), 8u) << c.w;
    EXPECT_EQ(longest_chain(g, res).has_value(), steps <= max_explicit_chain);  // too long to write out
    // The chain is valid: replay it segment by segment, the first and last repetitions in full.
    SetOps<FT> ops = g.ops();
    std::size_t node = lc->start;
    RootSpan<FT> x = lc->sigma;
    EXPECT_TRUE(ops.contains(survival_state(g, res, steps)->at(node), x));
    for (const auto& s : lc->segments) {
      for (std::size_t li : s.links) {
        ASSERT_EQ(g.links()[li].from, g.nodes()[node].t);
        ASSERT_TRUE(IntervalOps<FT>(g.basis()).contains(g.links()[li].domain, x));
        x = g.links()[li].map(x);
        node = g.target(li);
      }
      if (s.repeat > 1) {
        RootSpan<FT> shift = x;  // after one repetition; the walk is closed and translates
        RootSpan<FT> x0 = shift;
        for (std::size_t li : s.links) x0 = g.links()[li].map(x0);
        shift = x0 - x;
        RootSpan<FT> last = x + FT(s.repeat - 2) * shift;  // the start of the last repetition
        for (std::size_t li : s.links) {
          ASSERT_TRUE(IntervalOps<FT>(g.basis()).contains(g.links()[li].domain, last));
          last = g.links()[li].map(last);
        }
        x = last;
      }
    }
    EXPECT_EQ(x, lc->end_sigma);
  }
}

TYPED_TEST(PhaseTest, SquaresOfAnySizeAreRobust) {
  using FT = TypeParam;
  for (const char* w : {"1", "1000", "1000000007", "123456789012345"}) {
    StepGraph<FT> g(rectangle(FT(w), FT(w)));
    SurvivalResult<FT> res = survive(g);
    EXPECT_EQ(res.verdict, RobustVerdict::robust) << w;
    EXPECT_TRUE(res.fixpoint) << w;
  }
}

/// Horizons and single starts agree with the plain iteration where it finishes.
TYPED_TEST(PhaseTest, HorizonsAndStartsAgreeWithPlainRounds) {
  using FT = TypeParam;
  for (auto poly : {rectangle(FT(103), FT(100)), rectangle(FT(41), FT(40)), dexrot::test::poly<FT>({{0, 0}, {7, 0}, {2, 5}}),
                    dexrot::test::poly<FT>({{0, 0}, {9, 0}, {10, 8}, {-1, 8}})}) {
    StepGraph<FT> g(poly);
    SurvivalResult<FT> fast = survive(g), slow = plain(g);
    SetOps<FT> ops = g.ops();
    for (std::size_t a = 0; a < g.nodes().size(); ++a) {
      const IntervalSet<FT>& W0 = g.nodes()[a].W0;
      for (const auto& piece : W0.parts)
        for (int k = 1; k <= 7; ++k) {  // seven points spread over r2
          RootSpan<FT> x = piece.lo.x + FT(k, 8) * (piece.hi.x - piece.lo.x);
          std::size_t m = 0;  // the plain count: the largest m with x in W_m
          while (m + 1 < slow.W.size() && ops.contains(slow.W[m + 1][a], x)) ++m;
          bool forever = false, unknown = false;
          std::optional<std::size_t> k_fast = start_survives(g, fast, a, x, &forever, &unknown);
          EXPECT_FALSE(unknown);
          if (m + 1 == slow.W.size() && slow.fixpoint) {
            EXPECT_TRUE(forever);
          } else {
            ASSERT_TRUE(k_fast);
            EXPECT_EQ(*k_fast, m);
          }
        }
    }
  }
}

/// A phase is proved, not guessed: a wrong drift gives no phase, and the
/// repeats found are the most the lemma allows (the state one period later
/// is no longer S0 + (Q + 1) delta).
TYPED_TEST(PhaseTest, PhasesAreMaximalAndWrongDriftsAreRefused) {
  using FT = TypeParam;
  StepGraph<FT> g(rectangle(FT(302), FT(300)));
  SurvivalResult<FT> fast = survive(g), slow = plain(g);
  ASSERT_FALSE(fast.phases.empty());
  for (const auto& ph : fast.phases) {
    std::size_t work = 0;
    std::vector<RootSpan<FT>> wrong = ph.delta;
    wrong.front() = wrong.front() + RootSpan<FT>(FT(1, 3));
    EXPECT_FALSE(find_phase(g, ph.S0, ph.round, ph.period, wrong, 1000, work).has_value());
    const std::size_t next = ph.round + (ph.repeats + 1) * ph.period;
    if (next <= slow.rounds) EXPECT_NE(ph.at(ph.repeats + 1), slow.W[next]);
    EXPECT_EQ(ph.at(ph.repeats), slow.W[ph.round + ph.repeats * ph.period]);
  }
}

TYPED_TEST(PhaseTest, TheBudgetIsAStatedRefusal) {
  using FT = TypeParam;
  StepGraph<FT> g(rectangle(FT(103), FT(100)));
  SurvivalLimits lim;
  lim.accelerate = false;
  lim.max_rounds = 20;
  SurvivalResult<FT> res = survive(g, lim);
  EXPECT_EQ(res.verdict, RobustVerdict::undecided);
  EXPECT_TRUE(res.budget_exhausted);
  EXPECT_EQ(res.explicit_rounds, 20u);
  bool forever = false, unknown = false;
  const RootSpan<FT> x = some_point(res.last(0).empty() ? g.nodes()[0].W0 : res.last(0), g.basis());
  if (!res.last(0).empty()) {
    EXPECT_FALSE(start_survives(g, res, 0, x, &forever, &unknown).has_value());
    EXPECT_TRUE(unknown);
  }
  EXPECT_FALSE(survival_state(g, res, 21).has_value());
}

}  // namespace
