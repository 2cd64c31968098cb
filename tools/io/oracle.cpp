// oracle.cpp - the JSON Lines oracle (SPEC 4): registry, built-in ops, and the
// line/stream drivers. Protocol reference: tools/io/ORACLE.md.
#include "dexrot/io/oracle.hpp"

#include "dexrot/force_closure.hpp"
#include "dexrot/grip.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_blocking.hpp"
#include "dexrot/io/ops_containing.hpp"
#include "dexrot/io/ops_robust.hpp"
#include "dexrot/tracking.hpp"

#include <algorithm>
#include <istream>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>

namespace dexrot::io {

using nlohmann::json;

namespace {

// ---- built-in ops ----

/// Out fields of `motion` at one pose: u, R, G, X, sP, sQ.
template <class FT>
json motion_fields(const Grip<FT>& grip, const Pose<FT>& pose) {
  return {{"u", to_json(pose.u)},
          {"R", to_json(std::array<FT, 2>{pose.R.c, pose.R.s})},
          {"G", to_json(grip.grip_centre(pose))},
          {"X", to_json(grip.corner(pose))},
          {"sP", to_json(grip.s_P(pose))},
          {"sQ", to_json(grip.s_Q(pose))}};
}

/// motion - in: polygon, i, j, P, Q, t.
template <class FT>
json motion_op(const json& query) {
  Grip<FT> grip = grip_from_query<FT>(query);
  Pose<FT> pose = grip.pose_at(rational_field<FT>(query, "t"));
  return motion_fields(grip, pose);
}

/// track - motion plus k; adds M, sM, D, h2 (Lemma 2).
template <class FT>
json track_op(const json& query) {
  Grip<FT> grip = grip_from_query<FT>(query);
  long long k = index_field(query, "k");
  check_tracking_edge(grip, k);
  Pose<FT> pose = grip.pose_at(rational_field<FT>(query, "t"));
  TrackingState<FT> st = tracking_state(grip, static_cast<std::size_t>(k), pose);
  json out = motion_fields(grip, pose);
  out["M"] = to_json(st.M);
  out["sM"] = to_json(st.s_M);
  out["D"] = to_json(st.D);
  out["h2"] = to_json(st.h2);
  return out;
}

/// force_closure - in: contacts, polygon (needed by edge contacts). out:
/// force_closure, rank, wrenches, and unresisted when not force closure.
template <class FT>
json force_closure_op(const json& query) {
  std::optional<ConvexPolygon<FT>> poly;
  if (query.contains("polygon")) poly.emplace(polygon_field<FT>(query));
  std::vector<Wrench<FT>> wrenches;
  for (const auto& c : contacts_field<FT>(query, poly)) wrenches.push_back(contact_wrench(c));
  std::optional<Wrench<FT>> unresisted = unresisted_direction(wrenches);
  json out = {{"force_closure", !unresisted.has_value()}, {"rank", wrench_rank(wrenches)}, {"wrenches", to_json(wrenches)}};
  if (unresisted) out["unresisted"] = to_json(*unresisted);
  return out;
}

/// ops - out: ops, the sorted names of the registered ops.
json ops_op(const json&) { return {{"ops", op_names()}}; }

// ---- the registry ----

struct Registry {
  std::mutex mutex;
  std::map<std::string, Handler, std::less<>> ops;

  Registry() {
    ops["motion"] = on_backends(motion_op<Rational>, motion_op<CppRational>);
    ops["track"] = on_backends(track_op<Rational>, track_op<CppRational>);
    ops["force_closure"] = on_backends(force_closure_op<Rational>, force_closure_op<CppRational>);
    ops["ops"] = ops_op;
    ops["containing_triangles"] = containing_triangles_handler();
    ops["regions"] = regions_handler();
    ops["reach"] = reach_handler();
    ops["decide"] = decide_handler();
    ops["gait"] = gait_handler();
    ops["robust"] = robust_handler();
  }
};

}  // namespace

Handler on_backends(OpFunction mpq, OpFunction cpp) {
  return [mpq, cpp](const json& query) { return backend_of(query) == Backend::cpp ? cpp(query) : mpq(query); };
}

namespace {

Registry& registry() {
  static Registry r;
  return r;
}

std::optional<Handler> find_handler(std::string_view name) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  auto it = r.ops.find(name);
  if (it == r.ops.end()) return std::nullopt;
  return it->second;
}

// ---- answering ----

std::string join(const std::vector<std::string>& names) {
  std::string out;
  for (const auto& n : names) out += (out.empty() ? "" : ", ") + n;
  return out;
}

/// At most 64 bytes of untrusted text for a message.
std::string excerpt(std::string_view text) {
  return text.size() <= 64 ? std::string(text) : std::string(text.substr(0, 64)) + "...";
}

/// The op's answer with "op" and "id" added; throws what the handler throws.
json dispatch(const json& query) {
  if (!query.is_object())
    throw InputError(ErrorCode::parse, "a query must be a JSON object such as {\"op\": \"motion\", ...}; got " +
                                           describe_type(query));
  const json& op = require_field(query, "op");
  if (!op.is_string()) throw_parse("op", "expected the op name as a string such as \"motion\"; got " + describe_type(op));
  const std::string& name = op.get_ref<const std::string&>();
  std::optional<Handler> handler = find_handler(name);
  if (!handler)
    throw InputError(ErrorCode::unsupported, "unknown op \"" + excerpt(name) + "\"; supported ops: " + join(op_names()));
  json out = (*handler)(query);
  if (!out.is_object()) throw std::logic_error("op \"" + name + "\" returned " + describe_type(out) + ", not an object");
  out["op"] = name;
  if (query.contains("id")) out["id"] = query.at("id");
  return out;
}

std::string internal_message(std::string_view what) {
  return "internal error (a bug in dexrot; please report it with this query): " + std::string(what);
}

bool is_blank(std::string_view line) {
  return line.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos;
}

/// Deepest nesting of [ and { outside JSON strings (a cheap pre-parse guard:
/// copying and printing JSON values recurse).
std::size_t nesting_depth(std::string_view line) {
  std::size_t depth = 0, deepest = 0;
  bool in_string = false, escaped = false;
  for (char c : line) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
    } else if (c == '"') {
      in_string = true;
    } else if (c == '[' || c == '{') {
      deepest = std::max(deepest, ++depth);
    } else if ((c == ']' || c == '}') && depth > 0) {
      --depth;
    }
  }
  return deepest;
}

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string parse_error_message(const json::exception& e) {
  std::string_view what = e.what();
  std::size_t close = what.find("] ");
  return std::string(close == std::string_view::npos ? what : what.substr(close + 2));
}

