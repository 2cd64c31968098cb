// survival.hpp - robust rotation decided exactly: survival sets and their
// greatest fixpoint (SPEC 2d; claims T.theorem, T.corrected, T.n_bound; oracle
// op `robust`).
//
// Nodes are the triples T = (i, j, k) with candidate blocking regions (r2 of
// positive length); a node's state is the arc length sigma of its middle
// finger on e_j (step_map.hpp). Links are the Lemma 5 steps T -> (j, k, l),
// each an isometry of arc length valid on an interval of sigma.
//
//   W_0(T)     = r2(T)
//   W_{m+1}(T) = { sigma in W_0(T) : some valid step lands in W_m(T') }
//   W_inf      = the intersection of all W_m (the greatest fixpoint).
//
// W_m(T) is the set of starts from which m valid steps can follow one another;
// each W_m is a finite union of intervals with exact ends (interval_set.hpp),
// and W_{m+1} is a subset of W_m. survive() computes rounds until
//   * every W_m is empty: NOT ROBUST; the certificate is that round M (the
//     longest chain of blocked steps has M - 1 steps), with a longest chain;
//   * W_{m+1} == W_m: the fixpoint, reached exactly; ROBUST when some W_inf(T)
//     has positive length (a whole interval of starts survives for ever: the
//     tolerance to position error the paper means), ZERO_LENGTH when W_inf is
//     non-empty but only isolated points survive;
//   * the round limit: UNDECIDED (with the round reached), unless a cycle
//     certificate (below) proves robustness. Never a guess.
//
// Cycle certificates (T.corrected). A simple cycle of links C has a lap map
// (the composition of its isometries, x -> +-x + c) and a lap domain D_C (the
// starts from which every step of the lap is valid). An interval J of
// positive length with J subset of D_C and lap(J) = J proves robustness: from
// J the lap can be repeated for ever. J exists iff the lap is the identity
// (c = 0, J = D_C) or a reflection whose centre c/2 lies inside D_C (J =
// D_C intersect lap(D_C)); a translation with c != 0 drifts out of every
// bounded set. find_cycle_certificate() searches simple cycles with that
// propagation.
#pragma once

#include "dexrot/step_map.hpp"
#include "dexrot/survival_phase.hpp"

#include <algorithm>
#include <functional>
#include <limits>
#include <map>
#include <string_view>

namespace dexrot {

template <class FT>
struct StepNode {
  EdgeTriple t;
  ParameterInterval<FT> r2;
  IntervalSet<FT> W0;
  std::vector<std::size_t> out;  ///< link indices, in the choice rule's order (l counterclockwise after k)
};

/// All nodes and Lemma 5 steps of a polygon, with their exact maps.
template <class FT>
class StepGraph {
 public:
  explicit StepGraph(const ConvexPolygon<FT>& poly) : poly_(poly), len_(poly) {
    const std::size_t n = poly.size();
    SetOps<FT> ops(len_.basis());
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = 0; k < n; ++k) {
          if (i == j || j == k || i == k) continue;
          auto iv = r2_interval(poly, (long long)i, (long long)j, (long long)k);
          if (!iv || !(iv->lo < iv->hi)) continue;
          StepNode<FT> node;
          node.t = {i, j, k};
          node.r2 = *iv;
          node.W0 = ops.single(Interval<FT>::closed(iv->lo * len_.length(j), iv->hi * len_.length(j)));
          index_[node.t] = nodes_.size();
          nodes_.push_back(std::move(node));
        }
    for (std::size_t a = 0; a < nodes_.size(); ++a) {
      const EdgeTriple t = nodes_[a].t;
      if (poly.edges_parallel(t.j, t.k)) continue;  // no grip centre for the fingers kept on e_j, e_k
      for (std::size_t step = 1; step < n; ++step) {
        std::size_t l = (t.k + step) % n;
        if (l == t.j) continue;
        auto b = index({t.j, t.k, l});
        if (!b) continue;
        links_.push_back(make_step(poly, len_, t, nodes_[a].r2, nodes_[*b].t, nodes_[*b].r2));
        target_.push_back(*b);
        nodes_[a].out.push_back(links_.size() - 1);
      }
    }
  }

