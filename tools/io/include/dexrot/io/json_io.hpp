// json_io.hpp - exact values to and from JSON (SPEC 4: rationals, points,
// polygons, edge indices, and the query fields built from them).
//
// Rationals travel as JSON strings ("-3/4", "5", "0.125"); JSON integers are
// accepted on input. JSON numbers with a fraction or an exponent are refused:
// a JSON reader may already have rounded them. Output is always a string in
// lowest terms ("p/q", or "p" when q = 1). Every rejected value throws
// dexrot::io::InputError whose message names the offending field (a core
// precondition error becomes the InputError of its protocol code).
//
// The templates run on any exact backend (dexrot::Rational, dexrot::CppRational).
#pragma once

#include "dexrot/field.hpp"
#include "dexrot/force_closure.hpp"
#include "dexrot/grip.hpp"
#include "dexrot/grip_closed_form.hpp"
#include "dexrot/io/errors.hpp"
#include "dexrot/multiquadratic.hpp"
#include "dexrot/polygon.hpp"
#include "dexrot/vec2.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <charconv>
#include <optional>
#include <utility>
#include <boost/multiprecision/number.hpp>
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <vector>

namespace dexrot {
class SmallRational;
}

namespace dexrot::io {

// ---- non-template helpers (json_io.cpp) ----

/// "a string", "an integer", "a floating-point number", "an array", ... for messages.
std::string describe_type(const nlohmann::json& value);

/// InputError(parse) with the message `field "<field>": <what>`.
[[noreturn]] void throw_parse(std::string_view field, std::string_view what);

/// The same error with `field "<field>": ` put in front of its message.
InputError in_field(std::string_view field, const InputError& error);

/// query[name]; InputError(parse) when query has no such member.
/// Precondition: query is a JSON object.
const nlohmann::json& require_field(const nlohmann::json& query, std::string_view name);

/// True iff the object has member `name`.
bool has_field(const nlohmann::json& query, std::string_view name);

/// An edge index: a JSON integer only (strings, floats, booleans: parse). The
/// range is the core's business (bad_index); integers beyond long long are
/// reported as bad_index here.
long long index_from_json(const nlohmann::json& value, std::string_view field);

/// Names for messages: "polygon[3]", "contacts[1].point".
std::string element_path(std::string_view array_field, std::size_t index);
std::string member_path(std::string_view object_field, std::string_view member);

// ---- exact text ----

// ---- from JSON ----

/// A rational: a JSON string in the grammar of dexrot::parse_rational (decimal
/// digits only: leading zeros are not octal) of at most max_rational_chars
/// characters (else too_large), or a
/// JSON integer. Floats, booleans, null, arrays and objects: InputError(parse).
template <class FT>
FT rational_from_json(const nlohmann::json& value, std::string_view field) {
  if (value.is_string()) {
    const std::string& text = value.get_ref<const std::string&>();
    try {
      check_rational_chars(text);
      return with_input_errors([&] { return parse_rational<FT>(text); });
    } catch (const InputError& e) {
      throw in_field(field, e);
    }
  }
  if (value.is_number_integer() && !value.is_number_unsigned()) return FT(value.get<std::int64_t>());
  if (value.is_number_unsigned()) return FT(value.get<std::uint64_t>());
  if (value.is_number_float())
    throw_parse(field,
                "got a floating-point JSON number, which may already have been rounded (numbers with a "
                "fraction, an exponent or more than 64 bits are read as floats); write the exact value as a "
                "string such as \"1/3\" or \"0.2\"");
  throw_parse(field, "expected a rational: a string such as \"1/3\", \"-2\" or \"0.125\", or a JSON integer; got " +
                         describe_type(value));
}

/// A point [x, y] of two rationals.
template <class FT>
Point2<FT> point_from_json(const nlohmann::json& value, std::string_view field) {
  if (!value.is_array() || value.size() != 2)
    throw_parse(field, "expected a point [x, y] (an array of two rationals); got " + describe_type(value) +
                           (value.is_array() ? " of " + std::to_string(value.size()) + " elements" : ""));
  return {rational_from_json<FT>(value[0], element_path(field, 0)),
          rational_from_json<FT>(value[1], element_path(field, 1))};
}

/// A validated polygon: an array of at least three points, strictly convex and
/// counterclockwise. Codes: parse, too_large (> max_polygon_vertices),
/// degenerate / not_convex / not_ccw (from ConvexPolygon).
template <class FT>
ConvexPolygon<FT> polygon_from_json(const nlohmann::json& value, std::string_view field = "polygon") {
  if (!value.is_array())
    throw_parse(field, "expected a polygon: an array of points [[x0, y0], [x1, y1], ...] listed counterclockwise; got " +
                           describe_type(value));
  if (value.size() > max_polygon_vertices)
    throw in_field(field, InputError(ErrorCode::too_large, "the polygon has " + std::to_string(value.size()) +
                                                               " vertices; the limit is " +
                                                               std::to_string(max_polygon_vertices)));
  std::vector<Point2<FT>> vertices;
  vertices.reserve(value.size());
  for (std::size_t a = 0; a < value.size(); ++a) vertices.push_back(point_from_json<FT>(value[a], element_path(field, a)));
  try {
    return ConvexPolygon<FT>(std::move(vertices));
  } catch (const PreconditionError& e) {
    throw in_field(field, InputError(e));
  }
}

// ---- to JSON ----

/// A rational as a JSON string in lowest terms: "p/q", or "p" when q = 1.
template <class FT>
  requires boost::multiprecision::is_number<FT>::value
nlohmann::json to_json(const FT& x) {
  return to_text(x);
}
/// The same for SmallRational (small_rational.hpp; declared here only, so
/// that this header does not pull it in).
template <class FT>
  requires std::is_same_v<FT, SmallRational>
nlohmann::json to_json(const FT& x) {
  return x.text();
}

/// An element of a multiquadratic field (the gait's body frame on irrational
/// lengths) as RootSpan's text: "3/2", "1/2 - 3/4*sqrt(7) + sqrt(10)".
template <class FT>
nlohmann::json to_json(const Multiquadratic<FT>& x) {
  return x.text();
}

/// A point or vector as [x, y].
template <class FT>
nlohmann::json to_json(const Vec2<FT>& p) {
  return nlohmann::json::array({to_json(p.x), to_json(p.y)});
}

/// A fixed-size tuple of rationals (a wrench, a rotation [cos, sin]) as an array.
template <class FT, std::size_t N>
nlohmann::json to_json(const std::array<FT, N>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : values) out.push_back(to_json(v));
  return out;
}

