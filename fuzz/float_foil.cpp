// float_foil - writes corpus/counterexamples/float.*: the evidence of why an
// exact oracle matters (float_model.hpp).
//
//   float_foil [--out DIR] [--seed S] [--cases N] [--only float.KIND] [--per-kind K] [--quiet]
//
// For each decision kind it runs N generated cases (case c of kind K uses the
// seed splitmix(splitmix(S ^ fnv1a(K)) + c), as `dexrot verify` does), compares
// the exact decision with the double one, and groups the disagreements by
// flavor (exact answer, double answer). The first case of each flavor is
// shrunk (claims::shrink_choices, deterministic) to a locally minimal case
// of the same flavor, and at most K = 3 flavors are written to
// DIR/<kind>/exact_<a>__double_<b>.json, after removing DIR/<kind>/: the
// smallest query of each distinct exact answer first (smallest first), then
// the remaining flavors by query size. Same seed and case count: the same
// files, byte for byte (tools/regen-corpus.sh, ctest corpus_regeneration_clean).
#include "float_model.hpp"

#include "dexrot/claims/shrink.hpp"

#include <algorithm>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <tuple>
#include <vector>

namespace {

using namespace dexrot::fuzz;
using dexrot::claims::Choices;

constexpr std::size_t kDefaultCases = 4000;
constexpr std::uint64_t kDefaultSeed = 1;
constexpr std::size_t kDefaultPerKind = 3;

struct Found {
  Choices choices;
  std::size_t case_index = 0;
  std::size_t count = 0;
};

/// The verdict of the case replayed from `choices` (nullopt if it threw).
std::optional<std::pair<json, FloatVerdict>> replay(FloatKind kind, const Choices& choices) {
  try {
    dexrot::claims::ReplaySource src(choices);
    json q = float_case(kind, src);
    return std::make_pair(q, float_compare(kind, q));
  } catch (const std::exception&) {
    return std::nullopt;
  }
}

int usage(const char* argv0) {
  std::cerr << "usage: " << argv0 << " [--out DIR] [--seed S] [--cases N] [--only float.KIND] [--per-kind K] [--quiet]\n";
  return 2;
}

}  // namespace

int main(int argc, char** argv) {
  std::string out_dir, only;
  std::uint64_t seed = kDefaultSeed;
  std::size_t cases = kDefaultCases;
  std::size_t per_kind = kDefaultPerKind;
  bool quiet = false;
  for (int a = 1; a < argc; ++a) {
    std::string arg = argv[a];
    auto value = [&]() -> std::string {
      if (a + 1 >= argc) std::exit(usage(argv[0]));
      return argv[++a];
    };
    if (arg == "--out") out_dir = value();
    else if (arg == "--seed") seed = std::strtoull(value().c_str(), nullptr, 10);
    else if (arg == "--cases") cases = std::strtoull(value().c_str(), nullptr, 10);
    else if (arg == "--only") only = value();
    else if (arg == "--per-kind") per_kind = std::strtoull(value().c_str(), nullptr, 10);
    else if (arg == "--quiet" || arg == "-q") quiet = true;
    else return usage(argv[0]);
  }
  std::cout << "| kind | cases | exact side valid | disagreements | flavors (count) | written |\n"
            << "|---|---:|---:|---:|---|---|\n";
  for (FloatKind kind : all_float_kinds) {
    const std::string id = float_claim_id(kind);
    if (!only.empty() && id != only) continue;
    std::map<std::string, Found> flavors;
    std::size_t valid = 0, disagree = 0;
    for (std::size_t c = 0; c < cases; ++c) {
      dexrot::claims::PrngSource src(dexrot::claims::case_seed(seed, id, c));  // as dexrot verify does
      json q = float_case(kind, src);
      FloatVerdict v = float_compare(kind, q);
      if (!v.valid) continue;
      ++valid;
      if (!v.oracle_agrees) {
        std::cerr << "float_foil: the oracle disagrees with the core on " << q.dump() << "\n";
        return 1;
      }
      if (!v.disagree()) continue;
      ++disagree;
      Found& f = flavors[v.flavor()];
      if (f.count++ == 0) {
        f.choices = src.drawn();
        f.case_index = c;
      }
    }
    // Shrink the first case of every flavor; keep the smallest per_kind flavors.
    struct Entry {
      std::size_t size;
      std::string flavor;
      Choices choices;
      std::size_t case_index;
      json query;
      FloatVerdict verdict;
    };
    std::vector<Entry> entries;
    for (const auto& [flavor, f] : flavors) {
      const std::string want = flavor;
      Choices shrunk = dexrot::claims::shrink_choices(f.choices, [&](const Choices& ch) {
        auto r = replay(kind, ch);
        return r && r->second.disagree() && r->second.flavor() == want;
      });
      auto r = replay(kind, shrunk);
      if (!r) return 1;  // cannot happen: the shrinker keeps only failing cases
      entries.push_back({r->first.dump().size(), flavor, shrunk, f.case_index, r->first, r->second});
    }
    // By size; then, for variety, the smallest entry of each exact answer
    // first, and the rest by size.
    std::sort(entries.begin(), entries.end(),
              [](const Entry& a, const Entry& b) { return std::tie(a.size, a.flavor) < std::tie(b.size, b.flavor); });
    std::vector<Entry> chosen, rest;
    std::set<json> exact_answers;
    for (auto& e : entries)
      (exact_answers.insert(e.verdict.exact.at("decision")).second ? chosen : rest).push_back(std::move(e));
    for (auto& e : rest) chosen.push_back(std::move(e));
    entries = std::move(chosen);
    if (entries.size() > per_kind) entries.resize(per_kind);
    std::string written;
    if (!out_dir.empty()) {
      namespace fs = std::filesystem;
      fs::path dir = fs::path(out_dir) / id;
      fs::remove_all(dir);
      for (const auto& e : entries) {
        json entry = {{"claim", id},
                      {"reading", "plain_double"},
                      {"statement", float_statement(kind)},
                      {"op", float_op(kind)},
                      {"input", e.query},
                      {"witness",
                       {{"exact", e.verdict.exact},
                        {"double", e.verdict.dbl},
                        {"off_by", e.verdict.off},
                        {"oracle", e.verdict.oracle}}},
                      {"found_by",
                       {{"property", "float_foil " + id},
                        {"seed", seed},
                        {"case", e.case_index},
                        {"choices", e.choices},
                        {"command", "float_foil --seed " + std::to_string(seed) + " --cases " + std::to_string(cases) +
                                        " --only " + id + " --out corpus/counterexamples"}}}};
        fs::create_directories(dir);
        std::ofstream(dir / (e.flavor + ".json")) << entry.dump(2) << '\n';
        written += (written.empty() ? "" : ", ") + e.flavor + ".json";
      }
    }
    std::string list;
    for (const auto& [flavor, f] : flavors) list += (list.empty() ? "" : ", ") + flavor + " (" + std::to_string(f.count) + ")";
    std::cout << "| " << id << " | " << cases << " | " << valid << " | " << disagree << " | " << list << " | "
              << (written.empty() ? "-" : written) << " |\n";
    if (!quiet) std::cerr << "float_foil: " << id << " done\n";
  }
  return 0;
}
