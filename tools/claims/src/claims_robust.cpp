// claims_robust.cpp - the theorem decided for real (SPEC 2c, 2d): the exact
// step map against the event simulation (T.step_map), the theorem's
// hypothesis against the exact survival sets (T.theorem), the corrected
// condition (T.corrected), the iteration bound on actual chains
// (T.n_bound [actual_chain]) and the mechanics against the model
// (T.gait_agrees). The ground truth is core/survival.hpp; its step map is
// checked against first_event, never against the paper's own criterion.
#include "dexrot/claims/claim_kit.hpp"

#include "dexrot/events.hpp"
#include "dexrot/gait.hpp"
#include "dexrot/gait_field.hpp"
#include "dexrot/io/ops_blocking.hpp"
#include "dexrot/io/ops_robust.hpp"
#include "dexrot/closed_walks.hpp"
#include "dexrot/survival.hpp"

#include <map>

namespace dexrot::claims {

using io::to_json;

namespace {

// ------------------------------------------------------------ the decision

json robust_query(Source& src) {
  PolygonFamily f;
  std::vector<Pt> verts = gen_rational_polygon(src, &f);
  return {{"op", "robust"}, {"polygon", to_json(verts)}, {"family", family_name(f)}};
}

/// Everything the theorem's readings need, computed once per query.
struct Decided {
  ConvexPolygon<Q> poly;
  StepGraph<Q> g;
  SurvivalResult<Q> res;
  std::string family;

  explicit Decided(const json& q) : poly(io::polygon_field<Q>(q)), g(poly), res(survive(g)) {
    family = q.contains("family") && q["family"].is_string() ? q["family"].get<std::string>() : "given";
  }
  bool decided() const { return res.verdict != RobustVerdict::undecided; }
  bool robust() const { return res.verdict == RobustVerdict::robust; }
  /// decide's cycle of Lemma 5 links exists (computed on first use: a case
  /// that does not meet a reading's hypothesis never needs it).
  bool printed() const {
    if (!printed_) printed_ = !RegionGraph<Q>(poly).find_cycle().empty();
    return *printed_;
  }
  /// The chain reading's witness (on first use, with chain_complete).
  const std::optional<LemmaChain<Q>>& chain() const {
    if (!chain_searched_) {
      chain_ = find_lemma5_chain(g, SurvivalLimits{}.cycle_budget, &chain_complete_);
      chain_searched_ = true;
    }
    return chain_;
  }
  bool chain_complete() const {
    chain();
    return chain_complete_;
  }
  json chain_hypothesis() const { return chain() ? json(true) : chain_complete() ? json(false) : json(nullptr); }

  /// The oracle's own fields for this polygon (replayed by the corpus test).
  json oracle() const {
    return {{"verdict", std::string(verdict_name(res.verdict))},
            {"printed_hypothesis", printed()},
            {"chain_hypothesis", chain_hypothesis()},
            {"empty_round", res.empty_round ? json(*res.empty_round) : json(nullptr)}};
  }
  json triple(std::size_t node) const { return io::triple_json(g.nodes()[node].t); }
  json witness() const {
    json w = {{"oracle", oracle()}, {"rounds", res.rounds}, {"n", poly.size()}};
    if (auto lc = longest_chain(g, res)) {
      json triples = json::array({triple(lc->start)});
      for (std::size_t li : lc->links) triples.push_back(triple(g.target(li)));
      w["longest_chain"] = {{"steps", lc->links.size()}, {"triples", triples}};
    }
    if (res.cycle) {
      json cyc = json::array({triple(res.cycle->start)});
      for (std::size_t li : res.cycle->links) cyc.push_back(triple(g.target(li)));
      w["certificate"] = {{"cycle", cyc},
                          {"invariant", io::interval_text(res.cycle->invariant, g.basis())},
                          {"positive_length", res.cycle->positive_length}};
    }
    if (const auto& lc = chain()) {
      json triples = json::array({triple(lc->start)});
      for (std::size_t li : lc->links) triples.push_back(triple(g.target(li)));
      w["chain"] = {{"triples", triples}, {"starts", io::interval_text(lc->starts, g.basis())}};
    }
    return w;
  }
  /// Undecided by the survival sets (the round limit): the hypothesis is not
  /// met, counted apart by family ("not met: undecided, family F"), never a pass.
  Outcome undecided() const {
    Outcome o = not_met("undecided after " + std::to_string(res.rounds) + " rounds");
    o.tags = {"undecided", "undecided, family " + family};
    return o;
  }
  Outcome outcome(bool holds) const {
    Outcome o = met(holds, witness());
    o.tags.push_back("family " + family);
    o.tags.push_back(std::string("verdict ") + std::string(verdict_name(res.verdict)));
    o.tags.push_back(g.basis().size() > 1 ? "irrational lengths" : "rational lengths");
    if (!res.phases.empty())  // the plain iteration would have needed res.rounds rounds, not res.explicit_rounds
      o.tags.push_back(res.rounds > 4096 ? "accelerated (plain rounds > 4096)" : "accelerated (phases)");
    mark_degeneracies(o, polygon_degeneracies(poly));
    return o;
  }