/// A list of points (or of any of the above) as an array.
template <class T>
nlohmann::json to_json(const std::vector<T>& values) {
  nlohmann::json out = nlohmann::json::array();
  for (const auto& v : values) out.push_back(to_json(v));
  return out;
}

/// A point for messages: "(x, y)".
/// An exact angle as {"z": [x, y], "turns": k} (k 2pi + arg z, arg in [0, 2pi)),
/// z the primitive integer vector of its direction (one angle, one printed form).
template <class FT>
nlohmann::json to_json(const AngleValue<FT>& a) {
  return {{"z", to_json(primitive_direction(a.z))}, {"turns", a.turns}};
}

/// too_large when the query's "polygon" has more than `limit` vertices
/// (checked before the polygon itself: the op's cost grows with n).
inline void limit_vertices(const nlohmann::json& query, std::string_view op, std::size_t limit) {
  const nlohmann::json& field = require_field(query, "polygon");
  if (field.is_array() && field.size() > limit)
    throw InputError(ErrorCode::too_large, "field \"polygon\": " + std::string(op) + " takes at most " +
                                               std::to_string(limit) + " vertices");
}

template <class FT>
std::string point_text(const Vec2<FT>& p) {
  return "(" + to_text(p.x) + ", " + to_text(p.y) + ")";
}

// ---- query fields (the query is a JSON object; missing member: parse) ----

template <class FT>
FT rational_field(const nlohmann::json& query, std::string_view name) {
  return rational_from_json<FT>(require_field(query, name), name);
}

template <class FT>
Point2<FT> point_field(const nlohmann::json& query, std::string_view name) {
  return point_from_json<FT>(require_field(query, name), name);
}

template <class FT>
ConvexPolygon<FT> polygon_field(const nlohmann::json& query, std::string_view name = "polygon") {
  return polygon_from_json<FT>(require_field(query, name), name);
}

inline long long index_field(const nlohmann::json& query, std::string_view name) {
  return index_from_json(require_field(query, name), name);
}

/// The two fixed fingers of SPEC 1 from the query fields polygon, i, j, P, Q.
/// Codes: those of the fields, then bad_index, parallel_edges, not_on_edge (core Grip).
template <class FT>
Grip<FT> grip_from_query(const nlohmann::json& query) {
  ConvexPolygon<FT> poly = polygon_field<FT>(query);
  long long i = index_field(query, "i"), j = index_field(query, "j");
  Point2<FT> P = point_field<FT>(query, "P"), Q = point_field<FT>(query, "Q");
  try {
    return Grip<FT>(poly, i, j, std::move(P), std::move(Q));
  } catch (const PreconditionError& e) {
    if (e.violation() != Violation::not_on_edge) throw InputError(e);
    auto edge = [&](long long e) {  // indices are valid once not_on_edge is reported
      auto a = static_cast<std::size_t>(e);
      return "e_" + std::to_string(e) + " runs from " + point_text(poly.vertex(a)) + " to " +
             point_text(poly.vertex(a + 1));
    };
    throw InputError(ErrorCode::not_on_edge,
                     std::string(e.what()) + " at the reference pose (" + edge(i) + ", " + edge(j) + ")");
  }
}

