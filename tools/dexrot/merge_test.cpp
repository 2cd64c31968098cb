// merge_test - `dexrot merge` treats shard reports as untrusted input (issue
// 20 items 1 and 2). Real shards of a small `verify --shard` are edited, one
// field at a time, into every hostile value of a list (the property), and the
// issue's reproducers are replayed: merge never throws or crashes; it either
// refuses the edited shard (exit 2, a message naming the file) or accepts it,
// and then every "fails" it reports is a failure of the genuine run and every
// counterexample it writes still fails when its claim's check is run on it
// (claims::recheck_failure, the corpus replay's check).
#include "verify.hpp"

#include "dexrot/claims/claims.hpp"
#include "dexrot/claims/corpus.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

namespace fs = std::filesystem;
using dexrot::io::test::read_json;
using dexrot::tool::MergeOptions;
using nlohmann::json;

// Readings of L1.printed_u: printed_R fails within 12 cases, corrected holds.
constexpr const char* kOnly = "L1.printed_u";
constexpr std::size_t kCases = 12;

fs::path scratch() {
  static const fs::path dir = [] {
    fs::path d = fs::temp_directory_path() / ("dexrot-merge-test-" + std::to_string(::getpid()));
    fs::remove_all(d);
    fs::create_directories(d);
    return d;
  }();
  return dir;
}

void write_text(const fs::path& path, const std::string& text) {
  std::ofstream out(path, std::ios::binary);
  out << text;
}

/// What one merge gave: its exit code, its stderr, and (when accepted) the
/// report's verdicts and the corpus files it wrote.
struct MergeRun {
  int code = -1;
  std::string err;
  std::map<std::string, std::string> verdicts;  ///< label -> result
  std::vector<fs::path> corpus;
};

/// Runs dexrot merge on `files` in-process, stdout and stderr captured.
MergeRun merge(const std::vector<fs::path>& files, bool corpus) {
  static int n = 0;
  const fs::path out = scratch() / ("merge-" + std::to_string(++n));
  MergeOptions opts;
  for (const auto& f : files) opts.shard_files.push_back(f.string());
  opts.report_dir = (out / "report").string();
  if (corpus) opts.corpus_dir = (out / "corpus").string();
  opts.progress = false;
  opts.jobs = 1;
  std::ostringstream cout_text, cerr_text;
  auto* cout_buf = std::cout.rdbuf(cout_text.rdbuf());
  auto* cerr_buf = std::cerr.rdbuf(cerr_text.rdbuf());
  MergeRun run;
  try {
    run.code = dexrot::tool::run_merge(opts);
  } catch (const std::exception& e) {
    run.err = std::string("THREW: ") + e.what();
  }
  std::cout.rdbuf(cout_buf);
  std::cerr.rdbuf(cerr_buf);
  run.err += cerr_text.str();
  if (run.code != 2 && fs::exists(out / "report" / "report.json")) {
    const json report = read_json(out / "report" / "report.json");
    for (const auto& c : report.at("claims"))
      run.verdicts[c.at("claim").get<std::string>() + " [" + c.at("reading").get<std::string>() + "]"] =
          c.at("result").get<std::string>();
  }
  if (corpus) run.corpus = dexrot::claims::corpus_entries(out / "corpus");
  fs::remove_all(out / "report" / "figures");
  return run;
}

/// The genuine shards 1/2 and 2/2 of `verify --only L1.printed_u -n 5`.
const std::vector<json>& genuine_shards() {
  static const std::vector<json> shards = [] {
    std::vector<json> out;
    for (std::size_t k = 1; k <= 2; ++k) {
      dexrot::tool::VerifyOptions v;
      v.cases = kCases;
      v.only = kOnly;
      v.report_dir = (scratch() / "shards").string();
      v.progress = false;
      v.jobs = 1;
      v.shard = k;
      v.shards = 2;
      std::ostringstream quiet;
      auto* buf = std::cout.rdbuf(quiet.rdbuf());
      const int code = dexrot::tool::run_verify(v);
      std::cout.rdbuf(buf);
      EXPECT_EQ(code, 0);
      out.push_back(read_json(scratch() / "shards" / ("shard-" + std::to_string(k) + "-of-2.json")));
    }
    return out;
  }();
  return shards;
}

