// ops_robust.cpp - oracle op `robust` (see ops_robust.hpp).
#include "dexrot/io/ops_robust.hpp"

#include "dexrot/io/json_io.hpp"
#include "dexrot/long_chain.hpp"

#include <cctype>

namespace dexrot::io {

using nlohmann::json;

namespace {

/// The largest horizon `steps` a query may ask for.
constexpr std::uint64_t max_horizon = 1000000000000000000ULL;  // 10^18
/// Chains up to this many steps are also written out position by position.
constexpr std::size_t max_listed_chain = 256;

/// An arc length in RootSpan::text notation ("3/2", "5*sqrt(2) - sqrt(29)",
/// "-1/2 + 3/4*sqrt(7)"), each root in the square class of one of the
/// polygon's edge lengths (the basis).
template <class FT>
RootSpan<FT> span_from_json(const json& v, const RootBasis<FT>& basis, std::string_view field) {
  if (!v.is_string()) {
    return RootSpan<FT>(rational_from_json<FT>(v, field));
  }
  const std::string& text = v.get_ref<const std::string&>();
  if (text.size() > 4 * max_rational_chars) throw_parse(field, "too long");
  RootSpan<FT> sum;
  std::size_t pos = 0;
  bool first = true;
  auto skip = [&] {
    while (pos < text.size() && text[pos] == ' ') ++pos;
  };
  while (true) {
    skip();
    if (pos >= text.size()) {
      if (first) throw_parse(field, "empty");
      break;
    }
    int sgn = 1;
    if (text[pos] == '+' || text[pos] == '-') {
      if (text[pos] == '-') sgn = -1;
      ++pos;
      skip();
    } else if (!first) {
      throw_parse(field, "expected + or - between terms of \"" + text + "\"");
    }
    first = false;
    // term: [rational[*]]sqrt(INT) | rational
    std::size_t end = text.find_first_of("+- ", pos);
    std::string term = text.substr(pos, end == std::string::npos ? std::string::npos : end - pos);
    pos = end == std::string::npos ? text.size() : end;
    FT coef(1);
    std::string root;
    if (auto at = term.find("sqrt("); at != std::string::npos) {
      std::string c = term.substr(0, at);
      if (!c.empty()) {
        if (c.back() != '*') throw_parse(field, "expected \"c*sqrt(r)\" in \"" + term + "\"");
        c.pop_back();
        coef = rational_from_json<FT>(json(c), field);
      }
      if (term.back() != ')') throw_parse(field, "expected \")\" ending \"" + term + "\"");
      root = term.substr(at + 5, term.size() - at - 6);
      if (root.empty() || root.size() > max_rational_chars ||
          !std::all_of(root.begin(), root.end(), [](unsigned char ch) { return std::isdigit(ch); }))
        throw_parse(field, "expected a positive integer under sqrt in \"" + term + "\"");
    } else {
      coef = rational_from_json<FT>(json(term), field);
    }
    if (sgn < 0) coef = -coef;
    if (root.empty()) {
      sum = sum + RootSpan<FT>(coef);
      continue;
    }
    RootBasis<FT> probe = basis;  // a root outside the span of the edge lengths is refused
    auto [c, lambda] = probe.add(FT(parse_rational<FT>(root)));
    if (probe.size() != basis.size())
      throw InputError(ErrorCode::parse, "field \"" + std::string(field) + "\": sqrt(" + root +
                                             ") is not a rational multiple of a root of the basis of this "
                                             "polygon's edge lengths");
    sum = sum + RootSpan<FT>::term(c, FT(coef * lambda));
  }
  return sum;
}

template <class FT>
json survivors_json(const StepGraph<FT>& g, const SurvivalState<FT>& W) {
  json out = json::array();
  for (std::size_t a = 0; a < g.nodes().size(); ++a)
    if (!W[a].empty()) out.push_back({{"triple", triple_json(g.nodes()[a].t)}, {"W", set_json(W[a], g.basis())}});
  return out;
}

template <class FT>
std::size_t node_of(const StepGraph<FT>& g, const json& t, std::string_view field) {
  if (!t.is_array() || t.size() != 3) throw_parse(field, "expected a triple [i, j, k]");
  const long long n = (long long)g.polygon().size();
  std::size_t v[3];
  for (int c = 0; c < 3; ++c) {
    long long x = index_from_json(t[c], field);
    if (x < 0 || x >= n) throw InputError(ErrorCode::bad_index, "field \"" + std::string(field) + "\": index out of range");
    v[c] = (std::size_t)x;
  }
  auto a = g.index({v[0], v[1], v[2]});
  if (!a)
    throw InputError(ErrorCode::bad_index, "field \"" + std::string(field) +
                                               "\": this triple has no blocking region (r2 of positive length)");
  return *a;
}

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
  std::optional<std::size_t> horizon;
  if (query.contains("steps")) {
    const json& m = query["steps"];
    bool ok = (m.is_number_unsigned() && m.get<std::uint64_t>() >= 1 && m.get<std::uint64_t>() <= max_horizon) ||
              (m.is_number_integer() && m.get<long long>() >= 1 && (std::uint64_t)m.get<long long>() <= max_horizon);
    if (!ok) throw_parse("steps", "expected an integer in 1..10^18");
    horizon = (std::size_t)m.get<std::uint64_t>();
  }
  ConvexPolygon<FT> poly = polygon_field<FT>(query);
  StepGraph<FT> g(poly);
  std::optional<std::pair<std::size_t, RootSpan<FT>>> start;
  if (query.contains("start")) {
    const json& s = query["start"];
    if (!s.is_object() || !s.contains("triple") || !s.contains("sigma"))
      throw_parse("start", "expected {\"triple\": [i, j, k], \"sigma\": \"...\"}");
    std::size_t a = node_of(g, s["triple"], "start.triple");
    start = {a, span_from_json(s["sigma"], g.basis(), "start.sigma")};
    if (!g.ops().contains(g.nodes()[a].W0, start->second))
      throw InputError(ErrorCode::not_on_edge,
                       "field \"start.sigma\": not in r2 of the triple (no blocked configuration starts there); r2 = " +
                           set_json(g.nodes()[a].W0, g.basis()).dump());
  }
  SurvivalResult<FT> res = survive(g, lim);
  const RootBasis<FT>& basis = g.basis();
  auto T = [&](std::size_t node) { return triple_json(g.nodes()[node].t); };
  json phases = json::array();
  for (const auto& ph : res.phases)
    phases.push_back({{"round", ph.round}, {"period", ph.period}, {"repeats", ph.repeats}});
  json out = {{"verdict", std::string(verdict_name(res.verdict))},
              {"rounds", res.rounds},
              {"explicit_rounds", res.explicit_rounds},
              {"phases", phases},
              {"fixpoint", res.fixpoint},
              {"empty_round", res.empty_round ? json(*res.empty_round) : json(nullptr)},
              {"printed_hypothesis", !RegionGraph<FT>(poly).find_cycle().empty()},
              {"n", poly.size()},
              {"nodes", g.nodes().size()},
              {"links", g.links().size()},
              {"cycle_search_complete", res.cycle_search_complete}};
  if (res.verdict == RobustVerdict::undecided || res.budget_exhausted)
    out["budget"] = "the work budget of " + std::to_string(lim.max_rounds) +
                    " computed rounds (field \"max_rounds\", at most 4096) ran out at round " +
                    std::to_string(res.rounds) + " before the survival sets emptied or reached their fixpoint";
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
  out["survivors"] = survivors_json(g, res.W.back());
  if (res.fixpoint && res.verdict == RobustVerdict::robust) out["post_fixed"] = out["survivors"];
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
  if (auto lc = compact_longest_chain(g, res)) {
    json segments = json::array();
    for (const auto& s : lc->segments) {
      json triples = json::array();
      for (std::size_t li : s.links) triples.push_back(T(g.target(li)));
      segments.push_back({{"triples", triples}, {"repeat", s.repeat}});
    }
    json lcj = {{"steps", lc->steps},
                {"start", {{"triple", T(lc->start)}, {"sigma", lc->sigma.text(basis)}}},
                {"segments", segments},
                {"rotation", to_json(lc->rotation)}};
    if (lc->steps <= max_listed_chain) {
      json triples = json::array({T(lc->start)}), positions = json::array({lc->sigma.text(basis)});
      RootSpan<FT> x = lc->sigma;
      for (const auto& s : lc->segments)
        for (std::size_t r = 0; r < s.repeat; ++r)
          for (std::size_t li : s.links) {
            x = g.links()[li].map(x);
            triples.push_back(T(g.target(li)));
            positions.push_back(x.text(basis));
          }
      lcj["triples"] = triples;
      lcj["positions"] = positions;
    }
    out["longest_chain"] = lcj;
  }
  if (horizon) {
    std::optional<SurvivalState<FT>> Wm = survival_state(g, res, *horizon);
    if (Wm)
      out["horizon"] = {{"steps", *horizon}, {"survivors", survivors_json(g, *Wm)}};
    else
      out["horizon"] = {{"steps", *horizon}, {"survivors", nullptr}, {"budget", out["budget"]}};
  }
  if (start) {
    bool forever = false, unknown = false;
    std::optional<std::size_t> k = start_survives(g, res, start->first, start->second, &forever, &unknown);
    out["start_survives"] = forever ? json("forever") : k ? json(*k) : json(nullptr);
  }
  return out;
}

}  // namespace

Handler robust_handler() { return on_backends(robust_op<Rational>, robust_op<CppRational>); }

}  // namespace dexrot::io
