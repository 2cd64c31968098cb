// dexrot_module.cpp - the Python module `dexrot` (issue 10): the JSON Lines
// oracle in-process. query() hands a dict to the oracle's own handler
// (io::answer, what answers each line of `dexrot oracle`); query_line() is
// io::answer_line itself. Protocol: tools/io/ORACLE.md ("From Python").
#include "dexrot/io/oracle.hpp"

#include "dexrot/field.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cstdint>
#include <string>
#include <string_view>

namespace py = pybind11;
using nlohmann::json;

namespace {

/// A Python value as the JSON of a query: dict (str keys), list/tuple, str,
/// bool, int, float, None, fractions.Fraction (as its "p/q" string). An int
/// beyond 64 bits goes as its decimal string (exact, unlike a JSON reader's
/// float); a float stays a float, which the oracle refuses where a rational
/// goes. Nesting deeper than the oracle's limit: InputError(too_large).
json to_json(py::handle value, const py::handle& fraction, std::size_t depth = 0) {
  if (depth > dexrot::io::max_json_depth)
    throw dexrot::io::InputError(dexrot::io::ErrorCode::too_large,
                                 "JSON nested deeper than " + std::to_string(dexrot::io::max_json_depth) + " levels");
  if (value.is_none()) return nullptr;
  if (py::isinstance<py::bool_>(value)) return value.cast<bool>();
  if (py::isinstance<py::int_>(value)) {
    int overflow = 0;
    long long v = PyLong_AsLongLongAndOverflow(value.ptr(), &overflow);
    if (overflow == 0) return static_cast<std::int64_t>(v);
    if (overflow > 0) {
      unsigned long long u = PyLong_AsUnsignedLongLong(value.ptr());
      if (!PyErr_Occurred()) return static_cast<std::uint64_t>(u);
      PyErr_Clear();
    }
    return py::str(value).cast<std::string>();
  }
  if (py::isinstance<py::float_>(value)) return value.cast<double>();
  if (py::isinstance<py::str>(value)) return value.cast<std::string>();
  if (py::isinstance(value, fraction)) return py::str(value).cast<std::string>();  // "p/q", or "p" when q = 1
  if (py::isinstance<py::dict>(value)) {
    json out = json::object();
    for (auto item : value.cast<py::dict>()) {
      if (!py::isinstance<py::str>(item.first))
        throw py::type_error("dexrot.query: dict keys must be str, got " +
                             py::str(py::type::of(item.first).attr("__name__")).cast<std::string>());
      out[item.first.cast<std::string>()] = to_json(item.second, fraction, depth + 1);
    }
    return out;
  }
  if (py::isinstance<py::list>(value) || py::isinstance<py::tuple>(value)) {
    json out = json::array();
    for (auto item : value) out.push_back(to_json(item, fraction, depth + 1));
    return out;
  }
  throw py::type_error("dexrot.query: cannot send a " +
                       py::str(py::type::of(value).attr("__name__")).cast<std::string>() +
                       " (use dict, list, str, int, fractions.Fraction, bool or None)");
}

/// The oracle's lowest-terms rational text: -?digits or -?digits/digits.
bool is_rational_text(std::string_view s) {
  std::size_t i = s.substr(0, 1) == "-" ? 1 : 0;
  auto digits = [&] {
    std::size_t start = i;
    while (i < s.size() && s[i] >= '0' && s[i] <= '9') ++i;
    return i > start;
  };
  if (!digits()) return false;
  if (i == s.size()) return true;
  if (s[i++] != '/') return false;
  return digits() && i == s.size();
}

/// A surd {"a", "b", "r"} (ORACLE.md, "Exact values"): kept as printed.
bool is_surd(const json& v) {
  return v.is_object() && v.size() == 3 && v.contains("a") && v.contains("b") && v.contains("r");
}

/// An answer as Python values; with `fraction` (fractions.Fraction, or None
/// for strings) every rational string becomes a Fraction, except in the
/// answer's id, op and error and in surds.
py::object to_python(const json& v, const py::object& fraction, bool top = false) {
  switch (v.type()) {
    case json::value_t::null: return py::none();
    case json::value_t::boolean: return py::bool_(v.get<bool>());
    case json::value_t::number_integer: return py::int_(v.get<std::int64_t>());
    case json::value_t::number_unsigned: return py::int_(v.get<std::uint64_t>());
    case json::value_t::number_float: return py::float_(v.get<double>());
    case json::value_t::string: {
      const std::string& s = v.get_ref<const std::string&>();
      if (!fraction.is_none() && is_rational_text(s)) return fraction(s);
      return py::str(s);
    }
    case json::value_t::array: {
      py::list out;
      for (const auto& x : v) out.append(to_python(x, fraction));
      return out;
    }
    case json::value_t::object: {
      py::dict out;
      const py::object none = py::none();
      const bool as_printed = is_surd(v);
      for (auto it = v.begin(); it != v.end(); ++it) {
        const bool keep = as_printed || (top && (it.key() == "id" || it.key() == "op" || it.key() == "error"));
        out[py::str(it.key())] = to_python(it.value(), keep ? none : fraction);
      }
      return out;
    }
    default: throw py::type_error("dexrot: an answer holds a JSON value of an unsupported type");
  }
}

/// The query's "id" and "op" alone (each only when it converts: an id nested
/// too deep is left out), for the answer to a query that is too deep.
json id_and_op(const py::object& q, const py::handle& fraction) {
  json out = json::object();
  if (!py::isinstance<py::dict>(q)) return out;
  py::dict d = q.cast<py::dict>();
  for (const char* key : {"id", "op"}) {
    if (!d.contains(key)) continue;
    try {
      out[key] = to_json(d[key], fraction, 1);
    } catch (const dexrot::io::InputError&) {
    }
  }
  return out;
}

py::object query(const py::object& q, bool fractions) {
  py::object fraction = py::module_::import("fractions").attr("Fraction");
  json answer;
  try {
    json in = to_json(q, fraction);
    py::gil_scoped_release release;
    answer = dexrot::io::answer(in);
  } catch (const dexrot::io::InputError& e) {  // nested too deep: the oracle's answer, with the query's id and op
    answer = dexrot::io::error_answer(dexrot::io::code_name(e.code()), e.what(), id_and_op(q, fraction));
  }
  return to_python(answer, fractions ? fraction : py::none(), true);
}

std::string query_line(const std::string& line) {
  py::gil_scoped_release release;
  return dexrot::io::answer_line(line);
}

}  // namespace

PYBIND11_MODULE(dexrot, m) {
  m.doc() =
      "dexrot's exact oracle in-process (the JSON Lines protocol of `dexrot oracle`, tools/io/ORACLE.md).\n"
      "Rationals go in as fractions.Fraction, int or strings such as \"1/3\"; a float is refused\n"
      "(the oracle's parse error). Errors come back as the oracle's {\"error\": {\"code\", \"message\"}} dict.";
  m.def("query", &query, py::arg("query"), py::kw_only(), py::arg("fractions") = false,
        "Answers one query dict as one line of `dexrot oracle` would, as a dict (never raises for bad input:\n"
        "an error answer has \"error\": {\"code\": ..., \"message\": ...}). Rationals in the answer are\n"
        "strings \"p/q\"; with fractions=True, fractions.Fraction (surds, id, op and error stay as printed).");
  m.def("query_line", &query_line, py::arg("line"),
        "One JSON Lines query -> its answer line (no newline), byte for byte what `dexrot oracle` writes.");
  m.def("ops", [] { return dexrot::io::op_names(); }, "The sorted names of the oracle's ops.");
}
