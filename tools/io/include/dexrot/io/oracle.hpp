// oracle.hpp - the JSON Lines oracle of SPEC 4 (`dexrot oracle`).
//
// One query object per line in, one answer line out, same order. A query is
// {"op": NAME, ...fields..., "id": ANY?}; an answer holds the op's out fields at
// the top level beside "op" and "id" (echoed when the query had them). A bad
// query gets {"id":..., "op":..., "error": {"code": CODE, "message": TEXT}}.
// Nothing a line contains makes these functions throw, crash or stop the stream.
// Protocol reference: tools/io/ORACLE.md.
#pragma once

#include "dexrot/io/errors.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dexrot::io {

/// The error code of a caught exception that is neither an InputError nor a
/// core PreconditionError: a bug.
inline constexpr std::string_view internal_code = "internal";

// ---- the op registry ----

/// Computes the out fields of one op from the whole query object. Reports bad
/// input by throwing dexrot::io::InputError, or a core PreconditionError
/// (answered with its protocol_code); must return a JSON object ("op" and
/// "id" are added by the caller). Any other exception is reported as internal.
using Handler = std::function<nlohmann::json(const nlohmann::json& query)>;

/// Adds (or replaces) the op `name`. The built-in ops are registered on first
/// use of the registry. Thread safe; register before answering for determinism.
void register_op(std::string name, Handler handler);
bool has_op(std::string_view name);
/// Names of all registered ops, sorted.
std::vector<std::string> op_names();

using OpFunction = nlohmann::json (*)(const nlohmann::json&);

/// A handler that runs `mpq` or `cpp` as the query's "backend" field asks
/// (the default, "fast", runs `mpq` for ops without a SmallRational build).
Handler on_backends(OpFunction mpq, OpFunction cpp);
/// The same with the SmallRational build `fast` for "fast" (the default).
Handler on_backends(OpFunction fast, OpFunction mpq, OpFunction cpp);

/// The exact backend a query asks for with its optional "backend" field:
/// "fast" (default, dexrot::SmallRational), "mpq" (GMP) or "cpp" (Boost
/// cpp_rational). Anything else: parse.
enum class Backend { fast, mpq, cpp };
Backend backend_of(const nlohmann::json& query);

// ---- answering ----

/// The answer object for one parsed query. Never throws.
nlohmann::json answer(const nlohmann::json& query);

/// One input line -> one compact answer line (no newline in it). Never throws.
/// A blank or whitespace-only line gets a parse error; a line longer than
/// max_line_bytes, or nested deeper than max_json_depth, gets too_large. The
/// query's top-level "id" comes back as the JSON text the line wrote for it
/// (numbers digit for digit, e.g. 1E2 or 18446744073709551616), with only the
/// whitespace between its tokens removed; the rest is nlohmann's compact dump.
std::string answer_line(std::string_view line);

/// Deepest nesting of JSON arrays and objects in `text` (outside strings): the
/// guard answer_line applies before parsing, as copying and printing parsed
/// JSON recurse once per level.
std::size_t json_nesting_depth(std::string_view text);

/// Throws dexrot::io::InputError(too_large) when json_nesting_depth(text) exceeds
/// max_json_depth (the oracle's check and message; `dexrot draw` applies it too).
void check_json_depth(std::string_view text);

/// `text` as one JSON value, with the oracle's checks and messages: too_large
/// when nested deeper than max_json_depth; parse for a NUL byte (nlohmann
/// would stop at it and parse the text before it) or malformed JSON. The
/// reader of every untrusted JSON text: oracle lines, `dexrot draw` files,
/// `dexrot merge` shard reports.
nlohmann::json parse_json_text(std::string_view text);

/// The JSON text of the top-level member `key` of the object `object_text`
/// (valid JSON), without the whitespace between its tokens: what answer_line
/// echoes for "id". The last one when the key repeats; nullopt when absent.
std::optional<std::string> raw_member_text(std::string_view object_text, std::string_view key);

/// How run_oracle ended.
struct StreamEnd {
  enum class Kind {
    eof,          ///< the input ended and every answer was written
    read_error,   ///< reading the input failed (e.g. EBADF, EISDIR)
    write_error,  ///< writing an answer failed (e.g. ENOSPC, EPIPE)
  };
  Kind kind = Kind::eof;
  std::string message;      ///< what failed, for one line on stderr ("" at eof)
  std::size_t answers = 0;  ///< answer lines written whole (run_oracle: and flushed)
  bool ok() const { return kind == Kind::eof; }
};

/// Reads lines until EOF; writes one answer line per input line (a final line
/// without '\n' counts; a '\r' right before the line's end is dropped, then
/// the length limit applies) and flushes after each (run_oracle_fd flushes less). Memory per line is bounded
/// by max_line_bytes. Stops at the first read error (an exception thrown by
/// in's buffer) or write error (`out` failing on the write or flush of an
/// answer) and reports it; never throws.
StreamEnd run_oracle(std::istream& in, std::ostream& out);

/// run_oracle on file descriptors, as `dexrot oracle` runs on 0 and 1: read(2)
/// and write(2), retried on EINTR; a non-blocking descriptor is waited on with
/// poll(2), so no answer is dropped. Answers are flushed only when no further
/// input is waiting (before a read(2) that poll(2) says would block) and at the
/// end, so an interactive caller gets each answer at once; after a write error
/// StreamEnd::answers counts the answers write(2) took whole before it (by
/// bytes, however many were buffered: a file on stdin never blocks). An I/O error (closed descriptor, directory,
/// disk full, EPIPE when SIGPIPE is ignored, ...) ends the run, its errno text
/// in the message. With SIGPIPE at its default, a closed reader kills the
/// process (quietly) on the next write.
StreamEnd run_oracle_fd(int in_fd, int out_fd);

/// All bytes of the file descriptor `fd` up to EOF, read like run_oracle_fd
/// reads (EINTR retried, a non-blocking fd polled). Throws std::system_error
/// on a read error.
std::string read_all_fd(int fd);

/// {"error": {"code": code, "message": message}}, plus "id"/"op" copied from
/// `query` when it is an object that has them (op only when it is a string).
nlohmann::json error_answer(std::string_view code, std::string_view message,
                            const nlohmann::json& query = nlohmann::json());

/// The error code of an answer, or "" for a successful answer.
std::string error_code_of(const nlohmann::json& answer);

/// True iff the answer reports an internal error (an exception other than
/// InputError and PreconditionError: a bug the fuzzers should report).
bool is_internal_error(const nlohmann::json& answer);

}  // namespace dexrot::io
