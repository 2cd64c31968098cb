// json_io.hpp - exact values to and from JSON (SPEC 4: rationals, points,
// polygons, edge indices, and the query fields built from them).
//
// Rationals travel as JSON strings ("-3/4", "5", "0.125"); JSON integers are
// accepted on input. JSON numbers with a fraction or an exponent are refused:
// a JSON reader may already have rounded them. Output is always a string in
// lowest terms ("p/q", or "p" when q = 1). Every rejected value throws
// dexrot::InputError whose message names the offending field.
//
// The templates run on any exact backend (dexrot::Rational, dexrot::CppRational).
#pragma once

#include "dexrot/field.hpp"
#include "dexrot/grip.hpp"
#include "dexrot/polygon.hpp"
#include "dexrot/vec2.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <boost/multiprecision/number.hpp>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace dexrot::io {

/// Upper bound on the vertices of an input polygon (larger: too_large).
inline constexpr std::size_t max_polygon_vertices = 10000;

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
/// digits only: leading zeros are not octal), or a
/// JSON integer. Floats, booleans, null, arrays and objects: InputError(parse).
template <class FT>
FT rational_from_json(const nlohmann::json& value, std::string_view field) {
  if (value.is_string()) {
    try {
      return parse_rational<FT>(value.get_ref<const std::string&>());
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
  } catch (const InputError& e) {
    throw in_field(field, e);
  }
}

// ---- to JSON ----

/// A rational as a JSON string in lowest terms: "p/q", or "p" when q = 1.
template <class FT>
  requires boost::multiprecision::is_number<FT>::value
nlohmann::json to_json(const FT& x) {
  return to_text(x);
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
  } catch (const InputError& e) {
    if (e.code() != ErrorCode::not_on_edge) throw;
    auto edge = [&](long long e) {  // indices are valid once not_on_edge is reported
      auto a = static_cast<std::size_t>(e);
      return "e_" + std::to_string(e) + " runs from " + point_text(poly.vertex(a)) + " to " +
             point_text(poly.vertex(a + 1));
    };
    throw InputError(e.code(), std::string(e.what()) + " at the reference pose (" + edge(i) + ", " + edge(j) + ")");
  }
}

}  // namespace dexrot::io
