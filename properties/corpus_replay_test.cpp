// corpus_replay_test - every counterexample in corpus/counterexamples still
// shows what it claims: the oracle answers its input with the values recorded
// in witness.oracle, and the claim's check, run on the input, still meets the
// hypothesis, still fails, and reproduces the witness exactly.
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/testing.hpp"
#include "dexrot/claims/claims.hpp"
#include "dexrot/claims/corpus.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <set>

using namespace dexrot::claims;
using dexrot::io::test::counterexamples_dir;
using dexrot::io::test::read_json;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> entries() { return corpus_entries(counterexamples_dir()); }

TEST(CorpusReplay, EveryEntryStillShowsItsFailure) {
  std::size_t replayed = 0;
  for (const auto& path : entries()) {
    json e = read_json(path);
    const Claim* claim = find_claim(e.at("claim"), e.at("reading"));
    if (!claim) continue;  // entries of other kinds (float.*) have their own replay
    SCOPED_TRACE(path.string());
    EXPECT_EQ(path.parent_path().filename().string(), claim->id) << "corpus path must carry the claim ID";
    json answer = dexrot::io::answer(e.at("input"));
    const json& expected = e.at("witness").at("oracle");
    if (expected.contains("error_code")) {  // the failure is that the oracle must refuse the input
      EXPECT_EQ(dexrot::io::error_code_of(answer), expected.at("error_code").get<std::string>()) << answer.dump();
    } else {
      ASSERT_FALSE(answer.contains("error")) << answer.dump();
      for (const auto& [field, value] : expected.items()) EXPECT_EQ(answer.at(field), value) << "oracle field " << field;
    }
    const Recheck r = recheck_failure(*claim, e.at("input"));  // the re-check dexrot merge runs on a shard's failures
    EXPECT_TRUE(r.fails()) << r.problem;
    EXPECT_EQ(r.outcome.witness, e.at("witness"));
    ++replayed;
  }
  std::cout << "[ corpus   ] replayed " << replayed << " counterexamples\n";
  EXPECT_GT(replayed, 0u);
}

TEST(CorpusReplay, EveryFailingClaimHasAnEntry) {
  std::set<std::string> have;
  for (const auto& path : entries()) {
    json e = read_json(path);
    have.insert(e.at("claim").get<std::string>() + " [" + e.at("reading").get<std::string>() + "]");
  }
  for (const auto& label : failing_labels())
    EXPECT_TRUE(have.count(label)) << "missing counterexample for " << label << " (regenerate: tools/regen-corpus.sh)";
  for (const auto& label : have) {
    bool registered = false;
    for (const auto& c : all_claims()) registered = registered || (c.label() == label && found_failing(c));
    if (label.rfind("float.", 0) != 0) EXPECT_TRUE(registered) << "corpus entry for a reading not registered as failing: " << label;
  }
}

// A witness kept as the minimal NON-DEGENERATE one carries no degeneracy tag,
// and every entry of a claim that assesses degeneracy says which kind it is.
TEST(CorpusReplay, NondegenerateWitnessesHaveNoDegeneracyTag) {
  std::size_t nondegenerate = 0;
  for (const auto& path : entries()) {
    json e = read_json(path);
    const Claim* claim = find_claim(e.at("claim"), e.at("reading"));
    if (!claim || !claim->assesses_degeneracy) continue;
    SCOPED_TRACE(path.string());
    ASSERT_TRUE(e.contains("witness_kind"));
    ASSERT_TRUE(e.at("witness").contains("degeneracies"));
    const bool file_says_clean = path.filename().string().find(".nondegenerate.json") != std::string::npos;
    if (file_says_clean || e.at("witness_kind") == "nondegenerate") {
      EXPECT_EQ(e.at("witness_kind"), "nondegenerate");
      EXPECT_TRUE(e.at("witness").at("degeneracies").empty()) << e.at("witness").at("degeneracies").dump();
      ++nondegenerate;
    } else {
      EXPECT_FALSE(e.at("witness").at("degeneracies").empty());
    }
  }
  std::cout << "[ corpus   ] " << nondegenerate << " non-degenerate witnesses\n";
  EXPECT_GT(nondegenerate, 0u);
}

}  // namespace
