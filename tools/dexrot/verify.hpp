// verify.hpp - `dexrot verify`: every claim on N generated cases, a table, a
// report, and (optionally) the minimal counterexample of each failing claim
// written to the corpus. The cases run on -j threads and the output does not
// depend on it; `--shard K/N` runs a disjoint part of the cases and `dexrot
// merge` joins the shard reports into the report a single run gives.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

namespace dexrot::tool {

struct VerifyOptions {
  std::size_t cases = 2000;
  std::uint64_t seed = 1;
  std::string report_dir = "report";
  std::string corpus_dir;  ///< empty: do not write counterexamples
  std::string only;        ///< substring filter on claim labels
  bool progress = true;
  unsigned jobs = 0;           ///< threads; 0: std::thread::hardware_concurrency()
  std::size_t shard = 0;       ///< 1..shards with --shard K/N; 0: every case
  std::size_t shards = 1;      ///< N of --shard K/N
  bool markdown = false;       ///< --markdown: print report.md's full tables, not the compact ones
  bool operator==(const VerifyOptions&) const = default;
};

struct MergeOptions {
  std::vector<std::string> shard_files;  ///< shard reports (verify --shard K/N)
  std::string report_dir = "report";
  std::string corpus_dir;
  bool progress = true;
  unsigned jobs = 0;
  bool markdown = false;
  bool operator==(const MergeOptions&) const = default;
};

/// The most threads -j takes, and the most shards --shard K/N takes.
inline constexpr std::uint64_t max_jobs = 1024;
inline constexpr std::uint64_t max_shards = 100'000;

/// Returns the process exit code: 0 when every claim got a verdict (holding or
/// failing; failures are results), 1 when a claim was vacuous or errored, 2
/// when an output directory (--report, --write-corpus) cannot be used or
/// written (checked before any work starts). With --shard, writes only
/// <report>/shard-K-of-N.json (exit 0 unless it cannot be written: 2).
int run_verify(const VerifyOptions& opts);

/// `dexrot merge`: the report (and corpus) of the single run the shards are
/// parts of, or exit code 2 with a message when they do not fit together
/// (another seed, case count, --only, dexrot build, or a shard missing or
/// given twice). Otherwise the exit code of that run.
int run_merge(const MergeOptions& opts);

}  // namespace dexrot::tool
