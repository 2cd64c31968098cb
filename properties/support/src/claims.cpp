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
    for (auto group : {lemma_claims, blocking_claims, robust_claims, polygon_claims, gait_claims, friction_claims})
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
      "grip.force_closure [force_only_polygon]",
      "L3.blocking [printed_literal]",
      "L3.blocking [towards_target]",
      "L3.blocking [towards_target_acute]",
      "L3.blocking [first_blocked]",
      "L3.blocking [towards_any_blocked]",
      "L4.reach [towards_Q]",
      "L4.reach [any_blocked]",
      "L5.chain [any_pusher_start]",
      "T.n_bound [ccw_first_rule]",
      "T.theorem [printed]",
      "T.theorem [printed_nonempty]",
      "T.theorem [chain]",
      "T.n_bound [actual_chain]",
      "T.n_bound [actual_cycle_length]",
      "D1.acute_exists [ordered_some_k]",
      "D1.acute_exists [ordered_every_k]",
      "D1.acute_exists [unordered_some_k]",
      "D1.acute_exists [corner_some_k]",
      "L3.blocked_mechanics [compressive_reactions]",
      "L3.blocked_mechanics [iff_containing_triangle]",
      "L3.blocked_mechanics [push_moves_before]",
      "L3.blocked_mechanics [push_further_no_motion]",
      "S2.3.containing_triangle [least_area_more_edges_more]",
      "S2.3.containing_triangle [least_area_not_fewer]",
      "S2.3.polygon_gait [triangle_safe_start]",
      "S2.3.containing_triangle [printed]",
      "S2.3.containing_triangle [more_edges_more_triangles]",
      "A.finger_bound [four_finger_bounded]",
      "A.four_finger_gait [robust_acute]",
      "A.four_finger_gait [robust_any]",
      "A.four_finger_gait [exact_acute]",
      "A.four_finger_gait [non_robust_any]",
  };
  return labels;
}

const std::vector<Headline>& headlines() {
  static const std::vector<Headline> h = {
      {"L1.unique_motion [lemma1]", "the only reading"},
      {"L1.concyclic [lemma1]", "the only reading"},
      {"L1.printed_u [ccw_R]", "the printed formula with SPEC's counterclockwise rotation; with the printed matrix it fails too"},
      {"C1.1.instant_centre [dual_numbers]", "the only reading"},
      {"L2.circle [lemma2]", "the only reading"},
      {"C2.1.direction [left_facing_push]",
       "'left' seen facing along the pusher's force: the one reading that does not depend on where G lies"},
      {"C2.1.rest_iff_concurrent [torque]", "the only reading"},
      {"grip.force_closure [force_only_triangle]",
       "section 1.1 defines force closure as exerting an arbitrary force, and section 2.1 grips a triangle"},
      {"D1.regions [definition1]", "the definition"},
      {"D2.distances [definition2]", "the definition"},
      {"D1.acute_exists [corner_some_k]",
       "the most charitable: 'e_i, e_j is acute' as an acute corner of the polygon, either order, some third edge"},
      {"L3.blocked_mechanics [compressive_reactions]",
       "frictionless fingers only push (SPEC 1: a finger pushes along the inward normal)"},
      {"L3.blocking [towards_any_blocked]",
       "the printed hypothesis (only A acute), the sense that brings G to the target, the printed conclusion (some "
       "blocked configuration)"},
      {"L4.reach [any_blocked]", "the printed conclusion: 'reaches a blocking configuration', any of the two"},
      {"L5.chain [any_pusher_start]", "the printed hypotheses only (the pusher's start on e_l is not among them)"},
      {"T.step_angle [sector_angle]", "the derived statement (SPEC)"},
      {"T.n_bound [cycle_length]", "the iteration may start anywhere, so on the cycle it enters; the pre-period is the start's choice"},
      {"T.step_map [simulated]", "the derived statement (SPEC 2c)"},
      {"T.theorem [chain]",
       "'possible to iterate the conditions in lemma 5 until there is a repetition', with the actual finger distances"},
      {"T.corrected [simple_cycle]", "dexrot's corrected statement"},
      {"T.gait_agrees [model]", "the mechanics against the model"},
      {"S2.3.containing_triangle [printed]", "the printed sentence, 'minimal' read as inclusion-minimal (automatic)"},
      {"S2.3.polygon_gait [triangle_safe_start]",
       "the triangle algorithm's own safe starts (its survival sets), carried to the polygon by its containing triangle"},
      {"A.finger_bound [four_finger_bounded]",
       "'to bound the finger motions, we use a four finger hand', on the gait's own safe starts"},
      {"A.four_finger_gait [non_robust_any]",
       "the algorithm of section 2.2 as printed (steps 1-4: precalculated slip, fingers reassigned at every block or "
       "contact about to slide off) on the triangle it is given; the robust version needs lemma 3's condition, so its "
       "readings are variants"},
      {"F.two_finger [nguyen]", "Nguyen's criterion as stated, each finger with its own mu"},
      {"F.monotone [critical_switch]", "the only reading: monotone in mu, switching at the exact mu*"},
      {"F.frictionless_limit [mu_zero]", "the only reading (SPEC 2e: mu = 0 is today's contact)"},
  };
  return h;
}

const Headline* headline_of(const std::string& id) {
  for (const auto& h : headlines())
    if (h.label.rfind(id + " [", 0) == 0) return &h;
  return nullptr;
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
