// claims.cpp - the registry of all claims and the tally of their outcomes.
#include "dexrot/support/claim_kit.hpp"

#include <algorithm>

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
    for (auto group : {lemma_claims, blocking_claims, robust_claims, polygon_claims, gait_claims})
      for (auto& c : group()) all.push_back(std::move(c));
    return all;
  }();
  return claims;
}

const std::vector<std::string>& failing_labels() {
  static const std::vector<std::string> labels = {
      "L1.printed_u [printed_R]",
      "L1.printed_u [ccw_R]",
      "C2.1.direction [left_seen_from_G]",
      "C2.1.direction [left_seen_from_edge]",
      "grip.force_closure [printed_three_finger_grip]",
      "L3.blocking [printed_literal]",
      "L3.blocking [towards_target]",
      "L3.blocking [towards_target_acute]",
      "L3.blocking [first_blocked]",
      "L4.reach [towards_Q]",
      "L4.reach [any_blocked]",
      "L5.chain [any_pusher_start]",
      "T.n_bound [ccw_first_rule]",
      "T.theorem [printed]",
      "T.theorem [printed_nonempty]",
      "T.theorem [chain]",
      "T.n_bound [actual_chain]",
      "S2.3.containing_triangle [printed]",
      "S2.3.containing_triangle [more_edges_more_triangles]",
      "A.four_finger_gait [robust_acute]",
      "A.four_finger_gait [robust_any]",
      "A.four_finger_gait [exact_acute]",
  };
  return labels;
}

bool found_failing(const Claim& claim) {
  const auto& f = failing_labels();
  return std::find(f.begin(), f.end(), claim.label()) != f.end();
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
  if (!o.holds && o.degeneracies.empty()) ++nondegenerate_failures;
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
