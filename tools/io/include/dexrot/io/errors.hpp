// errors.hpp - the oracle protocol's error codes (SPEC 4; ORACLE.md, "Errors")
// and the input limits that answer too_large.
//
// Every rejected query is answered with one code and a message. The core's
// precondition violations (dexrot/errors.hpp) become the codes of the same
// name (malformed_rational: parse), with the core's message; parse,
// unsupported, too_large and no_solution are also io's own (malformed JSON or
// fields, unknown ops, the input limits, ops without an answer).
#pragma once

#include "dexrot/errors.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>

namespace dexrot::io {

/// The error classes of the oracle protocol (SPEC 4). Every rejected input
/// carries one of these, never a crash.
enum class ErrorCode {
  parse,
  not_convex,
  not_ccw,
  degenerate,
  not_on_edge,
  parallel_edges,
  bad_index,
  unsupported,
  too_large,
  no_solution,
};

/// Every code, in the order of the enum.
inline constexpr std::array<ErrorCode, 10> error_codes{
    ErrorCode::parse,       ErrorCode::not_convex,     ErrorCode::not_ccw,   ErrorCode::degenerate,
    ErrorCode::not_on_edge, ErrorCode::parallel_edges, ErrorCode::bad_index, ErrorCode::unsupported,
    ErrorCode::too_large,   ErrorCode::no_solution};

constexpr std::string_view code_name(ErrorCode c) {
  switch (c) {
    case ErrorCode::parse: return "parse";
    case ErrorCode::not_convex: return "not_convex";
    case ErrorCode::not_ccw: return "not_ccw";
    case ErrorCode::degenerate: return "degenerate";
    case ErrorCode::not_on_edge: return "not_on_edge";
    case ErrorCode::parallel_edges: return "parallel_edges";
    case ErrorCode::bad_index: return "bad_index";
    case ErrorCode::unsupported: return "unsupported";
    case ErrorCode::too_large: return "too_large";
    case ErrorCode::no_solution: return "no_solution";
  }
  return "unknown";
}

/// The code whose code_name is `name` (an answer's "code"), if any.
constexpr std::optional<ErrorCode> code_named(std::string_view name) {
  for (ErrorCode c : error_codes)
    if (code_name(c) == name) return c;
  return std::nullopt;
}

/// The protocol code of a core precondition violation.
constexpr ErrorCode protocol_code(Violation v) {
  switch (v) {
    case Violation::malformed_rational: return ErrorCode::parse;
    case Violation::degenerate: return ErrorCode::degenerate;
    case Violation::not_convex: return ErrorCode::not_convex;
    case Violation::not_ccw: return ErrorCode::not_ccw;
    case Violation::bad_index: return ErrorCode::bad_index;
    case Violation::parallel_edges: return ErrorCode::parallel_edges;
    case Violation::not_on_edge: return ErrorCode::not_on_edge;
  }
  return ErrorCode::parse;  // unreachable: every violation is listed
}

/// Thrown for every input the oracle rejects; `code` names the class.
class InputError : public std::runtime_error {
 public:
  InputError(ErrorCode code, const std::string& message) : std::runtime_error(message), code_(code) {}
  /// A core precondition's error as the protocol's: its protocol_code, the same message.
  explicit InputError(const PreconditionError& e) : InputError(protocol_code(e.violation()), e.what()) {}
  ErrorCode code() const { return code_; }

 private:
  ErrorCode code_;
};

/// f(), with a PreconditionError of the core leaving as its InputError: for
/// callers that handle the protocol's errors only.
template <class F>
decltype(auto) with_input_errors(F&& f) {
  try {
    return std::forward<F>(f)();
  } catch (const PreconditionError& e) {
    throw InputError(e);
  }
}

// ---- input limits (too_large); the ops' own limits are beside them (ops_*) ----

/// Upper bound on the characters of one rational in input text. Larger inputs
/// are rejected with `too_large` instead of running for minutes.
inline constexpr std::size_t max_rational_chars = 512;

/// Lines longer than this many bytes (without the newline) get too_large.
inline constexpr std::size_t max_line_bytes = std::size_t(1) << 20;
/// Deeper nesting of JSON arrays/objects in one line gets too_large.
inline constexpr std::size_t max_json_depth = 64;

/// Upper bound on the vertices of an input polygon (larger: too_large).
inline constexpr std::size_t max_polygon_vertices = 10000;

/// At most this many contacts in one query. The exact force-closure test costs
/// O(k^3) big-number products: 16 contacts of 500-digit values take about 0.7 s
/// with mpq and 40 s with the cpp backend; 32 take 9 s with mpq.
inline constexpr std::size_t max_contacts = 16;

/// too_large unless `text`, the input text of a rational, has at most
/// max_rational_chars characters.
inline void check_rational_chars(std::string_view text) {
  if (text.size() > max_rational_chars)
    throw InputError(ErrorCode::too_large, "rational has " + std::to_string(text.size()) + " characters; the limit is " +
                                               std::to_string(max_rational_chars));
}

}  // namespace dexrot::io
