// closed_walks.hpp - the survival operator F as a named piece, post-fixed
// sets (T.corrected [post_fixed]) and closed walks of steps with their lap
// maps (T.corrected [simple_cycle], its counterexample search).
//
// F is one round of survival.hpp's iteration:
//
//   F(W)(T) = W_0(T) intersect U_{links T -> T'} (domain intersect map^{-1}(W(T'))),
//
// so W_{m+1} = F(W_m) and W_inf is the greatest fixpoint of F. A family K of
// sets (per node a finite union of intervals) is POST-FIXED when K subset
// F(K): every point of K has a valid step landing in K. Then K subset W_m for
// every m (induction: K subset W_0, and K subset W_m gives K subset F(K)
// subset F(W_m) = W_{m+1}), so K subset W_inf (coinduction). Conversely
// W_inf itself is post-fixed when the iteration reaches its fixpoint. Hence
// "robust iff some post-fixed K has positive length" (T.corrected
// [post_fixed]), and a certificate of robustness is any post-fixed K of
// positive length, checkable in one round.
//
// A closed walk of links (nodes may repeat) at node s has a lap map (the
// composition of the steps' isometries, x -> +-x + c) and a lap domain D (the
// starts from which every step is valid: an interval, an intersection of
// intervals pulled back by isometries). Its invariant interval J is D when the
// lap is the identity, D intersect lap(D) when it is a reflection (non-empty
// iff the centre c/2 lies in D), and empty for a translation with c != 0
// (survival.hpp's cycle certificates are the simple walks). An invariant J
// of positive length gives a post-fixed K: J and its images along the walk.
//
// Each step has slope -1 in arc length (step_map.hpp), so a walk of m links
// has slope (-1)^m: odd walks reflect, even walks translate.
#pragma once

#include "dexrot/survival.hpp"

#include <functional>
#include <map>
#include <optional>
#include <string>
#include <utility>

