#include "verify.hpp"

#include "draw.hpp"

#include "dexrot/io/oracle.hpp"
#include "dexrot/support/claims.hpp"
#include "dexrot/support/shrink.hpp"

#include <cctype>
#include <chrono>
#include <optional>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <system_error>
#include <fcntl.h>
#include <unistd.h>

namespace dexrot::tool {

using support::Claim;
using support::json;
using support::Outcome;

namespace {

struct Row {
  const Claim* claim = nullptr;
  support::Tally tally;
  std::string verdict;
  std::string counterexample;  ///< corpus path, when written
  std::string nondegenerate;   ///< corpus path of the minimal non-degenerate witness, when written
  std::string error;
  double seconds = 0;
};

/// True iff the case replayed from `choices` meets the hypothesis and fails
/// (and, with `nondegenerate`, has no degeneracy).
bool fails_on(const Claim& claim, const support::Choices& choices, bool nondegenerate = false) {
  support::ReplaySource src(choices);
  try {
    Outcome o = support::run_case(claim, src);
    return o.hypothesis && !o.holds && (!nondegenerate || o.degeneracies.empty());
  } catch (const std::exception&) {
    return false;
  }
}

constexpr std::size_t kShrinkStarts = 8;

/// The size of a case: the length of its oracle query, then its choices.
std::pair<std::size_t, support::Choices> case_size(const Claim& claim, const support::Choices& choices) {
  support::ReplaySource src(choices);
  return {claim.generate(src).dump().size(), choices};
}

/// Shrinks each recorded failure and keeps the smallest (deterministic).
std::pair<support::Choices, std::size_t> smallest_counterexample(
    const Claim& claim, const std::vector<std::pair<support::Choices, std::size_t>>& failures, bool nondegenerate) {
  std::optional<std::pair<support::Choices, std::size_t>> best;
  for (const auto& [choices, index] : failures) {
    support::Choices shrunk = support::shrink_choices(
        choices, [&](const support::Choices& ch) { return fails_on(claim, ch, nondegenerate); });
    if (!best || case_size(claim, shrunk) < case_size(claim, best->first)) best = {shrunk, index};
  }
  return *best;
}

std::string slug(const std::string& s) {
  std::string out;
  for (char c : s) out += (std::isalnum(static_cast<unsigned char>(c)) || c == '.' || c == '_' || c == '-') ? c : '_';
  return out;
}

json corpus_entry(const Claim& claim, const support::Choices& choices, std::uint64_t seed, std::size_t cases,
                  std::size_t case_index, Outcome* outcome = nullptr) {
  support::ReplaySource src(choices);
  json query;
  Outcome o = support::run_case(claim, src, &query);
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
bool write_file(const std::filesystem::path& path, const std::string& text) {
  std::error_code ec;
  if (path.has_parent_path()) std::filesystem::create_directories(path.parent_path(), ec);
  if (!ec) {
    std::ofstream out(path, std::ios::binary);
    out << text;
    out.close();
    if (out) return true;
  }
  std::cerr << "dexrot verify: cannot write " << path.string() << (ec ? ": " + ec.message() : std::string()) << "\n";
  return false;
}

bool write_json(const std::filesystem::path& path, const json& j) { return write_file(path, j.dump(2) + '\n'); }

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
std::string nondegenerate_text(const Claim& claim, const support::Tally& t) {
  if (!claim.assesses_degeneracy) return t.failures ? "not assessed" : "-";
  if (!t.failures) return "-";
  if (!t.nondegenerate_failures) return "none: fails only in degenerate cases";
  return std::to_string(t.nondegenerate_failures);
}

}  // namespace

int run_verify(const VerifyOptions& opts) {
  std::vector<Row> rows;
  const auto& claims = support::all_claims();
  std::vector<const Claim*> selected;
  for (const auto& c : claims)
    if (opts.only.empty() || c.label().find(opts.only) != std::string::npos) selected.push_back(&c);
  if (selected.empty()) {
    std::cerr << "dexrot verify: no claim matches --only '" << opts.only << "'\n";
    return 2;
  }
  // The output directories are checked before the work: the work can take hours.
  auto usable = [](const char* option, const std::string& dir) {
    std::string why = dir.empty() ? std::string() : unusable_directory(dir);
    if (!why.empty()) std::cerr << "dexrot verify: cannot use " << option << " '" << dir << "': " << why << "\n";
    return why.empty();
  };
  if (!usable("--report", opts.report_dir) || !usable("--write-corpus", opts.corpus_dir)) return 2;
  bool write_failed = false;
  if (!opts.corpus_dir.empty()) {  // regeneration rewrites the claim folders from scratch
    for (const Claim* c : selected)
      for (const char* suffix : {".json", ".nondegenerate.json"}) {
        auto path = std::filesystem::path(opts.corpus_dir) / c->id / (slug(c->reading) + suffix);
        std::error_code ec;
        std::filesystem::remove(path, ec);
        if (ec) {
          std::cerr << "dexrot verify: cannot remove " << path.string() << ": " << ec.message() << "\n";
          return 2;
        }
      }
  }
  const bool tty = isatty(fileno(stderr));
  for (std::size_t n = 0; n < selected.size(); ++n) {
    const Claim& claim = *selected[n];
    Row row;
    row.claim = &claim;
    auto start = std::chrono::steady_clock::now();
    // The first few failures; each is shrunk and the smallest result is kept.
    std::vector<std::pair<support::Choices, std::size_t>> failures, clean_failures;
    const std::size_t cases = opts.cases * claim.case_factor;
    for (std::size_t c = 0; c < cases; ++c) {
      support::PrngSource src(support::case_seed(opts.seed, claim.label(), c));
      try {
        Outcome o = support::run_case(claim, src);
        row.tally.add(o);
        if (o.hypothesis && !o.holds && failures.size() < kShrinkStarts) failures.emplace_back(src.drawn(), c);
        if (o.hypothesis && !o.holds && o.degeneracies.empty() && clean_failures.size() < kShrinkStarts)
          clean_failures.emplace_back(src.drawn(), c);
      } catch (const std::exception& e) {
        row.error = std::string("case ") + std::to_string(c) + ": " + e.what();
        break;
      }
      if (opts.progress && tty && (c % 25 == 0 || c + 1 == cases))
        std::cerr << "\r[" << n + 1 << "/" << selected.size() << "] " << claim.label() << "  " << c + 1 << "/"
                  << cases << "   " << std::flush;
    }
    row.verdict = row.error.empty() ? row.tally.verdict(claim) : "error";
    if (!failures.empty() && !opts.corpus_dir.empty()) {
      auto [minimal, index] = smallest_counterexample(claim, failures, false);
      auto path = std::filesystem::path(opts.corpus_dir) / claim.id / (slug(claim.reading) + ".json");
      Outcome written;
      if (write_json(path, corpus_entry(claim, minimal, opts.seed, opts.cases, index, &written)))
        row.counterexample = path.string();
      else
        write_failed = true;
      // The minimal witness is degenerate: keep the minimal non-degenerate one beside it.
      if (claim.assesses_degeneracy && !written.degeneracies.empty() && !clean_failures.empty()) {
        auto [clean, clean_index] = smallest_counterexample(claim, clean_failures, true);
        auto cpath = std::filesystem::path(opts.corpus_dir) / claim.id / (slug(claim.reading) + ".nondegenerate.json");
        if (write_json(cpath, corpus_entry(claim, clean, opts.seed, opts.cases, clean_index)))
          row.nondegenerate = cpath.string();
        else
          write_failed = true;
      }
    }
    row.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    if (opts.progress)
      std::cerr << (tty ? "\r" : "") << "[" << n + 1 << "/" << selected.size() << "] " << claim.label() << ": "
                << row.verdict << " (" << row.tally.hypothesis << "/" << row.tally.cases << " met the hypothesis, "
                << fixed(row.seconds, 1) << " s)" << std::string(tty ? 10 : 0, ' ') << "\n";
    rows.push_back(std::move(row));
  }

  // The headline table: one row per claim ID, its fairest reading first.
  std::ostringstream head;
  head << "| claim | fairest reading | verdict | why this reading | variants |\n|---|---|---|---|---|\n";
  json headline_json = json::array();
  for (const auto& h : support::headlines()) {
    const Row* main = nullptr;
    for (const auto& r : rows)
      if (r.claim->label() == h.label) main = &r;
    if (!main) continue;
    std::string verdict = main->verdict;
    if (main->verdict == "fails")
      verdict = !main->claim->assesses_degeneracy        ? "fails (degeneracy not assessed)"
                : main->tally.nondegenerate_failures > 0 ? "fails (non-degenerate witness)"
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
  json report = {{"seed", opts.seed}, {"cases", opts.cases}, {"claims", json::array()}};
  int exit_code = 0;
  for (const auto& r : rows) {
    std::string tags;
    for (const auto& [t, count] : r.tally.tags) tags += (tags.empty() ? "" : ", ") + t + ": " + std::to_string(count);
    md << "| " << r.claim->id << " | " << r.claim->reading << " | " << support::expectation_name(r.claim->expected)
       << " | " << r.tally.cases << " | " << r.tally.hypothesis << " | **" << r.verdict << "**"
       << (r.tally.failures ? " (" + std::to_string(r.tally.failures) + " failing)" : "") << " | "
       << nondegenerate_text(*r.claim, r.tally) << " | " << tags << " | "
       << (r.counterexample.empty() ? (r.tally.failures ? "(not written)" : "-") : r.counterexample)
       << (r.nondegenerate.empty() ? "" : "; non-degenerate: " + r.nondegenerate) << " |\n";
    report["claims"].push_back({{"claim", r.claim->id},
                                {"reading", r.claim->reading},
                                {"statement", r.claim->statement},
                                {"expected", support::expectation_name(r.claim->expected)},
                                {"cases", r.tally.cases},
                                {"hypothesis_met", r.tally.hypothesis},
                                {"failures", r.tally.failures},
                                {"nondegenerate_failures", r.claim->assesses_degeneracy
                                                               ? json(r.tally.nondegenerate_failures)
                                                               : json(nullptr)},
                                {"nondegenerate_counterexample", r.nondegenerate},
                                {"result", r.verdict},
                                {"subcases", r.tally.tags},
                                {"counterexample", r.counterexample},
                                {"error", r.error},
                                {"seconds", r.seconds}});
    if (r.verdict == "vacuous" || r.verdict == "error") exit_code = 1;
  }
  if (!headline_json.empty()) std::cout << "Headline verdicts (the fairest reading of each claim):\n\n" << head.str() << "\nEvery reading:\n\n";
  std::cout << md.str();
  report["headline"] = headline_json;
  if (!opts.report_dir.empty()) {
    // A picture of every counterexample written (dexrot draw).
    std::ostringstream figures;
    for (auto& r : rows) {
      if (r.counterexample.empty()) continue;
      std::ifstream in(r.counterexample);
      auto rel = std::filesystem::path("figures") / r.claim->id / (slug(r.claim->reading) + ".svg");
      try {
        std::string svg = draw_svg(json::parse(in));
        if (write_file(std::filesystem::path(opts.report_dir) / rel, svg))
          figures << "- " << r.claim->label() << ": [" << rel.string() << "](" << rel.string() << ")\n";
        else
          write_failed = true;
      } catch (const std::exception& e) {
        figures << "- " << r.claim->label() << ": no figure (" << e.what() << ")\n";
      }
    }
    if (!figures.str().empty()) md << "\n## Counterexamples, drawn\n\n" << figures.str();
    std::ostringstream report_md;
    report_md << "# dexrot verify\n\nseed " << opts.seed << ", " << opts.cases << " cases per claim\n\n"
              << "## Headline verdicts (the fairest reading of each claim)\n\n" << head.str() << "\n## Every reading\n\n"
              << md.str();
    const bool md_ok = write_file(std::filesystem::path(opts.report_dir) / "report.md", report_md.str());
    const bool json_ok = write_file(std::filesystem::path(opts.report_dir) / "report.json", report.dump(2) + '\n');
    if (md_ok && json_ok) std::cerr << "report written to " << opts.report_dir << "/report.md and report.json\n";
    else write_failed = true;
  }
  if (write_failed) {
    std::cerr << "dexrot verify: some files could not be written (see above)\n";
    return 2;
  }
  return exit_code;
}

}  // namespace dexrot::tool
