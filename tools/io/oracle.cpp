// oracle.cpp - the JSON Lines oracle (SPEC 4): registry, built-in ops, and the
// line/stream drivers. Protocol reference: tools/io/ORACLE.md.
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/budget.hpp"
#include "dexrot/io/grip_query.hpp"

#include "dexrot/force_closure.hpp"
#include "dexrot/grip.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_blocking.hpp"
#include "dexrot/io/ops_containing.hpp"
#include "dexrot/io/ops_friction.hpp"
#include "dexrot/io/ops_robust.hpp"
#include "dexrot/small_rational.hpp"
#include "dexrot/tracking.hpp"

#include <poll.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdint>
#include <deque>
#include <functional>
#include <istream>
#include <map>
#include <mutex>
#include <optional>
#include <ostream>
#include <stdexcept>
#include <streambuf>
#include <system_error>
#include <utility>

namespace dexrot::io {

using nlohmann::json;

namespace {

// ---- answers as text (motion, track) ----

/// The out fields of one answer as compact JSON text, member by member: the
/// line path (answer_for_text) writes them without building a JSON tree.
struct AnswerText {
  const json* query = nullptr;  ///< the query being answered; only its op writes here
  bool written = false;         ///< the op wrote its fields here (its returned JSON is empty)
  std::vector<std::pair<std::string_view, std::string>> members;

