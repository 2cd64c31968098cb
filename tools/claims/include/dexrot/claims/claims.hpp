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

#include "dexrot/claims/source.hpp"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace dexrot::claims {

using json = nlohmann::json;

struct Outcome {
  bool hypothesis = false;       ///< the instance meets the claim's hypothesis
  bool holds = true;             ///< the conclusion holds (meaningful when hypothesis)
  json witness = json::object(); ///< exact values showing what was found
  /// Sub-cases reached (reported, some required). An outcome that did not
  /// meet its hypothesis may carry tags too: counted apart as "not met: <tag>"
  /// (e.g. the cases the survival sets left undecided, by family).
  std::vector<std::string> tags;
  /// Degeneracies of the instance (a contact on a vertex, a right angle,
  /// parallel or perpendicular edges, ...), for claims that assess them
  /// (`assesses_degeneracy`). A failure counts for the headline only when a
  /// non-degenerate witness exists; verify shrinks within that set too.
  std::vector<std::string> degeneracies;
};

enum class Expectation { holds, fails, to_find_out };
const char* expectation_name(Expectation e);

/// What this suite established for a reading (proofs/MODEL.md explains each):
/// `fails` means a counterexample exists and is in the corpus. claims_test,
/// the corpus replay, the fuzz harnesses (holding readings only), verify and
/// the README table all read it from the registry entry.
enum class Found { holds, fails };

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
  /// ... and this many times fewer (at least one case): its cases are costly
  /// (the slip gaits, whose values grow with their steps). The table prints
  /// the cases each reading ran.
  std::size_t case_divisor = 1;
  /// The cases a run of `cases` per reading gives this reading.
  /// A divisor never takes a reading below min(cases, 20) (small runs stay non-vacuous).
  std::size_t cases_for(std::size_t cases) const {
    return std::max<std::size_t>(std::min<std::size_t>(cases, 20), cases * case_factor / case_divisor);
  }
  /// The suite's established verdict (set beside the entry in its group file).
  Found found = Found::holds;
  /// Non-empty for the headline reading of its ID: its fairest reading (SPEC
  /// 2b: the most charitable reading consistent with the text) and why it is
  /// the fairest. Exactly one reading per ID has one (all_claims() checks);
  /// every other reading is a variant. proofs/MODEL.md section 15.
  std::string headline = {};
  /// The registry group (claims_<group>.cpp), filled in by all_claims().
  std::string group = {};

  std::string label() const { return id + " [" + reading + "]"; }
};

/// Every claim, in SPEC 2 order: the one registry. Throws std::logic_error
/// when it is inconsistent (a label twice, an ID without exactly one headline).
const std::vector<Claim>& all_claims();

/// The registry's invariants (all_claims() runs it): labels unique, exactly
/// one headline reading per ID. Throws std::logic_error naming the fault.
void check_registry(const std::vector<Claim>& all);

/// claim.found == Found::fails.
bool found_failing(const Claim& claim);
/// The labels of every reading found failing (derived from the registry).
const std::vector<std::string>& failing_labels();

/// The headline reading of each claim ID, in registry order (derived from the
/// entries' `headline`).
struct Headline {
  std::string label;  ///< "ID [reading]"
  std::string why;
};
const std::vector<Headline>& headlines();
/// The headline of a claim ID, or nullptr.
const Headline* headline_of(const std::string& id);
const Claim* find_claim(const std::string& id, const std::string& reading);

/// Runs one generated case: draws a query from `src`, checks it. An InputError
/// or PreconditionError from a generated query is a generator bug and is rethrown.
Outcome run_case(const Claim& claim, Source& src, json* query_out = nullptr);

/// A recorded failure checked again: the claim's check run on its input.
struct Recheck {
  Outcome outcome;      ///< what the check gave (empty when it threw)
  std::string problem;  ///< "" when the input shows the failure; else why it does not
  bool fails() const { return problem.empty(); }
};

/// Runs the claim's check on `input` (a corpus entry's "input", or the query
/// a shard's recorded choices generate) and says whether it shows a failure:
/// the hypothesis met and the conclusion false (and, with `nondegenerate`, no
/// degeneracy). Never throws: a check that throws is a problem. The one
/// re-check of recorded failures: corpus_replay_test and `dexrot merge`
/// (which must not believe a shard's word for a failure) both call it.
Recheck recheck_failure(const Claim& claim, const json& input, bool nondegenerate = false);

/// The query the recorded `choices` generate for `claim` (ReplaySource), and
/// recheck_failure on it. Never throws (a generator that throws is a problem).
Recheck recheck_choices(const Claim& claim, const std::vector<std::uint64_t>& choices, bool nondegenerate = false,
                        json* query_out = nullptr);

/// Aggregate over many cases of one claim.
struct Tally {
  std::size_t cases = 0, hypothesis = 0, failures = 0;
  std::size_t nondegenerate_failures = 0;  ///< failures whose instance has no degeneracy
  std::map<std::string, std::size_t> tags;
  /// "holds", "fails", or "vacuous" (no case met the hypothesis or a required tag).
  std::string verdict(const Claim& claim) const;
  void add(const Outcome& o);
  /// Adds the tally of other cases of the same claim (disjoint ones).
  void absorb(const Tally& other);
};

}  // namespace dexrot::claims
