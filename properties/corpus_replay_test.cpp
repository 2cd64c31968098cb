// corpus_replay_test - every counterexample in corpus/counterexamples still
// shows what it claims: the oracle answers its input with the values recorded
// in witness.oracle, and the claim's check, run on the input, still meets the
// hypothesis, still fails, and reproduces the witness exactly.
#include "dexrot/io/oracle.hpp"
#include "dexrot/support/claims.hpp"
#include "dexrot/support/corpus.hpp"

#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <set>

using namespace dexrot::support;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> entries() { return corpus_entries(fs::path(DEXROT_CORPUS_DIR) / "counterexamples"); }

json load(const fs::path& p) {
  std::ifstream in(p);
  return json::parse(in);
}

TEST(CorpusReplay, EveryEntryStillShowsItsFailure) {
  std::size_t replayed = 0;
  for (const auto& path : entries()) {
    json e = load(path);
    const Claim* claim = find_claim(e.at("claim"), e.at("reading"));
    if (!claim) continue;  // entries of other kinds (float.*) have their own replay
    SCOPED_TRACE(path.string());
    EXPECT_EQ(path.parent_path().filename().string(), claim->id) << "corpus path must carry the claim ID";
    json answer = dexrot::io::answer(e.at("input"));
    ASSERT_FALSE(answer.contains("error")) << answer.dump();
    for (const auto& [field, value] : e.at("witness").at("oracle").items())
      EXPECT_EQ(answer.at(field), value) << "oracle field " << field;
    Outcome o = claim->check(e.at("input"));
    EXPECT_TRUE(o.hypothesis);
    EXPECT_FALSE(o.holds);
    EXPECT_EQ(o.witness, e.at("witness"));
    ++replayed;
  }
  std::cout << "[ corpus   ] replayed " << replayed << " counterexamples\n";
  EXPECT_GT(replayed, 0u);
}

TEST(CorpusReplay, EveryFailingClaimHasAnEntry) {
  std::set<std::string> have;
  for (const auto& path : entries()) {
    json e = load(path);
    have.insert(e.at("claim").get<std::string>() + " [" + e.at("reading").get<std::string>() + "]");
  }
  for (const char* label : {"L1.printed_u [printed_R]", "L1.printed_u [ccw_R]"})
    EXPECT_TRUE(have.count(label)) << "missing counterexample for " << label;
}

}  // namespace