fs::path write_shard(const std::string& name, const std::string& text) {
  const fs::path p = scratch() / name;
  write_text(p, text);
  return p;
}

/// Merges shard 1 as given (text) with the genuine shard 2.
MergeRun merge_edited(const std::string& text, bool corpus = false) {
  return merge({write_shard("edited.json", text), write_shard("shard2.json", genuine_shards()[1].dump(1))}, corpus);
}

const MergeRun& genuine_merge() {
  static const MergeRun run = merge({write_shard("genuine1.json", genuine_shards()[0].dump(1)),
                                     write_shard("genuine2.json", genuine_shards()[1].dump(1))},
                                    true);
  return run;
}

/// The index in shard 1's readings of `reading` (a label).
std::size_t reading_index(const json& shard, const std::string& label) {
  for (std::size_t r = 0; r < shard.at("readings").size(); ++r)
    if (shard.at("readings").at(r).at("reading") == label) return r;
  ADD_FAILURE() << "no reading " << label;
  return 0;
}

/// A holding reading and a failing one of the selection (from the genuine merge).
std::string reading_with(const std::string& verdict) {
  for (const auto& [label, v] : genuine_merge().verdicts)
    if (v == verdict) return label;
  ADD_FAILURE() << "no reading " << verdict;
  return "";
}

void expect_refused(const MergeRun& run, const std::string& text) {
  EXPECT_EQ(run.code, 2) << run.err;
  EXPECT_NE(run.err.find("edited.json"), std::string::npos) << "the message names the file: " << run.err;
  EXPECT_NE(run.err.find(text), std::string::npos) << "the message says: " << text << "\ngot: " << run.err;
  EXPECT_EQ(run.err.find("THREW"), std::string::npos) << run.err;
}

TEST(MergeUntrusted, GenuineShardsMerge) {
  const MergeRun& run = genuine_merge();
  ASSERT_EQ(run.code, 0) << run.err;
  EXPECT_EQ(reading_with("holds").empty(), false);
  EXPECT_EQ(reading_with("fails").empty(), false);
  EXPECT_FALSE(run.corpus.empty());
}

// Issue 20 item 1: caps on the numbers, a wrongly typed field.
TEST(MergeUntrusted, Item1HugeShardCountsAndATypeErrorAreRefused) {
  json s = genuine_shards()[0];
  for (const json& n : {json(UINT64_MAX), json(std::uint64_t{1'000'000'000'000}), json(-1), json("2"), json(0)}) {
    json e = s;
    e["shards"] = n;
    expect_refused(merge_edited(e.dump(1)), "\"shards\" is " + n.dump());
  }
  json w = s;
  w["wall_seconds"] = "x";
  expect_refused(merge_edited(w.dump(1)), "\"wall_seconds\" is not a number");
  json c = s;
  c["cases"] = UINT64_MAX;
  expect_refused(merge_edited(c.dump(1)), "\"cases\" is");
}

// Issue 20 item 2: a made-up failure added to a holding reading, with and
// without the tally edited to match.
TEST(MergeUntrusted, Item2ForgedFailuresAreRefusedNamingTheReading) {
  const std::string holding = reading_with("holds");
  json s = genuine_shards()[0];
  const std::size_t r = reading_index(s, holding);
  json forged = s;
  forged["readings"][r]["failures"] = json::array({{{"case", 0}, {"choices", {1, 2, 3}}}});
  expect_refused(merge_edited(forged.dump(1), true), holding + ": the tally counts 0 failures");
  auto& t = forged["readings"][r]["tally"];
  t["failures"] = 1;
  expect_refused(merge_edited(forged.dump(1), true), holding + ": failure at case 0 records the choices [1,2,3]");
  // The choices case 0 really draws, for a case that holds: the re-check says it does not fail.
  dexrot::claims::PrngSource src(dexrot::claims::case_seed(1, holding, 0));
  dexrot::claims::run_case(*dexrot::claims::find_claim("L1.printed_u", holding.substr(holding.find('[') + 1,
                                                                                          holding.size() - holding.find('[') - 2)),
                           src);
  forged["readings"][r]["failures"] = json::array({{{"case", 0}, {"choices", src.drawn()}}});
  expect_refused(merge_edited(forged.dump(1), true), holding + ": failure at case 0 does not fail");
  // A reading's real failure dropped, the tally left: the tally and the list disagree.
  const std::string failing = reading_with("fails");
  json dropped = s;
  const std::size_t f = reading_index(s, failing);
  if (!dropped["readings"][f]["failures"].empty()) {
    dropped["readings"][f]["failures"] = json::array();
    expect_refused(merge_edited(dropped.dump(1)), failing + ": the tally counts");
  }
}

