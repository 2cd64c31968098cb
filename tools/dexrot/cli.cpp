// cli.cpp - `dexrot`'s command line (cli.hpp).
#include "cli.hpp"

#include <CLI/CLI.hpp>

#include <cstdint>
#include <limits>
#include <optional>
#include <sstream>
#include <string>
#include <tuple>
#include <utility>

namespace dexrot::tool {

namespace {

/// The most cases per claim `verify -n` takes.
constexpr std::uint64_t max_cases = max_verify_cases;

/// `text` as a plain decimal integer in [min, max]: digits only (no sign, no
/// 0x, no exponent, no spaces; leading zeros are decimal); nullopt otherwise.
std::optional<std::uint64_t> plain_decimal(const std::string& text, std::uint64_t min, std::uint64_t max) {
  if (text.empty() || text.size() > 1000) return std::nullopt;
  std::uint64_t n = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const std::uint64_t d = static_cast<std::uint64_t>(c - '0');
    if (d > max || n > (max - d) / 10) return std::nullopt;  // n * 10 + d > max (max - d must not wrap)
    n = n * 10 + d;
  }
  if (n < min) return std::nullopt;
  return n;
}

std::string decimal_rule(std::uint64_t min, std::uint64_t max) {
  return "expected a plain decimal integer from " + std::to_string(min) + " to " + std::to_string(max);
}

/// A CLI11 transform admitting plain_decimal(text, min, max) only. It rewrites
/// the value in canonical decimal, as CLI11's own conversion reads "010" as
/// octal and accepts "0x10" and "-1".
CLI::Validator plain_decimal_validator(std::uint64_t min, std::uint64_t max) {
  return CLI::Validator(
      [min, max](std::string& text) -> std::string {
        std::optional<std::uint64_t> n = plain_decimal(text, min, max);
        if (!n) return decimal_rule(min, max) + ", got '" + text + "'";
        text = std::to_string(*n);
        return std::string();
      },
      std::to_string(min) + ".." + std::to_string(max), "plain decimal");
}

/// "K/N" with plain decimals 1 <= K <= N <= max_shards: {{K, N}, ""}, else {{0, 0}, why}.
std::pair<std::pair<std::size_t, std::size_t>, std::string> shard_of(const std::string& text) {
  const std::size_t slash = text.find('/');
  std::optional<std::uint64_t> n =
      slash == std::string::npos ? std::nullopt : plain_decimal(text.substr(slash + 1), 1, max_shards);
  std::optional<std::uint64_t> k = n ? plain_decimal(text.substr(0, slash), 1, *n) : std::nullopt;
  if (!k) return {{0, 0}, "expected K/N, two plain decimal integers with 1 <= K <= N <= " + std::to_string(max_shards) +
                              " (e.g. 1/4), got '" + text + "'"};
  return {{static_cast<std::size_t>(*k), static_cast<std::size_t>(*n)}, ""};
}

}  // namespace

