// claims.cpp - the registry of all claims and the tally of their outcomes.
#include "dexrot/claims/claim_kit.hpp"

#include <map>
#include <stdexcept>
#include <utility>

namespace dexrot::claims {

const char* expectation_name(Expectation e) {
  switch (e) {
    case Expectation::holds: return "holds";
    case Expectation::fails: return "fails";
    case Expectation::to_find_out: return "to find out";
  }
  return "?";
}

void check_registry(const std::vector<Claim>& all) {
  std::map<std::string, std::size_t> labels, heads;
  for (const auto& c : all) {
    if (++labels[c.label()] > 1) throw std::logic_error("claim registry: " + c.label() + " registered twice");
    heads[c.id] += c.headline.empty() ? 0 : 1;
  }
  for (const auto& [id, n] : heads)
    if (n != 1)
      throw std::logic_error("claim registry: " + id + " has " + std::to_string(n) + " headline readings (needs exactly one)");
}

const std::vector<Claim>& all_claims() {
  static const std::vector<Claim> claims = [] {
    using Group = std::vector<Claim> (*)();
    const std::pair<const char*, Group> groups[] = {{"lemmas", lemma_claims},   {"blocking", blocking_claims},
                                                    {"robust", robust_claims},   {"polygon", polygon_claims},
                                                    {"gait", gait_claims},       {"friction", friction_claims}};
    std::vector<Claim> all;
    for (const auto& [name, group] : groups)
      for (auto& c : group()) {
        c.group = name;
        all.push_back(std::move(c));
      }
    check_registry(all);
    return all;
  }();
  return claims;
}

const std::vector<std::string>& failing_labels() {
  static const std::vector<std::string> labels = [] {
    std::vector<std::string> out;
    for (const auto& c : all_claims())
      if (c.found == Found::fails) out.push_back(c.label());
    return out;
  }();
  return labels;
}

const std::vector<Headline>& headlines() {
  static const std::vector<Headline> h = [] {
    std::vector<Headline> out;
    for (const auto& c : all_claims())
      if (!c.headline.empty()) out.push_back({c.label(), c.headline});
    return out;
  }();
  return h;
}

const Headline* headline_of(const std::string& id) {
  for (const auto& h : headlines())
    if (h.label.rfind(id + " [", 0) == 0) return &h;
  return nullptr;
}

bool found_failing(const Claim& claim) { return claim.found == Found::fails; }

const Claim* find_claim(const std::string& id, const std::string& reading) {
  for (const auto& c : all_claims())
    if (c.id == id && c.reading == reading) return &c;
  return nullptr;
}

Outcome run_case(const Claim& claim, Source& src, json* query_out) {
  json q = claim.generate(src);
  if (query_out) *query_out = q;
  return claim.check(q);
}

Recheck recheck_failure(const Claim& claim, const json& input, bool nondegenerate) {
  Recheck r;
  try {
    r.outcome = claim.check(input);
  } catch (const std::exception& e) {
    r.problem = std::string("its check throws: ") + e.what();
    return r;
  }
  if (!r.outcome.hypothesis) r.problem = "its input does not meet the hypothesis";
  else if (r.outcome.holds) r.problem = "the claim holds on its input (witness " + r.outcome.witness.dump().substr(0, 200) + ")";
  else if (nondegenerate && !r.outcome.degeneracies.empty())
    r.problem = "it is recorded as non-degenerate but has the degeneracies " + json(r.outcome.degeneracies).dump();
  return r;
}

Recheck recheck_choices(const Claim& claim, const std::vector<std::uint64_t>& choices, bool nondegenerate,
                        json* query_out) {
  json query;
  try {
    ReplaySource src(choices);
    query = claim.generate(src);
  } catch (const std::exception& e) {
    return {{}, std::string("its choices generate no query (the generator throws: ") + e.what() + ")"};
  }
  if (query_out) *query_out = query;
  return recheck_failure(claim, query, nondegenerate);
}

void Tally::add(const Outcome& o) {
  ++cases;
  if (!o.hypothesis) {  // counted apart, never as a pass (e.g. "undecided" by the survival sets)
    for (const auto& t : o.tags) ++tags["not met: " + t];
    return;
  }
  ++hypothesis;
  if (!o.holds) ++failures;
  if (!o.holds && o.degeneracies.empty()) ++nondegenerate_failures;
  for (const auto& t : o.tags) ++tags[t];
}

void Tally::absorb(const Tally& o) {
  cases += o.cases;
  hypothesis += o.hypothesis;
  failures += o.failures;
  nondegenerate_failures += o.nondegenerate_failures;
  for (const auto& [t, n] : o.tags) tags[t] += n;
}

std::string Tally::verdict(const Claim& claim) const {
  if (failures > 0) return "fails";
  if (hypothesis == 0) return "vacuous";
  for (const auto& t : claim.required_tags)
    if (!tags.count(t)) return "vacuous";
  return "holds";
}

}  // namespace dexrot::claims
