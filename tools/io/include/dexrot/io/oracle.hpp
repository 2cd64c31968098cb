// oracle.hpp - the JSON Lines oracle of SPEC 4 (`dexrot oracle`).
//
// One query object per line in, one answer line out, same order. A query is
// {"op": NAME, ...fields..., "id": ANY?}; an answer holds the op's out fields at
// the top level beside "op" and "id" (echoed when the query had them). A bad
// query gets {"id":..., "op":..., "error": {"code": CODE, "message": TEXT}}.
// Nothing a line contains makes these functions throw, crash or stop the stream.
// Protocol reference: tools/io/ORACLE.md.
#pragma once

#include <nlohmann/json.hpp>

#include <cstddef>
#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>
#include <vector>

namespace dexrot::io {

/// Lines longer than this many bytes (without the newline) get too_large.
inline constexpr std::size_t max_line_bytes = std::size_t(1) << 20;
/// Deeper nesting of JSON arrays/objects in one line gets too_large.
inline constexpr std::size_t max_json_depth = 64;

/// The error code of a caught exception that is not an InputError: a bug.
inline constexpr std::string_view internal_code = "internal";

// ---- the op registry ----

/// Computes the out fields of one op from the whole query object. Reports bad
/// input by throwing dexrot::InputError; must return a JSON object ("op" and
/// "id" are added by the caller). Any other exception is reported as internal.
using Handler = std::function<nlohmann::json(const nlohmann::json& query)>;

/// Adds (or replaces) the op `name`. The built-in ops are registered on first
/// use of the registry. Thread safe; register before answering for determinism.
void register_op(std::string name, Handler handler);
bool has_op(std::string_view name);
/// Names of all registered ops, sorted.
std::vector<std::string> op_names();

using OpFunction = nlohmann::json (*)(const nlohmann::json&);

/// A handler that runs `mpq` or `cpp` as the query's "backend" field asks.
Handler on_backends(OpFunction mpq, OpFunction cpp);

/// The exact backend a query asks for with its optional "backend" field:
/// "mpq" (default, GMP) or "cpp" (Boost cpp_rational). Anything else: parse.
enum class Backend { mpq, cpp };
Backend backend_of(const nlohmann::json& query);

// ---- answering ----

/// The answer object for one parsed query. Never throws.
nlohmann::json answer(const nlohmann::json& query);

/// One input line -> one compact answer line (no newline in it). Never throws.
/// A blank or whitespace-only line gets a parse error; a line longer than
/// max_line_bytes, or nested deeper than max_json_depth, gets too_large.
std::string answer_line(std::string_view line);

/// Reads lines until EOF; writes one answer line per input line (a final line
/// without '\n' counts; a trailing '\r' is dropped) and flushes after each.
/// Memory per line is bounded by max_line_bytes.
void run_oracle(std::istream& in, std::ostream& out);

/// {"error": {"code": code, "message": message}}, plus "id"/"op" copied from
/// `query` when it is an object that has them (op only when it is a string).
nlohmann::json error_answer(std::string_view code, std::string_view message,
                            const nlohmann::json& query = nlohmann::json());

/// The error code of an answer, or "" for a successful answer.
std::string error_code_of(const nlohmann::json& answer);

/// True iff the answer reports an internal error (an exception other than
/// dexrot::InputError: a bug the fuzzers should report).
bool is_internal_error(const nlohmann::json& answer);

}  // namespace dexrot::io
