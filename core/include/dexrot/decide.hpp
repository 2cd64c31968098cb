// decide.hpp - the theorem's decision procedure: chains of candidate blocking
// regions linked by Lemma 5 (SPEC 2 rows L5.chain, T.n_bound; oracle op `decide`).
//
// Nodes are the edge triples (i, j, k) whose candidate blocking regions exist
// (regions.hpp). Lemma 5 links (i, j, k) -> (j, k, l) (l != j, k; l may be i)
// when e_j and e_k are not parallel (the fingers kept on them need a grip
// centre), the regions of (j, k, l) exist and
//     Delta_Omega = Delta_{r2,r3}(i, j, k)  intersect  Delta_{r1,r2}(j, k, l)
// is non-empty: the distance between the fingers on e_j and e_k, which the
// blocked configuration of (i, j, k) fixes in Delta_{r2,r3}, can also serve the
// next step. Distances are compared through their squares.
//
// The theorem: "a polygon can be rotated robustly if it is possible to iterate
// the conditions in lemma 5 until there is a repetition of the edges". Read
// exactly: the link graph has a cycle (then the iteration can go on forever).
// decide() answers that and returns a cycle as certificate (a Decision).
//
// The iteration itself needs a choice rule when several l qualify. Ours:
// the first qualifying l in counterclockwise order after k (k+1, k+2, ...
// mod n, skipping j). walk() follows it from a start triple until a triple
// repeats or no l qualifies; T.n_bound asks whether the repetition comes
// within n iterations.
#pragma once

#include "dexrot/regions.hpp"

#include <algorithm>
#include <functional>
#include <map>
#include <optional>
#include <vector>

namespace dexrot {

struct EdgeTriple {
  std::size_t i = 0, j = 0, k = 0;
  friend bool operator==(const EdgeTriple& a, const EdgeTriple& b) { return a.i == b.i && a.j == b.j && a.k == b.k; }
  friend bool operator<(const EdgeTriple& a, const EdgeTriple& b) {
    return a.i != b.i ? a.i < b.i : a.j != b.j ? a.j < b.j : a.k < b.k;
  }
};

/// The closed interval [lo, hi] of squared distances, from two endpoint values in any order.
template <class FT>
std::array<FT, 2> sorted_range(const std::array<FT, 2>& r) {
  return r[1] < r[0] ? std::array<FT, 2>{r[1], r[0]} : r;
}

/// Delta_Omega of Lemma 5 as squared distances, or std::nullopt when it holds
/// no positive distance. Distance 0 would put both fingers on the shared
/// vertex of e_j and e_k (it is always in both ranges when the two edges are
/// adjacent and their regions reach the vertex), where there is no grip: such
/// a link would make every triangle "robust" through a degenerate grip.
template <class FT>
std::optional<std::array<FT, 2>> lemma5_overlap(const BlockingRegions<FT>& from, const BlockingRegions<FT>& to) {
  auto a = sorted_range(from.delta23), b = sorted_range(to.delta12);
  FT lo = a[0] < b[0] ? b[0] : a[0], hi = a[1] < b[1] ? a[1] : b[1];
  if (hi < lo || sign_of(hi) != Sign::positive) return std::nullopt;
  return std::array<FT, 2>{lo, hi};
}

template <class FT>
class RegionGraph {
 public:
  explicit RegionGraph(const ConvexPolygon<FT>& poly)
      : n_(poly.size()), parallel_(poly.size(), std::vector<bool>(poly.size(), false)) {
    for (std::size_t a = 0; a < n_; ++a)
      for (std::size_t b = 0; b < n_; ++b) parallel_[a][b] = a != b && poly.edges_parallel(a, b);
    for (std::size_t i = 0; i < n_; ++i)
      for (std::size_t j = 0; j < n_; ++j)
        for (std::size_t k = 0; k < n_; ++k) {
          if (i == j || j == k || i == k) continue;
          if (auto r = blocking_regions(poly, static_cast<long long>(i), static_cast<long long>(j),
                                        static_cast<long long>(k)))
            regions_.emplace(EdgeTriple{i, j, k}, *r);
        }
  }

