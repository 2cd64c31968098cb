// float_diff - differential: the exact oracle against a plain double
// implementation of the same decisions (float_model.hpp: rotation sense,
// region existence, event order, concurrency).
//
// A disagreement is a finding about floating point, not a bug: it is counted
// and, when DEXROT_FLOAT_FINDINGS names a directory, written there
// (<kind>/<flavor>-<hash>.json, one oracle query each) for `float_foil` and
// people to look at; the committed evidence in corpus/counterexamples/float.*
// is written by float_foil from fixed seeds. Findings that abort: the exact
// side throws anything but an input error (io's InputError; the core's
// PreconditionError arrives as one), or the oracle's answer differs from
// the core's values (float_model.cpp: oracle_agrees).
#include "dexrot/claims/source.hpp"
#include "fdp_source.hpp"
#include "float_model.hpp"
#include "harness.hpp"

#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>

namespace {

using namespace dexrot::fuzz;

constexpr std::string_view kHarness = "float_diff";

struct Counts {
  std::size_t cases = 0, valid = 0, disagree = 0;
  ~Counts() {
    if (std::getenv("DEXROT_FLOAT_FINDINGS") || std::getenv("DEXROT_FLOAT_STATS"))
      std::cerr << "float_diff: " << cases << " cases, " << valid << " valid, " << disagree
                << " disagreements between double and exact\n";
  }
};
Counts counts;

void record(FloatKind kind, const json& query, const FloatVerdict& v) {
  const char* dir = std::getenv("DEXROT_FLOAT_FINDINGS");
  if (!dir || !*dir) return;
  std::string text = query.dump();
  char name[32];
  std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(dexrot::claims::fnv1a(text)));
  auto path = std::filesystem::path(dir) / float_claim_id(kind) / (v.flavor() + "-" + name + ".json");
  std::error_code ec;
  std::filesystem::create_directories(path.parent_path(), ec);
  std::ofstream(path) << text << '\n';
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  FdpSource src(fdp);
  FloatKind kind = all_float_kinds[src.pick(all_float_kinds.size())];
  json q;
  FloatVerdict v;
  try {
    q = float_case(kind, src);
    v = float_compare(kind, q);
  } catch (const std::exception& e) {
    fail(kHarness, float_claim_id(kind) + ": threw: " + e.what(), q, &src.drawn());
  }
  ++counts.cases;
  if (!v.valid) return 0;
  ++counts.valid;
  if (!v.oracle_agrees)
    fail(kHarness, float_claim_id(kind) + ": the oracle's answer differs from the core: " + v.oracle.dump() +
                       " vs exact " + v.exact.dump(),
         q, &src.drawn());
  if (v.disagree()) {
    ++counts.disagree;
    record(kind, q, v);
  }
  return 0;
}
