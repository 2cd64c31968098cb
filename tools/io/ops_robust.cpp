// ops_robust.cpp - oracle op `robust` (see ops_robust.hpp).
#include "dexrot/io/ops_robust.hpp"

#include "dexrot/io/json_io.hpp"

namespace dexrot::io {

using nlohmann::json;

namespace {


template <class FT>
json robust_op(const json& query) {
  limit_vertices(query, "robust", max_robust_vertices);
  SurvivalLimits lim;
  if (query.contains("max_rounds")) {
    const json& m = query["max_rounds"];
    if (!m.is_number_integer() || m.get<long long>() < 1 || m.get<long long>() > 4096)
      throw_parse("max_rounds", "expected an integer in 1..4096");
    lim.max_rounds = static_cast<std::size_t>(m.get<long long>());
  }
  ConvexPolygon<FT> poly = polygon_field<FT>(query);
  StepGraph<FT> g(poly);
  SurvivalResult<FT> res = survive(g, lim);
  const RootBasis<FT>& basis = g.basis();
  auto T = [&](std::size_t node) { return triple_json(g.nodes()[node].t); };
  json out = {{"verdict", std::string(verdict_name(res.verdict))},
              {"rounds", res.rounds},
              {"fixpoint", res.fixpoint},
              {"empty_round", res.empty_round ? json(*res.empty_round) : json(nullptr)},
              {"printed_hypothesis", !RegionGraph<FT>(poly).find_cycle().empty()},
              {"n", poly.size()},
              {"nodes", g.nodes().size()},
              {"links", g.links().size()},
              {"cycle_search_complete", res.cycle_search_complete}};
  bool chain_complete = false;
  auto chain = find_lemma5_chain(g, lim.cycle_budget, &chain_complete);
  out["chain_hypothesis"] = chain ? json(true) : chain_complete ? json(false) : json(nullptr);
  if (chain) {
    json triples = json::array({T(chain->start)});
    for (std::size_t li : chain->links) triples.push_back(T(g.target(li)));
    out["chain"] = {{"triples", triples}, {"starts", interval_text(chain->starts, basis)}};
  }
  json basis_json = json::array();
  for (std::size_t c = 0; c < basis.size(); ++c) basis_json.push_back(basis.radicand(c).str());
  out["basis"] = basis_json;
  json survivors = json::array();
  for (std::size_t a = 0; a < g.nodes().size(); ++a)
    if (!res.last(a).empty()) survivors.push_back({{"triple", T(a)}, {"W", set_json(res.last(a), basis)}});
  out["survivors"] = survivors;
  if (res.cycle) {
    const auto& c = *res.cycle;
    json cyc = json::array({T(c.start)});
    for (std::size_t li : c.links) cyc.push_back(T(g.target(li)));
    out["certificate"] = {{"cycle", cyc},
                          {"lap", {{"slope", to_int(c.lap.slope)}, {"offset", c.lap.offset.text(basis)}}},
                          {"domain", interval_text(c.domain, basis)},
                          {"invariant", interval_text(c.invariant, basis)},
                          {"positive_length", c.positive_length},
                          {"lap_rotation", to_json(c.lap_rotation)}};
  } else {
    out["certificate"] = nullptr;
  }
  if (auto lc = longest_chain(g, res)) {
    json triples = json::array({T(lc->start)}), positions = json::array();
    for (std::size_t li : lc->links) triples.push_back(T(g.target(li)));
    for (const auto& x : lc->positions) positions.push_back(x.text(basis));
    out["longest_chain"] = {{"steps", lc->links.size()}, {"triples", triples}, {"positions", positions},
                            {"rotation", to_json(lc->rotation)}};
  }
  return out;
}

}  // namespace

Handler robust_handler() { return on_backends(robust_op<Rational>, robust_op<CppRational>); }

}  // namespace dexrot::io
