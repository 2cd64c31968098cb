// ops_robust.hpp - the oracle op `robust`: the theorem's conclusion decided
// exactly (SPEC 2d; core/survival.hpp). Field reference: tools/io/ORACLE.md.
//
// robust   in: polygon (at most 24 vertices), max_rounds (optional, 1..4096,
//          default 256: the rounds computed), steps (optional horizon m,
//          1..10^18), start (optional {triple, sigma}).
//          out: verdict (robust | zero_length | not_robust | undecided, the
//          last only with `budget`), rounds, explicit_rounds, phases
//          [{round, period, repeats}] (the exact jumps across laps,
//          survival_phase.hpp), fixpoint, empty_round (null unless
//          not_robust), printed_hypothesis, chain_hypothesis (true | false |
//          null when the search ran out), survivors [{triple, W}] (the last
//          W_m per node, W_inf at the fixpoint; intervals of arc length from
//          v_j as text "[a, b)"), post_fixed (robust at a fixpoint),
//          certificate (a cycle with its lap map, domain, invariant interval
//          and lap rotation) or null, cycle_search_complete, longest_chain
//          (not_robust: steps, start, segments, rotation; triples and
//          positions up to 256 steps), horizon {steps, survivors} (W_m),
//          start_survives (a count or "forever"), basis (the radicands r_c
//          of the lengths), nodes, links, n.
#pragma once

#include "dexrot/io/oracle.hpp"
#include "dexrot/survival.hpp"

namespace dexrot::io {

Handler robust_handler();

/// Text of an interval of arc lengths: "[a, b)", "(-inf, b]".
template <class FT>
std::string interval_text(const Interval<FT>& I, const RootBasis<FT>& basis) {
  std::string s = I.lo.infinite ? "(-inf" : (I.lo.closed ? "[" : "(") + I.lo.x.text(basis);
  s += ", ";
  s += I.hi.infinite ? "inf)" : I.hi.x.text(basis) + (I.hi.closed ? "]" : ")");
  return s;
}

template <class FT>
nlohmann::json set_json(const IntervalSet<FT>& s, const RootBasis<FT>& basis) {
  nlohmann::json a = nlohmann::json::array();
  for (const auto& p : s.parts) a.push_back(interval_text(p, basis));
  return a;
}

inline nlohmann::json triple_json(const EdgeTriple& t) { return nlohmann::json::array({t.i, t.j, t.k}); }

/// Largest polygon `robust` takes (its graph has up to n^4 links).
inline constexpr std::size_t max_robust_vertices = 24;

}  // namespace dexrot::io
