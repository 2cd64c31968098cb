// robust_certificate_test - every corpus entry about the theorem (op `robust`)
// re-checked from scratch, independently of the run that wrote it:
//  * the oracle on the second exact backend (cpp_rational) gives the recorded
//    verdict, hypotheses and empty round;
//  * a NOT ROBUST verdict with empty round M is re-derived by another
//    algorithm: exhaustive enumeration of all chains of valid steps (interval
//    propagation along every path, nodes may repeat) finds a longest chain of
//    exactly M - 1 steps (the survival sets compute it round by round);
//  * a ROBUST certificate is re-checked by mapping its invariant interval
//    around its cycle with steps rebuilt from the polygon;
//  * on rational-length polygons the longest chain is replayed by the exact
//    event simulation (the four-finger gait, events.hpp), which does not use
//    the step map: it blocks M - 1 times, and every next step from its end
//    fails in the simulation.
#include "dexrot/events.hpp"
#include "dexrot/gait.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/ops_robust.hpp"
#include "dexrot/io/testing.hpp"
#include "dexrot/claims/corpus.hpp"
#include "dexrot/survival.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <functional>

using namespace dexrot;
using nlohmann::json;
namespace fs = std::filesystem;
using C = CppRational;

namespace {

std::vector<json> robust_entries() {
  std::vector<json> out;
  for (const auto& p : claims::corpus_entries(io::test::counterexamples_dir())) {
    json e = io::test::read_json(p);
    if (e.at("input").at("op") == "robust") {
      e["path"] = p.string();
      out.push_back(e);
    }
  }
  return out;
}

/// The longest chain of valid steps, by enumerating paths (depth-capped).
std::size_t longest_by_paths(const StepGraph<C>& g, std::size_t cap) {
  IntervalOps<C> ops(g.basis());
  std::size_t best = 0;
  std::function<void(std::size_t, const Isometry<C>&, const Interval<C>&, std::size_t)> dfs =
      [&](std::size_t at, const Isometry<C>& to_here, const Interval<C>& starts, std::size_t depth) {
        best = std::max(best, depth);
        if (depth >= cap) return;
        for (std::size_t li : g.nodes()[at].out) {
          const StepLink<C>& L = g.links()[li];
          Interval<C> next = ops.intersect(starts, ops.image(L.domain, to_here.inverse()));
          if (ops.is_empty(next)) continue;
          dfs(g.target(li), then(to_here, L.map), next, depth + 1);
        }
      };
  for (std::size_t a = 0; a < g.nodes().size(); ++a)
    dfs(a, Isometry<C>{Sign::positive, {}}, g.nodes()[a].W0.parts.front(), 0);
  return best;
}

const StepLink<C>* link_between(const StepGraph<C>& g, const json& from, const json& to) {
  auto a = g.index({from[0].get<std::size_t>(), from[1].get<std::size_t>(), from[2].get<std::size_t>()});
  if (!a) return nullptr;
  for (std::size_t li : g.nodes()[*a].out) {
    const auto& t = g.links()[li].to;
    if (t.i == to[0].get<std::size_t>() && t.j == to[1].get<std::size_t>() && t.k == to[2].get<std::size_t>())
      return &g.links()[li];
  }
  return nullptr;
}

TEST(RobustCertificates, EveryTheoremEntryRecheckedFromScratch) {
  std::size_t entries = 0, not_robust = 0, robust = 0, simulated = 0;
  for (const json& e : robust_entries()) {
    SCOPED_TRACE(e.at("path").get<std::string>());
    ++entries;
    json q = e.at("input");
    q["backend"] = "cpp";
    json answer = io::answer(q);
    ASSERT_FALSE(answer.contains("error")) << answer.dump();
    for (const auto& [field, value] : e.at("witness").at("oracle").items())
      EXPECT_EQ(answer.at(field), value) << "cpp backend, field " << field;
    ConvexPolygon<C> poly = io::polygon_field<C>(q);
    StepGraph<C> g(poly);
    EXPECT_EQ(!RegionGraph<C>(poly).find_cycle().empty(), answer.at("printed_hypothesis").get<bool>());
    const std::string verdict = answer.at("verdict");
    if (verdict == "not_robust") {
      ++not_robust;
      const std::size_t M = answer.at("empty_round").get<std::size_t>();
      EXPECT_EQ(longest_by_paths(g, M + 2), M - 1) << "the longest chain found by enumerating paths";
      // The mechanics: replay the longest chain by the event simulation.
      SurvivalResult<C> res = survive(g);
      auto lc = longest_chain(g, res);
      ASSERT_TRUE(lc.has_value() || M == 0);
      if (!lc || g.basis().size() != 1 || lc->links.empty()) continue;
      const StepNode<C>& start = g.nodes()[lc->start];
      auto s = g.parameter(lc->start, lc->positions.front());
      ASSERT_TRUE(s.has_value());
      std::vector<std::size_t> seq = {start.t.j, start.t.k};
      for (std::size_t li : lc->links) seq.push_back(g.links()[li].to.k);
      Point2<C> V = poly.edge_point(start.t.j, *s), W = foot(V, poly.edge_line(start.t.k));
      AngleValue<C> request = AngleValue<C>::zero();
      request.turns = 1000;
      const Sign sense = g.links()[lc->links.front()].rotation.sense;
      GaitResult<C> run =
          run_gait(poly, seq, V, W, sense == Sign::positive ? request : -request, GaitMode::robust, lc->links.size());
      ASSERT_EQ(run.steps.size(), lc->links.size()) << run.reason;
      for (const auto& st : run.steps) EXPECT_TRUE(reaches(st.event, EventKind::blocked_j)) << run.reason;
      // From the chain's end every next step fails in the simulation.
      const auto& last = run.steps.back();
      ASSERT_TRUE(last.end_contacts.has_value());
      const Point2<C> V2 = (*last.end_contacts)[1], W2 = (*last.end_contacts)[2];
      const std::size_t end_node = g.target(lc->links.back());
      const EdgeTriple t = g.nodes()[end_node].t;
      for (std::size_t li : g.nodes()[end_node].out) {
        const std::size_t l = g.links()[li].to.k;
        bool blocks = false;
        if (V2 != W2) {
          Grip<C> grip(poly, (long long)t.j, (long long)t.k, V2, W2);
          if (auto sn = sense_towards(grip, EventKind::blocked_j)) {
            try {
              blocks = reaches(first_event(grip, l, *sn), EventKind::blocked_j);
            } catch (const PreconditionError&) {
              blocks = false;  // the pusher would start off its edge
            }
          }
        }
        EXPECT_FALSE(blocks) << "the simulation continues the chain past its claimed end, pushing on e_" << l;
      }
      ++simulated;
    } else if (e.at("witness").contains("certificate") && e.at("witness").at("certificate").at("positive_length").get<bool>()) {
      ++robust;
      const json& cert = answer.at("certificate");
      const json& cycle = cert.at("cycle");
      IntervalOps<C> ops(g.basis());
      Isometry<C> lap{Sign::positive, {}};
      Interval<C> dom = Interval<C>::everything();
      for (std::size_t a = 0; a + 1 < cycle.size(); ++a) {
        const StepLink<C>* L = link_between(g, cycle[a], cycle[a + 1]);
        ASSERT_NE(L, nullptr);
        dom = ops.intersect(dom, ops.image(L->domain, lap.inverse()));
        lap = then(lap, L->map);
      }
      EXPECT_EQ(cycle.front(), cycle.back());
      EXPECT_EQ(io::interval_text(dom, g.basis()), cert.at("domain").get<std::string>());
      // The invariant interval: inside the domain and mapped onto itself.
      Interval<C> J = lap.slope == Sign::positive ? dom : ops.intersect(dom, ops.image(dom, lap));
      EXPECT_EQ(io::interval_text(J, g.basis()), cert.at("invariant").get<std::string>());
      EXPECT_TRUE(ops.has_length(J));
      EXPECT_EQ(ops.image(J, lap), J);
      EXPECT_TRUE(lap.slope == Sign::negative || lap.offset.is_zero());
    }
  }
  std::cout << "[ robust   ] " << entries << " theorem entries: " << not_robust << " not robust (" << simulated
            << " replayed by the event simulation), " << robust << " robust certificates\n";
  EXPECT_GT(entries, 0u);
  EXPECT_GT(not_robust, 0u);
  EXPECT_GT(simulated, 0u);
}

}  // namespace