json answer_for_text(std::string_view line) {
  const std::string too_large(code_name(ErrorCode::too_large)), parse(code_name(ErrorCode::parse));
  if (line.size() > max_line_bytes)
    return error_answer(too_large, "the line has more than " + std::to_string(max_line_bytes) + " bytes");
  if (is_blank(line))
    return error_answer(parse, "empty line: expected one JSON object per line, such as {\"op\": \"ops\"}");
  if (nesting_depth(line) > max_json_depth)
    return error_answer(too_large, "JSON nested deeper than " + std::to_string(max_json_depth) + " levels");
  json query;
  try {
    query = json::parse(line.data(), line.data() + line.size());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number such as 1e999
    return error_answer(parse, "malformed JSON: " + parse_error_message(e));
  }
  return answer(query);
}

/// Compact, one line; invalid UTF-8 (e.g. from a cut excerpt) becomes U+FFFD.
std::string dump_line(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

/// Reads one line of at most max_line_bytes + 1 stored bytes (the rest of a
/// longer line is skipped); false at EOF with nothing read.
bool read_bounded_line(std::istream& in, std::string& line) {
  using traits = std::istream::traits_type;
  line.clear();
  std::streambuf* buf = in.rdbuf();
  if (buf == nullptr) return false;
  bool any = false;
  for (traits::int_type c = buf->sbumpc(); !traits::eq_int_type(c, traits::eof()); c = buf->sbumpc()) {
    any = true;
    if (traits::to_char_type(c) == '\n') break;
    if (line.size() <= max_line_bytes) line.push_back(traits::to_char_type(c));
  }
  if (!any) in.setstate(std::ios::eofbit);
  if (!line.empty() && line.back() == '\r') line.pop_back();
  return any;
}

}  // namespace

void register_op(std::string name, Handler handler) {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  r.ops[std::move(name)] = std::move(handler);
}

bool has_op(std::string_view name) { return find_handler(name).has_value(); }

std::vector<std::string> op_names() {
  Registry& r = registry();
  std::lock_guard lock(r.mutex);
  std::vector<std::string> names;
  for (const auto& entry : r.ops) names.push_back(entry.first);
  return names;
}

Backend backend_of(const json& query) {
  if (!query.is_object() || !query.contains("backend")) return Backend::mpq;
  const json& b = query.at("backend");
  if (b == "mpq") return Backend::mpq;
  if (b == "cpp") return Backend::cpp;
  throw_parse("backend", "expected \"mpq\" or \"cpp\"; got " + (b.is_string() ? excerpt(b.get_ref<const std::string&>()) : describe_type(b)));
}

json error_answer(std::string_view code, std::string_view message, const json& query) {
  json out = {{"error", {{"code", code}, {"message", message}}}};
  if (query.is_object()) {
    if (query.contains("id")) out["id"] = query.at("id");
    if (query.contains("op") && query.at("op").is_string()) out["op"] = query.at("op");
  }
  return out;
}

json answer(const json& query) {
  try {
    return dispatch(query);
  } catch (const InputError& e) {
    return error_answer(code_name(e.code()), e.what(), query);
  } catch (const std::exception& e) {
    return error_answer(internal_code, internal_message(e.what()), query);
  } catch (...) {
    return error_answer(internal_code, internal_message("an exception that is not a std::exception"), query);
  }
}

std::string answer_line(std::string_view line) {
  try {
    return dump_line(answer_for_text(line));
  } catch (...) {  // only if building the answer itself fails (e.g. out of memory)
    return R"({"error":{"code":"internal","message":"internal error: could not build the answer"}})";
  }
}

void run_oracle(std::istream& in, std::ostream& out) {
  std::string line;
  while (read_bounded_line(in, line)) out << answer_line(line) << '\n' << std::flush;
}

std::string error_code_of(const json& answer) {
  if (!answer.is_object()) return "";
  auto it = answer.find("error");
  if (it == answer.end() || !it->is_object()) return "";
  auto code = it->find("code");
  return code != it->end() && code->is_string() ? code->get<std::string>() : "";
}

bool is_internal_error(const json& answer) { return error_code_of(answer) == internal_code; }

}  // namespace dexrot::io
