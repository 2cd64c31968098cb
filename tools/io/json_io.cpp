// json_io.cpp - the non-template parts of json_io.hpp.
#include "dexrot/io/json_io.hpp"

#include <limits>

namespace dexrot::io {

using nlohmann::json;

std::string describe_type(const json& value) {
  switch (value.type()) {
    case json::value_t::null: return "null";
    case json::value_t::boolean: return "a boolean";
    case json::value_t::string: return "a string";
    case json::value_t::number_integer:
    case json::value_t::number_unsigned: return "an integer";
    case json::value_t::number_float: return "a floating-point number";
    case json::value_t::array: return "an array";
    case json::value_t::object: return "an object";
    default: return "an unsupported JSON value";
  }
}

static std::string field_prefix(std::string_view field) { return "field \"" + std::string(field) + "\": "; }

void throw_parse(std::string_view field, std::string_view what) {
  throw InputError(ErrorCode::parse, field_prefix(field) + std::string(what));
}

InputError in_field(std::string_view field, const InputError& error) {
  return InputError(error.code(), field_prefix(field) + error.what());
}

const json& require_field(const json& query, std::string_view name) {
  auto it = query.find(name);
  if (it == query.end()) throw InputError(ErrorCode::parse, "missing field \"" + std::string(name) + "\"");
  return *it;
}

bool has_field(const json& query, std::string_view name) { return query.is_object() && query.contains(name); }

long long index_from_json(const json& value, std::string_view field) {
  if (value.is_number_unsigned()) {
    auto u = value.get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<long long>::max()))
      throw in_field(field, InputError(ErrorCode::bad_index, "edge index " + std::to_string(u) + " is out of range"));
    return static_cast<long long>(u);
  }
  if (value.is_number_integer()) return value.get<long long>();
  throw_parse(field, "expected an edge index: a JSON integer such as 2; got " + describe_type(value));
}

void append_json_string(std::string& out, std::string_view text) {
  // Plain printable ASCII without '"' or '\\' is written as is; anything else
  // takes nlohmann's own escaping (the oracle's dump settings).
  bool plain = true;
  for (char c : text) plain = plain && c >= 0x20 && c < 0x7f && c != '"' && c != '\\';
  if (plain) {
    out += '"';
    out += text;
    out += '"';
  } else {
    out += json(std::string(text)).dump(-1, ' ', false, json::error_handler_t::replace);
  }
}

std::string element_path(std::string_view array_field, std::size_t index) {
  return std::string(array_field) + "[" + std::to_string(index) + "]";
}

std::string member_path(std::string_view object_field, std::string_view member) {
  return std::string(object_field) + "." + std::string(member);
}

}  // namespace dexrot::io
