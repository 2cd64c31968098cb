// long_chain.hpp - a longest chain of any length, written compactly (SPEC 2d
// "Complete"; proofs/MODEL.md section 14, "Phases").
//
// When the survival sets empty at round M, a longest chain has M - 1 blocked
// steps, and M may be 2 x 10^9. The chain descends from W_{M-1} to W_0: from
// level m it takes the first valid link (choice rule order) that lands in
// W_{m-1}. Inside a phase (survival_phase.hpp) the levels are S(q) and the
// rounds after it, affine in q, so the descent over one period is again a
// comparison tree on values affine in the period's index j: if the period
// taken from the top (j = 0) and the period j1 make the same comparisons with
// the same answers, every period in between takes the same links and moves
// the finger by the same translation (the period has an even number of steps
// of slope -1). The chain is then a list of segments, each a walk and its
// number of repetitions; its size does not grow with M.
#pragma once

#include "dexrot/survival.hpp"

namespace dexrot {

/// The longest chain period tried inside a phase, in phase periods.
inline constexpr std::size_t max_chain_period = 8;

struct ChainSegment {
  std::vector<std::size_t> links;  ///< link indices, in order
  std::size_t repeat = 1;
};

template <class FT>
struct CompactChain {
  std::size_t start = 0;
  RootSpan<FT> sigma;                   ///< the start's position on e_j of the start triple
  std::vector<ChainSegment> segments;   ///< the chain: each segment's links, `repeat` times, in order
  std::size_t steps = 0;                ///< sum of links.size() * repeat
  AngleValue<FT> rotation;              ///< the signed total
  std::size_t end = 0;                  ///< the node and position reached
  RootSpan<FT> end_sigma;
};

/// k a (k >= 0) by doubling.
template <class FT>
AngleValue<FT> times(AngleValue<FT> a, std::size_t k) {
  AngleValue<FT> r = AngleValue<FT>::zero();
  for (; k; k >>= 1) {
    if (k & 1) r = r + a;
    if (k > 1) a = a + a;
  }
  return r;
}

namespace detail {

/// The first valid link from (node, x) landing in `below`, every comparison into trace (may be null).
template <class FT>
std::optional<std::size_t> chain_step(const StepGraph<FT>& g, const SurvivalState<FT>& below, std::size_t node,
                                      const RootSpan<FT>& x, std::vector<Comparison>* trace) {
  SetOps<FT> ops(g.basis(), trace);
  IntervalOps<FT> iops(g.basis(), trace);
  return first_valid_link(g, iops, ops, node, x, &below);
}

template <class FT>
AngleValue<FT> walk_rotation(const StepGraph<FT>& g, const std::vector<std::size_t>& links) {
  AngleValue<FT> r = AngleValue<FT>::zero();
  for (std::size_t li : links) r = r + g.links()[li].rotation.angle();
  return r;
}

}  // namespace detail

/// From sigma in W_level(node): the chain of `level` steps the survival sets
/// promise, in segments (repeated periods inside phases, single steps elsewhere).
template <class FT>
CompactChain<FT> compact_descend(const StepGraph<FT>& g, const SurvivalResult<FT>& res, std::size_t node,
                                 RootSpan<FT> x, std::size_t level) {
  CompactChain<FT> c;
  c.start = node;
  c.sigma = x;
  c.rotation = AngleValue<FT>::zero();
  auto add = [&](std::vector<std::size_t> links, std::size_t repeat) {
    if (links.empty() || repeat == 0) return;
    c.steps += links.size() * repeat;
    c.rotation = c.rotation + times(detail::walk_rotation(g, links), repeat);
    if (repeat == 1 && !c.segments.empty() && c.segments.back().repeat == 1) {
      auto& l = c.segments.back().links;
      l.insert(l.end(), links.begin(), links.end());
    } else {
      c.segments.push_back({std::move(links), repeat});
    }
  };
  std::size_t m = level;
  while (m > 0) {
    const SurvivalPhase<FT>* ph = nullptr;
    for (const auto& P : res.phases)
      if (P.round < m && m <= P.round + P.repeats * P.period) ph = &P;
    if (ph && (m - ph->round) % ph->period == 0 && (m - ph->round) / ph->period >= 3) {
      const std::size_t p = ph->period, qtop = (m - ph->round) / p;
      // A chain period of k phase periods (k p levels, an even number of
      // steps): from level m0 + (q + k) p down to m0 + q p, from (nd, y).
      auto period = [&](std::size_t k, std::size_t q, std::size_t nd, RootSpan<FT> y, std::vector<Comparison>* tr,
                        std::vector<std::size_t>* links, std::size_t* end, RootSpan<FT>* end_x) {
        SetOps<FT> tops(g.basis(), tr);
        std::vector<SurvivalState<FT>> st{ph->at(q)};  // st[r] = W_{m0 + q p + r}
        for (std::size_t r = 1; r < k * p; ++r) st.push_back(survival_round(g, st.back(), tops));
        for (std::size_t r = k * p; r-- > 0;) {
          std::optional<std::size_t> pick = detail::chain_step(g, st[r], nd, y, tr);
          if (!pick) return false;
          links->push_back(*pick);
          y = g.links()[*pick].map(y);
          nd = g.target(*pick);
        }
        *end = nd;
        *end_x = y;
        return true;
      };
      // The smallest k (at most max_chain_period) whose walk closes at the start node.
      std::vector<Comparison> T0;
      std::vector<std::size_t> L0;
      std::size_t e0 = 0, k = 0;
      RootSpan<FT> z1;
      bool broke = false;
      for (std::size_t kk = 1; kk <= max_chain_period && kk * 3 <= qtop; ++kk) {
        T0.clear();
        L0.clear();
        if (!period(kk, qtop - kk, node, x, &T0, &L0, &e0, &z1)) {
          broke = true;  // the sets broke their promise
          break;
        }
        k = kk;
        if (e0 == node) break;
      }
      if (broke) break;
      if (k == 0) {  // too few periods left for a repetition: one explicit step below
        ph = nullptr;
      } else {
        std::size_t J = 1;
        if (e0 == node) {
          const RootSpan<FT> shift = z1 - x;  // the closed walk's translation (even length, slope +1)
          const std::size_t jmax = qtop / k - 1;  // period j runs from q = qtop - j k down to qtop - (j + 1) k >= 0
          auto good = [&](std::size_t j) {
            std::vector<Comparison> t;
            std::vector<std::size_t> l;
            std::size_t e = 0;
            RootSpan<FT> z;
            return period(k, qtop - (j + 1) * k, node, x + FT(j) * shift, &t, &l, &e, &z) && t == T0;
          };
          const std::size_t lo = largest_good(jmax, good);
          J = lo + 1;
          x = x + FT(J) * shift;
        } else {
          x = z1;
          node = e0;
        }
        add(L0, J);
        m -= J * k * p;
        continue;
      }
    }
    std::optional<SurvivalState<FT>> below = survival_state(g, res, m - 1);
    if (!below) break;
    std::optional<std::size_t> pick = detail::chain_step(g, *below, node, x, nullptr);
    if (!pick) break;
    add({*pick}, 1);
    x = g.links()[*pick].map(x);
    node = g.target(*pick);
    --m;
  }
  c.end = node;
  c.end_sigma = x;
  return c;
}

/// A longest chain of a not robust polygon (M = empty_round >= 1), compactly:
/// a start in W_{M-1} and M - 1 steps.
template <class FT>
std::optional<CompactChain<FT>> compact_longest_chain(const StepGraph<FT>& g, const SurvivalResult<FT>& res) {
  if (!res.empty_round || *res.empty_round == 0) return std::nullopt;
  const std::size_t M = *res.empty_round;
  const SurvivalState<FT> top = *survival_state(g, res, M - 1);
  for (std::size_t a = 0; a < top.size(); ++a)
    if (!top[a].empty()) return compact_descend(g, res, a, some_point(top[a], g.basis()), M - 1);
  return std::nullopt;
}

}  // namespace dexrot
