// ops_robust.cpp - the picture of the op robust (the oracle ops of tools/io/ops_robust.cpp).
#include "builders.hpp"

#include "decimal.hpp"
#include "scene.hpp"
#include "text.hpp"

#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_robust.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/long_chain.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

namespace {

/// A rational near x = sum_c c_c sqrt(r_c) (drawing only): each sqrt(r_c) with
/// r_c != 1 by an integer square root of a scaled integer (approx_sqrt, within
/// 10^-9 below it); r_0 = 1 is exact.
Q approx_span(const RootSpan<Q>& x, const RootBasis<Q>& basis) {
  Q sum(0);
  const std::vector<Q>& cs = x.coefficients();
  for (std::size_t c = 0; c < cs.size(); ++c) {
    if (sign_of(cs[c]) == Sign::zero) continue;
    const Q r(basis.radicand(c));
    sum += cs[c] * (r == Q(1) ? Q(1) : approx_sqrt(r, 9));
  }
  return sum;
}

/// The edge parameter x / |d_e| of the arc length x on edge e, clamped to
/// [0, 1]: exact when x is a rational multiple of |d_e|, else the quotient of
/// the approximations of x and |d_e| (drawing only).
Q arc_parameter(const StepGraph<Q>& g, std::size_t e, const RootSpan<Q>& x) {
  const RootSpan<Q>& L = g.lengths().length(e);
  std::optional<Q> exact = x.is_zero() ? std::optional<Q>(Q(0)) : ratio(x, L);
  Q s = exact ? *exact : approx_span(x, g.basis()) / approx_span(L, g.basis());
  if (sign_of(s) == Sign::negative) return Q(0);
  if (Q(1) < s) return Q(1);
  return s;
}

/// "(1, 3)", "[0, 1] U (2, 3)", "empty": the pieces' exact texts (io::interval_text).
std::string set_text(const IntervalSet<Q>& s, const RootBasis<Q>& basis) {
  if (s.empty()) return "empty";
  std::string out;
  for (const auto& p : s.parts) out += (out.empty() ? "" : " U ") + io::interval_text(p, basis);
  return out;
}

std::string chain_text(const StepGraph<Q>& g, std::size_t start, const std::vector<std::size_t>& links) {
  std::string s = triple_text(g.nodes()[start].t);
  for (std::size_t li : links) s += " -> " + triple_text(g.nodes()[g.target(li)].t);
  return s;
}

std::string robust_verdict_text(const SurvivalResult<Q>& res) {
  switch (res.verdict) {
    case RobustVerdict::robust:
      return res.fixpoint ? "robust (at the fixpoint some W_inf has positive length: a whole interval of starts "
                            "survives for ever)"
                          : "robust (no fixpoint within the round limit, but a cycle certificate of positive length)";
    case RobustVerdict::zero_length:
      return "zero_length (W_inf is non-empty at the fixpoint, but only isolated points survive)";
    case RobustVerdict::not_robust: return "not_robust (every W_m is empty from round empty_round on)";
    case RobustVerdict::undecided: return "undecided (the work budget ran out first, with no cycle certificate)";
  }
  return "unknown";
}

}  // namespace

