// cli.hpp - the command line of `dexrot` parsed into what to run, without
// running it (main.cpp runs it; fuzz/verify_args.cpp fuzzes the parse).
#pragma once

#include "verify.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace dexrot::tool {

struct Command {
  enum class Kind { oracle, verify, merge, claims, draw, exit };
  Kind kind = Kind::exit;
  int exit_code = 0;        ///< for Kind::exit: CLI11's code (0 after --help, nonzero on a bad command line)
  std::string message;      ///< for Kind::exit: what to print (help, or the error), and where
  bool message_to_stderr = false;
  VerifyOptions verify;     ///< for Kind::verify (cases in 1..max_verify_cases, progress = !--quiet)
  MergeOptions merge;       ///< for Kind::merge
  std::string draw_in, draw_out;  ///< for Kind::draw
  bool operator==(const Command&) const = default;  ///< every field (fuzz/verify_args: two parses agree)
};

/// The most cases per claim `verify -n` takes.
inline constexpr std::uint64_t max_verify_cases = 10'000'000;

/// Parses `args` (args[0] is the program name). `env_cases` is the value of
/// DEXROT_CASES (nullptr when unset), read when verify has no -n. Never runs a
/// command, never prints, never exits: a bad command line is Kind::exit with
/// a nonzero code and the message (exit code 2 for a bad DEXROT_CASES).
Command parse_command_line(const std::vector<std::string>& args, const char* env_cases);

}  // namespace dexrot::tool