 private:
  mutable std::optional<bool> printed_;
  mutable std::optional<LemmaChain<Q>> chain_;
  mutable bool chain_searched_ = false, chain_complete_ = false;
};

enum class TheoremReading { printed, printed_nonempty, chain, converse, chain_converse };

Outcome check_theorem(const json& q, TheoremReading reading) {
  Decided d(q);
  if (!d.decided()) return d.undecided();
  switch (reading) {
    case TheoremReading::printed:
      if (!d.printed()) return not_met("the printed hypothesis (a cycle of Lemma 5 links) does not hold");
      return d.outcome(d.robust());
    case TheoremReading::printed_nonempty:
      if (!d.printed()) return not_met("the printed hypothesis (a cycle of Lemma 5 links) does not hold");
      return d.outcome(d.res.verdict != RobustVerdict::not_robust);
    case TheoremReading::chain:
      if (!d.chain()) return not_met(d.chain_complete() ? "no start meets Lemma 5's conditions until a triple repeats"
                                                    : "the chain search ran out of budget");
      return d.outcome(d.robust());
    case TheoremReading::converse:
      if (!d.robust()) return not_met("not robust");
      return d.outcome(d.printed());
    case TheoremReading::chain_converse:
      if (!d.robust()) return not_met("not robust");
      if (!d.chain() && !d.chain_complete()) return not_met("the chain search ran out of budget");
      return d.outcome(d.chain().has_value());
  }
  return not_met("unknown reading");
}

/// T.corrected: robust iff some simple cycle of steps has an invariant interval
/// of positive length under its lap map (an identity lap with a domain of
/// positive length, or a reflection centred inside its domain).
Outcome check_corrected(const json& q) {
  Decided d(q);
  if (d.res.verdict == RobustVerdict::undecided) return d.undecided();
  const bool certified = d.res.cycle && d.res.cycle->positive_length;
  if (!certified && !d.res.cycle_search_complete) return not_met("the cycle search ran out of budget");
  Outcome o = d.outcome(certified == d.robust());
  o.tags.push_back(d.robust() ? "robust" : "not robust");
  if (certified) o.tags.push_back(d.res.cycle->lap.slope == Sign::positive ? "identity lap" : "reflection lap");
  // Which cases the proof covers (MODEL.md section 14): Theorem B when no node
  // lies on two simple cycles; the rest is the open case, tested only.
  const CycleStructure cs = cycle_structure(d.g);
  o.tags.push_back(cs.node_disjoint ? "proved (Theorem B: cycles node-disjoint)"
                                    : "open case (a component with several cycles)");
  return o;
}

/// T.corrected [closed_walk]: on polygons whose edge lengths are commensurable
/// (one square class), robust iff some closed walk of valid steps (nodes may
/// repeat) has an invariant interval of positive length. Proved (MODEL.md
/// section 14, Theorem A); checked here by its construction: from points of
/// a component of W_inf, the orbit that always steps into W_inf repeats a
/// state, and the closed walk between the repetitions must certify; not
/// robust: no closed walk of at most 2 N links certifies.
Outcome check_closed_walk(const json& q) {
  Decided d(q);
  if (!d.decided()) return d.undecided();
  if (!d.g.lengths().one_class()) return not_met("edge lengths not commensurable (Theorem A needs one square class)");
  const IntervalOps<Q> iops(d.g.basis());
  if (!d.robust()) {
    bool complete = false;
    auto w = find_walk_certificate(d.g, 2 * d.g.nodes().size(), 200000, &complete);
    Outcome o = d.outcome(!w.has_value());
    o.tags.push_back("not robust");
    o.tags.push_back(complete ? "not robust: every closed walk up to 2N links tried" : "not robust: walk search budget");
    return o;
  }
  if (!d.res.fixpoint) return not_met("robust by a cycle certificate before the fixpoint (W_inf not computed)");
  const auto& Winf = d.res.W.back();
  constexpr std::size_t max_orbit = 20000;
  std::size_t tried = 0, repeated = 0;
  for (std::size_t a = 0; a < d.g.nodes().size(); ++a)
    for (const auto& I : Winf[a].parts) {
      if (!iops.has_length(I)) continue;
      // Points at fractions k / (m + 1) of the component (Theorem A takes a
      // generic one; a rational one that meets a domain end gives a walk that
      // may not certify, so several are tried).
      for (long m : {2L, 3L, 5L, 7L})
        for (long k = 1; k <= m; ++k) {
          RootSpan<Q> sigma = I.lo.x + Q(k, m + 1) * (I.hi.x - I.lo.x);
          ++tried;
          auto w = orbit_walk(d.g, Winf, a, sigma, max_orbit);
          if (!w) continue;
          ++repeated;
          if (!w->positive_length) continue;
          // The walk: a simple cycle, a power of one (a reflection lap taken twice), or several cycles combined.
          const std::vector<std::size_t>& L = w->links;
          std::size_t period = L.size();
          for (std::size_t p = 1; p < L.size(); ++p)
            if (L.size() % p == 0 && std::equal(L.begin() + static_cast<std::ptrdiff_t>(p), L.end(), L.begin())) {
              period = p;
              break;
            }
          std::vector<std::size_t> seen;
          bool simple = true;
          std::size_t at = w->start;
          for (std::size_t i = 0; i < period; ++i) {
            simple = simple && std::find(seen.begin(), seen.end(), at) == seen.end();
            seen.push_back(at);
            at = d.g.target(L[i]);
          }
          Outcome o = d.outcome(true);
          o.tags.push_back("robust");
          o.tags.push_back(!simple ? "robust: the orbit closes on a walk of several cycles"
                           : period == L.size() ? "robust: the orbit closes on a simple cycle"
                                                : "robust: the orbit closes on a power of a simple cycle");
          o.tags.push_back(w->lap.slope == Sign::positive ? "identity lap" : "reflection lap");
          return o;
        }
    }
  Outcome o = d.outcome(false);
  o.tags.push_back("robust");
  o.witness["orbit_starts_tried"] = tried;
  o.witness["orbits_repeated"] = repeated;
  return o;
}

/// T.corrected [post_fixed]: robust iff some K (per node a finite union of
/// intervals) of positive length satisfies K subset F(K), F the one-round
/// operator W -> W_0 intersect U (domain intersect map^{-1}(W)) (closed_walks.hpp).
/// "If" is coinduction (K subset W_inf); "only if" takes K = W_inf at the
/// fixpoint. Tested against the survival sets: robust => W_inf is post-fixed
/// with positive length (and a simple-cycle certificate's orbit is post-fixed
/// and inside W_inf); zero_length => W_inf is post-fixed without length; not
/// robust => none of the (last 64) W_m before the empty round is post-fixed
/// (it would lie in the empty W_inf).
Outcome check_post_fixed(const json& q) {
  Decided d(q);
  if (d.res.verdict == RobustVerdict::undecided) return d.undecided();
  SetOps<Q> ops = d.g.ops();
  bool holds = true;
  json w = d.witness();
  const auto& Winf = d.res.W.back();
  if (d.res.fixpoint) {
    const bool post = is_post_fixed(d.g, Winf), length = has_length(d.g, Winf);
    holds = post && length == d.robust();
    w["W_inf_post_fixed"] = post;
    if (d.res.cycle && d.res.cycle->positive_length) {
      ClosedWalk<Q> cw{d.res.cycle->start, d.res.cycle->links, d.res.cycle->lap, d.res.cycle->domain,
                       d.res.cycle->invariant, true};
      std::vector<IntervalSet<Q>> K = walk_orbit(d.g, cw);
      bool inside = true;
      for (std::size_t a = 0; a < K.size(); ++a) inside = inside && ops.subset(K[a], Winf[a]);
      const bool orbit_post = is_post_fixed(d.g, K);
      w["certificate_orbit_post_fixed"] = orbit_post;
      w["certificate_orbit_in_W_inf"] = inside;
      holds = holds && orbit_post && inside;
    }
  } else {  // emptied at round M (not robust), or robust by a certificate before the fixpoint
    if (d.robust()) {
      ClosedWalk<Q> cw{d.res.cycle->start, d.res.cycle->links, d.res.cycle->lap, d.res.cycle->domain,
                       d.res.cycle->invariant, true};
      std::vector<IntervalSet<Q>> K = walk_orbit(d.g, cw);
      holds = is_post_fixed(d.g, K) && has_length(d.g, K);
      w["certificate_orbit_post_fixed"] = holds;
    } else {
      const std::size_t last = d.res.W.size() - 1;  // W[last] is empty; the 64 rounds before it are tried
      for (std::size_t m = last > 64 ? last - 64 : 0; m < last; ++m)
        if (has_length(d.g, d.res.W[m]) && is_post_fixed(d.g, d.res.W[m])) {
          holds = false;
          w["post_fixed_round"] = m;
        }
    }
  }
  Outcome o = d.outcome(holds);
  o.tags.push_back(d.robust() ? "robust" : std::string(verdict_name(d.res.verdict)));
  return o;
}

/// T.n_bound on actual chains: from a point of W_inf at every node, the chain
/// that always takes the first valid step (l counterclockwise after k) landing
/// in W_inf repeats a triple within n iterations.
Outcome check_n_bound_actual(const json& q, bool cycle_length) {
  Decided d(q);
  if (d.res.verdict == RobustVerdict::undecided) return d.undecided();
  if (!d.res.fixpoint) return not_met("no fixpoint");
  std::size_t worst = 0, starts = 0;
  json worst_chain;
  bool closed = true;
  for (std::size_t a = 0; a < d.g.nodes().size(); ++a) {
    const IntervalSet<Q>& W = d.res.last(a);
    if (W.empty()) continue;
    ++starts;
    bool repeated = false;
    Chain<Q> c = follow(d.g, a, some_point(W, d.g.basis()), &d.res.W.back(), 4 * d.g.nodes().size() + 4, true, &repeated);
    closed = closed && repeated;
    std::size_t measure = c.links.size();
    if (cycle_length && repeated) {  // steps from the first visit of the repeated triple
      const std::size_t end = d.g.target(c.links.back());
      std::size_t first = 0;
      std::size_t node = a;
      while (node != end) node = d.g.target(c.links[first++]);
      measure = c.links.size() - first;
    }
    if (measure >= worst) {
      worst = measure;
      worst_chain = json::array({d.triple(a)});
      for (std::size_t li : c.links) worst_chain.push_back(d.triple(d.g.target(li)));
    }
  }
  if (starts == 0) return not_met("W_inf is empty");
  Outcome o = d.outcome(closed && worst <= d.poly.size());
  o.witness["worst"] = worst;
  o.witness["worst_chain"] = worst_chain;
  if (!closed) o.witness["problem"] = "a point of W_inf has no valid step into W_inf";
  return o;
}

// ------------------------------------------------------------ T.step_map

/// A Lemma 5 step from the blocked configuration of a node, at a rational
/// position s of its r2: grip V (on e_j) and W (its foot on e_k), track e_l.
json step_query(Source& src) {
  std::vector<Pt> verts = src.coin() ? gen_pythagorean_polygon(src) : gen_rational_polygon(src);
  ConvexPolygon<Q> poly(verts);
  StepGraph<Q> g(poly);
  json q = {{"op", "reach"}, {"polygon", to_json(verts)}};
  if (g.links().empty()) return q;
  const StepLink<Q>& L = g.links()[src.pick(g.links().size())];
  const auto& r2 = g.nodes()[*g.index(L.from)].r2;
  Q s = r2.lo + (r2.hi - r2.lo) * gen_unit_parameter(src);
  Pt V = poly.edge_point(L.from.j, s), W = foot(V, poly.edge_line(L.from.k));
  q.update({{"i", L.from.j}, {"j", L.from.k}, {"k", L.to.k}, {"P", to_json(V)}, {"Q", to_json(W)}, {"sense", "ccw"},
            {"from", {L.from.i, L.from.j, L.from.k}}});
  if (V != W)
    if (auto sense = sense_towards(Grip<Q>(poly, (long long)L.from.j, (long long)L.from.k, V, W), EventKind::blocked_j))
      q["sense"] = *sense == Sense::ccw ? "ccw" : "cw";
  return q;
}

/// The model (step_map.hpp) against the exact event simulation: the step is
/// valid iff the simulated motion reaches the block (G at the finger on e_k),
/// and then the simulated end position, sense and rotation equal the model's.
Outcome check_step_map(const json& q) {
  if (!q.contains("from")) return not_met("the polygon has no Lemma 5 step");
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  StepGraph<Q> g(poly);
  const json& f = q.at("from");
  EdgeTriple from{f[0].get<std::size_t>(), f[1].get<std::size_t>(), f[2].get<std::size_t>()};
  EdgeTriple to{from.j, from.k, static_cast<std::size_t>(io::index_field(q, "k"))};
  auto a = g.index(from);
  if (!a) return not_met("from has no regions");
  const StepLink<Q>* L = nullptr;
  for (std::size_t li : g.nodes()[*a].out)
    if (g.links()[li].to == to) L = &g.links()[li];
  if (!L) return not_met("no such step");
  Pt V = io::point_field<Q>(q, "P"), W = io::point_field<Q>(q, "Q");
  const RootSpan<Q> sigma = g.arc(*a, poly.edge_parameter(from.j, V));
  std::optional<StepCondition> failed = failed_condition(*L, sigma, g.basis());
  if (failed == StepCondition::in_r2) return not_met("V is not in r2: not a blocked configuration");
  // The simulation.
  std::string simulated;
  std::optional<TrackingEvent<Q>> ev;
  std::optional<Grip<Q>> grip;
  if (V == W) {
    simulated = "degenerate: the fixed fingers coincide";
  } else {
    grip.emplace(poly, (long long)from.j, (long long)from.k, V, W);
    try {
      ev = first_event(*grip, to.k, io::sense_field(q));
      simulated = reaches(*ev, EventKind::blocked_j) ? "blocked" : std::string(event_name(ev->kind));
    } catch (const PreconditionError& e) {
      if (e.violation() != Violation::not_on_edge) throw;
      simulated = "the pusher starts off its edge";
    }
  }
  const bool sim_valid = simulated == "blocked";
  json w = {{"model", failed ? std::string(condition_name(*failed)) : std::string("valid")}, {"simulated", simulated},
            {"sigma", sigma.text(g.basis())}};
  Outcome o;
  if (!failed && sim_valid) {
    std::optional<Pose<Q>> end = blocked_pose(*grip, *ev);
    if (!end) return not_met("the blocked pose is irrational (the simulation cannot give a rational end point)");
    Pt Vp = end->to_body(W);
    const RootSpan<Q> predicted = L->map(sigma);
    const RootSpan<Q> simulated_arc = g.arc(*g.index(to), poly.edge_parameter(to.j, Vp));
    const bool same_sense = sense_sign(io::sense_field(q)) == L->rotation.sense;
    const bool same_rotation = sign_of(cross(*ev->rotation, L->rotation.z)) == Sign::zero &&
                               sign_of(dot(*ev->rotation, L->rotation.z)) == Sign::positive;
    w["predicted"] = predicted.text(g.basis());
    w["simulated_end"] = simulated_arc.text(g.basis());
    o = met(predicted == simulated_arc && poly.on_edge(to.j, Vp) && same_sense && same_rotation, w);
    o.tags.push_back("valid");
  } else {
    o = met(failed.has_value() && !sim_valid, w);
    o.tags.push_back(failed ? "invalid: " + std::string(condition_name(*failed)) : "invalid");
  }
  o.tags.push_back(g.basis().size() > 1 ? "irrational lengths" : "rational lengths");
  return o;
}

// ------------------------------------------------------------ T.gait_agrees

/// Rational-length polygons (tangential, Pythagorean or rectangles) and, as
/// often, polygons with irrational edge lengths (integer triangles of every
/// angle kind, hull quadrilaterals; the gait then runs in the multiquadratic
/// field of the edge lengths, gait_field.hpp), with a random start position.
json gait_model_query(Source& src) {
  std::vector<Pt> verts;
  switch (src.pick(5)) {
    case 0: verts = gen_tangential_polygon(src, 6); break;
    case 1: verts = gen_pythagorean_polygon(src, 5); break;
    case 3: verts = gen_triangle(src, AngleKind::any, AngleKind::any); break;
    case 4: verts = gen_hull_polygon(src, 4, 8); break;
    default: {  // rectangles, half of them squares (robust: an identity lap)
      Q w(1 + src.range(0, 3)), h = src.coin() ? w : Q(1 + src.range(0, 3));
      verts = {Pt(Q(0), Q(0)), Pt(w, Q(0)), Pt(w, h), Pt(Q(0), h)};
    }
  }
  ConvexPolygon<Q> poly(verts);
  StepGraph<Q> g(poly);
  json q = {{"op", "robust"}, {"polygon", to_json(verts)}};
  if (g.nodes().empty()) return q;
  q["gait_start"] = {{"node", src.pick(g.nodes().size())}, {"lambda", to_json(gen_unit_parameter(src, 24))}};
  return q;
}

/// The blocked configuration of node a at edge parameter s (V on e_j, W its
/// foot on e_k) and a request of 1000 turns in the sense `sense`.
struct GaitStart {
  Pt V, W;
  AngleValue<Q> request;
};
GaitStart gait_start(const StepGraph<Q>& g, std::size_t a, const Q& s, Sign sense) {
  const auto& poly = g.polygon();
  const EdgeTriple t = g.nodes()[a].t;
  GaitStart out{poly.edge_point(t.j, s), Pt(), AngleValue<Q>::zero()};
  out.W = foot(out.V, poly.edge_line(t.k));
  out.request.turns = 1000;
  if (sense == Sign::negative) out.request = -out.request;
  return out;
}

/// Runs the robust four-finger gait from the blocked configuration of node a
/// at sigma along `seq` for at most max_steps steps, in the sense `sense`.
GaitResult<Q> gait_from(const StepGraph<Q>& g, std::size_t a, const Q& s, const std::vector<std::size_t>& seq,
                        Sign sense, std::size_t max_steps) {
  const GaitStart st = gait_start(g, a, s, sense);
  return run_gait(g.polygon(), seq, st.V, st.W, st.request, GaitMode::robust, max_steps);
}

/// What T.gait_agrees reads of a run: its steps, blocked steps and stop.
struct GaitSummary {
  std::size_t steps = 0, blocked = 0;
  bool reached = false;
  GaitStop stop = GaitStop::none;
  std::string reason;
};
template <class FT>
GaitSummary summarise(const GaitResult<FT>& r) {
  GaitSummary out{r.steps.size(), 0, r.reached, r.stop, r.reason};
  for (const auto& st : r.steps) out.blocked += reaches(st.event, EventKind::blocked_j) ? 1 : 0;
  return out;
}

/// gait_from, exact on every rational polygon: over the rationals when the
/// edge lengths are rational, else in the multiquadratic field of the edge
/// lengths (gait_field.hpp).
GaitSummary exact_gait_from(const StepGraph<Q>& g, std::size_t a, const Q& s, const std::vector<std::size_t>& seq,
                            Sign sense, std::size_t max_steps) {
  const GaitStart st = gait_start(g, a, s, sense);
  if (gait_field_is_rational(g.polygon(), st.V, st.W))
    return summarise(run_gait(g.polygon(), seq, st.V, st.W, st.request, GaitMode::robust, max_steps));
  return summarise(run_gait_in_field(g.polygon(), seq, st.V, st.W, st.request, GaitMode::robust, max_steps));
}

bool one_sense(const StepGraph<Q>& g, const std::vector<std::size_t>& links) {
  for (std::size_t li : links)
    if (g.links()[li].rotation.sense != g.links()[links.front()].rotation.sense) return false;
  return true;
}

/// From a start in W_inf (a cycle certificate's invariant interval) the gait
/// along the cycle runs 100 steps; from a start in W_m minus W_{m+1} it makes
/// exactly m blocked steps along the model's chain and fails at the next.
Outcome check_gait_agrees(const json& q) {
  if (!q.contains("gait_start")) return not_met("no node with regions");
  Decided d(q);
  const std::size_t a = q.at("gait_start").at("node").get<std::size_t>();
  const Q lambda = io::rational_from_json<Q>(q.at("gait_start").at("lambda"), "gait_start.lambda");
  // Both kinds of polygon are counted: on irrational lengths the gait runs in
  // the field of the edge lengths (exact_gait_from), never stopping "irrational".
  const char* lengths = d.g.basis().size() > 1 ? "irrational lengths" : "rational lengths";
  SetOps<Q> ops = d.g.ops();
  json w = {{"oracle", d.oracle()}};
  if (d.robust() && d.res.cycle && d.res.cycle->positive_length) {
    // Survivors: a rational point of the certificate's invariant interval, around the cycle.
    const auto& c = *d.res.cycle;
    auto st = safe_rational_start(d.g, c, lambda);
    if (auto* why = std::get_if<std::string>(&st)) return not_met(*why);
    const SafeStart& ss = std::get<SafeStart>(st);
    if (!one_sense(d.g, c.links)) return not_met("the cycle mixes senses (the gait turns one way)");
    GaitSummary r = exact_gait_from(d.g, c.start, ss.s, ss.edges, ss.sense, 100);
    w["start"] = ss.sigma.text(d.g.basis());
    w["steps"] = r.steps;
    w["reason"] = r.reason;
    Outcome o = met(r.steps == 100 && r.stop == GaitStop::step_limit, w);
    o.tags.push_back("survives 100 steps");
    o.tags.push_back(lengths);
    return o;
  }
  // Dying: the start's level m (x in W_m, not in W_{m+1}) and the model's chain of m steps.
  const StepNode<Q>& node = d.g.nodes()[a];
  const Q s = node.r2.lo + (node.r2.hi - node.r2.lo) * lambda;
  const RootSpan<Q> x0 = d.g.arc(a, s);
  const Pt V = d.g.polygon().edge_point(node.t.j, s);
  if (V == foot(V, d.g.polygon().edge_line(node.t.k)))
    return not_met("the start is at the corner: the two fixed fingers coincide (no grip)");
  bool forever = false, unknown = false;
  const std::optional<std::size_t> level = start_survives(d.g, d.res, a, x0, &forever, &unknown);
  if (!level) return not_met("the start survives every computed round");
  const std::size_t m = *level;  // x0 in W_m, not in W_{m+1}
  if (m > 1000) return not_met("the start survives more than 1000 steps (a long phase): beyond this reading's gait runs");
  Chain<Q> model = descend(d.g, d.res, a, x0, m);
  std::vector<std::size_t> links = model.links;
  if (links.size() != m) return not_met("model chain incomplete (a W set without a witness step)");
  const std::size_t at = links.empty() ? a : d.g.target(links.back());
  if (d.g.nodes()[at].out.empty()) return not_met("the chain ends at a triple without Lemma 5 steps");
  links.push_back(d.g.nodes()[at].out.front());  // the step that must fail
  if (!one_sense(d.g, links)) return not_met("the chain mixes senses (the gait turns one way)");
  GaitSummary r =
      exact_gait_from(d.g, a, s, edge_sequence(d.g, a, links), d.g.links()[links.front()].rotation.sense, m + 1);
  const bool failed_last = !r.reached && r.stop != GaitStop::step_limit && r.blocked == m;
  w["start"] = x0.text(d.g.basis());
  w["level"] = m;
  w["gait_steps"] = r.steps;
  w["reason"] = r.reason;
  Outcome o = met(failed_last, w);
  o.tags.push_back("dies where predicted");
  o.tags.push_back(lengths);
  return o;
}

// ------------------------------------------------------------ A.finger_bound

/// "To bound the finger motions, we use a four finger hand." From a safe start
/// (a rational point of a cycle certificate's invariant interval) the gait's
/// body-frame state repeats after L steps (one lap for an identity lap, two for
/// a reflection), so the plane pose after kL steps is T_L^k, T_L the composed
/// plane pose of the first L steps (each step's pose maps the body at its end
/// to the plane frame at its start). The fingers' plane positions stay bounded
/// iff T_L is not a pure translation by a nonzero vector (a rotation about a
/// point, or the identity, keeps every orbit bounded).
Outcome check_finger_bound(const json& q) {
  if (!q.contains("gait_start")) return not_met("no node with regions");
  Decided d(q);
  if (d.g.basis().size() > 1) return not_met("irrational edge lengths: the gait's poses are not all rational");
  if (!d.robust() || !d.res.cycle || !d.res.cycle->positive_length) return not_met("no cycle certificate");
  const auto& c = *d.res.cycle;
  if (!one_sense(d.g, c.links)) return not_met("the cycle mixes senses (the gait turns one way)");
  const Q lambda = io::rational_from_json<Q>(q.at("gait_start").at("lambda"), "gait_start.lambda");
  auto st = safe_start(d.g, c, lambda);
  if (auto* why = std::get_if<std::string>(&st)) return not_met(*why);
  const SafeStart& ss = std::get<SafeStart>(st);
  const bool one_lap = c.lap(ss.sigma) == ss.sigma;  // identity lap, or the reflection's centre
  const std::size_t L = c.links.size() * (one_lap ? 1 : 2);
  GaitResult<Q> r = gait_from(d.g, c.start, ss.s, ss.edges, ss.sense, L);
  if (r.steps.size() != L) return not_met("the gait stopped before one period: " + r.reason);
  Pose<Q> T = Pose<Q>::identity();
  for (const auto& st : r.steps) {
    Grip<Q> grip(d.g.polygon(), (long long)st.fixed_first.edge, (long long)st.fixed_second.edge, st.fixed_first.point,
                 st.fixed_second.point);
    std::optional<Pose<Q>> p = blocked_pose(grip, st.event);
    if (!p) return not_met("an irrational blocked pose");
    T = Pose<Q>{T.R * p->R, T.R.apply(p->u) + T.u};  // T_{s+1}(x) = T_s(p(x))
  }
  const bool translation = T.R == Rotation<Q>{};
  const bool drifts = translation && !(sign_of(T.u.x) == Sign::zero && sign_of(T.u.y) == Sign::zero);
  Outcome o = met(!drifts, {{"period_steps", L},
                            {"R", {to_json(T.R.c), to_json(T.R.s)}},
                            {"u", to_json(T.u)},
                            {"oracle", d.oracle()}});
  o.tags.push_back(drifts ? "drifts" : translation ? "periodic" : "turns about a point");
  mark_degeneracies(o, polygon_degeneracies(d.poly));
  return o;
}

/// "Such an algorithm for rotations of angles > 2 pi performed by a three
/// finger hand requires complete revolutions of the fingers." With three
/// fingers on a triangle each finger keeps its edge (the released finger is
/// the next pusher, on its own edge). From a safe start, run the steps until
/// the body has turned by more than 2 pi; a finger on edge e then winds about
/// the body's centroid by the total rotation plus delta_e, the principal
/// angle from its first to its last body direction seen from the centroid
/// (|delta_e| < pi: an edge subtends less than pi from an interior point, so
/// the per-step changes telescope). Holds iff some finger winds by >= 2 pi.
json three_finger_query(Source& src) {
  std::vector<Pt> verts = gen_pythagorean_polygon(src, 3);
  ConvexPolygon<Q> poly(verts);
  StepGraph<Q> g(poly);
  json q = {{"op", "robust"}, {"polygon", to_json(verts)}};
  if (!g.nodes().empty()) q["gait_start"] = {{"node", 0}, {"lambda", to_json(gen_unit_parameter(src, 24))}};
  return q;
}

Outcome check_three_finger(const json& q) {
  if (!q.contains("gait_start")) return not_met("no node with regions");
  Decided d(q);
  if (d.poly.size() != 3) return not_met("the three-finger statement is about a triangle");
  if (d.g.basis().size() > 1) return not_met("irrational edge lengths");
  if (!d.robust() || !d.res.cycle || !d.res.cycle->positive_length) return not_met("no cycle certificate");
  const auto& c = *d.res.cycle;
  const Q lambda = io::rational_from_json<Q>(q.at("gait_start").at("lambda"), "gait_start.lambda");
  auto st = safe_start(d.g, c, lambda);
  if (auto* why = std::get_if<std::string>(&st)) return not_met(*why);
  const SafeStart& ss = std::get<SafeStart>(st);
  GaitResult<Q> r = gait_from(d.g, c.start, ss.s, ss.edges, ss.sense, 12);
  const AngleValue<Q> full = AngleValue<Q>{Vec2<Q>(Q(1), Q(0)), 1};  // 2 pi
  // The first prefix of steps whose total magnitude exceeds 2 pi.
  std::size_t steps = 0;
  AngleValue<Q> total = AngleValue<Q>::zero();
  for (const auto& st : r.steps) {
    if (!st.end_contacts) return not_met("an irrational blocked pose");
    total = st.total;
    ++steps;
    AngleValue<Q> mag = compare(total, AngleValue<Q>::zero()) == Comparison::smaller ? -total : total;
    if (full < mag) break;
  }
  AngleValue<Q> mag = compare(total, AngleValue<Q>::zero()) == Comparison::smaller ? -total : total;
  if (!(full < mag)) return not_met("the gait did not turn by more than 2 pi in 12 steps");
  const Pt centroid = (d.poly.vertex(0) + d.poly.vertex(1) + d.poly.vertex(2)) / Q(3);
  // Each edge's finger: its body point at the start and after the last step.
  const auto& first = r.steps.front();
  std::map<std::size_t, Pt> start_at = {{first.fixed_first.edge, first.fixed_first.point},
                                        {first.fixed_second.edge, first.fixed_second.point},
                                        {first.pusher.edge, first.pusher.point}};
  const auto& last = r.steps[steps - 1];
  std::array<std::size_t, 3> last_edges = {last.fixed_first.edge, last.fixed_second.edge, last.pusher.edge};
  json windings = json::array();
  bool revolves = false;
  for (std::size_t a = 0; a < 3; ++a) {
    const std::size_t e = last_edges[a];
    Vec2<Q> d0 = start_at.at(e) - centroid, d1 = (*last.end_contacts)[a] - centroid;
    Vec2<Q> rel{dot(d1, d0), cross(d0, d1)};  // d1 * conj(d0): the principal angle delta_e
    AngleValue<Q> delta = AngleValue<Q>::from_direction(rel);
    if (sign_of(rel.y) == Sign::negative) delta.turns = -1;  // (-pi, 0): arg in [pi, 2pi) minus one turn
    AngleValue<Q> winding = total + delta;
    AngleValue<Q> wmag = compare(winding, AngleValue<Q>::zero()) == Comparison::smaller ? -winding : winding;
    revolves = revolves || !(wmag < full);
    windings.push_back({{"edge", e}, {"winding", to_json(winding)}});
  }
  Outcome o = met(revolves, {{"steps", steps}, {"total", to_json(total)}, {"windings", windings}, {"oracle", d.oracle()}});
  mark_degeneracies(o, polygon_degeneracies(d.poly));
  return o;
}

}  // namespace

std::vector<Claim> robust_claims() {
  using E = Expectation;
  std::vector<Claim> c;
  c.push_back({"T.step_map", "simulated",
               "the exact step map (|XV'| = |XV|, X the corner of e_j, e_k) and its five validity conditions agree "
               "with the event simulation: valid iff the push blocks at the finger on e_k, at the predicted point",
               "reach", E::holds, step_query, check_step_map, {"valid", "invalid: lands_in_r2", "invalid: pusher_start"}});
  c.back().headline = "the derived statement (SPEC 2c)";
  c.push_back({"T.theorem", "printed",
               "a cycle of Lemma 5 links (Delta_Omega holding a positive distance) implies robust rotation: W_inf "
               "holds an interval of positive length",
               "robust", E::to_find_out, robust_query, [](const json& q) { return check_theorem(q, TheoremReading::printed); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"T.theorem", "printed_nonempty", "a cycle of Lemma 5 links implies W_inf non-empty (rotation by any "
               "angle from some exact start)",
               "robust", E::to_find_out, robust_query,
               [](const json& q) { return check_theorem(q, TheoremReading::printed_nonempty); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"T.theorem", "chain",
               "the fairest reading: a start from which Lemma 5's conditions hold with the actual distances at every "
               "iteration until the triple repeats implies robust rotation",
               "robust", E::to_find_out, robust_query, [](const json& q) { return check_theorem(q, TheoremReading::chain); }});
  c.back().found = Found::fails;
  c.back().headline =
      "'possible to iterate the conditions in lemma 5 until there is a repetition', with the actual "
      "finger distances";
  c.back().assesses_degeneracy = true;
  c.push_back({"T.theorem", "converse", "robust rotation implies a cycle of Lemma 5 links", "robust", E::to_find_out,
               robust_query, [](const json& q) { return check_theorem(q, TheoremReading::converse); }});
  c.back().assesses_degeneracy = true;
  c.push_back({"T.theorem", "chain_converse", "robust rotation implies the chain reading's hypothesis", "robust",
               E::to_find_out, robust_query, [](const json& q) { return check_theorem(q, TheoremReading::chain_converse); }});
  c.back().assesses_degeneracy = true;
  c.push_back({"T.corrected", "simple_cycle",
               "robust iff some simple cycle of valid Lemma 5 steps has an invariant interval of positive length: its "
               "lap map is the identity on a domain of positive length, or a reflection centred inside its domain "
               "(proved when no node lies on two simple cycles, MODEL.md section 14 Theorem B: each case is tagged "
               "proved or open)",
               "robust", E::to_find_out, robust_query, check_corrected, {"robust", "not robust"}});
  c.back().headline = "dexrot's corrected statement";
  c.back().assesses_degeneracy = true;
  c.push_back({"T.corrected", "closed_walk",
               "on polygons whose edge lengths are commensurable: robust iff some closed walk of valid steps (nodes may "
               "repeat) has an invariant interval of positive length (proved, MODEL.md section 14, Theorem A; checked "
               "by its construction: the orbit that always steps into W_inf repeats a state and the walk between "
               "certifies)",
               "robust", E::to_find_out, robust_query, check_closed_walk, {"robust", "not robust"}});
  c.back().assesses_degeneracy = true;
  c.push_back({"T.corrected", "post_fixed",
               "robust iff some K (per node a finite union of intervals) of positive length satisfies K subset F(K), F "
               "the one-round operator W -> W_0 intersect U (domain intersect map^{-1}(W)): checked against the "
               "survival sets (W_inf post-fixed exactly when robust or zero_length, a certificate's orbit post-fixed "
               "and inside W_inf, no W_m before the empty round post-fixed)",
               "robust", E::to_find_out, robust_query, check_post_fixed, {"robust", "not_robust"}});
  c.back().assesses_degeneracy = true;
  c.push_back({"T.n_bound", "actual_chain",
               "from W_inf, the chain taking the first valid step (l counterclockwise after k) into W_inf repeats a "
               "triple within n iterations",
               "robust", E::to_find_out, robust_query, [](const json& q) { return check_n_bound_actual(q, false); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"T.n_bound", "actual_cycle_length",
               "the cycle that chain (first valid step into W_inf) enters has at most n triples", "robust",
               E::to_find_out, robust_query, [](const json& q) { return check_n_bound_actual(q, true); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.back().case_factor = 10;  // about 1 failure in 1700 cases
  c.push_back({"T.gait_agrees", "model",
               "on rational polygons (rational or irrational edge lengths, the latter in the field of the lengths) the "
               "four-finger gait runs 100 steps from a start in W_inf, and from a start in W_m minus W_{m+1} blocks "
               "exactly m times and fails at the next step",
               "robust", E::holds, gait_model_query, check_gait_agrees,
               {"survives 100 steps", "dies where predicted", "rational lengths", "irrational lengths"}});
  c.back().headline = "the mechanics against the model";
  c.push_back({"A.finger_bound", "three_finger_revolves",
               "a three-finger rotation of a triangle by more than 2 pi (each finger keeps its edge) winds some finger "
               "about the body by at least 2 pi",
               "robust", E::to_find_out, three_finger_query, check_three_finger});
  c.back().assesses_degeneracy = true;
  c.push_back({"A.finger_bound", "four_finger_bounded",
               "along the four-finger gait from a safe start the fingers' plane positions stay in a bounded set (the "
               "body's plane pose after one period of the gait is not a nonzero translation)",
               "robust", E::to_find_out, gait_model_query, check_finger_bound});
  c.back().found = Found::fails;
  c.back().headline = "'to bound the finger motions, we use a four finger hand', on the gait's own safe starts";
  c.back().assesses_degeneracy = true;
  return c;
}

}  // namespace dexrot::claims