// Issue 20 item 4 at merge: a NUL byte ends nothing.
TEST(MergeUntrusted, ANulByteIsMalformed) {
  std::string text = genuine_shards()[0].dump(1);
  text.insert(text.size() - 1, std::string("\0garbage", 8));
  expect_refused(merge_edited(text), "NUL byte");
}

/// Every node of `doc`, as a JSON pointer.
/// Every node of `doc`, as a JSON pointer (of a failure's choices, the first
/// two: every choice is checked the same way).
void pointers(const json& doc, const json::json_pointer& at, std::vector<json::json_pointer>& out) {
  out.push_back(at);
  if (doc.is_object())
    for (const auto& [k, v] : doc.items()) pointers(v, at / k, out);
  else if (doc.is_array())
    for (std::size_t i = 0; i < doc.size() && (at.empty() || at.back() != "choices" || i < 2); ++i)
      pointers(doc[i], at / i, out);
}

// The property: shard 1 with any one node replaced by any hostile value, or
// removed. Counts how many edits merge refused and how many it accepted (an
// edit of a field merge cannot check, such as a time or a sub-case count);
// each outcome must be met.
TEST(MergeUntrusted, AnyOneEditedFieldIsRefusedOrHarmless) {
  const json& s = genuine_shards()[0];
  std::vector<json::json_pointer> nodes;
  pointers(s, json::json_pointer(), nodes);
  const std::vector<json> hostile = {nullptr, -1, 0, 1, 7, UINT64_MAX, std::uint64_t{1'000'000'000'000}, 1.5, "x", "",
                                     json::array(), json::object(), true, json::array({1, 2, 3})};
  std::size_t refused = 0, accepted = 0, edits = 0;
  const auto& genuine = genuine_merge().verdicts;
  for (const auto& at : nodes) {
    std::vector<json> edited;
    for (const auto& v : hostile) {
      json e = s;
      e[at] = v;
      if (e != s) edited.push_back(std::move(e));
    }
    if (!at.empty()) {
      json e = s;
      e.at(at.parent_pointer()).is_object() ? (void)e.at(at.parent_pointer()).erase(at.back())
                                            : e.at(at.parent_pointer()).erase(std::stoul(at.back()));
      edited.push_back(std::move(e));
    }
    for (const auto& e : edited) {
      SCOPED_TRACE(at.to_string());
      ++edits;
      // Writing the corpus shrinks: on every 8th edit (and on each accepted one below).
      const MergeRun run = merge_edited(e.dump(1), edits % 8 == 0);
      ASSERT_EQ(run.err.find("THREW"), std::string::npos) << at.to_string() << ": " << run.err;
      ASSERT_TRUE(run.code == 0 || run.code == 1 || run.code == 2) << at.to_string() << ": exit " << run.code;
      if (run.code == 2) {
        ++refused;
        EXPECT_NE(run.err.find("edited.json"), std::string::npos) << at.to_string() << ": " << run.err;
        continue;
      }
      ++accepted;
      for (const auto& [label, verdict] : run.verdicts)
        if (verdict == "fails")
          EXPECT_EQ(genuine.at(label), "fails") << at.to_string() << " := " << e.at(at).dump() << ": " << label;
      for (const auto& path : (run.corpus.empty() ? merge_edited(e.dump(1), true) : run).corpus) {
        json entry = read_json(path);
        const auto* claim = dexrot::claims::find_claim(entry.at("claim"), entry.at("reading"));
        ASSERT_NE(claim, nullptr);
        const auto r = dexrot::claims::recheck_failure(*claim, entry.at("input"));
        EXPECT_TRUE(r.fails()) << at.to_string() << ": " << path << ": " << r.problem;
      }
    }
  }
  std::cout << "[ merge    ] " << edits << " edited shards of " << nodes.size() << " nodes: " << refused
            << " refused, " << accepted << " accepted (harmless)\n";
  EXPECT_GT(refused, 0u);
  EXPECT_GT(accepted, 0u);
}

}  // namespace