  const ConvexPolygon<FT>& polygon() const { return poly_; }
  const EdgeLengths<FT>& lengths() const { return len_; }
  const RootBasis<FT>& basis() const { return len_.basis(); }
  SetOps<FT> ops() const { return SetOps<FT>(len_.basis()); }
  const std::vector<StepNode<FT>>& nodes() const { return nodes_; }
  const std::vector<StepLink<FT>>& links() const { return links_; }
  std::size_t target(std::size_t link) const { return target_.at(link); }
  std::optional<std::size_t> index(const EdgeTriple& t) const {
    auto it = index_.find(t);
    if (it == index_.end()) return std::nullopt;
    return it->second;
  }
  /// sigma of the point of edge parameter s on the middle edge of node a.
  RootSpan<FT> arc(std::size_t a, const FT& s) const { return s * len_.length(nodes_[a].t.j); }
  /// The edge parameter of sigma on the middle edge of node a, when rational.
  std::optional<FT> parameter(std::size_t a, const RootSpan<FT>& sigma) const {
    if (sigma.is_zero()) return FT(0);
    return ratio(sigma, len_.length(nodes_[a].t.j));
  }

 private:
  ConvexPolygon<FT> poly_;
  EdgeLengths<FT> len_;
  std::vector<StepNode<FT>> nodes_;
  std::vector<StepLink<FT>> links_;
  std::vector<std::size_t> target_;
  std::map<EdgeTriple, std::size_t> index_;
};

enum class RobustVerdict { robust, zero_length, not_robust, undecided };

constexpr std::string_view verdict_name(RobustVerdict v) {
  switch (v) {
    case RobustVerdict::robust: return "robust";
    case RobustVerdict::zero_length: return "zero_length";
    case RobustVerdict::not_robust: return "not_robust";
    case RobustVerdict::undecided: return "undecided";
  }
  return "unknown";
}

/// A closed walk of links with an invariant interval of its lap map.
template <class FT>
struct CycleCertificate {
  std::vector<std::size_t> links;  ///< in order; links[0] starts at node `start`
  std::size_t start = 0;
  Isometry<FT> lap;                ///< sigma at start -> sigma after one lap
  Interval<FT> domain;             ///< starts from which the whole lap is valid
  Interval<FT> invariant;          ///< J subset of domain with lap(J) = J
  bool positive_length = false;
  AngleValue<FT> lap_rotation;     ///< the signed rotation of one lap
};

template <class FT>
struct SurvivalResult {
  RobustVerdict verdict = RobustVerdict::undecided;
  std::size_t rounds = 0;                        ///< the last round reached (W_rounds is W.back())
  bool fixpoint = false;                         ///< W_rounds == W_{rounds-1}
  std::optional<std::size_t> empty_round;        ///< the first m with W_m empty everywhere
  /// The states computed explicitly, W[i] = W_{W_round[i]}, rounds increasing;
  /// without phases W_round[i] == i. Between W_round[i] and W_round[i+1] > W_round[i] + 1
  /// lies a phase (survival_phase.hpp) starting at W_round[i].
  std::vector<SurvivalState<FT>> W;
  std::vector<std::size_t> W_round;
  std::vector<SurvivalPhase<FT>> phases;         ///< the accelerated jumps, in order
  std::size_t explicit_rounds = 0;               ///< rounds computed (plain rounds and the phases' probes)
  std::size_t plain_rounds_needed = 0;           ///< = rounds: what the plain iteration computes to get here
  bool budget_exhausted = false;                 ///< stopped by SurvivalLimits::max_rounds
  bool reached_target = false;                   ///< stopped at SurvivalLimits::target
  std::optional<CycleCertificate<FT>> cycle;     ///< a cycle certificate, when the search found one
  bool cycle_search_complete = false;
  const IntervalSet<FT>& last(std::size_t node) const { return W.back().at(node); }
};

/// Positions of node `a` from which the step `link` is valid and lands in `target_set`.
template <class FT>
IntervalSet<FT> step_preimage(const StepGraph<FT>& g, std::size_t link, const IntervalSet<FT>& target_set) {
  SetOps<FT> ops = g.ops();
  const StepLink<FT>& L = g.links()[link];
  return ops.intersect(ops.image(target_set, L.map.inverse()), L.domain);
}

