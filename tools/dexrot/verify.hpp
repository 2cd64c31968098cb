// verify.hpp - `dexrot verify`: every claim on N generated cases, a table, a
// report, and (optionally) the minimal counterexample of each failing claim
// written to the corpus.
#pragma once

#include <cstdint>
#include <string>

namespace dexrot::tool {

struct VerifyOptions {
  std::size_t cases = 2000;
  std::uint64_t seed = 1;
  std::string report_dir = "report";
  std::string corpus_dir;  ///< empty: do not write counterexamples
  std::string only;        ///< substring filter on claim labels
  bool progress = true;
};

/// Returns the process exit code: 0 when every claim got a verdict (holding or
/// failing; failures are results), 1 when a claim was vacuous or errored, 2
/// when an output directory (--report, --write-corpus) cannot be used or
/// written (checked before any work starts).
int run_verify(const VerifyOptions& opts);

}  // namespace dexrot::tool
