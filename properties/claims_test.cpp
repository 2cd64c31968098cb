// claims_test - one property per claim reading of SPEC 2 (test names carry the
// claim ID). A claim the suite found to hold is a RapidCheck property over a
// shrinkable choice vector; a claim found to fail must show a counterexample
// within the case budget. Both report how many cases met the hypothesis, and
// a property whose generator never reached its hypothesis (or a required
// sub-case) fails as vacuous.
#include "props.hpp"

#include "dexrot/claims/claims.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <filesystem>
#include <iostream>
#include <set>

using namespace dexrot::claims;

namespace {

/// What the suite established for each reading: the registry's list (claims.cpp).
std::string found(const Claim& c) { return found_failing(c) ? "fails" : "holds"; }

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

namespace dexrot::claims {
// gtest prints the parameter of a failing test with this.
void PrintTo(const Claim* c, std::ostream* os) { *os << c->label(); }
}  // namespace dexrot::claims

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
    const std::size_t n = claim.cases_for(dexrot::props::case_count()) / claim.case_factor;
    for (std::size_t c = 0; c < n; ++c) {
      PrngSource src = dexrot::props::case_source(claim.label(), c);
      tally.add(run_case(claim, src));
    }
    EXPECT_GT(tally.hypothesis, 0u) << "vacuous: no case met the hypothesis";
    if (tally.failures == 0) {
      // A rare failure: the budget missed it, so the committed counterexample
      // (its recorded choices, replayed through the generator) must still fail.
      namespace fs = std::filesystem;
      fs::path entry = dexrot::io::test::counterexamples_dir() / claim.id / (claim.reading + ".json");
      ASSERT_TRUE(fs::exists(entry)) << claim.label() << " held on " << tally.hypothesis
                                     << " cases and has no corpus entry to replay";
      json e = dexrot::io::test::read_json(entry);
      ReplaySource src(e.at("found_by").at("choices").get<std::vector<std::uint64_t>>());
      Outcome o = run_case(claim, src);
      EXPECT_TRUE(o.hypothesis && !o.holds) << claim.label() << " was expected to fail (see proofs/MODEL.md) but held on "
                                            << tally.hypothesis << " cases and on its corpus entry " << entry;
      std::cout << "[ claim    ] " << claim.label() << ": no failure in " << n
                << " cases (a rare failure); its corpus entry still fails\n";
    }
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

// The registry is the one place a reading's status and headline live; its
// invariants hold, and a broken copy of it is refused.
TEST(Registry, OneHeadlinePerIdAndUniqueLabels) {
  const auto& all = all_claims();
  EXPECT_NO_THROW(check_registry(all));
  std::set<std::string> ids;
  for (const auto& c : all) ids.insert(c.id);
  EXPECT_EQ(headlines().size(), ids.size());
  std::size_t failing = 0;
  for (const auto& c : all) {
    EXPECT_FALSE(c.group.empty()) << c.label();
    failing += c.found == Found::fails;
  }
  EXPECT_EQ(failing_labels().size(), failing);
  auto twice = all;
  twice.push_back(all.front());
  EXPECT_THROW(check_registry(twice), std::logic_error);
  auto headless = all;
  for (auto& c : headless)
    if (c.id == "L2.circle") c.headline.clear();
  EXPECT_THROW(check_registry(headless), std::logic_error);
  auto two_heads = all;
  for (auto& c : two_heads)
    if (c.id == "L1.printed_u") c.headline = "both";
  EXPECT_THROW(check_registry(two_heads), std::logic_error);
}

INSTANTIATE_TEST_SUITE_P(Spec2, ClaimTest, testing::ValuesIn(claim_ptrs()), test_name);

}  // namespace
