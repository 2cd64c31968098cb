// dexrot - command line front end: the oracle, the claim verifier, the drawings.
#include "draw.hpp"
#include "verify.hpp"

#include "dexrot/field.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/support/claims.hpp"

#include <CLI/CLI.hpp>

#include <cstdlib>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>

namespace {

std::size_t env_size(const char* name, std::size_t fallback) {
  const char* v = std::getenv(name);
  if (!v || !*v) return fallback;
  char* end = nullptr;
  unsigned long long n = std::strtoull(v, &end, 10);
  return (end && *end == '\0' && n > 0) ? static_cast<std::size_t>(n) : fallback;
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
  vo.cases = env_size("DEXROT_CASES", vo.cases);
  auto* verify = app.add_subcommand(
      "verify",
      "Check every claim of SPEC 2 on generated cases; print the table (claim, cases, hypothesis met, result,\n"
      "counterexample) and write report.md / report.json. Failing claims are results, not errors: the exit code\n"
      "is nonzero only when a claim could not be decided (no case met its hypothesis) or a case errored.");
  verify->add_option("-n,--cases", vo.cases, "cases per claim (default: $DEXROT_CASES or 2000)");
  verify->add_option("-s,--seed", vo.seed, "base seed; the same seed gives the same cases and counterexamples");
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
    std::ios::sync_with_stdio(false);
    dexrot::io::run_oracle(std::cin, std::cout);
    return 0;
  }
  if (*verify) {
    vo.progress = !quiet;
    return dexrot::tool::run_verify(vo);
  }
  if (*draw) {
    std::string text;
    if (draw_in.empty() || draw_in == "-") {
      text.assign(std::istreambuf_iterator<char>(std::cin), std::istreambuf_iterator<char>());
    } else {
      std::ifstream in(draw_in, std::ios::binary);
      if (!in) {
        std::cerr << "dexrot draw: cannot read " << draw_in << "\n";
        return 2;
      }
      text.assign(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
    }
    std::string svg;
    try {
      svg = dexrot::tool::draw_svg_text(text);
    } catch (const dexrot::InputError& e) {
      std::cerr << "dexrot draw: " << dexrot::code_name(e.code()) << ": " << e.what() << "\n";
      return 2;
    } catch (const std::exception& e) {
      std::cerr << "dexrot draw: internal: " << e.what() << "\n";
      return 1;
    }
    if (draw_out.empty()) {
      std::cout << svg;
      return std::cout ? 0 : 1;
    }
    std::ofstream out(draw_out, std::ios::binary);
    out << svg;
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
