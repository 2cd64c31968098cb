// verify.cpp - `dexrot verify` and `dexrot merge` (verify.hpp).
//
// Determinism (issue 10, "verify on all cores", "past one machine"): case c of
// a reading is seeded by claims::case_seed(seed, label, c) alone, so it is the
// same case whichever thread, shard or machine runs it. What the cases give is
// joined by Part::absorb, which is commutative: tallies add, and the failures
// kept for shrinking are the first kShrinkStarts *by case index*. So -j N,
// --shard K/N + merge and a single -j 1 run give the same rows, hence the same
// table, report and corpus, byte for byte. Wall times, the one thing that
// differs, go to timing.json only.
//
// Thread safety of what the cases run (checked for issue 10): the claim
// registry, the headlines and the failing list are function-local `static
// const` (initialised once, thread-safe since C++11, never written after);
// the oracle's op registry is a function-local static behind a mutex; the
// work budget (io/budget.cpp) is pure; RootSpan's `mutable` refinement cache
// is per object and objects are per case; GMP/MPFR keep no shared mutable
// state; claims use CGAL's Simple_cartesian over mpq (no filter, no static
// cache). RapidCheck is not linked into dexrot (only into the property suites).
#include "verify.hpp"

#include "cli.hpp"
#include "draw.hpp"

#include "dexrot/io/oracle.hpp"
#include "dexrot/claims/claims.hpp"
#include "dexrot/claims/shrink.hpp"

#include <algorithm>
#include <atomic>
#include <cctype>
#include <chrono>
#include <cstdio>
#include <exception>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iomanip>
#include <iostream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <system_error>
#include <thread>
#include <fcntl.h>
#include <unistd.h>

#ifndef DEXROT_VERSION
#define DEXROT_VERSION "unknown"
#endif

namespace dexrot::tool {

using claims::Claim;
using claims::json;
using claims::Outcome;

namespace {

constexpr std::size_t kShrinkStarts = 8;  ///< failures shrunk per reading (the first ones by case index)
constexpr std::size_t kChunk = 16;        ///< cases per task on the thread pool
constexpr const char* kShardFormat = "dexrot verify shard report 1";

/// A failing case: its index and the choices it drew.
struct Found {
  std::size_t index = 0;
  claims::Choices choices;
};

/// Appends `more` to `into` and keeps the first kShrinkStarts by case index.
void keep_first(std::vector<Found>& into, std::vector<Found>&& more) {
  for (auto& f : more) into.push_back(std::move(f));
  std::sort(into.begin(), into.end(), [](const Found& a, const Found& b) { return a.index < b.index; });
  if (into.size() > kShrinkStarts) into.resize(kShrinkStarts);
}

/// What some of the cases of one reading gave (a chunk, a shard, or all).
struct Part {
  claims::Tally tally;
  std::vector<Found> failures, clean_failures;  ///< the first kShrinkStarts by case index
  std::size_t errors = 0;                       ///< cases whose generator or check threw
  std::size_t first_error_case = 0;             ///< the lowest such case (when errors > 0)
  std::string first_error;
  double seconds = 0;  ///< work time (summed over threads; timing.json only)