  std::size_t edges() const { return n_; }
  const std::map<EdgeTriple, BlockingRegions<FT>>& nodes() const { return regions_; }
  const BlockingRegions<FT>* regions(const EdgeTriple& t) const {
    auto it = regions_.find(t);
    return it == regions_.end() ? nullptr : &it->second;
  }

  /// The Lemma 5 successors of t, in the choice rule's order.
  std::vector<EdgeTriple> successors(const EdgeTriple& t) const {
    std::vector<EdgeTriple> out;
    const BlockingRegions<FT>* from = regions(t);
    if (!from || parallel_[t.j][t.k]) return out;  // fingers on parallel e_j, e_k have no grip centre
    for (std::size_t step = 1; step < n_; ++step) {
      std::size_t l = (t.k + step) % n_;
      if (l == t.j) continue;
      EdgeTriple next{t.j, t.k, l};
      if (const BlockingRegions<FT>* to = regions(next))
        if (lemma5_overlap(*from, *to)) out.push_back(next);
    }
    return out;
  }

  struct Walk {
    std::vector<EdgeTriple> chain;  ///< start, then each triple the rule chose
    bool repeated = false;          ///< the last triple of chain occurred before
    std::size_t iterations = 0;     ///< Lemma 5 applications made (chain.size() - 1)
  };

  /// Follows the choice rule from `start` until a triple repeats or none qualifies.
  Walk walk(const EdgeTriple& start) const {
    Walk w;
    w.chain.push_back(start);
    std::map<EdgeTriple, bool> seen{{start, true}};
    while (true) {
      auto next = successors(w.chain.back());
      if (next.empty()) break;
      w.chain.push_back(next.front());
      ++w.iterations;
      if (seen.count(next.front())) {
        w.repeated = true;
        break;
      }
      seen[next.front()] = true;
    }
    return w;
  }

  /// A cycle of the link graph (the theorem's certificate), or empty if none.
  std::vector<EdgeTriple> find_cycle() const {
    std::map<EdgeTriple, int> state;  // 0 new, 1 on stack, 2 done
    std::vector<EdgeTriple> stack;
    std::vector<EdgeTriple> cycle;
    std::function<bool(const EdgeTriple&)> dfs = [&](const EdgeTriple& t) {
      state[t] = 1;
      stack.push_back(t);
      for (const auto& s : successors(t)) {
        if (state[s] == 1) {
          auto it = std::find(stack.begin(), stack.end(), s);
          cycle.assign(it, stack.end());
          return true;
        }
        if (state[s] == 0 && dfs(s)) return true;
      }
      stack.pop_back();
      state[t] = 2;
      return false;
    };
    for (const auto& [t, r] : regions_)
      if (state[t] == 0 && dfs(t)) return cycle;
    return {};
  }

 private:
  std::size_t n_;
  std::vector<std::vector<bool>> parallel_;
  std::map<EdgeTriple, BlockingRegions<FT>> regions_;
};

/// The theorem's decision on one polygon (oracle op `decide`, draw, claims):
/// its printed hypothesis (a cycle of Lemma 5 links), the certificate, and
/// the choice rule's iteration over every start.
template <class FT>
struct Decision {
  bool robust = false;                ///< the link graph has a cycle
  std::vector<EdgeTriple> cycle;      ///< one cycle (empty when not robust)
  std::size_t triples = 0;            ///< nodes: triples whose blocking regions exist
  std::size_t max_iterations = 0;     ///< over the starts whose walk repeats
  std::optional<typename RegionGraph<FT>::Walk> first_repeating_walk;  ///< in node order
};

template <class FT>
Decision<FT> decide(const RegionGraph<FT>& graph) {
  Decision<FT> d;
  d.cycle = graph.find_cycle();
  d.robust = !d.cycle.empty();
  d.triples = graph.nodes().size();
  for (const auto& [t, r] : graph.nodes()) {
    auto w = graph.walk(t);
    if (!w.repeated) continue;
    d.max_iterations = std::max(d.max_iterations, w.iterations);
    if (!d.first_repeating_walk) d.first_repeating_walk = std::move(w);
  }
  return d;
}

}  // namespace dexrot