Command parse_command_line(const std::vector<std::string>& args, const char* env_cases) {
  CLI::App app{
      "dexrot - exact reference geometry for dexterous rotations of polygons.\n"
      "Every number is an exact rational; nothing is rounded. See README.md and SPEC.md."};
  app.require_subcommand(1);

  auto* oracle = app.add_subcommand(
      "oracle",
      "Answer JSON Lines queries on stdin, one answer line per query line (SPEC 4; tools/io/ORACLE.md).\n"
      "Example: echo '{\"op\":\"motion\",\"polygon\":[[0,0],[4,0],[1,3]],\"i\":2,\"j\":0,\"P\":[\"1/3\",1],"
      "\"Q\":[1,0],\"t\":\"1/5\"}' | dexrot oracle");

  Command cmd;
  VerifyOptions& vo = cmd.verify;
  auto* verify = app.add_subcommand(
      "verify",
      "Check every claim of SPEC 2 on generated cases; print the table (claim, cases, hypothesis met, result,\n"
      "counterexample) and write report.md / report.json. Failing claims are results, not errors: the exit code\n"
      "is nonzero only when a claim could not be decided (no case met its hypothesis) or a case errored.");
  auto* cases_option = verify->add_option("-n,--cases", vo.cases,
                                          "cases per claim, 1 to " + std::to_string(max_cases) +
                                              " (default: $DEXROT_CASES or 2000)")
                           ->transform(plain_decimal_validator(1, max_cases));
  verify->add_option("-s,--seed", vo.seed, "base seed; the same seed gives the same cases and counterexamples")
      ->transform(plain_decimal_validator(0, std::numeric_limits<std::uint64_t>::max()));
  verify->add_option("--report", vo.report_dir, "directory for report.md and report.json ('' to skip)");
  verify->add_option("--write-corpus", vo.corpus_dir,
                     "shrink the first counterexample of each failing claim and write it to DIR/<claim>/<reading>.json "
                     "(regenerates the corpus: use corpus/counterexamples)");
  verify->add_option("--only", vo.only, "only claims whose label contains this text, e.g. 'L1.printed_u'");
  bool quiet = false;
  verify->add_flag("-q,--quiet", quiet, "no progress on stderr");
  verify->add_flag("--markdown", vo.markdown, "print report.md's full markdown tables instead of the compact ones");
  verify->add_option("-j,--jobs", vo.jobs,
                     "threads, 1 to " + std::to_string(max_jobs) +
                         " (default: every core); the table, report and corpus are the same whatever it is")
      ->transform(plain_decimal_validator(1, max_jobs));
  std::string shard_text;
  verify->add_option("--shard", shard_text,
                     "K/N: run only the cases whose index % N == K - 1 (of every reading) and write the shard report "
                     "DIR/shard-K-of-N.json (--report DIR) instead of the report; `dexrot merge` joins the N shard "
                     "reports into the report (and corpus) of the whole run")
      ->check(CLI::Validator(
          [](std::string& text) -> std::string { return shard_of(text).second; }, "K/N", "shard"));

  MergeOptions& mo = cmd.merge;
  auto* merge = app.add_subcommand(
      "merge",
      "Join the shard reports of `dexrot verify --shard K/N` (every K of 1..N, same seed, cases, --only and build)\n"
      "into exactly the table, report and corpus of the single run: the first failures of each reading (by case\n"
      "index, over all shards) are shrunk here. Shards that do not fit together are refused (exit code 2).\n"
      "Example: dexrot merge out/shard-*-of-4.json --write-corpus corpus/counterexamples --report report");
  merge->add_option("SHARDS", mo.shard_files, "shard reports (DIR/shard-K-of-N.json)")->required();
  merge->add_option("--report", mo.report_dir, "directory for report.md and report.json ('' to skip)");
  merge->add_option("--write-corpus", mo.corpus_dir, "shrink the first counterexample of each failing claim into DIR");
  merge->add_option("-j,--jobs", mo.jobs, "threads for shrinking, 1 to " + std::to_string(max_jobs) +
                                              " (default: every core)")
      ->transform(plain_decimal_validator(1, max_jobs));
  bool merge_quiet = false;
  merge->add_flag("-q,--quiet", merge_quiet, "no progress on stderr");
  merge->add_flag("--markdown", mo.markdown, "print report.md's full markdown tables instead of the compact ones");

  auto* list = app.add_subcommand("claims", "List the claims with their readings and statements.");

  std::string& draw_in = cmd.draw_in;
  std::string& draw_out = cmd.draw_out;
  auto* draw = app.add_subcommand(
      "draw",
      "Draw one query or corpus entry as SVG: reads one JSON object (an oracle query such as {\"op\":\"track\",...},\n"
      "or a corpus entry with an \"input\" field, e.g. corpus/counterexamples/L3.blocking/first_blocked.json) from\n"
      "FILE or stdin and writes the picture to stdout or -o. Ops: motion, track, reach, regions, containing_triangles,\n"
      "gait, decide, force_closure. Values in the picture are exact; only SVG coordinates are rounded, to draw.\n"
      "Bad input: 'dexrot draw: <code>: <message>' (the oracle's error) on stderr, exit code 2.\n"
      "Example: dexrot draw corpus/counterexamples/L4.reach/towards_Q.json -o towards_Q.svg");
  draw->add_option("FILE", draw_in, "JSON file (default: stdin)");
  draw->add_option("-o,--output", draw_out, "write the SVG here (default: stdout)");


  if (!args.empty()) app.name(args.front());
  std::vector<std::string> rest(args.rbegin(), args.rend());  // CLI11 takes the arguments reversed, without argv[0]
  if (!rest.empty()) rest.pop_back();
  try {
    app.parse(rest);
  } catch (const CLI::ParseError& e) {
    std::ostringstream out, err;
    cmd.kind = Command::Kind::exit;
    cmd.exit_code = app.exit(e, out, err);
    cmd.message_to_stderr = !err.str().empty();
    cmd.message = cmd.message_to_stderr ? err.str() : out.str();
    return cmd;
  }
  if (*oracle) {
    cmd.kind = Command::Kind::oracle;
  } else if (*verify) {
    cmd.kind = Command::Kind::verify;
    if (cases_option->count() == 0 && env_cases != nullptr && *env_cases != '\0') {
      std::optional<std::uint64_t> n = plain_decimal(env_cases, 1, max_cases);
      if (!n) {
        cmd.kind = Command::Kind::exit;
        cmd.exit_code = 2;
        cmd.message_to_stderr = true;
        cmd.message = "dexrot verify: DEXROT_CASES: " + decimal_rule(1, max_cases) + ", got '" + env_cases + "'\n";
        return cmd;
      }
      vo.cases = static_cast<std::size_t>(*n);
    }
    vo.progress = !quiet;
    if (!shard_text.empty()) std::tie(vo.shard, vo.shards) = shard_of(shard_text).first;
  } else if (*merge) {
    cmd.kind = Command::Kind::merge;
    mo.progress = !merge_quiet;
  } else if (*draw) {
    cmd.kind = Command::Kind::draw;
  } else if (*list) {
    cmd.kind = Command::Kind::claims;
  }
  return cmd;
}

}  // namespace dexrot::tool
