// dexrot - command line front end: the oracle, the claim verifier (and its shard merge), the drawings.
#include "cli.hpp"
#include "draw.hpp"
#include "verify.hpp"

#include "dexrot/field.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/claims/claims.hpp"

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
#include <vector>

namespace {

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
  const dexrot::tool::Command cmd =
      dexrot::tool::parse_command_line(std::vector<std::string>(argv, argv + argc), std::getenv("DEXROT_CASES"));
  using Kind = dexrot::tool::Command::Kind;
  if (cmd.kind == Kind::exit) {
    (cmd.message_to_stderr ? std::cerr : std::cout) << cmd.message << std::flush;
    return cmd.exit_code;
  }
  const std::string& draw_in = cmd.draw_in;
  const std::string& draw_out = cmd.draw_out;


  if (cmd.kind == Kind::oracle) {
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
  if (cmd.kind == Kind::verify) return dexrot::tool::run_verify(cmd.verify);
  if (cmd.kind == Kind::merge) return dexrot::tool::run_merge(cmd.merge);
  if (cmd.kind == Kind::draw) {
    std::optional<std::string> text = read_input(draw_in, "dexrot draw");
    if (!text) return 2;
    std::string svg;
    try {
      svg = dexrot::tool::draw_svg_text(*text);
    } catch (const dexrot::io::InputError& e) {
      std::cerr << "dexrot draw: " << dexrot::io::code_name(e.code()) << ": " << e.what() << "\n";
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
  if (cmd.kind == Kind::claims) {
    for (const auto& c : dexrot::claims::all_claims())
      std::cout << c.label() << "  (op " << c.op << ", expected " << dexrot::claims::expectation_name(c.expected)
                << ")\n    " << c.statement << "\n";
    return 0;
  }
  return 0;
}
