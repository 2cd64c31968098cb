// corrected_search - a search for a counterexample to T.corrected [simple_cycle]
// (issue 18; proofs/MODEL.md section 14, "Is T.corrected true?").
//
// T.corrected [simple_cycle]: robust (W_inf holds an interval of positive
// length) iff some simple cycle of valid Lemma 5 steps has an invariant
// interval of positive length under its lap map. "If" is proved; "only if"
// could fail where a node lies on several cycles: two closed walks at one node
// translating by +a (valid on the left of an interval J) and by -b (valid on
// its right) keep J alive for ever while neither walk has an invariant
// interval. This program draws polygons aimed at that regime (n >= 5, near-
// tangential polygons with small drifts of different signs, centrally
// symmetric polygons, hulls) and for each computes, exactly:
//   * the survival verdict (survival.hpp: the fixpoint of positive length = robust);
//   * every simple cycle with its lap (identity, translation, reflection) and
//     whether it certifies (an invariant interval of positive length);
//   * per node, the translation laps of the simple cycles through it (at that
//     node): "opposite drifts" when two have offsets of opposite signs;
//   * for a polygon robust with no certifying simple cycle (T.corrected
//     refuted): W_inf post-fixed (K subset F(K)), and whether some non-simple
//     closed walk of at most --walk-length links certifies.
// It prints one table row per family with the counts, and writes every
// counterexample (and every undecided polygon that no simple cycle certifies)
// as an oracle query, one JSON line each, to --out.
//
//   dexrot_corrected_search [--cases N] [--seed S] [--family F] [--walk-length L] [--out FILE]
#include "dexrot/claims/generators.hpp"
#include "dexrot/closed_walks.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_robust.hpp"

#include <CLI/CLI.hpp>

#include <fstream>
#include <functional>
#include <iostream>
#include <map>
#include <string>