/// Searches simple cycles of links for an invariant interval of positive
/// length (and remembers a zero-length one). `budget` bounds the links tried;
/// `complete` says whether the whole search space was covered.
template <class FT>
std::optional<CycleCertificate<FT>> find_cycle_certificate(const StepGraph<FT>& g, std::size_t budget, bool* complete) {
  const IntervalOps<FT> iops(g.basis());
  std::optional<CycleCertificate<FT>> best;
  std::size_t tried = 0;
  bool out_of_budget = false;
  const std::size_t N = g.nodes().size();
  std::vector<bool> on_path(N, false);
  std::vector<std::size_t> path;
  for (std::size_t s = 0; s < N && !(best && best->positive_length) && !out_of_budget; ++s) {
    std::function<bool(std::size_t, const Isometry<FT>&, const Interval<FT>&)> dfs =
        [&](std::size_t at, const Isometry<FT>& to_here, const Interval<FT>& dom) -> bool {
      for (std::size_t li : g.nodes()[at].out) {
        if (++tried > budget) {
          out_of_budget = true;
          return false;
        }
        const StepLink<FT>& L = g.links()[li];
        const std::size_t b = g.target(li);
        if (b < s || (b != s && on_path[b])) continue;
        Interval<FT> d2 = iops.intersect(dom, iops.image(L.domain, to_here.inverse()));
        if (iops.is_empty(d2)) continue;
        Isometry<FT> f = then(to_here, L.map);
        path.push_back(li);
        if (b == s) {
          Interval<FT> J =
              f.slope == Sign::positive
                  ? (f.offset.is_zero() ? d2 : Interval<FT>::closed(RootSpan<FT>(FT(1)), RootSpan<FT>(FT(0))))
                  : iops.intersect(d2, iops.image(d2, f));
          if (!iops.is_empty(J) && (!best || (!best->positive_length && iops.has_length(J)))) {
            CycleCertificate<FT> c;
            c.links = path;
            c.start = s;
            c.lap = f;
            c.domain = d2;
            c.invariant = J;
            c.positive_length = iops.has_length(J);
            c.lap_rotation = AngleValue<FT>::zero();
            for (std::size_t x : path) c.lap_rotation = c.lap_rotation + g.links()[x].rotation.angle();
            best = c;
            if (c.positive_length) {
              path.pop_back();
              return true;
            }
          }
        } else {
          on_path[b] = true;
          bool done = dfs(b, f, d2);
          on_path[b] = false;
          if (done) {
            path.pop_back();
            return true;
          }
          if (out_of_budget) {
            path.pop_back();
            return false;
          }
        }
        path.pop_back();
      }
      return false;
    };
    on_path[s] = true;
    dfs(s, Isometry<FT>{Sign::positive, {}}, Interval<FT>::everything());
    on_path[s] = false;
  }
  if (complete) *complete = !out_of_budget || (best && best->positive_length);
  return best;
}

struct SurvivalLimits {
  std::size_t max_rounds = 256;        ///< the work budget: rounds computed explicitly (plain or probes)
  std::size_t cycle_budget = 200000;
  bool accelerate = true;              ///< jump across laps by the phase lemma (survival_phase.hpp)
  std::size_t max_period = 0;          ///< longest period tried; 0: 4 n, at most 96
  std::optional<std::size_t> target;   ///< stop at this round (a finite horizon W_target)
};

namespace detail {

template <class FT>
bool all_empty(const SurvivalState<FT>& W) {
  for (const auto& s : W)
    if (!s.empty()) return false;
  return true;
}

}  // namespace detail