  /// Joins another part of the same reading (disjoint cases): commutative.
  void absorb(Part&& o) {
    tally.absorb(o.tally);
    keep_first(failures, std::move(o.failures));
    keep_first(clean_failures, std::move(o.clean_failures));
    if (o.errors && (!errors || o.first_error_case < first_error_case)) {
      first_error_case = o.first_error_case;
      first_error = std::move(o.first_error);
    }
    errors += o.errors;
    seconds += o.seconds;
  }
};

/// Runs cases begin, begin + stride, ... (< end) of `claim`. A case that
/// throws is counted as an error and the others still run, so the result does
/// not depend on which cases ran together.
Part run_cases(const Claim& claim, std::uint64_t seed, std::size_t begin, std::size_t end, std::size_t stride) {
  Part p;
  const auto start = std::chrono::steady_clock::now();
  const std::string label = claim.label();
  for (std::size_t c = begin; c < end; c += stride) {
    claims::PrngSource src(claims::case_seed(seed, label, c));
    try {
      Outcome o = claims::run_case(claim, src);
      p.tally.add(o);
      if (o.hypothesis && !o.holds) {
        if (p.failures.size() < kShrinkStarts) p.failures.push_back({c, src.drawn()});
        if (o.degeneracies.empty() && p.clean_failures.size() < kShrinkStarts)
          p.clean_failures.push_back({c, src.drawn()});
      }
    } catch (const std::exception& e) {
      if (p.errors++ == 0) {
        p.first_error_case = c;
        p.first_error = e.what();
      }
    }
  }
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return p;
}

/// Runs task(0), task(1), ... on `jobs` threads, taken in order as threads
/// free up. An exception escaping a task stops the rest and is rethrown.
void parallel_for(std::size_t n, unsigned jobs, const std::function<void(std::size_t)>& task) {
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  std::mutex failure_mutex;
  auto work = [&] {
    for (std::size_t i; (i = next.fetch_add(1)) < n;) {
      try {
        task(i);
      } catch (...) {
        std::lock_guard lock(failure_mutex);
        if (!failure) failure = std::current_exception();
        next.store(n);
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(jobs, n);
  if (threads <= 1) {
    work();
  } else {
    std::vector<std::thread> pool;
    for (std::size_t t = 0; t < threads; ++t) pool.emplace_back(work);
    for (auto& t : pool) t.join();
  }
  if (failure) std::rethrow_exception(failure);
}

unsigned resolve_jobs(unsigned jobs) {
  if (jobs) return jobs;
  const unsigned hw = std::thread::hardware_concurrency();
  return hw ? hw : 1;
}

/// stderr for N threads: whole lines under one lock; on a terminal, one
/// status line that updates in place under the finished lines.
class Progress {
 public:
  explicit Progress(bool enabled) : enabled_(enabled), tty_(isatty(fileno(stderr)) != 0) {}
  ~Progress() { clear(); }
  void line(const std::string& text) {
    if (!enabled_) return;
    std::lock_guard lock(mutex_);
    std::cerr << (tty_ && !status_.empty() ? "\r\033[K" : "") << text << "\n";
    if (tty_ && !status_.empty()) std::cerr << status_;
    std::cerr << std::flush;
  }
  void status(const std::string& text) {
    if (!enabled_ || !tty_) return;
    std::lock_guard lock(mutex_);
    status_ = text;
    std::cerr << "\r\033[K" << status_ << std::flush;
  }
  void clear() {
    if (!enabled_ || !tty_) return;
    std::lock_guard lock(mutex_);
    if (!status_.empty()) std::cerr << "\r\033[K" << std::flush;
    status_.clear();
  }

 private:
  bool enabled_, tty_;
  std::mutex mutex_;
  std::string status_;
};

struct Row {
  const Claim* claim = nullptr;
  Part part;
  std::string verdict;
  std::string counterexample;  ///< corpus path, when written
  std::string nondegenerate;   ///< corpus path of the minimal non-degenerate witness, when written
  std::string error;
};

/// True iff the case replayed from `choices` meets the hypothesis and fails
/// (and, with `nondegenerate`, has no degeneracy).
bool fails_on(const Claim& claim, const claims::Choices& choices, bool nondegenerate = false) {
  claims::ReplaySource src(choices);
  try {
    Outcome o = claims::run_case(claim, src);
    return o.hypothesis && !o.holds && (!nondegenerate || o.degeneracies.empty());
  } catch (const std::exception&) {
    return false;
  }
}

/// The size of a case: the length of its oracle query, then its choices.
std::pair<std::size_t, claims::Choices> case_size(const Claim& claim, const claims::Choices& choices) {
  claims::ReplaySource src(choices);
  return {claim.generate(src).dump().size(), choices};
}

/// Shrinks each recorded failure and keeps the smallest (deterministic).
std::pair<claims::Choices, std::size_t> smallest_counterexample(const Claim& claim, const std::vector<Found>& failures,
                                                                 bool nondegenerate) {
  std::optional<std::pair<claims::Choices, std::size_t>> best;
  for (const auto& [index, choices] : failures) {
    claims::Choices shrunk = claims::shrink_choices(
        choices, [&](const claims::Choices& ch) { return fails_on(claim, ch, nondegenerate); });
    if (!best || case_size(claim, shrunk) < case_size(claim, best->first)) best = {shrunk, index};
  }
  return *best;
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  return out;
}

json corpus_entry(const Claim& claim, const claims::Choices& choices, std::uint64_t seed, std::size_t cases,
                  std::size_t case_index, Outcome* outcome = nullptr) {
  claims::ReplaySource src(choices);
  json query;
  Outcome o = claims::run_case(claim, src, &query);
  if (outcome) *outcome = o;
  json entry;
  entry["claim"] = claim.id;
  entry["reading"] = claim.reading;
  if (claim.assesses_degeneracy) entry["witness_kind"] = o.degeneracies.empty() ? "nondegenerate" : "degenerate";
  entry["statement"] = claim.statement;
  entry["op"] = claim.op;
  entry["input"] = query;
  entry["witness"] = o.witness;
  entry["found_by"] = {{"property", claim.label()},
                       {"seed", seed},
                       {"case", case_index},
                       {"choices", choices},
                       {"command", "dexrot verify --seed " + std::to_string(seed) + " --cases " + std::to_string(cases) +
                                       " --only '" + claim.label() + "'"}};
  return entry;
}

/// Writes `text` to `path`, creating its directory; false after a message on stderr.
bool write_file(const std::filesystem::path& path, const std::string& text, const char* who = "dexrot verify") {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (!ec) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (out) return true;
  }
  std::cerr << who << ": cannot write " << path.string() << (ec ? ": " + ec.message() : std::string()) << "\n";
  return false;
}

/// "" when `dir` is (now) a directory dexrot can create files in; else why not.
std::string unusable_directory(const std::string& dir) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) return "cannot create the directory: " + ec.message();
  if (!std::filesystem::is_directory(dir, ec)) return ec ? ec.message() : "it is not a directory";
  // Create (and remove) a file: the only sure test (permissions, read-only or special file systems).
  const std::filesystem::path probe = std::filesystem::path(dir) / (".dexrot-verify-probe-" + std::to_string(::getpid()));
  int fd = ::open(probe.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0600);
  if (fd < 0) return "cannot create files in it: " + std::generic_category().message(errno);
  ::close(fd);
  std::filesystem::remove(probe, ec);
  return "";
}

std::string fixed(double v, int digits) {
  std::ostringstream os;
  os << std::fixed << std::setprecision(digits) << v;
  return os.str();
}

/// The table's verdict on degeneracy for a row.
std::string nondegenerate_text(const Claim& claim, const claims::Tally& t) {
  if (!claim.assesses_degeneracy) return t.failures ? "not assessed" : "-";
  if (!t.failures) return "-";
  if (!t.nondegenerate_failures) return "none: fails only in degenerate cases";
  return std::to_string(t.nondegenerate_failures);
}

/// The readings --only selects, in SPEC 2 order.
std::vector<const Claim*> select_claims(const std::string& only) {
  std::vector<const Claim*> selected;
  for (const auto& c : claims::all_claims())
    if (only.empty() || c.label().find(only) != std::string::npos) selected.push_back(&c);
  return selected;
}

/// A hash of what the cases of `selected` depend on besides the seed: each
/// reading's definition and the query its generator draws for case 0. Shards
/// and the merge must agree on it (the merge shrinks with its own claims).
std::string claims_fingerprint(const std::vector<const Claim*>& selected, std::uint64_t seed) {
  std::string text;
  for (const Claim* c : selected) {
    text += c->label() + '\n' + c->statement + '\n' + c->op + '\n' + claims::expectation_name(c->expected) + '\n' +
            std::to_string(c->case_factor) + "/" + std::to_string(c->case_divisor) +
            (c->assesses_degeneracy ? " degeneracy\n" : "\n");
    for (const auto& t : c->required_tags) text += "requires " + t + '\n';
    claims::PrngSource src(claims::case_seed(seed, c->label(), 0));
    try {
      text += c->generate(src).dump() + '\n';
    } catch (const std::exception& e) {
      text += std::string("throws ") + e.what() + '\n';
    }
  }
  std::ostringstream hex;
  hex << std::hex << std::setw(16) << std::setfill('0') << claims::fnv1a(text);
  return hex.str();
}

/// Clears the corpus files of `selected` (regeneration rewrites them from scratch); false after a message.
bool clear_corpus(const std::string& corpus_dir, const std::vector<const Claim*>& selected, const char* who) {
  for (const Claim* c : selected)
    for (const char* suffix : {".json", ".nondegenerate.json"}) {
      auto path = std::filesystem::path(corpus_dir) / c->id / (slug(c->reading) + suffix);
      std::error_code ec;
      std::filesystem::remove(path, ec);
      if (ec) {
        std::cerr << who << ": cannot remove " << path.string() << ": " << ec.message() << "\n";
        return false;
      }
    }
  return true;
}

/// Checks the output directories before any work; false after a message.
bool usable_dirs(const std::string& report_dir, const std::string& corpus_dir, const char* who) {
  auto usable = [who](const char* option, const std::string& dir) {
    std::string why = dir.empty() ? std::string() : unusable_directory(dir);
    if (!why.empty()) std::cerr << who << ": cannot use " << option << " '" << dir << "': " << why << "\n";
    return why.empty();
  };
  return usable("--report", report_dir) && usable("--write-corpus", corpus_dir);
}

std::string reading_line(std::size_t n, std::size_t total, const Claim& claim, const std::string& verdict,
                         const Part& p) {
  return "[" + std::to_string(n + 1) + "/" + std::to_string(total) + "] " + claim.label() + ": " + verdict + " (" +
         std::to_string(p.tally.hypothesis) + "/" + std::to_string(p.tally.cases) + " met the hypothesis, " +
         fixed(p.seconds, 1) + " s)";
}

std::string row_verdict(const Claim& claim, const Part& p) { return p.errors ? "error" : p.tally.verdict(claim); }

std::string row_error(const Part& p) {
  if (!p.errors) return "";
  return "case " + std::to_string(p.first_error_case) + ": " + p.first_error +
         (p.errors > 1 ? " (and " + std::to_string(p.errors - 1) + " more cases)" : "");
}

/// One row per reading from its joined part (a run and a merge both end here).
std::vector<Row> make_rows(const std::vector<const Claim*>& selected, std::vector<Part> parts) {
  std::vector<Row> rows(selected.size());
  for (std::size_t r = 0; r < selected.size(); ++r) {
    rows[r].claim = selected[r];
    rows[r].part = std::move(parts[r]);
    rows[r].verdict = row_verdict(*selected[r], rows[r].part);
    rows[r].error = row_error(rows[r].part);
  }
  return rows;
}

struct Finish {
  std::uint64_t seed = 0;
  std::size_t cases = 0;
  std::string report_dir, corpus_dir;
  unsigned jobs = 1;
  bool progress = true;
  bool markdown = false;  ///< print the full markdown tables instead of the compact ones
  const char* who = "dexrot verify";
  json timing;  ///< what timing.json says besides the readings
};

/// Where a failing reading's counterexample is, for the table: the file this
/// run wrote, else the committed corpus entry (corpus/counterexamples, from
/// the current directory, as tools/verify.sh runs), else how to write one.
std::string counterexample_text(const Row& r) {
  if (!r.counterexample.empty())
    return r.counterexample + (r.nondegenerate.empty() ? "" : "; non-degenerate: " + r.nondegenerate);
  if (!r.part.tally.failures) return "-";
  const auto committed = std::filesystem::path("corpus/counterexamples") / r.claim->id / (slug(r.claim->reading) + ".json");
  std::error_code ec;
  if (std::filesystem::is_regular_file(committed, ec))
    return "committed: " + committed.string() + " (seed 1, 2000 cases; `--write-corpus DIR` writes this run's)";
  return "not written (`--write-corpus DIR` writes it)";
}

/// `text` padded with spaces to `width` characters (ASCII).
std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text + ' ' : text + std::string(width - text.size(), ' ');
}

/// The terminal's tables (rows of at most about 100 characters): each claim's
/// headline verdict, then every reading with its counts; the full tables
/// (why, variants, sub-cases, counterexamples) are report.md's.
std::string compact_tables(const std::vector<Row>& rows, const json& headline, const Finish& f) {
  std::ostringstream os;
  os << "dexrot verify: seed " << f.seed << ", " << f.cases << " cases per reading\n"
     << (f.report_dir.empty() ? std::string("no report (--report '')")
                              : "the full tables: " + (std::filesystem::path(f.report_dir) / "report.md").string() +
                                    " (why each reading, variants, sub-cases, counterexamples)")
     << "\n";
  if (!headline.empty()) {
    std::size_t w = 0;
    for (const auto& h : headline) w = std::max(w, h.at("claim").get<std::string>().size());
    os << "\nHeadline verdicts (the fairest reading of each claim):\n\n";
    for (const auto& h : headline)
      os << "  " << padded(h.at("claim").get<std::string>(), w + 1) << padded(h.at("reading").get<std::string>(), 22)
         << h.at("verdict").get<std::string>() << "\n";
  }
  std::size_t w = 0;
  for (const auto& r : rows) w = std::max(w, r.claim->label().size());
  os << "\nEvery reading: its verdict, the cases that met its hypothesis / the cases, the failing cases\n"
     << "and (where degeneracy is assessed) the non-degenerate ones:\n\n";
  for (const auto& r : rows) {
    const claims::Tally& t = r.part.tally;
    std::string counts = std::to_string(t.hypothesis) + "/" + std::to_string(t.cases);
    std::string line = "  " + padded(r.claim->label(), w + 1) + padded(r.verdict, 8) + padded(counts, 12);
    if (t.failures) {
      line += padded(std::to_string(t.failures), 7);
      if (r.claim->assesses_degeneracy) line += std::to_string(t.nondegenerate_failures);
    }
    if (!r.error.empty()) line += "  " + r.error.substr(0, 60);
    os << line.substr(0, line.find_last_not_of(' ') + 1) << "\n";
  }
  bool any_failing = false;
  for (const auto& r : rows) any_failing = any_failing || r.part.tally.failures;
  if (any_failing) {
    os << "\nCounterexamples: " << (f.corpus_dir.empty() ? std::string("corpus/counterexamples") : f.corpus_dir)
       << "/<claim>/<reading>.json" << (f.corpus_dir.empty() ? " (committed)\n--write-corpus DIR writes this run's" : "")
       << "\n";
    if (!f.report_dir.empty())
      os << "(each one's file: " << (std::filesystem::path(f.report_dir) / "report.md").string() << ")\n";
  }
  return os.str();
}

/// The five readings that took longest (work seconds, summed over threads), for stderr.
std::string slowest_readings(const std::vector<Row>& rows) {
  std::vector<const Row*> order;
  for (const auto& r : rows) order.push_back(&r);
  std::stable_sort(order.begin(), order.end(), [](const Row* a, const Row* b) { return a->part.seconds > b->part.seconds; });
  double total = 0;
  for (const auto& r : rows) total += r.part.seconds;
  std::string out = "slowest readings (work seconds over every thread; all " + std::to_string(rows.size()) +
                    " readings: " + fixed(total, 1) + " s):";
  for (std::size_t n = 0; n < std::min<std::size_t>(5, order.size()); ++n)
    out += (n ? ", " : " ") + order[n]->claim->label() + " " + fixed(order[n]->part.seconds, 1) + " s";
  return out + "\n";
}

/// From the rows (every case tallied): shrink and write the corpus, print the
/// table, write report.md, report.json and timing.json. Returns the exit code.
int finish(std::vector<Row>& rows, const Finish& f) {
  const auto start = std::chrono::steady_clock::now();
  bool write_failed = false;
  // Shrinking, one reading per task; the files are written below in reading order.
  struct Shrunk {
    std::optional<json> entry, clean_entry;
  };
  std::vector<Shrunk> shrunk(rows.size());
  if (!f.corpus_dir.empty()) {
    std::vector<std::size_t> todo;
    for (std::size_t i = 0; i < rows.size(); ++i)
      if (!rows[i].part.failures.empty()) todo.push_back(i);
    Progress progress(f.progress);
    std::mutex m;
    std::size_t done = 0;
    progress.status("shrinking 0/" + std::to_string(todo.size()) + " failing readings");
    parallel_for(todo.size(), f.jobs, [&](std::size_t t) {
      const Row& row = rows[todo[t]];
      const Claim& claim = *row.claim;
      Shrunk s;
      auto [minimal, index] = smallest_counterexample(claim, row.part.failures, false);
      Outcome written;
      s.entry = corpus_entry(claim, minimal, f.seed, f.cases, index, &written);
      // The minimal witness is degenerate: keep the minimal non-degenerate one beside it.
      if (claim.assesses_degeneracy && !written.degeneracies.empty() && !row.part.clean_failures.empty()) {
        auto [clean, clean_index] = smallest_counterexample(claim, row.part.clean_failures, true);
        s.clean_entry = corpus_entry(claim, clean, f.seed, f.cases, clean_index);
      }
      shrunk[todo[t]] = std::move(s);
      std::lock_guard lock(m);
      progress.status("shrinking " + std::to_string(++done) + "/" + std::to_string(todo.size()) + " failing readings");
    });
  }
  for (std::size_t i = 0; i < rows.size(); ++i) {
    Row& row = rows[i];
    if (shrunk[i].entry) {
      auto path = std::filesystem::path(f.corpus_dir) / row.claim->id / (slug(row.claim->reading) + ".json");
      if (write_file(path, shrunk[i].entry->dump(2) + '\n', f.who)) row.counterexample = path.string();
      else write_failed = true;
    }
    if (shrunk[i].clean_entry) {
      auto path =
          std::filesystem::path(f.corpus_dir) / row.claim->id / (slug(row.claim->reading) + ".nondegenerate.json");
      if (write_file(path, shrunk[i].clean_entry->dump(2) + '\n', f.who)) row.nondegenerate = path.string();
      else write_failed = true;
    }
  }

  // The headline table: one row per claim ID, its fairest reading first.
  std::ostringstream head;
  head << "| claim | fairest reading | verdict | why this reading | variants |\n|---|---|---|---|---|\n";
  json headline_json = json::array();
  for (const auto& h : claims::headlines()) {
    const Row* main = nullptr;
    for (const auto& r : rows)
      if (r.claim->label() == h.label) main = &r;
    if (!main) continue;
    std::string verdict = main->verdict;
    if (main->verdict == "fails")
      verdict = !main->claim->assesses_degeneracy             ? "fails (degeneracy not assessed)"
                : main->part.tally.nondegenerate_failures > 0 ? "fails (non-degenerate witness)"
                                                              : "fails only in degenerate cases";
    std::string variants;
    for (const auto& r : rows)
      if (r.claim->id == main->claim->id && &r != main)
        variants += (variants.empty() ? "" : "; ") + r.claim->reading + ": " + r.verdict;
    head << "| " << main->claim->id << " | " << main->claim->reading << " | **" << verdict << "** | " << h.why << " | "
         << (variants.empty() ? "-" : variants) << " |\n";
    headline_json.push_back({{"claim", main->claim->id}, {"reading", main->claim->reading}, {"verdict", verdict},
                             {"why", h.why}, {"variants", variants}});
  }

  // The table.
  std::ostringstream md;
  md << "| claim | reading | expected | cases | hypothesis met | result | non-degenerate failures | sub-cases | "
        "counterexample |\n"
     << "|---|---|---|---:|---:|---|---|---|---|\n";
  json report = {{"seed", f.seed}, {"cases", f.cases}, {"claims", json::array()}};
  json timing_readings = json::array();
  int exit_code = 0;
  for (const auto& r : rows) {
    const claims::Tally& t = r.part.tally;
    std::string tags;
    for (const auto& [tag, count] : t.tags) tags += (tags.empty() ? "" : ", ") + tag + ": " + std::to_string(count);
    md << "| " << r.claim->id << " | " << r.claim->reading << " | " << claims::expectation_name(r.claim->expected)
       << " | " << t.cases << " | " << t.hypothesis << " | **" << r.verdict << "**"
       << (t.failures ? " (" + std::to_string(t.failures) + " failing)" : "") << " | "
       << nondegenerate_text(*r.claim, t) << " | " << tags << " | " << counterexample_text(r) << " |\n";
    report["claims"].push_back(
        {{"claim", r.claim->id},
         {"reading", r.claim->reading},
         {"statement", r.claim->statement},
         {"expected", claims::expectation_name(r.claim->expected)},
         {"cases", t.cases},
         {"hypothesis_met", t.hypothesis},
         {"failures", t.failures},
         {"nondegenerate_failures", r.claim->assesses_degeneracy ? json(t.nondegenerate_failures) : json(nullptr)},
         {"nondegenerate_counterexample", r.nondegenerate},
         {"result", r.verdict},
         {"subcases", t.tags},
         {"counterexample", r.counterexample},
         {"error", r.error}});
    timing_readings.push_back({{"reading", r.claim->label()}, {"seconds", r.part.seconds}});
    if (r.verdict == "vacuous" || r.verdict == "error") exit_code = 1;
  }
  if (f.markdown) {
    if (!headline_json.empty())
      std::cout << "Headline verdicts (the fairest reading of each claim):\n\n" << head.str() << "\nEvery reading:\n\n";
    std::cout << md.str() << std::flush;
  } else {
    std::cout << compact_tables(rows, headline_json, f) << std::flush;
  }
  report["headline"] = headline_json;
  if (!f.report_dir.empty()) {
    // A picture of every counterexample written (dexrot draw).
    std::ostringstream figures;
    for (auto& r : rows) {
      if (r.counterexample.empty()) continue;
      std::ifstream in(r.counterexample);
      auto rel = std::filesystem::path("figures") / r.claim->id / (slug(r.claim->reading) + ".svg");
      try {
        std::string svg = draw_svg(json::parse(in));
        if (write_file(std::filesystem::path(f.report_dir) / rel, svg, f.who))
          figures << "- " << r.claim->label() << ": [" << rel.string() << "](" << rel.string() << ")\n";
        else
          write_failed = true;
      } catch (const std::exception& e) {
        figures << "- " << r.claim->label() << ": no figure (" << e.what() << ")\n";
      }
    }
    if (!figures.str().empty()) md << "\n## Counterexamples, drawn\n\n" << figures.str();
    std::ostringstream report_md;
    report_md << "# dexrot verify\n\nseed " << f.seed << ", " << f.cases << " cases per claim\n\n"
              << "## Headline verdicts (the fairest reading of each claim)\n\n" << head.str() << "\n## Every reading\n\n"
              << md.str();
    // Wall times vary from run to run: they stay out of report.md and report.json (deterministic).
    json timing = f.timing;
    timing["finish_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    timing["readings"] = timing_readings;
    const std::filesystem::path dir(f.report_dir);
    const bool md_ok = write_file(dir / "report.md", report_md.str(), f.who);
    const bool json_ok = write_file(dir / "report.json", report.dump(2) + '\n', f.who);
    const bool timing_ok = write_file(dir / "timing.json", timing.dump(2) + '\n', f.who);
    if (md_ok && json_ok && timing_ok) {
      const std::string d = dir.string();
      std::cerr << "report written to " << d << "/report.md and " << d << "/report.json (times: " << d
                << "/timing.json)\n";
    }
    else
      write_failed = true;
  }
  if (f.progress) std::cerr << slowest_readings(rows);
  if (write_failed) {
    std::cerr << f.who << ": some files could not be written (see above)\n";
    return 2;
  }
  return exit_code;
}

json tally_json(const claims::Tally& t) {
  return {{"cases", t.cases},
          {"hypothesis", t.hypothesis},
          {"failures", t.failures},
          {"nondegenerate_failures", t.nondegenerate_failures},
          {"tags", t.tags}};
}

json found_json(const std::vector<Found>& found) {
  json out = json::array();
  for (const auto& f : found) out.push_back({{"case", f.index}, {"choices", f.choices}});
  return out;
}

/// found_json read back; throws json::exception or std::runtime_error when malformed.
std::vector<Found> found_of(const json& j) {
  if (!j.is_array()) throw std::runtime_error("not an array");
  if (j.size() > kShrinkStarts) throw std::runtime_error("more than " + std::to_string(kShrinkStarts) + " failures");
  std::vector<Found> out;
  for (const auto& f : j) {
    if (!f.is_object() || !f.contains("case") || !f.at("case").is_number_unsigned() || !f.contains("choices") ||
        !f.at("choices").is_array())
      throw std::runtime_error("a failure is not {\"case\": N, \"choices\": [...]}");
    Found found{f.at("case").get<std::size_t>(), {}};
    for (const auto& c : f.at("choices")) {
      if (!c.is_number_unsigned()) throw std::runtime_error("a choice is not an unsigned integer: " + c.dump().substr(0, 40));
      found.choices.push_back(c.get<std::uint64_t>());
    }
    out.push_back(std::move(found));
  }
  return out;
}

/// A shard report read back (the fields of verify --shard).
struct Shard {
  std::string file;
  json doc;
  std::size_t k = 0, n = 0;
};

std::string shard_name(const Shard& s) { return std::to_string(s.k) + "/" + std::to_string(s.n); }

/// The unsigned integer `obj[key]` in lo..hi; throws std::runtime_error naming the field.
std::uint64_t bounded_count(const json& obj, const char* key, std::uint64_t lo, std::uint64_t hi) {
  if (!obj.is_object() || !obj.contains(key)) throw std::runtime_error(std::string("no \"") + key + "\"");
  const json& v = obj.at(key);
  if (!v.is_number_unsigned() || v.get<std::uint64_t>() < lo || v.get<std::uint64_t>() > hi)
    throw std::runtime_error(std::string("\"") + key + "\" is " + v.dump().substr(0, 40) + ", not an integer in " +
                             std::to_string(lo) + ".." + std::to_string(hi));
  return v.get<std::uint64_t>();
}

/// One failure of a shard, checked as the corpus replay checks an entry: its
/// case must be one of the shard's, its choices the ones that case draws, and
/// the claim's check on the query they generate must fail (without
/// degeneracy, for a clean failure). Throws std::runtime_error saying why not.
void recheck_found(const Claim& claim, const Found& f, const Shard& s, std::uint64_t seed, std::size_t all,
                   bool clean) {
  const std::string what = std::string(clean ? "clean failure" : "failure") + " at case " + std::to_string(f.index);
  if (f.index >= all || f.index % s.n != s.k - 1)
    throw std::runtime_error(claim.label() + ": " + what + " is not a case of shard " + shard_name(s));
  claims::PrngSource src(claims::case_seed(seed, claim.label(), f.index));
  try {
    claims::run_case(claim, src);
  } catch (const std::exception&) {  // the case errs: its choices are what it drew before
  }
  if (src.drawn() != f.choices)
    throw std::runtime_error(claim.label() + ": " + what + " records the choices " +
                             json(f.choices).dump().substr(0, 80) + ", not the ones case " + std::to_string(f.index) +
                             " draws");
  const claims::Recheck r = claims::recheck_choices(claim, f.choices, clean);
  if (!r.fails()) throw std::runtime_error(claim.label() + ": " + what + " does not fail: " + r.problem);
}

/// What a shard says of one reading, read field by field and checked: the
/// tally adds up, it covers exactly the shard's share of the cases, and each
/// recorded failure fails when re-checked. Throws std::runtime_error.
Part checked_part(const Claim& claim, const json& j, const Shard& s, std::uint64_t seed, std::size_t cases) {
  const std::string who = claim.label() + ": ";
  auto count = [&](const json& obj, const char* key) {
    try {
      return static_cast<std::size_t>(bounded_count(obj, key, 0, SIZE_MAX));
    } catch (const std::exception& e) {
      throw std::runtime_error(who + e.what());
    }
  };
  Part p;
  if (!j.contains("tally") || !j.at("tally").is_object()) throw std::runtime_error(who + "no \"tally\" object");
  const json& t = j.at("tally");
  p.tally.cases = count(t, "cases");
  p.tally.hypothesis = count(t, "hypothesis");
  p.tally.failures = count(t, "failures");
  p.tally.nondegenerate_failures = count(t, "nondegenerate_failures");
  if (!t.contains("tags") || !t.at("tags").is_object()) throw std::runtime_error(who + "the tally has no \"tags\" object");
  for (const auto& [tag, n] : t.at("tags").items()) p.tally.tags[tag] = count(t.at("tags"), tag.c_str());
  p.errors = count(j, "errors");
  if (p.errors) {
    const json* fe = j.contains("first_error") ? &j.at("first_error") : nullptr;
    if (!fe || !fe->is_object() || !fe->contains("message") || !fe->at("message").is_string())
      throw std::runtime_error(who + "errors without a \"first_error\" {\"case\", \"message\"}");
    p.first_error_case = count(*fe, "case");
    p.first_error = fe->at("message").get<std::string>();
  }
  for (auto [key, list] : {std::pair{"failures", &p.failures}, std::pair{"clean_failures", &p.clean_failures}}) {
    if (!j.contains(key) || !j.at(key).is_array()) throw std::runtime_error(who + "no \"" + key + "\" array");
    try {
      *list = found_of(j.at(key));
    } catch (const std::exception& e) {
      throw std::runtime_error(who + "\"" + key + "\": " + e.what());
    }
  }
  if (!j.contains("seconds") || !j.at("seconds").is_number()) throw std::runtime_error(who + "\"seconds\" is not a number");
  p.seconds = j.at("seconds").get<double>();
  // The tally adds up (Tally::add: a failure meets the hypothesis, a tag is counted only then).
  const claims::Tally& y = p.tally;
  if (y.hypothesis > y.cases || y.failures > y.hypothesis || y.nondegenerate_failures > y.failures)
    throw std::runtime_error(who + "the tally does not add up (cases " + std::to_string(y.cases) + ", hypothesis " +
                             std::to_string(y.hypothesis) + ", failures " + std::to_string(y.failures) +
                             ", non-degenerate failures " + std::to_string(y.nondegenerate_failures) + ")");
  for (const auto& [tag, n] : y.tags)
    if (tag.rfind("not met: ", 0) == 0 ? n > y.cases - y.hypothesis : n > y.hypothesis)
      throw std::runtime_error(who + "the tally counts sub-case " + tag + " " + std::to_string(n) +
                               " times, more than the cases meeting the hypothesis");
  // This shard's share of the reading's cases: every index with index % N == K - 1.
  const std::size_t all = claim.cases_for(cases);
  const std::size_t share = all > s.k - 1 ? (all - (s.k - 1) + s.n - 1) / s.n : 0;
  if (y.cases > share || p.errors > share - y.cases || y.cases + p.errors != share)
    throw std::runtime_error(who + std::to_string(y.cases) + " cases and " + std::to_string(p.errors) +
                             " errors, its share is " + std::to_string(share) + " cases");
  if (p.errors && (p.first_error_case >= all || p.first_error_case % s.n != s.k - 1))
    throw std::runtime_error(who + "its first error is at case " + std::to_string(p.first_error_case) +
                             ", not a case of shard " + shard_name(s));
  // The recorded failures are the first kShrinkStarts of the tally's, in case order.
  if (p.failures.size() != std::min(y.failures, kShrinkStarts) ||
      p.clean_failures.size() != std::min(y.nondegenerate_failures, kShrinkStarts))
    throw std::runtime_error(who + "the tally counts " + std::to_string(y.failures) + " failures (" +
                             std::to_string(y.nondegenerate_failures) + " non-degenerate) but the shard records " +
                             std::to_string(p.failures.size()) + " (" + std::to_string(p.clean_failures.size()) +
                             " clean); it must record the first " + std::to_string(kShrinkStarts) + " of each");
  for (auto [list, clean] : {std::pair{&p.failures, false}, std::pair{&p.clean_failures, true}}) {
    for (std::size_t i = 0; i < list->size(); ++i) {
      if (i > 0 && (*list)[i].index <= (*list)[i - 1].index)
        throw std::runtime_error(who + "its failures are not in increasing case order");
      recheck_found(claim, (*list)[i], s, seed, all, clean);
    }
  }
  return p;
}

}  // namespace

int run_verify(const VerifyOptions& opts) {
  const char* who = "dexrot verify";
  const std::vector<const Claim*> selected = select_claims(opts.only);
  if (selected.empty()) {
    std::cerr << who << ": no claim matches --only '" << opts.only << "'\n";
    return 2;
  }
  const bool sharded = opts.shard != 0;
  if (sharded && (opts.shards == 0 || opts.shard > opts.shards)) {
    std::cerr << who << ": --shard K/N needs 1 <= K <= N\n";
    return 2;
  }
  if (sharded && opts.report_dir.empty()) {
    std::cerr << who << ": --shard K/N writes its shard report to --report DIR; give a directory\n";
    return 2;
  }
  if (sharded && !opts.corpus_dir.empty()) {
    std::cerr << who << ": --write-corpus does not go with --shard: the counterexamples are shrunk when the shards "
                        "are joined (dexrot merge ... --write-corpus DIR)\n";
    return 2;
  }
  // The output directories are checked before the work: the work can take hours.
  if (!usable_dirs(opts.report_dir, opts.corpus_dir, who)) return 2;
  if (!opts.corpus_dir.empty() && !clear_corpus(opts.corpus_dir, selected, who)) return 2;

  const unsigned jobs = resolve_jobs(opts.jobs);
  const std::size_t first = sharded ? opts.shard - 1 : 0, stride = sharded ? opts.shards : 1;
  // Tasks: chunks of kChunk of this shard's cases, readings in order.
  struct Task {
    std::size_t reading, begin, end;
  };
  std::vector<Task> tasks;
  std::vector<std::size_t> remaining(selected.size(), 0);
  std::size_t total_cases = 0;
  for (std::size_t r = 0; r < selected.size(); ++r) {
    const std::size_t cases = selected[r]->cases_for(opts.cases);
    for (std::size_t b = first; b < cases; b += kChunk * stride) {
      const std::size_t e = std::min(cases, b + kChunk * stride);
      tasks.push_back({r, b, e});
      ++remaining[r];
      total_cases += (e - b + stride - 1) / stride;
    }
  }
  std::vector<Part> parts(selected.size());
  const auto start = std::chrono::steady_clock::now();
  {
    Progress progress(opts.progress);
    std::mutex m;
    std::size_t cases_done = 0, readings_done = 0;
    for (std::size_t r = 0; r < selected.size(); ++r)
      if (!remaining[r]) ++readings_done;
    parallel_for(tasks.size(), jobs, [&](std::size_t i) {
      const Task& task = tasks[i];
      const Claim& claim = *selected[task.reading];
      Part p = run_cases(claim, opts.seed, task.begin, task.end, stride);
      std::lock_guard lock(m);
      cases_done += p.tally.cases + p.errors;
      parts[task.reading].absorb(std::move(p));
      const bool reading_done = --remaining[task.reading] == 0;
      if (reading_done) ++readings_done;
      // Printed under the lock: the status line only moves forward.
      if (reading_done)
        progress.line(reading_line(task.reading, selected.size(), claim,
                                   sharded ? "shard " + std::to_string(opts.shard) + "/" + std::to_string(opts.shards)
                                           : row_verdict(claim, parts[task.reading]),
                                   parts[task.reading]));
      progress.status("[" + std::to_string(readings_done) + "/" + std::to_string(selected.size()) + " readings, " +
                      std::to_string(cases_done) + "/" + std::to_string(total_cases) + " cases, " +
                      std::to_string(jobs) + " threads]");
    });
  }
  const double case_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();

  if (sharded) {
    json readings = json::array();
    for (std::size_t r = 0; r < selected.size(); ++r) {
      const Part& p = parts[r];
      readings.push_back({{"reading", selected[r]->label()},
                          {"tally", tally_json(p.tally)},
                          {"errors", p.errors},
                          {"first_error", p.errors ? json{{"case", p.first_error_case}, {"message", p.first_error}}
                                                   : json(nullptr)},
                          {"failures", found_json(p.failures)},
                          {"clean_failures", found_json(p.clean_failures)},
                          {"seconds", p.seconds}});
    }
    json shard = {{"format", kShardFormat},
                  {"dexrot", DEXROT_VERSION},
                  {"claims_fingerprint", claims_fingerprint(selected, opts.seed)},
                  {"seed", opts.seed},
                  {"cases", opts.cases},
                  {"only", opts.only},
                  {"shard", opts.shard},
                  {"shards", opts.shards},
                  {"jobs", jobs},
                  {"wall_seconds", case_seconds},
                  {"readings", readings}};
    const auto path = std::filesystem::path(opts.report_dir) /
                      ("shard-" + std::to_string(opts.shard) + "-of-" + std::to_string(opts.shards) + ".json");
    if (!write_file(path, shard.dump(1) + '\n', who)) return 2;
    std::cout << "shard " << opts.shard << "/" << opts.shards << ": " << total_cases << " cases of "
              << selected.size() << " readings in " << fixed(case_seconds, 1) << " s; shard report " << path.string()
              << "\n(join every shard with: dexrot merge " << opts.report_dir << "/shard-*-of-" << opts.shards
              << ".json [--write-corpus DIR] [--report DIR])\n";
    return 0;
  }

  std::vector<Row> rows = make_rows(selected, std::move(parts));
  return finish(rows, {.seed = opts.seed, .cases = opts.cases, .report_dir = opts.report_dir, .corpus_dir = opts.corpus_dir,
                       .jobs = jobs, .progress = opts.progress, .markdown = opts.markdown, .who = who,
                       .timing = {{"jobs", jobs}, {"case_seconds", case_seconds}}});
}

int run_merge(const MergeOptions& opts) {
  const char* who = "dexrot merge";
  if (opts.shard_files.empty()) {
    std::cerr << who << ": give the shard reports to join (files written by dexrot verify --shard K/N)\n";
    return 2;
  }
  // Read every shard report and check that they are the shards of one run.
  std::vector<Shard> shards;
  for (const auto& file : opts.shard_files) {
    Shard s;
    s.file = file;
    std::ifstream in(file, std::ios::binary);
    if (!in) {
      std::cerr << who << ": cannot read " << file << ": " << std::generic_category().message(errno) << "\n";
      return 2;
    }
    try {
      // Shards are untrusted input (other machines write them): the oracle's
      // reader (nesting guard, NUL bytes), then every field checked before use.
      std::ostringstream text;
      text << in.rdbuf();
      if (!in && !in.eof()) throw std::runtime_error("cannot read it");
      s.doc = io::parse_json_text(text.str());
      const json* format = s.doc.is_object() && s.doc.contains("format") ? &s.doc.at("format") : nullptr;
      if (!format || !format->is_string() || *format != kShardFormat)
        throw std::runtime_error("no \"format\": \"" + std::string(kShardFormat) + "\"");
      s.n = bounded_count(s.doc, "shards", 1, max_shards);
      s.k = bounded_count(s.doc, "shard", 1, s.n);
      bounded_count(s.doc, "seed", 0, UINT64_MAX);
      bounded_count(s.doc, "cases", 1, max_verify_cases);
      for (const char* field : {"only", "dexrot", "claims_fingerprint"})
        if (!s.doc.contains(field) || !s.doc.at(field).is_string())
          throw std::runtime_error(std::string("\"") + field + "\" is not a string");
      if (s.doc.contains("wall_seconds") && !s.doc.at("wall_seconds").is_number())
        throw std::runtime_error("\"wall_seconds\" is not a number");
    } catch (const std::exception& e) {
      std::cerr << who << ": " << file << " is not a shard report of dexrot verify --shard K/N (" << e.what() << ")\n";
      return 2;
    }
    shards.push_back(std::move(s));
  }
  const Shard& ref = shards.front();
  for (const Shard& s : shards) {
    for (const char* field : {"seed", "cases", "only", "shards", "dexrot", "claims_fingerprint"})
      if (s.doc.at(field) != ref.doc.at(field)) {
        std::cerr << who << ": " << s.file << " has " << field << " " << s.doc.at(field).dump() << " but " << ref.file
                  << " has " << ref.doc.at(field).dump()
                  << ": these are shards of different runs (every shard needs the same dexrot build, --seed, --cases, "
                     "--only and N)\n";
        return 2;
      }
  }
  const std::size_t n = ref.n;
  std::vector<const Shard*> by_k(n + 1, nullptr);
  for (const Shard& s : shards) {
    if (by_k[s.k]) {
      std::cerr << who << ": shard " << shard_name(s) << " is given twice (" << by_k[s.k]->file << " and " << s.file
                << "): their cases overlap\n";
      return 2;
    }
    by_k[s.k] = &s;
  }
  std::string missing;
  for (std::size_t k = 1; k <= n; ++k)
    if (!by_k[k]) missing += (missing.empty() ? "" : ", ") + std::to_string(k) + "/" + std::to_string(n);
  if (!missing.empty()) {
    std::cerr << who << ": shard(s) " << missing << " missing: a merge needs every shard 1/" << n << " .. " << n << "/"
              << n << "\n";
    return 2;
  }
  const std::uint64_t seed = ref.doc.at("seed").get<std::uint64_t>();
  const std::size_t cases = ref.doc.at("cases").get<std::size_t>();
  const std::string only = ref.doc.at("only").get<std::string>();
  const std::vector<const Claim*> selected = select_claims(only);
  // The merge shrinks with its own claims: they must be the claims the shards ran.
  const std::string fingerprint = claims_fingerprint(selected, seed);
  if (ref.doc.at("dexrot") != DEXROT_VERSION || ref.doc.at("claims_fingerprint") != fingerprint) {
    std::cerr << who << ": the shards were written by dexrot " << ref.doc.at("dexrot").get<std::string>()
              << " (claims fingerprint " << ref.doc.at("claims_fingerprint").get<std::string>() << "), this is dexrot "
              << DEXROT_VERSION << " (claims fingerprint " << fingerprint
              << "): run the shards and the merge with the same build\n";
    return 2;
  }
  std::vector<Part> parts(selected.size());
  for (const Shard& s : shards) {
    try {
      const json& readings = s.doc.at("readings");
      if (!readings.is_array() || readings.size() != selected.size())
        throw std::runtime_error("it lists " + std::to_string(readings.is_array() ? readings.size() : 0) +
                                 " readings, --only '" + only + "' selects " + std::to_string(selected.size()));
      for (std::size_t r = 0; r < selected.size(); ++r) {
        const json& j = readings.at(r);
        if (!j.is_object() || !j.contains("reading") || j.at("reading") != selected[r]->label())
          throw std::runtime_error("reading " + std::to_string(r + 1) + " is " +
                                   (j.is_object() && j.contains("reading") ? j.at("reading").dump().substr(0, 100)
                                                                           : std::string("missing")) +
                                   ", not " + selected[r]->label());
        parts[r].absorb(checked_part(*selected[r], j, s, seed, cases));
      }
    } catch (const std::exception& e) {
      std::cerr << who << ": " << s.file << ": refused: " << e.what()
                << " (a shard is untrusted input: edited, damaged or not written by dexrot verify --shard)\n";
      return 2;
    }
  }
  if (!usable_dirs(opts.report_dir, opts.corpus_dir, who)) return 2;
  if (!opts.corpus_dir.empty() && !clear_corpus(opts.corpus_dir, selected, who)) return 2;
  std::vector<Row> rows = make_rows(selected, std::move(parts));
  json shard_times = json::array();
  for (const Shard& s : shards)
    shard_times.push_back({{"shard", shard_name(s)}, {"file", s.file},
                           {"wall_seconds", s.doc.contains("wall_seconds") ? s.doc.at("wall_seconds") : json(0.0)}});
  const unsigned jobs = resolve_jobs(opts.jobs);
  return finish(rows, {.seed = seed, .cases = cases, .report_dir = opts.report_dir, .corpus_dir = opts.corpus_dir,
                       .jobs = jobs, .progress = opts.progress, .markdown = opts.markdown, .who = who,
                       .timing = {{"jobs", jobs}, {"shards", shard_times}}});
}

}  // namespace dexrot::tool