  template <class T>
  void put(std::string_view key, const T& value) {
    std::string text;
    append_json(text, value);
    members.emplace_back(key, std::move(text));
  }
};

/// The line path's sink for the query it answers (answer_for_text sets it).
thread_local AnswerText* text_sink = nullptr;

/// The out fields of an op as a JSON object, key by key.
struct JsonFields {
  json out = json::object();
  template <class T>
  void put(std::string_view key, const T& value) {
    out[std::string(key)] = to_json(value);
  }
};

/// Runs `fields(sink)` on the line path's text sink when it is answering this
/// very `query` (then returns an empty object), else builds the JSON object.
template <class Fields>
json emit_fields(const json& query, Fields&& fields) {
  if (text_sink != nullptr && text_sink->query == &query && !text_sink->written) {
    AnswerText& sink = *text_sink;
    sink.members.clear();
    fields(sink);
    sink.written = true;
    return json::object();
  }
  JsonFields j;
  fields(j);
  return std::move(j.out);
}

// ---- built-in ops ----

/// motion - in: polygon, i, j, P, Q, t (grip_query.hpp writes the fields).
template <class FT>
json motion_op(const json& query) {
  const CachedGrip<FT>& g = cached_grip<FT>(query);
  FT t = rational_field<FT>(query, "t");
  return emit_fields(query, [&](auto& out) { motion_answer(out, g, t); });
}

/// track - motion plus k; adds M, sM, D, h2 (Lemma 2).
template <class FT>
json track_op(const json& query) {
  const CachedGrip<FT>& g = cached_grip<FT>(query);
  long long k = index_field(query, "k");
  check_tracking_edge(g.grip, k);
  FT t = rational_field<FT>(query, "t");
  return emit_fields(query, [&](auto& out) { track_answer(out, g, k, t); });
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
    ops["motion"] = on_backends(motion_op<SmallRational>, motion_op<Rational>, motion_op<CppRational>);
    ops["track"] = on_backends(track_op<SmallRational>, track_op<Rational>, track_op<CppRational>);
    ops["force_closure"] =
        force_closure_with_friction(on_backends(force_closure_op<Rational>, force_closure_op<CppRational>));
    ops["critical_friction"] = critical_friction_handler();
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

Handler on_backends(OpFunction fast, OpFunction mpq, OpFunction cpp) {
  return [fast, mpq, cpp](const json& query) {
    switch (backend_of(query)) {
      case Backend::fast: return fast(query);
      case Backend::mpq: return mpq(query);
      case Backend::cpp: break;
    }
    return cpp(query);
  };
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
  backend_of(query);          // every op reads "backend" the same way (a bad one is parse, ops included)
  check_budget(name, query);  // too_large before any work when the estimate exceeds the budget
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

/// nlohmann's message without its "[json.exception.parse_error.101] " prefix.
std::string parse_error_message(const json::exception& e) {
  std::string_view what = e.what();
  std::size_t close = what.find("] ");
  return std::string(close == std::string_view::npos ? what : what.substr(close + 2));
}

// ---- the query's id, as written ----

bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

/// Whether the bytes of JSON text fed one by one lie inside a string literal
/// (escapes included): the one lexer of the scanners below.
struct StringTracker {
  bool in_string = false, escaped = false;
  /// Feeds c; true when c is structural (outside every string, not a quote).
  bool structural(char c) {
    if (in_string) {
      if (escaped) escaped = false;
      else if (c == '\\') escaped = true;
      else if (c == '"') in_string = false;
      return false;
    }
    if (c == '"') in_string = true;
    return !in_string;
  }
};

std::size_t skip_space(std::string_view s, std::size_t i) {
  while (i < s.size() && is_json_space(s[i])) ++i;
  return i;
}

/// The end of the JSON value that starts at s[i], in text known to be valid
/// JSON: past the closing quote or bracket, or at the byte ending a number or
/// literal. Iterative (the depth was checked, but nothing here recurses).
std::size_t skip_value(std::string_view s, std::size_t i) {
  std::size_t depth = 0;
  StringTracker str;
  for (; i < s.size(); ++i) {
    char c = s[i];
    const bool was_in_string = str.in_string;
    if (!str.structural(c)) {
      if (was_in_string && !str.in_string && depth == 0) return i + 1;  // a string value ended
      continue;
    }
    if (c == '[' || c == '{') {
      ++depth;
    } else if (c == ']' || c == '}') {
      if (depth == 0) return i;  // the end of the enclosing object: a number or literal ended here
      if (--depth == 0) return i + 1;
    } else if (depth == 0 && (c == ',' || is_json_space(c))) {
      return i;
    }
  }
  return s.size();
}

/// `text` without the whitespace between its tokens (strings are kept as written).
std::string without_space(std::string_view text) {
  std::string out;
  out.reserve(text.size());
  StringTracker str;
  for (char c : text)
    if (!(str.structural(c) && is_json_space(c))) out.push_back(c);
  return out;
}

/// True iff the JSON string literal `literal` (quotes included) spells `key`.
bool spells(std::string_view literal, std::string_view key) {
  if (literal.size() == key.size() + 2 && literal.substr(1, key.size()) == key) return true;
  if (literal.find('\\') == std::string_view::npos) return false;  // only an escape can spell it otherwise
  json decoded = json::parse(literal.begin(), literal.end(), nullptr, false);
  return decoded.is_string() && decoded.get_ref<const std::string&>() == key;
}

/// The text of the value of the top-level member `key` of the object in
/// `line` (valid JSON), the last one when the key repeats (as nlohmann keeps
/// the last); nullopt when there is none.
std::optional<std::string_view> member_text(std::string_view line, std::string_view key) {
  std::size_t i = 0;
  if (line.substr(0, 3) == "\xEF\xBB\xBF") i = 3;  // a UTF-8 byte order mark, which nlohmann skips
  i = skip_space(line, i);
  if (i >= line.size() || line[i] != '{') return std::nullopt;
  std::optional<std::string_view> found;
  i = skip_space(line, i + 1);
  while (i < line.size() && line[i] == '"') {
    std::size_t key_end = skip_value(line, i);
    std::string_view name = line.substr(i, key_end - i);
    i = skip_space(line, key_end);
    if (i >= line.size() || line[i] != ':') return std::nullopt;
    i = skip_space(line, i + 1);
    std::size_t value_end = skip_value(line, i);
    if (value_end == i) return std::nullopt;
    if (spells(name, key)) found = line.substr(i, value_end - i);
    i = skip_space(line, value_end);
    if (i >= line.size() || line[i] != ',') break;
    i = skip_space(line, i + 1);
  }
  return found;
}

/// An answer, and the text of the query's id to put in it verbatim; `text`
/// holds the op's fields when the op wrote them as text (answer is then
/// {"op": .., "id": ..} only).
struct TextAnswer {
  json answer;
  std::optional<std::string> id_text;
  AnswerText text;
};

/// Sets text_sink for one answer (reset on every exit).
struct SinkScope {
  explicit SinkScope(AnswerText& sink) : saved(std::exchange(text_sink, &sink)) {}
  ~SinkScope() { text_sink = saved; }
  SinkScope(const SinkScope&) = delete;
  SinkScope& operator=(const SinkScope&) = delete;
  AnswerText* saved;
};

TextAnswer answer_for_text(std::string_view line) {
  const std::string too_large(code_name(ErrorCode::too_large)), parse(code_name(ErrorCode::parse));
  if (line.size() > max_line_bytes)
    return {error_answer(too_large, "the line has more than " + std::to_string(max_line_bytes) + " bytes"), {}};
  if (is_blank(line))
    return {error_answer(parse, "empty line: expected one JSON object per line, such as {\"op\": \"ops\"}"), {}};
  json query;
  try {
    query = parse_json_text(line);
  } catch (const InputError& e) {  // nested too deep, a NUL byte, malformed JSON
    return {error_answer(code_name(e.code()), e.what()), {}};
  }
  TextAnswer out;
  out.text.query = &query;
  {
    SinkScope scope(out.text);
    out.answer = answer(query);
  }
  if (out.answer.contains("error")) out.text.written = false;  // an error after the fields: the error is the answer
  if (query.is_object() && query.contains("id"))
    if (std::optional<std::string_view> id = member_text(line, "id")) out.id_text = without_space(*id);
  return out;
}

/// Compact, one line; invalid UTF-8 (e.g. from a cut excerpt) becomes U+FFFD.
std::string dump_line(const json& value) { return value.dump(-1, ' ', false, json::error_handler_t::replace); }

/// dump_line(answer), but with `id_text` as the text of its "id" member: the
/// same bytes nlohmann writes for a compact object, member by member.
std::string dump_answer(TextAnswer& a) {
  if (!a.text.written && (!a.id_text || !a.answer.is_object() || !a.answer.contains("id"))) return dump_line(a.answer);
  // Member by member: the op's text fields (when it wrote them) with the
  // answer's own members, in nlohmann's (sorted) key order.
  auto& members = a.text.members;
  if (!a.text.written) members.clear();
  for (auto it = a.answer.begin(); it != a.answer.end(); ++it)
    members.emplace_back(it.key(), it.key() == "id" && a.id_text ? *a.id_text : dump_line(it.value()));
  std::sort(members.begin(), members.end(), [](const auto& x, const auto& y) { return x.first < y.first; });
  std::string out = "{";
  for (const auto& [key, text] : members) {
    if (out.size() > 1) out += ',';
    append_json_string(out, key);
    out += ':';
    out += text;
  }
  return out + "}";
}

// ---- the stream ----

/// Reads one line into `line`: its content, or, when the content is longer
/// than max_line_bytes, its first max_line_bytes + 1 bytes (the rest is read
/// and dropped, so answer_line says too_large). The content is the bytes
/// before the '\n' (or EOF), without one '\r' right before it: a '\r' is
/// dropped only there, and only after the whole line has been counted.
/// False at EOF with nothing read. Throws what `buf` throws.
bool read_bounded_line(std::streambuf& buf, std::string& line) {
  using traits = std::streambuf::traits_type;
  line.clear();
  bool any = false, last_cr = false;
  std::size_t length = 0;  // bytes before the '\n'
  for (traits::int_type c = buf.sbumpc(); !traits::eq_int_type(c, traits::eof()); c = buf.sbumpc()) {
    any = true;
    const char ch = traits::to_char_type(c);
    if (ch == '\n') break;
    ++length;
    last_cr = ch == '\r';
    if (line.size() < max_line_bytes + 2) line.push_back(ch);
  }
  const std::size_t content = length - (last_cr ? 1 : 0);
  if (content > max_line_bytes) line.resize(max_line_bytes + 1);
  else if (last_cr) line.pop_back();
  return any;
}

std::string what_of(std::exception_ptr e) {
  try {
    std::rethrow_exception(e);
  } catch (const std::exception& x) {
    return x.what();
  } catch (...) {
    return "an exception that is not a std::exception";
  }
}

/// Waits until `fd` is ready for `events` (POLLIN or POLLOUT); 0 or an errno.
int wait_for(int fd, short events) {
  pollfd p{fd, events, 0};
  while (::poll(&p, 1, -1) < 0)
    if (errno != EINTR) return errno;
  return 0;  // ready, or POLLERR / POLLHUP / POLLNVAL: the next read or write says which
}

/// read(2) on `fd` into `data`: > 0 bytes, or 0 at EOF. Retries on EINTR,
/// polls a non-blocking fd; throws std::system_error on an error.
std::size_t read_some(int fd, char* data, std::size_t size) {
  for (;;) {
    ssize_t n = ::read(fd, data, size);
    if (n >= 0) return static_cast<std::size_t>(n);
    int err = errno;
    if (err == EINTR) continue;
    if (err == EAGAIN || err == EWOULDBLOCK) err = wait_for(fd, POLLIN);
    if (err == 0) continue;
    throw std::system_error(std::error_code(err, std::generic_category()));
  }
}

/// True iff a read(2) on `fd` would not block now (data, EOF or an error).
bool readable_now(int fd) {
  pollfd p{fd, POLLIN, 0};
  return ::poll(&p, 1, 0) > 0;
}

/// An input buffer on a file descriptor (see read_some). When it has to read
/// and no input is waiting, it first calls the before_blocking hook, and ends
/// the input (EOF) if the hook returns false.
class FdInBuf : public std::streambuf {
 public:
  explicit FdInBuf(int fd) : fd_(fd) {}
  void before_blocking(std::function<bool()> hook) { hook_ = std::move(hook); }

 protected:
  int_type underflow() override {
    if (gptr() == egptr()) {
      if (hook_ && !readable_now(fd_) && !hook_()) return traits_type::eof();  // the caller may wait for answers
      std::size_t n = read_some(fd_, data_, sizeof data_);
      if (n == 0) return traits_type::eof();
      setg(data_, data_, data_ + n);
    }
    return traits_type::to_int_type(*gptr());
  }

 private:
  int fd_;
  std::function<bool()> hook_;
  char data_[1 << 16];
};

/// An output buffer on a file descriptor: write(2) until all is written,
/// retrying on EINTR and polling a non-blocking fd; the first error is kept
/// (error()) and fails every later write.
class FdOutBuf : public std::streambuf {
 public:
  explicit FdOutBuf(int fd) : fd_(fd) { setp(data_, data_ + sizeof data_); }
  int error() const { return error_; }
  /// Bytes write(2) took so far (the reader may have them; what is still buffered is not counted).
  std::uint64_t written() const { return written_; }

 protected:
  int_type overflow(int_type c) override {
    if (!drain()) return traits_type::eof();
    if (!traits_type::eq_int_type(c, traits_type::eof())) {
      *pptr() = traits_type::to_char_type(c);
      pbump(1);
    }
    return traits_type::not_eof(c);
  }
  int sync() override { return drain() ? 0 : -1; }

 private:
  bool drain() {
    const char* p = pbase();
    const char* stop = pptr();
    while (error_ == 0 && p < stop) {
      ssize_t n = ::write(fd_, p, static_cast<std::size_t>(stop - p));
      if (n > 0) {
        p += n;
        written_ += static_cast<std::uint64_t>(n);
        continue;
      }
      int err = n == 0 ? EIO : errno;
      if (err == EINTR) continue;
      if (err == EAGAIN || err == EWOULDBLOCK) err = wait_for(fd_, POLLOUT);
      error_ = err;
    }
    setp(data_, data_ + sizeof data_);
    return error_ == 0;
  }

  int fd_;
  int error_ = 0;
  std::uint64_t written_ = 0;
  char data_[1 << 16];
};

/// run_oracle, with `write_detail` saying why a write failed. With `fd_in`
/// and `fd_out` (the buffers under `in` and `out`), answers are flushed only
/// before a read that would block and at the end; otherwise after each answer.
/// StreamEnd::answers counts the answers whose every byte was written: on the
/// descriptors, by the bytes write(2) took (fd_out->written()), so a write
/// error names the first answer the reader did not get whole, however many
/// answers were buffered before it (issue 20 item 5: a file on stdin never
/// blocks, so nothing is flushed until the 64 KiB buffer fills).
StreamEnd run_stream(std::istream& in, std::ostream& out, const std::function<std::string()>& write_detail,
                     FdInBuf* fd_in = nullptr, const FdOutBuf* fd_out = nullptr) {
  StreamEnd end;
  std::uint64_t queued = 0;           // bytes of the answers given to `out` (fd_in only)
  std::deque<std::uint64_t> pending;  // where each answer not yet counted ends, in `queued` bytes (fd_in only)
  bool write_failed = false;
  auto settle = [&] {  // counts the answers the descriptor took whole
    const std::uint64_t taken = fd_out != nullptr ? fd_out->written() : (write_failed ? 0 : queued);
    while (!pending.empty() && pending.front() <= taken) {
      pending.pop_front();
      ++end.answers;
    }
  };
  auto flush = [&] {
    if (write_failed || pending.empty()) return;
    try {
      out.flush();
      write_failed = out.fail();
    } catch (...) {  // `out` has exceptions enabled
      write_failed = true;
    }
    settle();
  };
  auto write_error = [&] {
    settle();
    end.kind = StreamEnd::Kind::write_error;
    end.message = "cannot write the answer to line " + std::to_string(end.answers + 1) + ": " + write_detail();
    return end;
  };
  if (fd_in != nullptr) fd_in->before_blocking([&] {
      flush();
      return !write_failed;  // stop reading once an answer cannot be written
    });
  std::streambuf* buf = in.rdbuf();
  std::string line;
  while (buf != nullptr) {
    bool got = false;
    try {
      got = read_bounded_line(*buf, line);
    } catch (...) {
      if (fd_in != nullptr) fd_in->before_blocking(nullptr);
      flush();
      if (write_failed) return write_error();
      end.kind = StreamEnd::Kind::read_error;
      end.message = "cannot read line " + std::to_string(end.answers + 1) + " of the input: " +
                    what_of(std::current_exception());
      return end;
    }
    if (write_failed) break;  // a flush before a blocking read failed
    if (!got) break;
    const std::string answer = answer_line(line);
    try {
      out << answer << '\n';
      if (fd_in == nullptr) out << std::flush;
      write_failed = out.fail();
    } catch (...) {  // `out` has exceptions enabled
      write_failed = true;
    }
    if (fd_in != nullptr) {
      queued += answer.size() + 1;
      pending.push_back(queued);
      settle();
    }
    if (write_failed) break;
    if (fd_in == nullptr) ++end.answers;
  }
  if (fd_in != nullptr) fd_in->before_blocking(nullptr);
  flush();
  if (write_failed) return write_error();
  try {
    in.setstate(std::ios::eofbit);
  } catch (...) {  // `in` has exceptions enabled
  }
  return end;
}

}  // namespace

std::optional<std::string> raw_member_text(std::string_view object_text, std::string_view key) {
  auto t = member_text(object_text, key);
  if (!t) return std::nullopt;
  return without_space(*t);
}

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
  if (!query.is_object() || !query.contains("backend")) return Backend::fast;
  const json& b = query.at("backend");
  if (b == "fast") return Backend::fast;
  if (b == "mpq") return Backend::mpq;
  if (b == "cpp") return Backend::cpp;
  throw_parse("backend", "expected \"fast\", \"mpq\" or \"cpp\"; got " + (b.is_string() ? excerpt(b.get_ref<const std::string&>()) : describe_type(b)));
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
  } catch (const PreconditionError& e) {  // a core precondition: its protocol code, the core's message
    return error_answer(code_name(protocol_code(e.violation())), e.what(), query);
  } catch (const std::exception& e) {
    return error_answer(internal_code, internal_message(e.what()), query);
  } catch (...) {
    return error_answer(internal_code, internal_message("an exception that is not a std::exception"), query);
  }
}

std::string answer_line(std::string_view line) {
  try {
    // motion and track of the plain shape without a JSON tree (grip_query.hpp); everything else below.
    if (line.size() <= max_line_bytes)
      if (std::optional<std::string> fast = grip_answer_line(line)) return std::move(*fast);
    TextAnswer a = answer_for_text(line);
    return dump_answer(a);
  } catch (...) {  // only if building the answer itself fails (e.g. out of memory)
    return R"({"error":{"code":"internal","message":"internal error: could not build the answer"}})";
  }
}

std::size_t json_nesting_depth(std::string_view text) {
  std::size_t depth = 0, deepest = 0;
  StringTracker str;
  for (char c : text) {
    if (!str.structural(c)) continue;
    if (c == '[' || c == '{') deepest = std::max(deepest, ++depth);
    else if ((c == ']' || c == '}') && depth > 0) --depth;
  }
  return deepest;
}

void check_json_depth(std::string_view text) {
  if (json_nesting_depth(text) > max_json_depth)
    throw InputError(ErrorCode::too_large, "JSON nested deeper than " + std::to_string(max_json_depth) + " levels");
}

json parse_json_text(std::string_view text) {
  check_json_depth(text);
  // nlohmann's lexer takes a NUL byte for the end of the input and would
  // answer the JSON before it: the text is one JSON value, NUL is not JSON.
  if (std::size_t nul = text.find('\0'); nul != std::string_view::npos)
    throw InputError(ErrorCode::parse, "malformed JSON: a NUL byte at byte " + std::to_string(nul + 1) +
                                           " (JSON text has no NUL outside a string's \\u0000 escape)");
  try {
    return json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {  // parse_error, or out_of_range for a number such as 1e999
    throw InputError(ErrorCode::parse, "malformed JSON: " + parse_error_message(e));
  }
}

StreamEnd run_oracle(std::istream& in, std::ostream& out) {
  return run_stream(in, out, [] { return std::string("the output stream failed"); });
}

StreamEnd run_oracle_fd(int in_fd, int out_fd) {
  FdInBuf in_buf(in_fd);
  FdOutBuf out_buf(out_fd);
  std::istream in(&in_buf);
  std::ostream out(&out_buf);
  return run_stream(
      in, out,
      [&out_buf] {
        int err = out_buf.error();
        if (err == 0) return std::string("the output stream failed");
        std::string text = std::generic_category().message(err);
        return err == EPIPE ? text + " (the reader closed the pipe)" : text;
      },
      &in_buf, &out_buf);
}

std::string read_all_fd(int fd) {
  std::string text;
  char data[1 << 16];
  while (std::size_t n = read_some(fd, data, sizeof data)) text.append(data, n);
  return text;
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