namespace {

using namespace dexrot;
using claims::Pt;
using claims::Q;
using claims::Source;
using json = nlohmann::json;

struct Family {
  std::string name;
  std::function<std::vector<Pt>(Source&)> generate;
};

std::vector<Family> families() {
  using namespace dexrot::claims;
  return {
      {"near_tangential", [](Source& s) { return gen_near_tangential(s, false, 5, 8); }},
      {"near_tangential_symmetric", [](Source& s) { return gen_near_tangential(s, true, 4, 8); }},
      {"near_tangential_quad", [](Source& s) { return gen_near_tangential(s, false, 4, 4); }},
      {"symmetric_tangential", [](Source& s) { return gen_symmetric(s, 2, 4, Q(0)); }},
      {"symmetric", [](Source& s) { return gen_symmetric(s, 3, 4, Q(1, 4)); }},
      {"multi_cycle", [](Source& s) { return gen_support_polygon(s, 5, 8, Q(1, 5)); }},
      {"hull", [](Source& s) { return gen_hull_polygon(s, 10, 10); }},
      {"quadrilateral", [](Source& s) { return gen_hull_polygon(s, 4, 8); }},
      {"cut_quadrilateral", [](Source& s) { return gen_multi_cycle(s); }},
      {"opposite_drift", [](Source& s) { return gen_opposite_drift(s); }},
      {"cone", [](Source& s) { return gen_cone(s); }},
      {"quadrilateral_wide", [](Source& s) { return gen_hull_polygon(s, 4, 40); }},
      {"pentagon", [](Source& s) { return gen_hull_polygon(s, 6, 30); }},
      {"pythagorean", [](Source& s) { return gen_pythagorean_polygon(s, 8); }},
      {"equiangular_octagon", [](Source& s) { return gen_equiangular_octagon(s, Q(1, 10)); }},
      {"equiangular_octagon_near_regular", [](Source& s) { return gen_equiangular_octagon(s, Q(1, 100)); }},
  };
}

struct Tally {
  std::size_t cases = 0, invalid = 0, robust = 0, not_robust = 0, zero_length = 0, undecided = 0;
  std::size_t certified = 0, counterexamples = 0, undecided_uncertified = 0, cycle_search_incomplete = 0;
  std::size_t n5 = 0;                          ///< polygons with at least 5 edges
  std::size_t opposite_drift_polygons = 0;     ///< some node with translation laps of both signs
  std::size_t opposite_drift_robust_uncertified = 0;
  std::size_t cycles_identity = 0, cycles_translation = 0, cycles_reflection = 0, cycles_certifying = 0;
  std::size_t walk_certified = 0, post_fixed_ok = 0;
  std::size_t only_even_cycles = 0;            ///< every simple cycle (positive-length domain) is even
  std::size_t with_shared_node = 0;            ///< some node on two or more simple cycles
};

struct Analysis {
  RobustVerdict verdict;
  bool certified = false, complete = true, opposite = false, only_even = true;
  std::size_t shared_nodes = 0;  ///< nodes on two or more simple cycles (positive-length lap domains)
  std::size_t identity = 0, translation = 0, reflection = 0, certifying = 0;
};

bool g_detail = false;

std::string triple_text(const EdgeTriple& t) {
  return "(" + std::to_string(t.i) + "," + std::to_string(t.j) + "," + std::to_string(t.k) + ")";
}

Analysis analyse(const StepGraph<Q>& g, const SurvivalResult<Q>& res, std::size_t budget) {
  Analysis a;
  a.verdict = res.verdict;
  // Every simple cycle once per node on it, its lap at that node.
  WalkSearch<Q> opt;
  opt.rooted_once = false;
  opt.budget = budget;
  std::vector<bool> plus(g.nodes().size(), false), minus(g.nodes().size(), false);
  std::vector<std::size_t> through(g.nodes().size(), 0);
  IntervalOps<Q> iops(g.basis());
  a.complete = for_each_closed_walk(g, opt, [&](const ClosedWalk<Q>& w) {
    bool rooted = true;  // counted once: at its smallest node
    for (std::size_t li : w.links) rooted = rooted && *g.index(g.links()[li].from) >= w.start;
    if (rooted) {
      switch (w.kind()) {
        case LapKind::identity: ++a.identity; break;
        case LapKind::translation: ++a.translation; break;
        case LapKind::reflection: ++a.reflection; break;
      }
      if (w.positive_length) ++a.certifying;
      if (w.links.size() % 2 == 1) a.only_even = false;
    }
    ++through[w.start];
    if (g_detail) {
      std::cout << "  at " << triple_text(g.nodes()[w.start].t) << " len " << w.links.size() << " "
                << lap_kind_name(w.kind()) << " c=" << w.lap.offset.text(g.basis()) << " dom="
                << io::interval_text(w.domain, g.basis()) << (w.positive_length ? " CERTIFIES" : "") << " via";
      for (std::size_t li : w.links) std::cout << " " << triple_text(g.links()[li].to);
      std::cout << "\n";
    }
    if (w.kind() == LapKind::translation) {
      (w.lap.offset.sign(g.basis()) == Sign::positive ? plus : minus)[w.start] = true;
    }
    return false;
  });
  a.certified = a.certifying > 0;
  for (std::size_t n = 0; n < plus.size(); ++n) {
    a.opposite = a.opposite || (plus[n] && minus[n]);
    a.shared_nodes += through[n] >= 2;
  }
  return a;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{"dexrot_corrected_search: polygons robust with no certifying simple cycle (T.corrected)"};
  std::size_t cases = 20, walk_length = 0, budget = 400000, rounds = 256;
  std::uint64_t seed = 1;
  std::string only, out_path;
  long long detail_case = -1;
  app.add_option("-n,--cases", cases, "candidates per family")->check(CLI::Range(std::size_t(1), std::size_t(10000000)));
  app.add_option("-s,--seed", seed, "seed");
  app.add_option("--family", only, "one family only");
  app.add_option("--walk-length", walk_length, "longest non-simple closed walk tried on a counterexample (0: 2n)");
  app.add_option("--budget", budget, "links tried per cycle enumeration");
  app.add_option("--max-rounds", rounds, "survival rounds before undecided");
  app.add_option("--out", out_path, "write counterexamples (JSON lines of oracle queries) here");
  app.add_option("--detail", detail_case, "print every simple cycle of this case (with --family)");
  CLI11_PARSE(app, argc, argv);

  std::ofstream out;
  if (!out_path.empty()) {
    out.open(out_path);
    if (!out) {
      std::cerr << "dexrot_corrected_search: cannot write " << out_path << '\n';
      return 2;
    }
  }
  bool known = only.empty();
  std::cout << "| family | cases | n>=5 | robust | not robust | zero length | undecided | certified (simple cycle) | "
               "robust, no simple cycle certifies | undecided, none certifies | a node on 2+ cycles | opposite drifts at a node | "
               "only even cycles | cycles id/transl/refl (certifying) | non-simple walk certifies |\n"
               "|---|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---:|---|---:|\n";
  std::size_t total_counterexamples = 0;
  for (const Family& fam : families()) {
    if (!only.empty() && fam.name != only) continue;
    known = true;
    Tally t;
    for (std::size_t c = 0; c < cases; ++c) {
      claims::PrngSource src(claims::case_seed(seed, fam.name, c));
      std::vector<Pt> verts = fam.generate(src);
      g_detail = detail_case >= 0 && static_cast<std::size_t>(detail_case) == c;
      if (g_detail) std::cout << "case " << c << ": " << io::to_json(verts).dump() << "\n";
      ++t.cases;
      std::optional<ConvexPolygon<Q>> poly;
      try {
        poly.emplace(verts);
      } catch (const PreconditionError&) {
        ++t.invalid;
        continue;
      }
      if (poly->size() >= 5) ++t.n5;
      StepGraph<Q> g(*poly);
      SurvivalLimits lim;
      lim.max_rounds = rounds;
      SurvivalResult<Q> res = survive(g, lim);
      Analysis a = analyse(g, res, budget);
      switch (res.verdict) {
        case RobustVerdict::robust: ++t.robust; break;
        case RobustVerdict::not_robust: ++t.not_robust; break;
        case RobustVerdict::zero_length: ++t.zero_length; break;
        case RobustVerdict::undecided: ++t.undecided; break;
      }
      t.certified += a.certified;
      t.cycle_search_incomplete += !a.complete;
      t.opposite_drift_polygons += a.opposite;
      t.with_shared_node += a.shared_nodes > 0;
      t.only_even_cycles += a.only_even && (a.identity + a.translation + a.reflection) > 0;
      t.cycles_identity += a.identity;
      t.cycles_translation += a.translation;
      t.cycles_reflection += a.reflection;
      t.cycles_certifying += a.certifying;
      const bool refutes = res.verdict == RobustVerdict::robust && !a.certified && a.complete;
      const bool open = res.verdict == RobustVerdict::undecided && !a.certified;
      if (refutes) {
        ++t.counterexamples;
        t.opposite_drift_robust_uncertified += a.opposite;
        t.post_fixed_ok += is_post_fixed(g, res.W.back()) && has_length(g, res.W.back());
      }
      if (open) ++t.undecided_uncertified;
      if (refutes || open) {
        bool complete = false;
        auto w = find_walk_certificate(g, walk_length ? walk_length : 2 * poly->size(), budget, &complete);
        if (w) ++t.walk_certified;
        json line = {{"op", "robust"},
                     {"polygon", io::to_json(verts)},
                     {"family", fam.name},
                     {"case", c},
                     {"choices", src.drawn()},
                     {"verdict", std::string(verdict_name(res.verdict))},
                     {"rounds", res.rounds},
                     {"opposite_drifts", a.opposite},
                     {"simple_cycles", {a.identity, a.translation, a.reflection}},
                     {"walk_certificate", w ? json(w->links.size()) : json(complete ? "none" : "budget")}};
        if (out) out << line.dump() << '\n';
        std::cerr << (refutes ? "COUNTEREXAMPLE " : "undecided, uncertified ") << line.dump() << '\n';
      }
    }
    total_counterexamples += t.counterexamples;
    std::cout << "| " << fam.name << " | " << t.cases << (t.invalid ? " (" + std::to_string(t.invalid) + " invalid)" : "")
              << " | " << t.n5 << " | " << t.robust << " | " << t.not_robust << " | " << t.zero_length << " | "
              << t.undecided << " | " << t.certified << " | " << t.counterexamples << " | " << t.undecided_uncertified
              << " | " << t.with_shared_node << " | " << t.opposite_drift_polygons << " | " << t.only_even_cycles << " | " << t.cycles_identity << "/"
              << t.cycles_translation << "/" << t.cycles_reflection << " (" << t.cycles_certifying << ") | "
              << t.walk_certified << " |" << std::endl;
    if (t.cycle_search_incomplete)
      std::cout << "  (" << t.cycle_search_incomplete << " cycle enumerations ran out of budget)\n";
  }
  if (!known) {
    std::cerr << "dexrot_corrected_search: no family named " << only << '\n';
    return 2;
  }
  std::cout << "counterexamples to T.corrected [simple_cycle]: " << total_counterexamples << '\n';
  return 0;
}