/// robust: the survival sets W on the middle edges, with the cycle certificate
/// (robust) or the longest chain of valid steps (not robust).
Picture draw_robust(const json& q, const json& answer) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  SurvivalLimits lim;
  if (q.contains("max_rounds")) lim.max_rounds = static_cast<std::size_t>(q["max_rounds"].get<long long>());  // checked by the oracle
  StepGraph<Q> g(poly);
  SurvivalResult<Q> res = survive(g, lim);
  std::optional<Chain<Q>> lc = longest_chain(g, res);  // written out when short enough
  std::optional<CompactChain<Q>> cc = compact_longest_chain(g, res);
  // The same computation the oracle ran: make sure this run is the oracle's run.
  const bool same_chain = cc ? answer.contains("longest_chain") &&
                                   answer["longest_chain"].value("steps", cc->steps + 1) == cc->steps
                             : !answer.contains("longest_chain");
  // A finite horizon (field "steps"): draw W_m instead of the last round.
  std::optional<std::size_t> horizon;
  if (q.contains("steps") && answer.contains("horizon") && !answer["horizon"]["survivors"].is_null())
    horizon = static_cast<std::size_t>(q["steps"].get<std::uint64_t>());
  const SurvivalState<Q> shown = horizon ? *survival_state(g, res, *horizon) : res.W.back();
  if (answer.value("verdict", std::string()) != verdict_name(res.verdict) ||
      answer.value("rounds", res.rounds + 1) != res.rounds || !same_chain)
    throw std::logic_error("dexrot draw: the survival sets drawn differ from the oracle's answer " +
                           answer.dump().substr(0, 200));
  const RootBasis<Q>& basis = g.basis();
  const auto& nodes = g.nodes();
  auto edge_of = [&](std::size_t node) { return nodes[node].t.j; };

  Picture pic;
  pic.legend_w = Q(480);  // the exact texts of W are long
  pic.legend_chars = 62;
  Panel panel;
  add_reference(pic, panel, poly);

  // Lanes: the nodes with a non-empty last W, side by side inward from their
  // middle edge (lane 0 on the edge itself), in node order on each edge.
  constexpr std::size_t max_drawn = 24, max_lanes = 8;  // 8 lanes: the colour classes c0..c7
  const Q lane_px(9);
  std::vector<std::size_t> drawn;
  std::map<std::size_t, std::size_t> lane;
  std::vector<std::size_t> lanes_used(poly.size(), 0);
  std::vector<std::string> not_drawn;
  std::size_t survivors = 0;
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    if (shown[a].empty()) continue;
    ++survivors;
    const std::size_t j = edge_of(a);
    if (drawn.size() < max_drawn && lanes_used[j] < max_lanes) {
      lane[a] = lanes_used[j]++;
      drawn.push_back(a);
    } else {
      not_drawn.push_back(triple_text(nodes[a].t) + ": W = " + set_text(shown[a], basis));
    }
  }
  // One interval of arc length on edge e, in lane ln: a thick segment, or a round dot when it is one point.
  auto mark = [&](std::size_t e, const Interval<Q>& I, std::size_t ln, const std::string& cls,
                  const std::string& point_cls) {
    Q lo = I.lo.infinite ? Q(0) : arc_parameter(g, e, I.lo.x);
    Q hi = I.hi.infinite ? Q(1) : arc_parameter(g, e, I.hi.x);
    const bool point = !I.lo.infinite && !I.hi.infinite && I.lo.x == I.hi.x;
    add_segment(panel, poly.edge_point(e, lo), poly.edge_point(e, hi), point ? point_cls : cls);
    V off = unit_approx(-poly.outward_normal(e)) * (lane_px * Q(static_cast<long>(ln)));
    panel.prims.back().dx = off.x;
    panel.prims.back().dy = -off.y;
  };
  const CycleCertificate<Q>* cert = res.cycle ? &*res.cycle : nullptr;
  if (cert) {  // under the W marks
    auto it = lane.find(cert->start);
    const std::size_t j = edge_of(cert->start);
    mark(j, cert->invariant, it == lane.end() ? 0 : it->second, "invariant", "invariant-point");
    pic.legend.push_back({"line:invariant", "cycle certificate: invariant interval J = " +
                                                io::interval_text(cert->invariant, basis) + " of " +
                                                triple_text(nodes[cert->start].t) + " on e" + std::to_string(j)});
  }
  // Legend by edge, then node. Colours: one per node when at most 8 are drawn,
  // else one per lane (at most 8 lanes, so on each edge the colours differ).
  std::stable_sort(drawn.begin(), drawn.end(), [&](std::size_t a, std::size_t b) { return edge_of(a) < edge_of(b); });
  for (std::size_t d = 0; d < drawn.size(); ++d) {
    const std::size_t a = drawn[d];
    const std::string colour = " c" + std::to_string(drawn.size() <= 8 ? d : lane[a]);
    for (const auto& piece : shown[a].parts) mark(edge_of(a), piece, lane[a], "wset" + colour, "wpoint" + colour);
    pic.legend.push_back({"line:wset" + colour, triple_text(nodes[a].t) + ": W = " + set_text(shown[a], basis)});
  }
  if (lc) {
    constexpr std::size_t shown_dots = 32;
    std::vector<V> pts;
    std::size_t node = lc->start;
    for (std::size_t m = 0; m < lc->positions.size(); ++m) {
      if (m > 0) node = g.target(lc->links[m - 1]);
      const std::size_t j = edge_of(node);
      pts.push_back(poly.edge_point(j, arc_parameter(g, j, lc->positions[m])));
    }
    for (std::size_t m = 1; m < pts.size(); ++m) add_segment(panel, pts[m - 1], pts[m], "chain");
    for (std::size_t m = 0; m < pts.size() && m < shown_dots; ++m)
      add_dot(panel, pts[m], "p" + std::to_string(m), "pt-chain");
    pic.legend.push_back({"dot:pt-chain", "longest chain: p0, p1, .. the middle finger on each node's middle edge" +
                                              std::string(pts.size() > shown_dots ? " (first 32 labelled)" : "")});
    pic.legend.push_back({"line:chain", "its " + std::to_string(lc->links.size()) + " steps, in order"});
  }

  const std::string round_name = horizon       ? "W_m for the horizon m = " + std::to_string(*horizon) +
                                                     " (the starts from which m blocked steps follow one another)"
                                 : res.fixpoint ? "W_inf (the fixpoint)"
                                                : "the last W_m, m = " + std::to_string(res.rounds);
  panel.caption = {"verdict: " + std::string(verdict_name(res.verdict)) + ", rounds = " + std::to_string(res.rounds) +
                       (res.fixpoint ? ", fixpoint" : "") +
                       (res.empty_round ? ", empty at round " + std::to_string(*res.empty_round) : ""),
                   survivors ? "thick: " + round_name + " per node on its middle edge e_j; inward lanes: nodes sharing e_j"
                             : "no node keeps a non-empty W (the last W_m is empty everywhere)"};

  auto& val = pic.values;
  auto tf = [](bool b) { return std::string(b ? "true" : "false"); };
  val.push_back("polygon = " + polygon_text(poly) + "   n = " + std::to_string(poly.size()) + "   nodes = " +
                std::to_string(nodes.size()) + "   links = " + std::to_string(g.links().size()));
  val.push_back("verdict: " + robust_verdict_text(res));
  val.push_back("rounds = " + std::to_string(res.rounds) + "   fixpoint = " + tf(res.fixpoint) + "   empty_round = " +
                (res.empty_round ? std::to_string(*res.empty_round) : std::string("null")) +
                "   max_rounds = " + std::to_string(lim.max_rounds) + "   computed = " +
                std::to_string(res.explicit_rounds) + "   phases = " + std::to_string(res.phases.size()));
  bool chain_complete = false;
  auto lemma_chain = find_lemma5_chain(g, lim.cycle_budget, &chain_complete);
  val.push_back("printed_hypothesis = " + tf(!RegionGraph<Q>(poly).find_cycle().empty()) +
                " (decide: Lemma 5's link graph has a cycle)   chain_hypothesis = " +
                (lemma_chain ? "true" : chain_complete ? "false" : "null (the search ran out)") +
                " (a Lemma 5 chain at the actual distances)");
  if (lemma_chain)
    val.push_back("  Lemma 5 chain: " + chain_text(g, lemma_chain->start, lemma_chain->links) + "   starts = " +
                  io::interval_text(lemma_chain->starts, basis));
  std::string radicands, lengths;
  for (std::size_t c = 0; c < basis.size(); ++c) radicands += (c ? ", " : "") + basis.radicand(c).str();
  for (std::size_t e = 0; e < poly.size(); ++e)
    lengths += (e ? ", " : "") + std::string("|d_") + std::to_string(e) + "| = " + g.lengths().length(e).text(basis);
  val.push_back("basis (radicands r_c) = [" + radicands + "]   edge lengths: " + lengths);
  val.push_back("survivors (" + round_name + ", arc length from v_j on e_j): " + std::to_string(survivors) + " of " +
                std::to_string(nodes.size()) + " nodes non-empty" +
                (not_drawn.empty() ? std::string() : ", " + std::to_string(not_drawn.size()) + " not drawn:"));
  if (!not_drawn.empty()) {
    std::string s;
    for (const auto& x : not_drawn) s += (s.empty() ? "  " : "; ") + x;
    val.push_back(s);
  }
  if (cert) {
    val.push_back("cycle certificate: " + chain_text(g, cert->start, cert->links));
    val.push_back("  lap map: slope = " + std::to_string(to_int(cert->lap.slope)) +
                  ", offset = " + cert->lap.offset.text(basis) + "   lap rotation: " + angle_text(cert->lap_rotation));
    val.push_back("  domain = " + io::interval_text(cert->domain, basis));
    val.push_back("  invariant = " + io::interval_text(cert->invariant, basis) + "   positive_length = " +
                  tf(cert->positive_length) + "   cycle_search_complete = " + tf(res.cycle_search_complete));
  } else {
    val.push_back("cycle certificate: none   cycle_search_complete = " + tf(res.cycle_search_complete));
  }
  if (lc) {
    val.push_back("longest chain: " + std::to_string(lc->links.size()) + " steps (empty_round - 1)   rotation: " +
                  angle_text(lc->rotation));
    val.push_back("  triples: " + chain_text(g, lc->start, lc->links));
    std::string s;
    for (std::size_t m = 0; m < lc->positions.size(); ++m)
      s += (m ? ", " : "") + std::string("p") + std::to_string(m) + " = " + lc->positions[m].text(basis);
    val.push_back("  positions (arc length from v_j on each middle edge): " + s);
  } else if (cc) {
    val.push_back("longest chain: " + std::to_string(cc->steps) + " steps (empty_round - 1), in " +
                  std::to_string(cc->segments.size()) + " segments (a walk and its repetitions)   rotation: " +
                  angle_text(cc->rotation));
    for (const auto& seg : cc->segments)
      val.push_back("  " + std::to_string(seg.repeat) + " x " + std::to_string(seg.links.size()) + " steps");
  } else if (res.empty_round) {
    val.push_back("longest chain: none (W_0 is empty: no triple has a blocking region of positive length)");
  }
  pic.panels.push_back(std::move(panel));
  return pic;
}

}  // namespace dexrot::tool::drawing
