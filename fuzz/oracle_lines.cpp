// oracle_lines - the oracle's JSON Lines front end on arbitrary bytes.
//
// The input is a JSON Lines stream, answered by io::run_oracle exactly as
// `dexrot oracle` answers stdin. Findings (abort):
//  - not exactly one answer line per input line (a final line without '\n'
//    counts; a trailing '\r' is dropped);
//  - an answer line that is not one compact JSON object;
//  - an answer that is not well-typed (harness.cpp: answer_problem): an error
//    object without a known code and a message, an `internal` error (an
//    exception other than InputError or the core's PreconditionError: a bug),
//    a successful answer missing a field of its op or with a field of the
//    wrong type (rationals must be canonical "p/q" text);
//  - a query object whose "id" (or string "op") is not echoed.
//  - a line over 1 MiB (its '\r' counted, issue 11 item 1) not answered
//    too_large, or a line within 1 MiB answered as if it were over.
// The 1 MiB boundary within max_len: the first two occurrences of the token
// "\0MiB" followed by a byte d expand into spaces up to 1 MiB - 4 + (d mod 9)
// bytes of the current line, so the bytes after the token sit at and around
// the boundary ("\0MiB\x04\r\n" ends a line of exactly 1 MiB + "\r\n").
// Crashes, hangs (-timeout), leaks and sanitizer reports are found by the
// engine. Dictionary: oracle_lines.dict (ops, fields, values, JSON tokens,
// the boundary token and '\r' placements).
#include "harness.hpp"

#include "dexrot/io/oracle.hpp"

#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

using dexrot::fuzz::fail;
using dexrot::fuzz::json;

constexpr std::string_view kHarness = "oracle_lines";

/// The input lines as run_oracle reads them.
std::vector<std::string_view> split_lines(std::string_view text) {
  std::vector<std::string_view> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t nl = text.find('\n', start);
    std::size_t end = nl == std::string_view::npos ? text.size() : nl;
    std::string_view line = text.substr(start, end - start);
    if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
    out.push_back(line);
    if (nl == std::string_view::npos) break;
    start = nl + 1;
  }
  return out;
}

std::size_t depth_of(const json& v) {
  if (!v.is_structured()) return 0;
  std::size_t d = 0;
  for (const auto& x : v) d = std::max(d, depth_of(x));
  return d + 1;
}

void check_answer(std::string_view line, std::string_view answer_text) {
  std::string q(line.substr(0, 4096));
  json answer;
  try {
    answer = json::parse(answer_text);
  } catch (const json::exception& e) {
    fail(kHarness, std::string("the answer line is not JSON: ") + e.what() + "\nanswer: " + std::string(answer_text) +
                       "\ninput line: " + q);
  }
  // The answer is nlohmann's compact dump with sorted keys, except the "id"
  // member, which is the query's own text for it (ORACLE.md "Lines").
  std::string expected = answer.dump(-1, ' ', false, json::error_handler_t::replace);
  if (answer.is_object() && answer.contains("id")) {
    json without = answer;
    without["id"] = nullptr;
    expected = without.dump(-1, ' ', false, json::error_handler_t::replace);
    const std::string slot = "\"id\":null";
    auto raw = dexrot::io::raw_member_text(answer_text, "id");
    std::size_t at = expected.find(slot);
    if (raw && at != std::string::npos) expected.replace(at, slot.size(), "\"id\":" + *raw);
  }
  if (expected != answer_text)
    fail(kHarness, "the answer line is not compact JSON with sorted keys\nanswer: " + std::string(answer_text) +
                       "\ninput line: " + q);
  std::string problem = dexrot::fuzz::answer_problem(answer);
  if (!problem.empty()) fail(kHarness, problem + "\nanswer: " + std::string(answer_text) + "\ninput line: " + q);
  const bool over = line.size() > dexrot::io::max_line_bytes;
  const bool said_over = dexrot::io::error_code_of(answer) == "too_large" && answer["error"]["message"].is_string() &&
                         answer["error"]["message"].get<std::string>().rfind("the line has more than", 0) == 0;
  if (over != said_over)
    fail(kHarness, "a line of " + std::to_string(line.size()) + " bytes (without its line end) got " +
                       (said_over ? "" : "no ") + "line-length too_large\nanswer: " + std::string(answer_text).substr(0, 512) +
                       "\ninput line: " + q);
  // A line that parses as an object (within the size and depth limits) is a
  // query: its id and string op come back.
  if (line.size() > dexrot::io::max_line_bytes) return;
  // Malformed JSON has no id to echo; not lexing it again halves the cost of the 1 MiB lines.
  if (dexrot::io::error_code_of(answer) == "parse" &&
      answer["error"]["message"].get<std::string>().rfind("malformed JSON", 0) == 0)
    return;
  json query = json::parse(line.begin(), line.end(), nullptr, false);
  if (query.is_discarded() || !query.is_object() || depth_of(query) > dexrot::io::max_json_depth) return;
  if (query.contains("id") && (!answer.contains("id") || dexrot::io::raw_member_text(answer_text, "id") !=
                                                           dexrot::io::raw_member_text(line, "id")))
    fail(kHarness, "the query's id is not echoed as written\nanswer: " + std::string(answer_text) + "\ninput line: " + q);
  if (query.contains("op") && query["op"].is_string() && answer.value("op", json()) != query["op"])
    fail(kHarness, "the query's op is not echoed\nanswer: " + std::string(answer_text) + "\ninput line: " + q);
}

/// `raw` with the first two boundary tokens expanded (see the top of the file).
std::string expand_boundary_tokens(std::string_view raw) {
  static constexpr std::string_view token("\0MiB", 4);
  std::string out;
  std::size_t from = 0;
  for (int expanded = 0; expanded < 2; ++expanded) {
    std::size_t at = raw.find(token, from);
    if (at == std::string_view::npos || at + token.size() >= raw.size()) break;
    out.append(raw.substr(from, at - from));
    const std::size_t line_start = out.rfind('\n') == std::string::npos ? 0 : out.rfind('\n') + 1;
    const std::size_t want = dexrot::io::max_line_bytes - 4 + static_cast<unsigned char>(raw[at + token.size()]) % 9;
    const std::size_t have = out.size() - line_start;
    if (want > have) out.append(want - have, ' ');
    from = at + token.size() + 1;
  }
  out.append(raw.substr(from));
  return out;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string expanded = expand_boundary_tokens(std::string_view(reinterpret_cast<const char*>(data), size));
  std::string_view text(expanded);
  std::istringstream in{expanded};
  std::ostringstream out;
  dexrot::io::run_oracle(in, out);
  const std::string answers = out.str();
  std::vector<std::string_view> lines = split_lines(text);
  std::vector<std::string_view> answer_lines;
  std::size_t start = 0;
  while (start < answers.size()) {
    std::size_t nl = answers.find('\n', start);
    if (nl == std::string::npos) fail(kHarness, "the last answer line has no newline");
    answer_lines.push_back(std::string_view(answers).substr(start, nl - start));
    start = nl + 1;
  }
  if (answer_lines.size() != lines.size())
    fail(kHarness, std::to_string(lines.size()) + " input lines got " + std::to_string(answer_lines.size()) +
                       " answer lines\ninput: " + std::string(text.substr(0, 4096)));
  for (std::size_t n = 0; n < lines.size(); ++n) check_answer(lines[n], answer_lines[n]);
  return 0;
}
