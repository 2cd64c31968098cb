// claims.cpp - the registry of all claims and the tally of their outcomes.
#include "dexrot/support/claim_kit.hpp"

namespace dexrot::support {

const char* expectation_name(Expectation e) {
  switch (e) {
    case Expectation::holds: return "holds";
    case Expectation::fails: return "fails";
    case Expectation::to_find_out: return "to find out";
  }
  return "?";
}

const std::vector<Claim>& all_claims() {
  static const std::vector<Claim> claims = [] {
    std::vector<Claim> all;
    for (auto group : {lemma_claims, blocking_claims, polygon_claims, gait_claims})
      for (auto& c : group()) all.push_back(std::move(c));
    return all;
  }();
  return claims;
}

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

void Tally::add(const Outcome& o) {
  ++cases;
  if (!o.hypothesis) return;
  ++hypothesis;
  if (!o.holds) ++failures;
  for (const auto& t : o.tags) ++tags[t];
}

std::string Tally::verdict(const Claim& claim) const {
  if (failures > 0) return "fails";
  if (hypothesis == 0) return "vacuous";
  for (const auto& t : claim.required_tags)
    if (!tags.count(t)) return "vacuous";
  return "holds";
}

}  // namespace dexrot::support