/// The survival sets to their fixpoint (or emptiness, or the work budget, or
/// the target round), accelerated across laps (survival_phase.hpp), and a
/// cycle certificate. Exact throughout.
template <class FT>
SurvivalResult<FT> survive(const StepGraph<FT>& g, const SurvivalLimits& lim = {}) {
  SurvivalResult<FT> res;
  SetOps<FT> ops = g.ops();
  const std::size_t N = g.nodes().size();
  const std::size_t target = lim.target ? *lim.target : std::numeric_limits<std::size_t>::max() / 2;
  const std::size_t max_period =
      lim.max_period ? lim.max_period : std::min<std::size_t>(96, 4 * g.polygon().size());
  SurvivalState<FT> W(N);
  for (std::size_t a = 0; a < N; ++a) W[a] = g.nodes()[a].W0;
  res.W.push_back(W);
  res.W_round.push_back(0);
  std::vector<bool> changed(N, true);
  bool full = true;                  // recompute every node (first round, after a jump)
  std::size_t since = 0;             // index in res.W of the first state after the last jump
  std::size_t no_try_before = 0;     // a failed attempt waits a period before the next
  if (detail::all_empty(W)) res.empty_round = 0;
  while (!res.empty_round && res.rounds < target) {
    if (res.explicit_rounds >= lim.max_rounds) {
      res.budget_exhausted = true;
      break;
    }
    bool jumped = false;
    const std::size_t h = res.W.size() - since;  // consecutive rounds W_{rounds-h+1} .. W_rounds
    for (std::size_t p = 2; lim.accelerate && p <= max_period && 2 * p < h && res.rounds >= no_try_before; p += 2) {
      const std::size_t e = res.W.size() - 1;
      const SurvivalState<FT>&A = res.W[e - 2 * p], &B = res.W[e - p], &C = res.W[e];
      if (!same_structure(A, B) || !same_structure(B, C)) continue;
      std::vector<RootSpan<FT>> d = drift(B, C);
      if (is_zero_drift(d) || d != drift(A, B)) continue;
      std::optional<SurvivalPhase<FT>> ph =
          find_phase(g, C, res.rounds, p, d, (target - res.rounds) / p, res.explicit_rounds);
      if (!ph || ph->repeats < 2) {
        no_try_before = res.rounds + p;
        break;
      }
      W = ph->at(ph->repeats);
      res.rounds += ph->repeats * p;
      res.phases.push_back(std::move(*ph));
      res.W.push_back(W);
      res.W_round.push_back(res.rounds);
      since = res.W.size() - 1;
      full = true;
      jumped = true;
      break;
    }
    if (jumped) continue;
    SurvivalState<FT> next = W;
    std::vector<bool> now_changed(N, false);
    bool any = false;
    for (std::size_t a = 0; a < N; ++a) {
      bool dirty = full;
      for (std::size_t li : g.nodes()[a].out) dirty = dirty || changed[g.target(li)];
      if (!dirty || W[a].empty()) continue;
      IntervalSet<FT> alive;
      for (std::size_t li : g.nodes()[a].out) alive = ops.unite(alive, step_preimage(g, li, W[g.target(li)]));
      alive = ops.intersect(alive, W[a]);
      if (alive != W[a]) {
        next[a] = std::move(alive);
        now_changed[a] = true;
        any = true;
      }
    }
    full = false;
    W = std::move(next);
    changed = now_changed;
    ++res.rounds;
    ++res.explicit_rounds;
    res.W.push_back(W);
    res.W_round.push_back(res.rounds);
    if (detail::all_empty(W)) res.empty_round = res.rounds;
    if (!any) {
      res.fixpoint = true;
      break;
    }
  }
  res.reached_target = !res.empty_round && !res.fixpoint && res.rounds >= target;
  res.plain_rounds_needed = res.rounds;
  res.cycle = find_cycle_certificate(g, lim.cycle_budget, &res.cycle_search_complete);
  if (res.empty_round) {
    res.verdict = RobustVerdict::not_robust;
  } else if (res.fixpoint) {
    bool length = false;
    for (const auto& s : W) length = length || ops.has_length(s);
    res.verdict = length ? RobustVerdict::robust : RobustVerdict::zero_length;
  } else {
    res.verdict = res.cycle && res.cycle->positive_length ? RobustVerdict::robust : RobustVerdict::undecided;
  }
  return res;
}

/// W_m for any m the result covers: a stored state, a phase's S(q) followed by
/// the rounds left of its period, or (past a fixpoint or emptiness) the last
/// state; nullopt past the last round of an unfinished run.
template <class FT>
std::optional<SurvivalState<FT>> survival_state(const StepGraph<FT>& g, const SurvivalResult<FT>& res, std::size_t m) {
  if (m >= res.rounds) {
    if (m == res.rounds || res.fixpoint || res.empty_round) return res.W.back();
    return std::nullopt;
  }
  auto it = std::upper_bound(res.W_round.begin(), res.W_round.end(), m);
  const std::size_t i = std::size_t(it - res.W_round.begin()) - 1;  // W_round[i] <= m
  if (res.W_round[i] == m) return res.W[i];
  const std::size_t m0 = res.W_round[i];
  for (const auto& ph : res.phases)
    if (ph.round == m0) {
      const std::size_t q = (m - m0) / ph.period, r = (m - m0) % ph.period;
      return traced_rounds(g, ph.at(q), r, nullptr);
    }
  return std::nullopt;  // not reached: every gap between stored rounds is a phase
}