/// A validated grip with the constants of its closed forms
/// (grip_closed_form.hpp), and those of the last tracking edge asked for.
template <class FT>
struct CachedGrip {
  explicit CachedGrip(Grip<FT> g) : grip(std::move(g)), constants(grip_constants(grip)) {}

  /// The constants of tracking edge k (k != i, j), kept while k repeats.
  const TrackingConstants<FT>& tracking(std::size_t k) const {
    if (!last_tracking || last_tracking->k != k) last_tracking = tracking_constants(grip, constants, k);
    return *last_tracking;
  }

  Grip<FT> grip;
  GripConstants<FT> constants;

 private:
  mutable std::optional<TrackingConstants<FT>> last_tracking;
};

/// How often the grip cache of FT (this thread) reused its entry (hits) or
/// built a grip (misses: grips built, and grips the JSON path rejected; a
/// query the fast path of grip_query.hpp gives up on is counted once, by the
/// JSON path that answers it).
struct GripCacheCounts {
  std::size_t hits = 0, misses = 0;
};
template <class FT>
GripCacheCounts& grip_cache_counts() {
  thread_local GripCacheCounts counts;
  return counts;
}

/// The grip cache's one entry per thread and field type FT: the last grip
/// built, keyed by its own values (polygon, i, j, P, Q). Shared by the JSON
/// path (cached_grip(json)) and the fast path (grip_query.hpp).
template <class FT>
std::optional<CachedGrip<FT>>& grip_cache_entry() {
  thread_local std::optional<CachedGrip<FT>> last;
  return last;
}

/// True iff the entry holds the grip of exactly these values.
template <class FT>
bool grip_cache_holds(const std::vector<Point2<FT>>& polygon, long long i, long long j, const Point2<FT>& P,
                      const Point2<FT>& Q) {
  const std::optional<CachedGrip<FT>>& last = grip_cache_entry<FT>();
  if (!last) return false;
  const Grip<FT>& g = last->grip;
  return static_cast<long long>(g.i()) == i && static_cast<long long>(g.j()) == j && g.P() == P && g.Q() == Q &&
         g.polygon().vertices() == polygon;
}

/// grip_from_query, reused while consecutive queries (of one thread) give
/// the fields polygon, i, j, P, Q the same values (ORACLE.md, "Repeated
/// grips"): the planner's loop over t. One entry per field type FT, so the
/// backend is part of the key. A query whose fields do not read cleanly, or
/// whose grip fails, empties the entry and throws what grip_from_query throws
/// (in its order of checks); a hit returns what grip_from_query would build,
/// so no answer changes. The reference is valid until the thread's next call.
template <class FT>
const CachedGrip<FT>& cached_grip(const nlohmann::json& query) {
  std::optional<CachedGrip<FT>>& last = grip_cache_entry<FT>();
  if (last) {
    bool hit = false;
    try {  // the key's values; anything that does not read is a miss (grip_from_query below says why)
      const nlohmann::json& poly = require_field(query, "polygon");
      if (poly.is_array() && poly.size() == last->grip.polygon().size()) {
        std::vector<Point2<FT>> vertices;
        vertices.reserve(poly.size());
        for (std::size_t a = 0; a < poly.size(); ++a) vertices.push_back(point_from_json<FT>(poly[a], "polygon"));
        hit = grip_cache_holds<FT>(vertices, index_field(query, "i"), index_field(query, "j"), point_field<FT>(query, "P"),
                                   point_field<FT>(query, "Q"));
      }
    } catch (const InputError&) {
    } catch (const PreconditionError&) {
    }
    if (hit) {
      ++grip_cache_counts<FT>().hits;
      return *last;
    }
  }
  ++grip_cache_counts<FT>().misses;
  last.reset();
  last.emplace(grip_from_query<FT>(query));
  return *last;
}

// ---- to JSON text, without a JSON tree (the bytes of nlohmann's compact dump) ----

/// Appends `text` as a JSON string literal, escaped as nlohmann's dump escapes it.
void append_json_string(std::string& out, std::string_view text);

/// Appends to_json(x) as compact JSON text.
template <class FT>
  requires boost::multiprecision::is_number<FT>::value
void append_json(std::string& out, const FT& x) {
  append_json_string(out, to_text(x));
}
/// The same for SmallRational (small_rational.hpp is not included here): a
/// small value's digits written in place, without a temporary string.
template <class FT>
  requires std::is_same_v<FT, SmallRational>
