// grip_query.cpp - the plain-shape reader of motion/track lines and their
// answer as text (grip_query.hpp).
#include "dexrot/io/grip_query.hpp"

#include "dexrot/small_rational.hpp"

#include <algorithm>
#include <charconv>

namespace dexrot::io {

void TextFields::append_object(std::string& out) {
  std::sort(members_.begin(), members_.end(), [](const Member& a, const Member& b) { return a.key < b.key; });
  out += '{';
  bool first = true;
  for (const Member& m : members_) {
    if (!first) out += ',';
    first = false;
    out += '"';
    out += m.key;  // the ops' own keys: nothing to escape
    out += "\":";
    out.append(buffer_, m.begin, m.end - m.begin);
  }
  out += '}';
}

bool is_plain_rational(std::string_view s) {
  std::size_t i = !s.empty() && s[0] == '-' ? 1 : 0;
  auto digits = [&] {
    const std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > start && i - start <= 18;
  };
  if (!digits()) return false;
  if (i == s.size()) return true;
  if (s[i++] != '/') return false;
  const std::size_t den = i;
  if (!digits() || i != s.size()) return false;
  return s.substr(den).find_first_not_of('0') != std::string_view::npos;  // a nonzero denominator
}

namespace {

/// A cursor over the line; every reader returns false on anything but the plain shape.
struct Reader {
  std::string_view s;
  std::size_t i = 0;

  void space() {
    while (i < s.size() && (s[i] == ' ' || s[i] == '\t' || s[i] == '\n' || s[i] == '\r')) ++i;
  }
  bool eat(char c) {
    space();
    if (i >= s.size() || s[i] != c) return false;
    ++i;
    return true;
  }
  /// A string literal of printable ASCII without escapes; `inner` gets its content.
  bool plain_string(std::string_view& inner) {
    space();
    if (i >= s.size() || s[i] != '"') return false;
    const std::size_t start = ++i;
    while (i < s.size() && s[i] != '"') {
      const unsigned char c = static_cast<unsigned char>(s[i]);
      if (c < 0x20 || c >= 0x7f || c == '\\') return false;
      ++i;
    }
    if (i >= s.size()) return false;
    inner = s.substr(start, i - start);
    ++i;
    return true;
  }
  /// A JSON integer literal (-?(0|[1-9][0-9]*)) of at most `max_digits` digits.
  bool integer_text(std::string_view& text, std::size_t max_digits) {
    space();
    const std::size_t start = i;
    if (i < s.size() && s[i] == '-') ++i;
    const std::size_t first = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    const std::size_t n = i - first;
    if (n == 0 || n > max_digits || (n > 1 && s[first] == '0')) return false;
    if (i < s.size() && (s[i] == '.' || s[i] == 'e' || s[i] == 'E')) return false;  // a float: the JSON path says why
    text = s.substr(start, i - start);
    return true;
  }
  bool integer(long long& out) {
    std::string_view text;
    if (!integer_text(text, 18)) return false;
    std::from_chars(text.data(), text.data() + text.size(), out);
    return true;
  }
  bool rational(SmallRational& out) {
    space();
    if (i < s.size() && s[i] == '"') {
      std::string_view text;
      if (!plain_string(text) || !is_plain_rational(text)) return false;
      out = parse_rational<SmallRational>(text);
      return true;
    }
    long long v = 0;
    if (!integer(v)) return false;
    out = SmallRational(v);
    return true;
  }
  bool point(Point2<SmallRational>& p) { return eat('[') && rational(p.x) && eat(',') && rational(p.y) && eat(']'); }
  bool polygon(std::vector<Point2<SmallRational>>& v) {
    if (!eat('[')) return false;
    v.clear();
    do {
      if (v.size() == max_polygon_vertices) return false;
      v.emplace_back();
      if (!point(v.back())) return false;
    } while (eat(','));
    return eat(']');
  }
};

}  // namespace

std::optional<GripLine> read_grip_line(std::string_view line) {
  Reader r{line};
  GripLine out;
  GripQuery<SmallRational>& q = out.query;
  enum Field { op, id, polygon, i, j, k, P, Q, t, count };
  constexpr std::array<std::string_view, count> names{"op", "id", "polygon", "i", "j", "k", "P", "Q", "t"};
  std::array<bool, count> seen{};
  if (!r.eat('{')) return std::nullopt;
  do {
    std::string_view key;
    if (!r.plain_string(key) || !r.eat(':')) return std::nullopt;
    const auto at = std::find(names.begin(), names.end(), key);
    if (at == names.end()) return std::nullopt;  // another field (backend, budget, ...): the JSON path
    const auto f = static_cast<Field>(at - names.begin());
    if (seen[f]) return std::nullopt;  // a repeated key: the JSON path keeps the last
    seen[f] = true;
    bool ok = false;
    switch (f) {
      case op: {
        std::string_view name;
        ok = r.plain_string(name) && (name == "motion" || name == "track");
        q.op = name == "track" ? GripOp::track : GripOp::motion;
        break;
      }
      case id: {  // its text as written (a string literal with its quotes), as the JSON path echoes it
        r.space();
        const std::size_t start = r.i;
        std::string_view inner;
        ok = start < line.size() && line[start] == '"' ? r.plain_string(inner) : r.integer_text(inner, 19);
        out.id_text = line.substr(start, r.i - start);
        break;
      }
      case polygon: ok = r.polygon(q.polygon); break;
      case i: ok = r.integer(q.i); break;
      case j: ok = r.integer(q.j); break;
      case k: ok = r.integer(q.k); break;
      case P: ok = r.point(q.P); break;
      case Q: ok = r.point(q.Q); break;
      case t: ok = r.rational(q.t); break;
      case count: break;
    }
    if (!ok) return std::nullopt;
  } while (r.eat(','));
  if (!r.eat('}')) return std::nullopt;
  r.space();
  if (r.i != line.size()) return std::nullopt;
  if (!seen[op] || !seen[polygon] || !seen[i] || !seen[j] || !seen[P] || !seen[Q] || !seen[t]) return std::nullopt;
  if (seen[k] != (q.op == GripOp::track)) return std::nullopt;  // motion with a k: the JSON path (which ignores it)
  return out;
}

std::optional<std::string> grip_answer_line(std::string_view line) {
  std::optional<GripLine> g = read_grip_line(line);
  if (!g) return std::nullopt;
  thread_local TextFields fields;
  fields.clear();
  if (!answer_grip_query(g->query, fields)) return std::nullopt;
  if (!g->id_text.empty()) fields.put_text("id", g->id_text);
  fields.put_text("op", g->query.op == GripOp::track ? "\"track\"" : "\"motion\"");
  std::string out;
  out.reserve(256);
  fields.append_object(out);
  return out;
}

}  // namespace dexrot::io