/// The number of blocked steps that can follow one another from sigma at
/// node a: the largest m with sigma in W_m(a); "forever" (nullopt with
/// *forever) when sigma is in W_inf at a fixpoint. Needs sigma in W_0(a).
/// *unknown is set when the run stopped (budget) before deciding it.
template <class FT>
std::optional<std::size_t> start_survives(const StepGraph<FT>& g, const SurvivalResult<FT>& res, std::size_t a,
                                          const RootSpan<FT>& sigma, bool* forever, bool* unknown) {
  SetOps<FT> ops = g.ops();
  *forever = false;
  *unknown = false;
  if (!ops.contains(res.W.front().at(a), sigma)) return std::nullopt;
  if (ops.contains(res.last(a), sigma)) {
    if (res.fixpoint) *forever = true;
    else *unknown = true;
    return std::nullopt;
  }
  std::size_t lo = 0, hi = res.rounds;  // sigma in W_lo(a), not in W_hi(a)
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (ops.contains(survival_state(g, res, mid)->at(a), sigma)) lo = mid;
    else hi = mid;
  }
  return lo;
}

/// A point of a non-empty set: the midpoint of its first bounded piece of
/// positive length, else its first point.
template <class FT>
RootSpan<FT> some_point(const IntervalSet<FT>& s, const RootBasis<FT>& basis) {
  IntervalOps<FT> ops(basis);
  for (const auto& p : s.parts)
    if (!p.lo.infinite && !p.hi.infinite && ops.has_length(p)) return FT(1, 2) * (p.lo.x + p.hi.x);
  const auto& p = s.parts.front();
  return p.lo.infinite ? p.hi.x : p.lo.x;
}

/// One chain of valid steps: the links taken and the positions visited.
template <class FT>
struct Chain {
  std::size_t start = 0;
  std::vector<RootSpan<FT>> positions;  ///< sigma at each node visited (positions.size() = links.size() + 1)
  std::vector<std::size_t> links;
  AngleValue<FT> rotation;              ///< signed total
};

/// Follows valid steps from (node, sigma) that stay in the sets `stay`
/// (indexed by node; nullptr: any valid step), choosing the first valid link
/// in the choice rule's order, for at most max_steps steps or until a node
/// repeats when stop_at_repeat.
namespace detail {

/// The first link out of `node` (the choice rule's order) that is valid from
/// x and, when `land` is given, lands in land[target]; std::nullopt if none.
template <class FT>
std::optional<std::size_t> first_valid_link(const StepGraph<FT>& g, const IntervalOps<FT>& iops, const SetOps<FT>& ops,
                                            std::size_t node, const RootSpan<FT>& x,
                                            const std::vector<IntervalSet<FT>>* land) {
  for (std::size_t li : g.nodes()[node].out) {
    const StepLink<FT>& L = g.links()[li];
    if (!iops.contains(L.domain, x)) continue;
    if (land && !ops.contains((*land)[g.target(li)], L.map(x))) continue;
    return li;
  }
  return std::nullopt;
}

/// Takes link li from (node, x): moves both on and records the step in c.
template <class FT>
void take_link(Chain<FT>& c, const StepGraph<FT>& g, std::size_t li, std::size_t& node, RootSpan<FT>& x) {
  const StepLink<FT>& L = g.links()[li];
  x = L.map(x);
  node = g.target(li);
  c.links.push_back(li);
  c.positions.push_back(x);
  c.rotation = c.rotation + L.rotation.angle();
}

}  // namespace detail

template <class FT>
Chain<FT> follow(const StepGraph<FT>& g, std::size_t node, RootSpan<FT> sigma,
                 const std::vector<IntervalSet<FT>>* stay, std::size_t max_steps, bool stop_at_repeat,
                 bool* repeated = nullptr) {
  SetOps<FT> ops = g.ops();
  IntervalOps<FT> iops(g.basis());
  Chain<FT> c{node, {sigma}, {}, AngleValue<FT>::zero()};
  std::vector<bool> seen(g.nodes().size(), false);
  seen[node] = true;
  if (repeated) *repeated = false;
  while (c.links.size() < max_steps) {
    std::optional<std::size_t> pick = detail::first_valid_link(g, iops, ops, node, sigma, stay);
    if (!pick) break;
    detail::take_link(c, g, *pick, node, sigma);
    if (seen[node] && stop_at_repeat) {
      if (repeated) *repeated = true;
      break;
    }
    seen[node] = true;
  }
  return c;
}

