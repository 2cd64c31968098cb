// claims_test - one property per claim reading of SPEC 2 (test names carry the
// claim ID). A claim the suite found to hold is a RapidCheck property over a
// shrinkable choice vector; a claim found to fail must show a counterexample
// within the case budget. Both report how many cases met the hypothesis, and
// a property whose generator never reached its hypothesis (or a required
// sub-case) fails as vacuous.
#include "props.hpp"

#include "dexrot/support/claims.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <iostream>
#include <set>

using namespace dexrot::support;

namespace {

/// What the suite established for each reading (proofs/MODEL.md explains).
/// Every other reading holds.
std::string found(const Claim& c) {
  static const std::set<std::string> fails = {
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
      "T.n_bound [ccw_first_rule]",
      "S2.3.containing_triangle [printed]",
      "S2.3.containing_triangle [more_edges_more_triangles]",
      "A.four_finger_gait [robust_acute]",
      "A.four_finger_gait [robust_any]",
      "A.four_finger_gait [exact_acute]",
  };
  return fails.count(c.label()) ? "fails" : "holds";
}

void report(const Claim& c, const Tally& t) {
  std::cout << "[ claim    ] " << c.label() << ": " << t.cases << " cases, " << t.hypothesis << " met the hypothesis, "
            << t.failures << " failed";
  for (const auto& [tag, n] : t.tags) std::cout << "; " << tag << ": " << n;
  std::cout << "\n";
  testing::Test::RecordProperty("cases", static_cast<int>(t.cases));
  testing::Test::RecordProperty("hypothesis_met", static_cast<int>(t.hypothesis));
}

class ClaimTest : public testing::TestWithParam<const Claim*> {};

}  // namespace

namespace dexrot::support {
// gtest prints the parameter of a failing test with this.
void PrintTo(const Claim* c, std::ostream* os) { *os << c->label(); }
}  // namespace dexrot::support

namespace {

TEST_P(ClaimTest, AsFound) {
  const Claim& claim = *GetParam();
  Tally tally;
  if (found(claim) == "holds") {
    bool ok = rc::check(claim.label(), [&] {
      ReplaySource src(dexrot::props::any_choices());
      json query;
      Outcome o = run_case(claim, src, &query);
      tally.add(o);
      RC_CLASSIFY(o.hypothesis, "hypothesis met");
      if (o.hypothesis) {
        RC_LOG() << "oracle query: " << query.dump() << "\nwitness: " << o.witness.dump() << "\n";
        RC_ASSERT(o.holds);
      }
    });
    EXPECT_TRUE(ok) << claim.label() << " failed; the shrunk oracle query is printed above";
    EXPECT_EQ(tally.verdict(claim), "holds") << "no generated case met the hypothesis or a required sub-case";
  } else {
    const std::size_t n = dexrot::props::case_count();
    for (std::size_t c = 0; c < n; ++c) {
      PrngSource src(0x5eed0000 + c);
      tally.add(run_case(claim, src));
    }
    EXPECT_GT(tally.hypothesis, 0u) << "vacuous: no case met the hypothesis";
    EXPECT_GT(tally.failures, 0u) << claim.label() << " was expected to fail (see proofs/MODEL.md) but held on "
                                  << tally.hypothesis << " cases";
  }
  report(claim, tally);
}

std::string test_name(const testing::TestParamInfo<const Claim*>& info) {
  std::string s = info.param->id + "__" + info.param->reading;
  for (char& ch : s)
    if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
  return s;
}

std::vector<const Claim*> claim_ptrs() {
  std::vector<const Claim*> out;
  for (const auto& c : all_claims()) out.push_back(&c);
  return out;
}

INSTANTIATE_TEST_SUITE_P(Spec2, ClaimTest, testing::ValuesIn(claim_ptrs()), test_name);

}  // namespace
