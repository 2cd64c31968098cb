// float_replay_test - every entry of corpus/counterexamples/float.* still
// shows what it claims: the exact side, recomputed by the core from the
// entry's input, is the recorded exact answer (decision and values), the
// oracle answers the input with the recorded fields, and the recorded double
// answer differs from the exact one. The double side is recomputed too; on
// this machine it reproduces the record, elsewhere (another compiler, FMA
// contraction, x87) it may not, which is reported but is not a failure.
#include "float_model.hpp"

#include "dexrot/io/oracle.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>

#include "dexrot/claims/corpus.hpp"

#include <filesystem>
#include <iostream>
#include <set>

using namespace dexrot::fuzz;
using dexrot::io::test::counterexamples_dir;
using dexrot::io::test::read_json;
namespace fs = std::filesystem;

namespace {

std::vector<fs::path> float_entries() {
  return dexrot::claims::corpus_entries(counterexamples_dir(), "float.");
}

TEST(FloatCorpus, EveryEntryStillShowsTheDisagreement) {
  std::set<std::string> kinds;
  for (const auto& path : float_entries()) {
    SCOPED_TRACE(path.string());
    json e = read_json(path);
    std::string id = e.at("claim");
    auto kind = float_kind_of(id);
    ASSERT_TRUE(kind.has_value()) << "unknown float claim " << id;
    EXPECT_EQ(path.parent_path().filename().string(), id) << "the folder must be the claim ID";
    EXPECT_EQ(e.at("op"), float_op(*kind));
    const json& input = e.at("input");
    const json& w = e.at("witness");
    FloatVerdict v = float_compare(*kind, input);
    ASSERT_TRUE(v.valid) << v.why;
    EXPECT_EQ(v.exact, w.at("exact")) << "the exact side changed";
    EXPECT_NE(w.at("double").at("decision"), w.at("exact").at("decision")) << "the recorded double answer agrees";
    EXPECT_EQ(path.stem().string(), v.flavor()) << "the file name must be the flavor";
    json answer = dexrot::io::answer(input);
    ASSERT_FALSE(answer.contains("error")) << answer.dump();
    for (const auto& [field, value] : w.at("oracle").items())
      EXPECT_EQ(answer.value(field, json()), value) << "oracle field " << field;
    EXPECT_TRUE(v.oracle_agrees);
    if (v.dbl != w.at("double"))
      std::cout << "[ note     ] " << path.filename().string() << ": the double side differs on this platform: "
                << v.dbl.dump() << " (recorded " << w.at("double").dump() << ")\n";
    kinds.insert(id);
  }
  std::cout << "[ float    ] replayed " << float_entries().size() << " floating-point counterexamples of "
            << kinds.size() << " decision kinds\n";
  for (FloatKind k : all_float_kinds)
    EXPECT_TRUE(kinds.count(float_claim_id(k))) << "no floating-point counterexample for " << float_claim_id(k)
                                                << " (run tools/regen-corpus.sh)";
}

}  // namespace
