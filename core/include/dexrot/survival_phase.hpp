// survival_phase.hpp - the survival rounds accelerated exactly across laps
// (SPEC 2d "Complete"; proofs/MODEL.md section 14, "Phases").
//
// A state is the vector of survival sets W_m(T), one per node. One round
// F: W_m -> W_{m+1} (survival_round) computes every value it makes by
// isometries x -> c - x of values it was given (offsets fixed by the
// polygon) and chooses between values only by comparisons, all made through
// IntervalOps::cmp. So a run of p rounds is a comparison tree whose leaves
// are affine maps of the input's end points.
//
// Phase lemma. Let S(q) = S0 + q delta (same structure: per node the same
// number of intervals with the same open/closed/infinite flags; end points
// moved by delta, q an integer). Every comparison made in p rounds from S(q)
// is the sign of a function of q that is affine as long as the earlier
// comparisons came out the same. If the p rounds from S(0) and from S(q1)
// make the same comparisons with the same three-way answers (the same
// trace), then every q in [0, q1] gives that trace too (a linear function
// with one sign at both ends has it in between), the p rounds are one affine
// map A on all of them, and A(S(q)) - S(q + 1) is affine in q. It vanishes at
// q = 0 and q = q1 (checked), hence everywhere: F^p(S(q)) = S(q + 1) for every
// q in [0, q1]. The rounds m0 + q p, q = 0..q1 + 1, are S(q), and the
// iteration jumps from m0 to m0 + (q1 + 1) p. The set of q whose trace equals
// the trace at 0 is an interval containing 0, so its end is found by
// doubling and bisection: O(log) probes of p rounds each, whatever the
// number of laps. Every step of this is exact; nothing is extrapolated that
// the two end checks do not prove.
#pragma once

#include "dexrot/step_map.hpp"

#include <cstdint>
#include <optional>
#include <vector>

namespace dexrot {

template <class FT>
using SurvivalState = std::vector<IntervalSet<FT>>;

/// Same number of pieces per node with the same end flags.
template <class FT>
bool same_structure(const SurvivalState<FT>& a, const SurvivalState<FT>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t n = 0; n < a.size(); ++n) {
    if (a[n].parts.size() != b[n].parts.size()) return false;
    for (std::size_t i = 0; i < a[n].parts.size(); ++i) {
      const Interval<FT>&I = a[n].parts[i], &J = b[n].parts[i];
      if (I.lo.infinite != J.lo.infinite || I.hi.infinite != J.hi.infinite || I.lo.closed != J.lo.closed ||
          I.hi.closed != J.hi.closed)
        return false;
    }
  }
  return true;
}

/// The finite end points of a state, in order (node, piece, lo before hi).
template <class FT>
std::vector<RootSpan<FT>> end_points(const SurvivalState<FT>& s) {
  std::vector<RootSpan<FT>> v;
  for (const auto& set : s)
    for (const auto& I : set.parts) {
      if (!I.lo.infinite) v.push_back(I.lo.x);
      if (!I.hi.infinite) v.push_back(I.hi.x);
    }
  return v;
}

/// b - a end point by end point (same structure).
template <class FT>
std::vector<RootSpan<FT>> drift(const SurvivalState<FT>& a, const SurvivalState<FT>& b) {
  std::vector<RootSpan<FT>> x = end_points(a), y = end_points(b);
  for (std::size_t i = 0; i < x.size(); ++i) y[i] = y[i] - x[i];
  return y;
}

template <class FT>
bool is_zero_drift(const std::vector<RootSpan<FT>>& d) {
  for (const auto& x : d)
    if (!x.is_zero()) return false;
  return true;
}

/// s + q delta.
template <class FT>
SurvivalState<FT> shifted(SurvivalState<FT> s, const std::vector<RootSpan<FT>>& delta, const FT& q) {
  std::size_t e = 0;
  for (auto& set : s)
    for (auto& I : set.parts) {
      if (!I.lo.infinite) I.lo.x = I.lo.x + q * delta[e++];
      if (!I.hi.infinite) I.hi.x = I.hi.x + q * delta[e++];
    }
  return s;
}

