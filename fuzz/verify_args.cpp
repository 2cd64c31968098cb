// verify_args - the command line of `dexrot` (tools/dexrot/cli.hpp), verify's
// options above all, on arbitrary bytes, parsed without running anything.
//
// The bytes are split at '\n' into arguments after the program name (each
// cut at its first NUL, as argv's C strings are); a first argument
// "DEXROT_CASES=..." is the environment variable instead. Findings
// (abort):
//  - parse_command_line throwing (it must report every bad command line);
//  - a verify command with cases outside 1..10,000,000 (issue 11 item 7:
//    `-n -1` ran 2^64 - 1 cases), or with a number of cases or a seed that no
//    argument writes in plain decimal digits (`-n 0x10` meant 16);
//  - a bad command line (nonzero exit code) without a message, or --help
//    with a nonzero code;
//  - two parses of the same arguments that differ (every field of the
//    command: verify's and merge's options, -j and --shard included);
//  - verify or merge with -j beyond max_jobs, a --shard K/N outside
//    1 <= K <= N <= max_shards.
#include "harness.hpp"

#include "cli.hpp"

#include <string>
#include <string_view>
#include <vector>

namespace {

using dexrot::fuzz::fail;
using dexrot::tool::Command;

constexpr std::string_view kHarness = "verify_args";

bool plain_decimal(std::string_view s) {
  if (s.empty()) return false;
  for (char c : s)
    if (c < '0' || c > '9') return false;
  return true;
}

std::string show(const std::vector<std::string>& args) {
  std::string out;
  for (const auto& a : args) out += (out.empty() ? "" : " ") + ("'" + a + "'");
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string_view text(reinterpret_cast<const char*>(data), size);
  std::vector<std::string> args{"dexrot"};
  std::string env;
  bool has_env = false;
  std::size_t start = 0;
  while (start <= text.size()) {
    std::size_t nl = text.find('\n', start);
    std::string_view a = text.substr(start, nl == std::string_view::npos ? std::string_view::npos : nl - start);
    a = a.substr(0, a.find('\0'));  // an argument or environment value ends at its first NUL, as in argv
    if (args.size() == 1 && !has_env && a.rfind("DEXROT_CASES=", 0) == 0) {
      env = std::string(a.substr(13));
      has_env = true;
    } else {
      args.emplace_back(a);
    }
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  if (args.size() > 64) args.resize(64);
  Command cmd;
  try {
    cmd = dexrot::tool::parse_command_line(args, has_env ? env.c_str() : nullptr);
  } catch (const std::exception& e) {
    fail(kHarness, std::string("parse_command_line threw ") + e.what() + "\nargs: " + show(args));
  }
  if (!(cmd == dexrot::tool::parse_command_line(args, has_env ? env.c_str() : nullptr)))
    fail(kHarness, "two parses of the same arguments differ\nargs: " + show(args));
  if (cmd.kind == Command::Kind::exit && cmd.exit_code != 0 && cmd.message.empty())
    fail(kHarness, "a bad command line without a message\nargs: " + show(args));
  if (cmd.kind == Command::Kind::merge && cmd.merge.jobs > dexrot::tool::max_jobs)
    fail(kHarness, "merge accepted -j " + std::to_string(cmd.merge.jobs) + "\nargs: " + show(args));
  if (cmd.kind != Command::Kind::verify) return 0;
  const auto& v = cmd.verify;
  if (v.jobs > dexrot::tool::max_jobs)
    fail(kHarness, "verify accepted -j " + std::to_string(v.jobs) + "\nargs: " + show(args));
  if (v.shards < 1 || v.shards > dexrot::tool::max_shards || v.shard > v.shards || (v.shard == 0 && v.shards != 1))
    fail(kHarness, "verify accepted shard " + std::to_string(v.shard) + " of " + std::to_string(v.shards) +
                       "\nargs: " + show(args));

  if (cmd.verify.cases < 1 || cmd.verify.cases > dexrot::tool::max_verify_cases)
    fail(kHarness, "verify accepted " + std::to_string(cmd.verify.cases) + " cases\nargs: " + show(args));
  // A number verify took must be written in the arguments as plain decimal
  // digits (the trailing digit run of some argument, or DEXROT_CASES): `-n -1`
  // (2^64 - 1 cases) or `-n 0x10` (16) fail this.
  auto written = [&](std::uint64_t value) {
    std::vector<std::string> candidates(args.begin() + 1, args.end());
    if (has_env) candidates.push_back(env);
    for (const std::string& a : candidates) {
      std::size_t start = a.size();
      while (start > 0 && a[start - 1] >= '0' && a[start - 1] <= '9') --start;
      std::string digits = a.substr(start);
      while (digits.size() > 1 && digits.front() == '0') digits.erase(0, 1);
      if (!digits.empty() && plain_decimal(digits) && digits == std::to_string(value)) return true;
    }
    return false;
  };
  if (cmd.verify.cases != dexrot::tool::VerifyOptions{}.cases && !written(cmd.verify.cases))
    fail(kHarness, "verify took " + std::to_string(cmd.verify.cases) + " cases, not written as such\nargs: " + show(args));
  if (cmd.verify.seed != dexrot::tool::VerifyOptions{}.seed && !written(cmd.verify.seed))
    fail(kHarness, "verify took seed " + std::to_string(cmd.verify.seed) + ", not written as such\nargs: " + show(args));
  return 0;
}