void append_json(std::string& out, const FT& x) {
  if (!x.is_small()) {
    append_json_string(out, x.text());
    return;
  }
  char digits[24];  // an int64 has at most 20 characters
  out += '"';
  out.append(digits, std::to_chars(digits, digits + sizeof digits, x.small_num()).ptr);
  if (x.small_den() != 1) {
    out += '/';
    out.append(digits, std::to_chars(digits, digits + sizeof digits, x.small_den()).ptr);
  }
  out += '"';
}

template <class FT>
void append_json(std::string& out, const Vec2<FT>& p) {
  out += '[';
  append_json(out, p.x);
  out += ',';
  append_json(out, p.y);
  out += ']';
}

template <class FT, std::size_t N>
void append_json(std::string& out, const std::array<FT, N>& values) {
  out += '[';
  for (std::size_t n = 0; n < N; ++n) {
    if (n > 0) out += ',';
    append_json(out, values[n]);
  }
  out += ']';
}

// ---- contacts (force closure) ----

/// object[name] of a nested object named `path`; parse error naming path.name.
inline const nlohmann::json& require_member(const nlohmann::json& object, std::string_view path, std::string_view name) {
  auto it = object.find(name);
  if (it == object.end()) throw InputError(ErrorCode::parse, "missing field \"" + member_path(path, name) + "\"");
  return *it;
}

/// {"edge": e, "point": [x, y]}: a finger on the closed edge e pushing along its inward normal.
template <class FT>
PointContact<FT> edge_contact(const nlohmann::json& c, const std::string& path, const std::optional<ConvexPolygon<FT>>& poly) {
  const std::string edge_path = member_path(path, "edge");
  if (!poly) throw_parse(edge_path, "an edge contact needs the query field \"polygon\"");
  long long e = index_from_json(require_member(c, path, "edge"), edge_path);
  with_input_errors([&] { poly->check_index(e, edge_path.c_str()); });
  Point2<FT> point = point_from_json<FT>(require_member(c, path, "point"), member_path(path, "point"));
  auto edge = static_cast<std::size_t>(e);
  if (!poly->on_edge(edge, point))
    throw InputError(ErrorCode::not_on_edge, "field \"" + member_path(path, "point") + "\": " + point_text(point) +
                                                 " is not on the closed edge e_" + std::to_string(e) + " from " +
                                                 point_text(poly->vertex(edge)) + " to " +
                                                 point_text(poly->vertex(edge + 1)));
  return {point, -poly->outward_normal(edge)};
}

/// {"point": [x, y], "push": [dx, dy]}: a raw frictionless contact, push != 0.
template <class FT>
PointContact<FT> raw_contact(const nlohmann::json& c, const std::string& path) {
  Point2<FT> point = point_from_json<FT>(require_member(c, path, "point"), member_path(path, "point"));
  Vec2<FT> push = point_from_json<FT>(require_member(c, path, "push"), member_path(path, "push"));
  if (sign_of(push.x) == Sign::zero && sign_of(push.y) == Sign::zero)
    throw InputError(ErrorCode::degenerate, "field \"" + member_path(path, "push") + "\": the push direction is zero");
  return {point, push};
}

template <class FT>
PointContact<FT> contact_from_json(const nlohmann::json& c, const std::string& path, const std::optional<ConvexPolygon<FT>>& poly) {
  if (!c.is_object())
    throw_parse(path, "expected a contact {\"edge\": e, \"point\": [x, y]} or {\"point\": [x, y], \"push\": [dx, dy]}; got " +
                          describe_type(c));
  bool by_edge = c.contains("edge"), by_push = c.contains("push");
  if (by_edge && by_push) throw_parse(path, "give either \"edge\" or \"push\", not both");
  if (!by_edge && !by_push) throw_parse(path, "a contact needs \"edge\" (with the query's polygon) or \"push\"");
  return by_edge ? edge_contact<FT>(c, path, poly) : raw_contact<FT>(c, path);
}


/// The query's "contacts": edge contacts (need `poly`) or raw contacts.
/// Codes: parse, too_large (> max_contacts), bad_index, not_on_edge, degenerate.
template <class FT>
std::vector<PointContact<FT>> contacts_field(const nlohmann::json& query, const std::optional<ConvexPolygon<FT>>& poly) {
  const nlohmann::json& list = require_field(query, "contacts");
  if (!list.is_array()) throw_parse("contacts", "expected an array of contacts; got " + describe_type(list));
  if (list.size() > max_contacts)
    throw InputError(ErrorCode::too_large, "field \"contacts\": " + std::to_string(list.size()) +
                                               " contacts; the limit is " + std::to_string(max_contacts));
  std::vector<PointContact<FT>> out;
  for (std::size_t a = 0; a < list.size(); ++a) out.push_back(contact_from_json<FT>(list[a], element_path("contacts", a), poly));
  return out;
}

}  // namespace dexrot::io