/// From sigma in W_level(node), the chain of `level` steps that the survival
/// sets promise: each step the first valid one (choice rule order) landing in
/// the next lower W. Shorter only if the sets break that promise.
template <class FT>
Chain<FT> descend(const StepGraph<FT>& g, const SurvivalResult<FT>& res, std::size_t node, RootSpan<FT> x,
                  std::size_t level) {
  SetOps<FT> ops = g.ops();
  IntervalOps<FT> iops(g.basis());
  Chain<FT> c{node, {x}, {}, AngleValue<FT>::zero()};
  for (std::size_t m = level; m > 0; --m) {
    std::optional<SurvivalState<FT>> below = survival_state(g, res, m - 1);
    if (!below) break;
    std::optional<std::size_t> pick = detail::first_valid_link(g, iops, ops, node, x, &*below);
    if (!pick) break;
    detail::take_link(c, g, *pick, node, x);
  }
  return c;
}

/// The longest chains written out step by step: up to this many steps
/// (long_chain.hpp writes any length compactly).
inline constexpr std::size_t max_explicit_chain = 4096;

/// A longest chain when the survival sets empty at round M: a start in
/// W_{M-1} and M - 1 steps, each landing in the next lower W; nullopt when
/// M - 1 > max_explicit_chain (see compact_longest_chain).
template <class FT>
std::optional<Chain<FT>> longest_chain(const StepGraph<FT>& g, const SurvivalResult<FT>& res) {
  if (!res.empty_round || *res.empty_round == 0) return std::nullopt;
  const std::size_t M = *res.empty_round;
  if (M - 1 > max_explicit_chain) return std::nullopt;
  const auto top = *survival_state(g, res, M - 1);
  for (std::size_t a = 0; a < top.size(); ++a)
    if (!top[a].empty()) return descend(g, res, a, some_point(top[a], g.basis()), M - 1);
  return std::nullopt;
}

/// The theorem's hypothesis read with the actual distances (T.theorem [chain]):
/// a start and a path of Lemma 5 steps, each meeting Lemma 5's conditions
/// (in_r2, positive_distance, lands_in_r2) at the actual position, until a
/// triple repeats. Returns the path's links and the set of such starts, or
/// nullopt; `complete` is false when the budget ran out first.
template <class FT>
struct LemmaChain {
  std::size_t start = 0;
  std::vector<std::size_t> links;
  Interval<FT> starts;
};

template <class FT>
std::optional<LemmaChain<FT>> find_lemma5_chain(const StepGraph<FT>& g, std::size_t budget, bool* complete) {
  IntervalOps<FT> iops(g.basis());
  const std::size_t N = g.nodes().size();
  std::vector<bool> on_path(N, false);
  std::vector<std::size_t> path;
  std::size_t tried = 0;
  bool out = false;
  std::optional<LemmaChain<FT>> found;
  for (std::size_t s = 0; s < N && !found && !out; ++s) {
    std::function<bool(std::size_t, const Isometry<FT>&, const Interval<FT>&)> dfs =
        [&](std::size_t at, const Isometry<FT>& to_here, const Interval<FT>& dom) -> bool {
      for (std::size_t li : g.nodes()[at].out) {
        if (++tried > budget) return (out = true, false);
        const StepLink<FT>& L = g.links()[li];
        if (L.lemma5_domain.empty()) continue;
        Interval<FT> d2 = iops.intersect(dom, iops.image(L.lemma5_domain.parts.front(), to_here.inverse()));
        if (iops.is_empty(d2)) continue;
        const std::size_t b = g.target(li);
        path.push_back(li);
        if (on_path[b]) {
          found = LemmaChain<FT>{s, path, d2};
          return true;
        }
        on_path[b] = true;
        bool done = dfs(b, then(to_here, L.map), d2);
        on_path[b] = false;
        if (done) return true;
        path.pop_back();
        if (out) return false;
      }
      return false;
    };
    on_path[s] = true;
    dfs(s, Isometry<FT>{Sign::positive, {}}, g.nodes()[s].W0.parts.front());
    on_path[s] = false;
  }
  if (complete) *complete = found.has_value() || !out;
  return found;
}

}  // namespace dexrot