namespace dexrot {

/// One round of the survival iteration: F(W) (W indexed by node).
template <class FT>
std::vector<IntervalSet<FT>> survival_round(const StepGraph<FT>& g, const std::vector<IntervalSet<FT>>& W) {
  SetOps<FT> ops = g.ops();
  std::vector<IntervalSet<FT>> out(g.nodes().size());
  for (std::size_t a = 0; a < g.nodes().size(); ++a) {
    IntervalSet<FT> alive;
    for (std::size_t li : g.nodes()[a].out) alive = ops.unite(alive, step_preimage(g, li, W.at(g.target(li))));
    out[a] = ops.intersect(alive, g.nodes()[a].W0);
  }
  return out;
}

/// K subset F(K): every point of K has a valid step landing in K.
template <class FT>
bool is_post_fixed(const StepGraph<FT>& g, const std::vector<IntervalSet<FT>>& K) {
  SetOps<FT> ops = g.ops();
  const std::vector<IntervalSet<FT>> FK = survival_round(g, K);
  for (std::size_t a = 0; a < K.size(); ++a)
    if (!ops.subset(K[a], FK[a])) return false;
  return true;
}

/// Some node's set has positive length.
template <class FT>
bool has_length(const StepGraph<FT>& g, const std::vector<IntervalSet<FT>>& K) {
  SetOps<FT> ops = g.ops();
  for (const auto& s : K)
    if (ops.has_length(s)) return true;
  return false;
}

enum class LapKind { identity, translation, reflection };

constexpr std::string_view lap_kind_name(LapKind k) {
  switch (k) {
    case LapKind::identity: return "identity";
    case LapKind::translation: return "translation";
    case LapKind::reflection: return "reflection";
  }
  return "unknown";
}

template <class FT>
LapKind lap_kind(const Isometry<FT>& f) {
  if (f.slope == Sign::negative) return LapKind::reflection;
  return f.offset.is_zero() ? LapKind::identity : LapKind::translation;
}

/// The invariant interval of a lap f on its domain D: D (identity), D
/// intersect f(D) (reflection), empty (a translation with c != 0).
template <class FT>
Interval<FT> lap_invariant(const IntervalOps<FT>& iops, const Isometry<FT>& f, const Interval<FT>& D) {
  switch (lap_kind(f)) {
    case LapKind::identity: return D;
    case LapKind::reflection: return iops.intersect(D, iops.image(D, f));
    case LapKind::translation: break;
  }
  return Interval<FT>::closed(RootSpan<FT>(FT(1)), RootSpan<FT>(FT(0)));  // empty
}

/// A closed walk of links at node `start`, with its lap and lap domain.
template <class FT>
struct ClosedWalk {
  std::size_t start = 0;
  std::vector<std::size_t> links;
  Isometry<FT> lap;
  Interval<FT> domain;
  Interval<FT> invariant;
  bool positive_length = false;  ///< the invariant interval has positive length
  LapKind kind() const { return lap_kind(lap); }
};

/// The sets K of a walk's invariant interval J and its images along the
/// walk (J at the start, then each step's image): post-fixed when J is
/// invariant (each point of K has the walk's next step into K).
template <class FT>
std::vector<IntervalSet<FT>> walk_orbit(const StepGraph<FT>& g, const ClosedWalk<FT>& w) {
  SetOps<FT> ops = g.ops();
  IntervalOps<FT> iops(g.basis());
  std::vector<IntervalSet<FT>> K(g.nodes().size());
  Interval<FT> J = w.invariant;
  std::size_t at = w.start;
  for (std::size_t li : w.links) {
    K[at] = ops.unite(K[at], ops.single(J));
    J = iops.image(J, g.links()[li].map);
    at = g.target(li);
  }
  return K;
}

namespace detail {
/// A closed walk at `start` from its lap and lap domain: its invariant interval.
template <class FT>
ClosedWalk<FT> make_closed_walk(const IntervalOps<FT>& iops, std::size_t start, std::vector<std::size_t> links,
                                const Isometry<FT>& lap, const Interval<FT>& domain) {
  ClosedWalk<FT> w;
  w.start = start;
  w.links = std::move(links);
  w.lap = lap;
  w.domain = domain;
  if (iops.is_empty(domain)) return w;
  w.invariant = lap_invariant(iops, lap, domain);
  w.positive_length = !iops.is_empty(w.invariant) && iops.has_length(w.invariant);
  return w;
}
}  // namespace detail

/// Depth-first enumeration of closed walks at each start node of at most
/// `max_links` links whose lap domain has positive length. `simple`: no node
/// twice (each simple cycle once per node on it, at that node: `rooted_once`
/// keeps only the walk at its smallest node). `visit(walk)` returns true to
/// stop. `budget` bounds the links tried; returns false when it ran out.
template <class FT>
struct WalkSearch {
  std::size_t max_links = 0;  ///< 0: the number of nodes (every simple cycle)
  bool simple = true;
  bool rooted_once = true;
  std::size_t budget = 200000;
};

template <class FT, class Visit>
bool for_each_closed_walk(const StepGraph<FT>& g, const WalkSearch<FT>& opt, Visit&& visit) {
  const IntervalOps<FT> iops(g.basis());
  const std::size_t N = g.nodes().size();
  const std::size_t max_links = opt.max_links ? opt.max_links : N;
  std::size_t tried = 0;
  bool out_of_budget = false, stop = false;
  std::vector<bool> on_path(N, false);
  std::vector<std::size_t> path;
  for (std::size_t s = 0; s < N && !stop && !out_of_budget; ++s) {
    std::function<void(std::size_t, const Isometry<FT>&, const Interval<FT>&)> dfs =
        [&](std::size_t at, const Isometry<FT>& to_here, const Interval<FT>& dom) {
          for (std::size_t li : g.nodes()[at].out) {
            if (stop) return;
            if (++tried > opt.budget) {
              out_of_budget = true;
              return;
            }
            const StepLink<FT>& L = g.links()[li];
            const std::size_t b = g.target(li);
            if (opt.simple && opt.rooted_once && b < s) continue;
            if (opt.simple && b != s && on_path[b]) continue;
            Interval<FT> d2 = iops.intersect(dom, iops.image(L.domain, to_here.inverse()));
            if (!iops.has_length(d2)) continue;
            Isometry<FT> f = then(to_here, L.map);
            path.push_back(li);
            if (b == s) {
              const ClosedWalk<FT> w = detail::make_closed_walk(iops, s, path, f, d2);
              stop = visit(w);
            }
            if (!stop && path.size() < max_links && (b != s || !opt.simple)) {
              on_path[b] = true;
              dfs(b, f, d2);
              on_path[b] = b == s;
            }
            path.pop_back();
            if (out_of_budget) return;
          }
        };
    on_path[s] = true;
    dfs(s, Isometry<FT>{Sign::positive, {}}, Interval<FT>::everything());
    on_path[s] = false;
  }
  return !out_of_budget;
}

/// The closed walk `links` at node `start` (each link starting where the last
/// ended): its lap, lap domain and invariant interval.
template <class FT>
ClosedWalk<FT> closed_walk(const StepGraph<FT>& g, std::size_t start, const std::vector<std::size_t>& links) {
  const IntervalOps<FT> iops(g.basis());
  Isometry<FT> f{Sign::positive, {}};
  Interval<FT> dom = Interval<FT>::everything();
  for (std::size_t li : links) {
    dom = iops.intersect(dom, iops.image(g.links()[li].domain, f.inverse()));
    f = then(f, g.links()[li].map);
  }
  return detail::make_closed_walk(iops, start, links, f, dom);
}

/// The cycle structure behind MODEL.md section 14's Theorem B: the strongly
/// connected components of the links whose domain has positive length. When
/// every component is one simple cycle or has none (`node_disjoint`: no node
/// lies on two simple cycles), robust iff some simple cycle certifies.
struct CycleStructure {
  bool node_disjoint = true;
  std::size_t cyclic_components = 0;  ///< components holding a cycle
  std::size_t rich_components = 0;    ///< ... holding more links than nodes (several cycles)
};

template <class FT>
CycleStructure cycle_structure(const StepGraph<FT>& g) {
  const IntervalOps<FT> iops(g.basis());
  const std::size_t N = g.nodes().size();
  std::vector<std::vector<std::size_t>> out(N), in(N);
  for (std::size_t a = 0; a < N; ++a)
    for (std::size_t li : g.nodes()[a].out)
      if (iops.has_length(g.links()[li].domain)) {
        out[a].push_back(g.target(li));
        in[g.target(li)].push_back(a);
      }
  // Kosaraju, iterative (n^3 nodes: no recursion): finishing order on `out`, then components on `in`.
  std::vector<std::size_t> order;
  std::vector<char> seen(N, 0);
  for (std::size_t r = 0; r < N; ++r) {
    if (seen[r]) continue;
    std::vector<std::pair<std::size_t, std::size_t>> stack{{r, 0}};
    seen[r] = 1;
    while (!stack.empty()) {
      auto& [v, i] = stack.back();
      if (i < out[v].size()) {
        std::size_t w = out[v][i++];
        if (!seen[w]) {
          seen[w] = 1;
          stack.push_back({w, 0});
        }
      } else {
        order.push_back(v);
        stack.pop_back();
      }
    }
  }
  std::vector<std::size_t> comp(N, N);
  std::size_t count = 0;
  for (std::size_t k = N; k-- > 0;) {
    const std::size_t r = order[k];
    if (comp[r] != N) continue;
    std::vector<std::size_t> stack{r};
    comp[r] = count;
    while (!stack.empty()) {
      std::size_t v = stack.back();
      stack.pop_back();
      for (std::size_t w : in[v])
        if (comp[w] == N) {
          comp[w] = count;
          stack.push_back(w);
        }
    }
    ++count;
  }
  std::vector<std::size_t> nodes(count, 0), links(count, 0);
  for (std::size_t a = 0; a < N; ++a) {
    ++nodes[comp[a]];
    for (std::size_t b : out[a])
      if (comp[b] == comp[a]) ++links[comp[a]];
  }
  CycleStructure cs;
  for (std::size_t c = 0; c < count; ++c) {
    if (links[c] == 0) continue;  // one node, no link inside (a link never returns to its node)
    ++cs.cyclic_components;
    if (links[c] > nodes[c]) {  // strongly connected with more links than nodes: two cycles share a node
      ++cs.rich_components;
      cs.node_disjoint = false;
    }
  }
  return cs;
}

/// Theorem A's construction (MODEL.md section 14): from sigma in W(node), W
/// post-fixed (e.g. W_inf), take at each state the first valid link (the
/// choice rule's order) landing in W, until a state (node, position) repeats;
/// the closed walk between the two visits. nullopt when some state has no
/// such link (W is not post-fixed there) or after max_steps steps.
template <class FT>
std::optional<ClosedWalk<FT>> orbit_walk(const StepGraph<FT>& g, const std::vector<IntervalSet<FT>>& W, std::size_t node,
                                         RootSpan<FT> sigma, std::size_t max_steps, std::size_t* steps = nullptr) {
  SetOps<FT> ops = g.ops();
  const IntervalOps<FT> iops(g.basis());
  std::map<std::pair<std::size_t, std::string>, std::size_t> visited;  // state -> time
  std::vector<std::size_t> links;
  for (std::size_t t = 0; t <= max_steps; ++t) {
    auto [it, fresh] = visited.emplace(std::make_pair(node, sigma.text(g.basis())), t);
    if (!fresh) {
      if (steps) *steps = t;
      return closed_walk(g, node, std::vector<std::size_t>(links.begin() + static_cast<std::ptrdiff_t>(it->second), links.end()));
    }
    std::optional<std::size_t> next;
    RootSpan<FT> landed;
    for (std::size_t li : g.nodes()[node].out) {
      const StepLink<FT>& L = g.links()[li];
      if (!iops.contains(L.domain, sigma)) continue;
      landed = L.map(sigma);
      if (ops.contains(W[g.target(li)], landed)) {
        next = li;
        break;
      }
    }
    if (!next) return std::nullopt;
    links.push_back(*next);
    sigma = std::move(landed);
    node = g.target(*next);
  }
  return std::nullopt;
}

/// The first closed walk (nodes may repeat) of at most max_links links with
/// an invariant interval of positive length; `complete` says whether every
/// walk up to that length was tried.
template <class FT>
std::optional<ClosedWalk<FT>> find_walk_certificate(const StepGraph<FT>& g, std::size_t max_links, std::size_t budget,
                                                    bool* complete) {
  std::optional<ClosedWalk<FT>> found;
  WalkSearch<FT> opt;
  opt.max_links = max_links;
  opt.simple = false;
  opt.rooted_once = false;
  opt.budget = budget;
  bool done = for_each_closed_walk(g, opt, [&](const ClosedWalk<FT>& w) {
    if (!w.positive_length) return false;
    found = w;
    return true;
  });
  if (complete) *complete = done || found.has_value();
  return found;
}

}  // namespace dexrot
