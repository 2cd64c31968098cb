// claims.hpp - the claims of SPEC 2 as executable checks.
//
// A claim (one reading of one statement of the paper) is a pair:
//   generate: Source -> oracle query (JSON, SPEC 4), built so that the claim's
//             hypothesis is met often (counted, never assumed);
//   check:    oracle query -> Outcome (hypothesis met? holds? exact witness).
// Because a check starts from an oracle query, a corpus entry is replayed by
// calling the same check on its "input". Property suites, `dexrot verify`, the
// corpus regenerator and the fuzz harnesses all run these functions.
#pragma once

#include "dexrot/support/source.hpp"

#include <nlohmann/json.hpp>

#include <functional>
#include <map>
#include <string>
#include <vector>

namespace dexrot::support {

using json = nlohmann::json;

struct Outcome {
  bool hypothesis = false;       ///< the instance meets the claim's hypothesis
  bool holds = true;             ///< the conclusion holds (meaningful when hypothesis)
  json witness = json::object(); ///< exact values showing what was found
  std::vector<std::string> tags; ///< sub-cases reached (reported, some required)
  /// Degeneracies of the instance (a contact on a vertex, a right angle,
  /// parallel or perpendicular edges, ...), for claims that assess them
  /// (`assesses_degeneracy`). A failure counts for the headline only when a
  /// non-degenerate witness exists; verify shrinks within that set too.
  std::vector<std::string> degeneracies;
};

enum class Expectation { holds, fails, to_find_out };
const char* expectation_name(Expectation e);

struct Claim {
  std::string id;       ///< SPEC 2 claim ID, e.g. "L1.printed_u"
  std::string reading;  ///< short slug of the reading, e.g. "printed_R"
  std::string statement;  ///< the reading in words
  std::string op;       ///< oracle op of the queries it generates
  Expectation expected; ///< what SPEC 2 expected (the suite decides)
  std::function<json(Source&)> generate;
  std::function<Outcome(const json& query)> check;
  /// Tags that must each be met at least once for a "holds" verdict (a
  /// "sometimes" claim, or a sub-case the generator is required to reach).
  std::vector<std::string> required_tags = {};
  /// The check fills Outcome::degeneracies (else: "not assessed").
  bool assesses_degeneracy = false;
  /// verify runs this many times its case count for this reading (rare
  /// failures: the corpus must find them deterministically).
  std::size_t case_factor = 1;

  std::string label() const { return id + " [" + reading + "]"; }
};

/// Every claim, in SPEC 2 order.
const std::vector<Claim>& all_claims();

/// What the suite established for a reading (proofs/MODEL.md explains each):
/// true when it fails (a counterexample exists and is in the corpus). The one
/// list of failing readings: claims_test, the corpus replay and the fuzz
/// harnesses read it.
bool found_failing(const Claim& claim);
/// The labels of every reading found failing.
const std::vector<std::string>& failing_labels();

/// The headline reading of each claim ID: its fairest reading (SPEC 2b: the
/// most charitable reading consistent with the text), with why it is the
/// fairest. Every other reading of the ID is a variant. proofs/MODEL.md
/// section 15 explains each choice.
struct Headline {
  std::string label;  ///< "ID [reading]"
  std::string why;
};
const std::vector<Headline>& headlines();
/// The headline of a claim ID, or nullptr.
const Headline* headline_of(const std::string& id);
const Claim* find_claim(const std::string& id, const std::string& reading);

/// Runs one generated case: draws a query from `src`, checks it. An InputError
/// from a generated query is a generator bug and is rethrown.
Outcome run_case(const Claim& claim, Source& src, json* query_out = nullptr);

/// Aggregate over many cases of one claim.
struct Tally {
  std::size_t cases = 0, hypothesis = 0, failures = 0;
  std::size_t nondegenerate_failures = 0;  ///< failures whose instance has no degeneracy
  std::map<std::string, std::size_t> tags;
  /// "holds", "fails", or "vacuous" (no case met the hypothesis or a required tag).
  std::string verdict(const Claim& claim) const;
  void add(const Outcome& o);
};

}  // namespace dexrot::support