/// One survival round W_m -> W_{m+1} on every node (no shortcut), every
/// decision made through `ops` (which may record a trace):
///   W_{m+1}(T) = W_m(T) ∩ ∪_links (domain ∩ map^{-1}(W_m(T'))).
template <class FT, class Graph>
SurvivalState<FT> survival_round(const Graph& g, const SurvivalState<FT>& W, const SetOps<FT>& ops) {
  SurvivalState<FT> next(W.size());
  for (std::size_t a = 0; a < W.size(); ++a) {
    if (W[a].empty()) continue;
    IntervalSet<FT> alive;
    for (std::size_t li : g.nodes()[a].out) {
      const StepLink<FT>& L = g.links()[li];
      alive = ops.unite(alive, ops.intersect(ops.image(W[g.target(li)], L.map.inverse()), L.domain));
    }
    next[a] = ops.intersect(alive, W[a]);
  }
  return next;
}

/// p rounds from s, recording every comparison in *trace.
template <class FT, class Graph>
SurvivalState<FT> traced_rounds(const Graph& g, SurvivalState<FT> s, std::size_t p, std::vector<Comparison>* trace) {
  SetOps<FT> ops(g.basis(), trace);
  for (std::size_t r = 0; r < p; ++r) s = survival_round(g, s, ops);
  return s;
}

/// The largest q in [0, qmax] with good(q), for a predicate true on an
/// interval containing 0 (the phase lemma's traces): doubling, then bisection.
template <class Good>
std::size_t largest_good(std::size_t qmax, Good&& good) {
  std::size_t lo = 0, hi = qmax + 1;  // good(lo); hi is bad or beyond qmax
  for (std::size_t q = 1; q <= qmax; q = q > qmax / 2 ? qmax : 2 * q) {
    if (!good(q)) {
      hi = q;
      break;
    }
    lo = q;
    if (q == qmax) break;
  }
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (good(mid)) lo = mid;
    else hi = mid;
  }
  return lo;
}

/// An accelerated jump: the rounds m0 + q p are S0 + q delta for q = 0..repeats.
template <class FT>
struct SurvivalPhase {
  std::size_t round = 0;    ///< m0
  std::size_t period = 0;   ///< p
  std::size_t repeats = 0;  ///< Q
  SurvivalState<FT> S0;
  std::vector<RootSpan<FT>> delta;
  SurvivalState<FT> at(std::size_t q) const { return shifted(S0, delta, FT(q)); }
};

/// Tries the phase lemma from S0 (at round m0) with period p and drift delta:
/// returns the phase with the largest provable repeats Q <= max_repeats (Q >= 1),
/// or nullopt when even one period does not repeat. `work` counts the rounds
/// computed (p per probe).
template <class FT, class Graph>
std::optional<SurvivalPhase<FT>> find_phase(const Graph& g, const SurvivalState<FT>& S0, std::size_t m0, std::size_t p,
                                            const std::vector<RootSpan<FT>>& delta, std::size_t max_repeats,
                                            std::size_t& work) {
  if (max_repeats == 0) return std::nullopt;
  SurvivalPhase<FT> ph{m0, p, 0, S0, delta};
  std::vector<Comparison> trace0;
  SurvivalState<FT> R0 = traced_rounds(g, S0, p, &trace0);
  work += p;
  if (!same_structure(R0, S0) || end_points(R0) != end_points(ph.at(1))) return std::nullopt;
  // good(q): the p rounds from S(q) make trace0's comparisons with trace0's answers.
  SurvivalState<FT> last_good = R0;  // F^p(S(q_good))
  auto good = [&](std::size_t q, SurvivalState<FT>* out) {
    std::vector<Comparison> t;
    t.reserve(trace0.size());
    SurvivalState<FT> R = traced_rounds(g, ph.at(q), p, &t);
    work += p;
    if (t != trace0) return false;
    *out = std::move(R);
    return true;
  };
  const std::size_t qmax = max_repeats - 1;  // the largest q whose period may be proved
  std::size_t lo = largest_good(qmax, [&](std::size_t q) {  // last_good ends as F^p(S(lo))
    SurvivalState<FT> R;
    if (!good(q, &R)) return false;
    last_good = std::move(R);
    return true;
  });
  // The second end check: F^p(S(lo)) = S(lo + 1). (At lo = 0 it is R0's check.)
  if (lo > 0 && (!same_structure(last_good, S0) || end_points(last_good) != end_points(ph.at(lo + 1)))) {
    lo = 0;  // A(S(q)) - S(q + 1) is affine, zero at 0 and not at lo: only q = 0 is proved
  }
  ph.repeats = lo + 1;
  return ph;
}

}  // namespace dexrot
