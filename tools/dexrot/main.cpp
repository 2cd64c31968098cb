// dexrot - command line front end: the oracle, the claim verifier, the drawings.
#include "draw.hpp"
#include "verify.hpp"

#include "dexrot/field.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/support/claims.hpp"

#include <CLI/CLI.hpp>

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdint>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <limits>
#include <optional>
#include <string>
#include <system_error>

namespace {

/// The most cases per claim `verify -n` takes.
constexpr std::uint64_t max_cases = 10'000'000;

/// `text` as a plain decimal integer in [min, max]: digits only (no sign, no
/// 0x, no exponent, no spaces; leading zeros are decimal); nullopt otherwise.
std::optional<std::uint64_t> plain_decimal(const std::string& text, std::uint64_t min, std::uint64_t max) {
  if (text.empty() || text.size() > 1000) return std::nullopt;
  std::uint64_t n = 0;
  for (char c : text) {
    if (c < '0' || c > '9') return std::nullopt;
    const std::uint64_t d = static_cast<std::uint64_t>(c - '0');
    if (n > (max - d) / 10) return std::nullopt;  // n * 10 + d > max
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

/// The whole of `path` ("" or "-": stdin); nullopt after a message on stderr.
std::optional<std::string> read_input(const std::string& path, const char* who) {
  const bool from_stdin = path.empty() || path == "-";
  const std::string name = from_stdin ? "stdin" : path;
  int fd = 0;
  if (!from_stdin) {
    fd = ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) {
      std::cerr << who << ": cannot read " << name << ": " << std::generic_category().message(errno) << "\n";
      return std::nullopt;
    }
  }
  std::optional<std::string> text;
  try {
    text = dexrot::io::read_all_fd(fd);
  } catch (const std::system_error& e) {
    std::cerr << who << ": cannot read " << name << ": " << e.code().message() << "\n";
  }
  if (!from_stdin) ::close(fd);
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "dexrot - exact reference geometry for dexterous rotations of polygons.\n"
      "Every number is an exact rational; nothing is rounded. See README.md and SPEC.md."};
  app.require_subcommand(1);

  auto* oracle = app.add_subcommand(
      "oracle",
      "Answer JSON Lines queries on stdin, one answer line per query line (SPEC 4; tools/io/ORACLE.md).\n"
      "Example: echo '{\"op\":\"motion\",\"polygon\":[[0,0],[4,0],[1,3]],\"i\":2,\"j\":0,\"P\":[\"1/3\",1],"
      "\"Q\":[1,0],\"t\":\"1/5\"}' | dexrot oracle");

  dexrot::tool::VerifyOptions vo;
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

  auto* list = app.add_subcommand("claims", "List the claims with their readings and statements.");

  std::string draw_in, draw_out;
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

  CLI11_PARSE(app, argc, argv);

  if (*oracle) {
    // Stream contract (tools/io/ORACLE.md, "Lines"): a read or write error ends
    // the run with a message and exit code 1; SIGPIPE, when not ignored, ends
    // it quietly; a non-blocking stdout is waited on.
    dexrot::io::StreamEnd end = dexrot::io::run_oracle_fd(0, 1);
    if (!end.ok()) {
      std::cerr << "dexrot oracle: " << end.message << "\n";
      return 1;
    }
    return 0;
  }
  if (*verify) {
    if (cases_option->count() == 0) {
      const char* env = std::getenv("DEXROT_CASES");
      if (env != nullptr && *env != '\0') {
        std::optional<std::uint64_t> n = plain_decimal(env, 1, max_cases);
        if (!n) {
          std::cerr << "dexrot verify: DEXROT_CASES: " << decimal_rule(1, max_cases) << ", got '" << env << "'\n";
          return 2;
        }
        vo.cases = static_cast<std::size_t>(*n);
      }
    }
    vo.progress = !quiet;
    return dexrot::tool::run_verify(vo);
  }
  if (*draw) {
    std::optional<std::string> text = read_input(draw_in, "dexrot draw");
    if (!text) return 2;
    std::string svg;
    try {
      svg = dexrot::tool::draw_svg_text(*text);
    } catch (const dexrot::InputError& e) {
      std::cerr << "dexrot draw: " << dexrot::code_name(e.code()) << ": " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "dexrot draw: internal: " << e.what() << "\n";
      return 1;
    }
    if (draw_out.empty()) {
      std::cout << svg << std::flush;
      if (!std::cout) {
        std::cerr << "dexrot draw: cannot write the SVG to stdout\n";
        return 1;
      }
      return 0;
    }
    std::ofstream out(draw_out, std::ios::binary);
    out << svg;
    out.close();
    if (!out) {
      std::cerr << "dexrot draw: cannot write " << draw_out << "\n";
      return 1;
    }
    return 0;
  }
  if (*list) {
    for (const auto& c : dexrot::support::all_claims())
      std::cout << c.label() << "  (op " << c.op << ", expected " << dexrot::support::expectation_name(c.expected)
                << ")\n    " << c.statement << "\n";
    return 0;
  }
  return 0;
}
