// dexrot_module.cpp - the Python module `dexrot` (issue 10): the JSON Lines
// oracle in-process. query() hands a dict to the oracle's own handler
// (io::answer, what answers each line of `dexrot oracle`); query_line() is
// io::answer_line itself. Protocol: tools/io/ORACLE.md ("From Python").
#include "dexrot/io/grip_query.hpp"
#include "dexrot/io/oracle.hpp"

#include "dexrot/field.hpp"

#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <structmember.h>  // PyMemberDef: T_OBJECT_EX, READONLY

#include <algorithm>
#include <array>
#include <charconv>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <utility>
#include <vector>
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

// ---- the fast path of motion and track (grip_query.hpp) ----

/// fractions.Fraction, and how to make one from a numerator and a denominator
/// already in lowest terms without its constructor's gcd: as Python 3.12's
/// Fraction._from_coprime_ints does, a bare instance with its two slots set
/// (when this Python's Fraction has those slots; else the constructor). The
/// slots are read and written at their offsets in the instance, which their
/// member descriptors give (else through attribute access).
struct FractionType {
  py::object type;
  bool slots = false;
  Py_ssize_t numerator_offset = 0, denominator_offset = 0;  ///< 0: not known, use the attributes
  py::str numerator_name{"_numerator"}, denominator_name{"_denominator"};

  FractionType() : type(py::module_::import("fractions").attr("Fraction")) {
    py::object names = py::getattr(type, "__slots__", py::tuple());
    for (auto n : names)
      if (py::str(n).cast<std::string>() == "_numerator") slots = true;
    if (slots) {
      numerator_offset = slot_offset(numerator_name);
      denominator_offset = slot_offset(denominator_name);
      if (numerator_offset == 0 || denominator_offset == 0) numerator_offset = denominator_offset = 0;
    }
  }
  py::object make(py::object n, py::object d) const {
    if (!slots) return type(n, d);
    auto* t = reinterpret_cast<PyTypeObject*>(type.ptr());
    py::object f = py::reinterpret_steal<py::object>(t->tp_alloc(t, 0));
    if (!f) throw py::error_already_set();
    if (numerator_offset != 0) {  // the fresh slots are NULL: they take the references
      slot(f.ptr(), numerator_offset) = n.release().ptr();
      slot(f.ptr(), denominator_offset) = d.release().ptr();
      return f;
    }
    if (PyObject_SetAttr(f.ptr(), numerator_name.ptr(), n.ptr()) < 0 ||
        PyObject_SetAttr(f.ptr(), denominator_name.ptr(), d.ptr()) < 0)
      throw py::error_already_set();
    return f;
  }
  /// Numerator and denominator of a Fraction (new references), or null ones (no error set).
  std::pair<py::object, py::object> parts(PyObject* f) const {
    if (numerator_offset != 0 && slot(f, numerator_offset) != nullptr && slot(f, denominator_offset) != nullptr)
      return {py::reinterpret_borrow<py::object>(slot(f, numerator_offset)),
              py::reinterpret_borrow<py::object>(slot(f, denominator_offset))};
    py::object num = py::reinterpret_steal<py::object>(PyObject_GetAttrString(f, "numerator"));
    py::object den = py::reinterpret_steal<py::object>(PyObject_GetAttrString(f, "denominator"));
    if (!num || !den) {
      PyErr_Clear();
      return {};
    }
    return {std::move(num), std::move(den)};
  }

 private:
  static PyObject*& slot(PyObject* f, Py_ssize_t offset) {
    return *reinterpret_cast<PyObject**>(reinterpret_cast<char*>(f) + offset);
  }
  /// The offset of an object slot of the type (a member descriptor), or 0.
  Py_ssize_t slot_offset(const py::str& name) const {
    PyObject* d = PyDict_GetItem(reinterpret_cast<PyTypeObject*>(type.ptr())->tp_dict, name.ptr());  // borrowed
    if (d == nullptr || !Py_IS_TYPE(d, &PyMemberDescr_Type)) return 0;
    const PyMemberDef* m = reinterpret_cast<PyMemberDescrObject*>(d)->d_member;
    return m->type == T_OBJECT_EX && (m->flags & READONLY) == 0 ? m->offset : 0;
  }
};

const FractionType& fraction_type() {
  static const FractionType* f = new FractionType();  // never destroyed: Python may be gone at exit
  return *f;
}

/// A Python int of 64 bits (not a bool); false otherwise.
bool read_int64(py::handle v, long long& out) {
  if (!PyLong_CheckExact(v.ptr())) return false;
  int overflow = 0;
  out = PyLong_AsLongLongAndOverflow(v.ptr(), &overflow);
  if (out == -1 && PyErr_Occurred()) {
    PyErr_Clear();
    return false;
  }
  return overflow == 0;
}

/// A rational the plain way: a Fraction (exactly, with 64-bit parts), an int
/// of 64 bits or a plain-shape string (io::is_plain_rational); false otherwise.
bool read_rational(py::handle v, dexrot::SmallRational& out) {
  using dexrot::SmallRational;
  long long n = 0, d = 1;
  if (read_int64(v, n)) {
    out = SmallRational(n);
    return true;
  }
  if (PyUnicode_CheckExact(v.ptr())) {
    Py_ssize_t size = 0;
    const char* text = PyUnicode_AsUTF8AndSize(v.ptr(), &size);
    if (text == nullptr) {
      PyErr_Clear();
      return false;
    }
    std::string_view s(text, static_cast<std::size_t>(size));
    if (!dexrot::io::is_plain_rational(s)) return false;
    out = dexrot::parse_rational<SmallRational>(s);
    return true;
  }
  if (Py_TYPE(v.ptr()) != reinterpret_cast<PyTypeObject*>(fraction_type().type.ptr())) return false;
  const auto [num, den] = fraction_type().parts(v.ptr());
  if (!num || !read_int64(num, n) || !read_int64(den, d) || d <= 0) return false;
  out = SmallRational(n) / SmallRational(d);
  return true;
}

/// A list or tuple of `n` items (n = 0: any length, at least one); false otherwise.
bool read_sequence(py::handle v, std::size_t n, std::size_t& size) {
  if (!PyList_CheckExact(v.ptr()) && !PyTuple_CheckExact(v.ptr())) return false;
  size = static_cast<std::size_t>(PySequence_Fast_GET_SIZE(v.ptr()));
  return n == 0 ? size >= 1 : size == n;
}

bool read_point(py::handle v, dexrot::Point2<dexrot::SmallRational>& p) {
  std::size_t size = 0;
  if (!read_sequence(v, 2, size)) return false;
  PyObject** items = PySequence_Fast_ITEMS(v.ptr());
  return read_rational(items[0], p.x) && read_rational(items[1], p.y);
}

bool read_polygon(py::handle v, std::vector<dexrot::Point2<dexrot::SmallRational>>& out) {
  std::size_t size = 0;
  if (!read_sequence(v, 0, size) || size > dexrot::io::max_polygon_vertices) return false;
  out.resize(size);
  PyObject** items = PySequence_Fast_ITEMS(v.ptr());
  for (std::size_t a = 0; a < size; ++a)
    if (!read_point(items[a], out[a])) return false;
  return true;
}

/// The str objects of a constexpr array of names, interned once (never
/// destroyed: Python may be gone at exit).
template <const auto& names>
const std::array<PyObject*, std::size(names)>& interned() {
  static const auto* objects = [] {
    auto* out = new std::array<PyObject*, std::size(names)>();
    for (std::size_t a = 0; a < out->size(); ++a) {
      (*out)[a] = PyUnicode_InternFromString(std::string(names[a]).c_str());
      if ((*out)[a] == nullptr) throw py::error_already_set();
    }
    return out;
  }();
  return *objects;
}

/// The index of str `key` among `names` (the same object when the key is
/// interned, as literal keys are; else by text), or their count for any other key.
template <const auto& names>
std::size_t name_index(PyObject* key) {
  const auto& objects = interned<names>();
  for (std::size_t a = 0; a < objects.size(); ++a)
    if (objects[a] == key) return a;
  Py_ssize_t size = 0;
  const char* text = PyUnicode_AsUTF8AndSize(key, &size);
  if (text == nullptr) {
    PyErr_Clear();
    return objects.size();
  }
  return static_cast<std::size_t>(
      std::find(names.begin(), names.end(), std::string_view(text, static_cast<std::size_t>(size))) - names.begin());
}

constexpr std::array<std::string_view, 9> query_keys = {"op", "id", "polygon", "i", "j", "k", "P", "Q", "t"};
constexpr std::array<std::string_view, 2> op_names = {"motion", "track"};

/// A query dict of the plain shape (the Python twin of io::read_grip_line:
/// keys op, id, polygon, i, j, P, Q, t and track's k, nothing else; id an int
/// of 64 bits or a str); `id` gets the id object (empty without one).
std::optional<dexrot::io::GripQuery<dexrot::SmallRational>> read_grip_dict(py::handle q, py::object& id) {
  using dexrot::io::GripOp;
  if (!PyDict_CheckExact(q.ptr())) return std::nullopt;
  dexrot::io::GripQuery<dexrot::SmallRational> out;
  PyObject *key = nullptr, *value = nullptr;
  Py_ssize_t pos = 0;
  unsigned seen = 0;
  enum : unsigned { op = 1, polygon = 2, i = 4, j = 8, k = 16, P = 32, Q = 64, t = 128 };
  while (PyDict_Next(q.ptr(), &pos, &key, &value)) {
    if (!PyUnicode_CheckExact(key)) return std::nullopt;
    bool ok = false;
    switch (name_index<query_keys>(key)) {
      case 0: {  // op
        seen |= op;
        const std::size_t o = PyUnicode_CheckExact(value) ? name_index<op_names>(value) : op_names.size();
        ok = o < op_names.size();
        out.op = o == 1 ? GripOp::track : GripOp::motion;
        break;
      }
      case 1: {  // id
        long long unused = 0;
        ok = read_int64(value, unused);
        if (!ok && PyUnicode_CheckExact(value)) {
          Py_ssize_t size = 0;
          ok = PyUnicode_AsUTF8AndSize(value, &size) != nullptr;  // a str JSON can carry
          if (!ok) PyErr_Clear();
        }
        id = py::reinterpret_borrow<py::object>(value);
        break;
      }
      case 2: seen |= polygon; ok = read_polygon(value, out.polygon); break;
      case 3: seen |= i; ok = read_int64(value, out.i); break;
      case 4: seen |= j; ok = read_int64(value, out.j); break;
      case 5: seen |= k; ok = read_int64(value, out.k); break;
      case 6: seen |= P; ok = read_point(value, out.P); break;
      case 7: seen |= Q; ok = read_point(value, out.Q); break;
      case 8: seen |= t; ok = read_rational(value, out.t); break;
      default: break;
    }
    if (!ok) return std::nullopt;  // another key (backend, budget, ...) or another shape: the JSON path
  }
  const unsigned want = op | polygon | i | j | P | Q | t | (out.op == GripOp::track ? k : 0u);
  if (seen != want) return std::nullopt;
  return out;
}

/// The keys of a grip query's answer in nlohmann's (sorted) key order.
constexpr std::array<std::string_view, 12> answer_keys = {"D", "G", "M", "R", "X", "h2", "id", "op", "sM", "sP", "sQ", "u"};
static_assert(std::is_sorted(answer_keys.begin(), answer_keys.end()));

/// The out fields of a grip query as Python values, one slot per answer key,
/// put into a dict in the keys' order, as to_python gives them.
class DictFields {
 public:
  explicit DictFields(bool fractions) : fractions_(fractions) {}

  void put(std::string_view key, const dexrot::SmallRational& x) { slot(key) = value(x); }
  void put(std::string_view key, const dexrot::Point2<dexrot::SmallRational>& p) { slot(key) = pair(p.x, p.y); }
  void put(std::string_view key, const std::array<dexrot::SmallRational, 2>& a) { slot(key) = pair(a[0], a[1]); }
  void put_object(std::string_view key, py::object v) { slot(key) = std::move(v); }

  // dict() and pair() untrack what they make: the answer's dict and its
  // [x, y] lists hold only str, int or Fraction values, which refer to no
  // container, so they can be in no reference cycle and Python's cycle
  // collector need not walk them (a planner that keeps its answers spent a
  // fifth of its in-process time in the collector, issue 21). CPython does
  // the same for tuples and dicts of such values. A dict you add a container
  // to is tracked again (CPython does that on insertion); a container appended
  // to an answer's list that refers back to it is a cycle the collector does
  // not see (ORACLE.md, "From Python").
  py::dict dict() {
    py::dict out;
    const auto& keys = interned<answer_keys>();
    for (std::size_t a = 0; a < keys.size(); ++a)
      if (slots_[a] && PyDict_SetItem(out.ptr(), keys[a], slots_[a].ptr()) < 0) throw py::error_already_set();
    PyObject_GC_UnTrack(out.ptr());  // untracked: see above
    return out;
  }

 private:
  py::object& slot(std::string_view key) {
    const auto at = std::lower_bound(answer_keys.begin(), answer_keys.end(), key);
    if (at == answer_keys.end() || *at != key) throw std::logic_error("dexrot: an answer key without a slot");
    return slots_[static_cast<std::size_t>(at - answer_keys.begin())];
  }
  py::object value(const dexrot::SmallRational& x) const {
    if (!x.is_small()) return fractions_ ? fraction_type().type(py::str(x.text())) : py::str(x.text());
    if (!fractions_) {  // x.text() straight into an ASCII str
      char text[48];
      char* end = std::to_chars(text, text + 20, x.small_num()).ptr;
      if (x.small_den() != 1) {
        *end++ = '/';
        end = std::to_chars(end, end + 20, x.small_den()).ptr;
      }
      PyObject* str = PyUnicode_New(end - text, 127);
      if (str == nullptr) throw py::error_already_set();
      std::copy(text, end, reinterpret_cast<char*>(PyUnicode_1BYTE_DATA(str)));
      return py::reinterpret_steal<py::object>(str);
    }
    return fraction_type().make(py::reinterpret_steal<py::object>(PyLong_FromLongLong(x.small_num())),
                                py::reinterpret_steal<py::object>(PyLong_FromLongLong(x.small_den())));
  }
  py::object pair(const dexrot::SmallRational& a, const dexrot::SmallRational& b) const {
    PyObject* out = PyList_New(2);
    if (out == nullptr) throw py::error_already_set();
    py::object list = py::reinterpret_steal<py::object>(out);
    PyList_SET_ITEM(out, 0, value(a).release().ptr());
    PyList_SET_ITEM(out, 1, value(b).release().ptr());
    PyObject_GC_UnTrack(out);  // untracked: see dict()
    return list;
  }

  bool fractions_;
  std::array<py::object, answer_keys.size()> slots_;
};

/// The fast path's answer dict, or nullopt (the JSON path answers).
std::optional<py::object> fast_query(const py::object& q, bool fractions) {
  py::object id;
  std::optional<dexrot::io::GripQuery<dexrot::SmallRational>> g = read_grip_dict(q, id);
  if (!g) return std::nullopt;
  DictFields fields(fractions);
  if (!dexrot::io::answer_grip_query(*g, fields)) return std::nullopt;
  if (id) fields.put_object("id", id);
  fields.put_object("op", py::reinterpret_borrow<py::object>(interned<op_names>()[g->op == dexrot::io::GripOp::track]));
  return fields.dict();
}

// ---- query ----

py::object query(const py::object& q, bool fractions) {
  if (std::optional<py::object> fast = fast_query(q, fractions)) return std::move(*fast);
  py::object fraction = fraction_type().type;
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

/// query() of each item of a list (or any iterable), in order: a planner's batch.
py::list query_many(const py::iterable& queries, bool fractions) {
  py::list out;
  for (py::handle q : queries) out.append(query(py::reinterpret_borrow<py::object>(q), fractions));
  return out;
}

/// query()'s `fractions` as pybind11 reads a bool: True, False, None (False)
/// or an object's __bool__; anything else is a TypeError.
bool read_flag(PyObject* v) {
  if (v == Py_True) return true;
  if (v == Py_False || v == Py_None) return false;
  PyNumberMethods* number = Py_TYPE(v)->tp_as_number;
  if (number != nullptr && number->nb_bool != nullptr) {
    const int r = number->nb_bool(v);
    if (r == 0 || r == 1) return r == 1;
    PyErr_Clear();
  }
  throw py::type_error("dexrot.query: fractions must be a bool");
}

/// query(query, *, fractions=False) called by vectorcall (METH_FASTCALL |
/// METH_KEYWORDS): the arguments read without pybind11's dispatch, which
/// costs about as much as a grip query itself. C++ exceptions become Python
/// ones as pybind11 translates them.
PyObject* query_entry(PyObject*, PyObject* const* args, Py_ssize_t nargs, PyObject* kwnames) {
  try {
    if (nargs > 1) throw py::type_error("dexrot.query takes one positional argument (fractions is a keyword)");
    PyObject* q = nargs == 1 ? args[0] : nullptr;
    bool fractions = false;
    const Py_ssize_t keywords = kwnames != nullptr ? PyTuple_GET_SIZE(kwnames) : 0;
    for (Py_ssize_t a = 0; a < keywords; ++a) {
      const std::string name = py::reinterpret_borrow<py::str>(PyTuple_GET_ITEM(kwnames, a)).cast<std::string>();
      if (name == "fractions") fractions = read_flag(args[nargs + a]);
      else if (name == "query" && q == nullptr) q = args[nargs + a];
      else throw py::type_error("dexrot.query got an unexpected keyword argument '" + name + "'");
    }
    if (q == nullptr) throw py::type_error("dexrot.query missing its argument 'query'");
    return query(py::reinterpret_borrow<py::object>(q), fractions).release().ptr();
  } catch (py::error_already_set& e) {
    e.restore();
  } catch (const py::builtin_exception& e) {
    e.set_error();
  } catch (const std::bad_alloc&) {
    PyErr_NoMemory();
  } catch (const std::exception& e) {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
  return nullptr;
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
  static PyMethodDef query_def = {
      "query", reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&query_entry)), METH_FASTCALL | METH_KEYWORDS,
      "query(query, *, fractions=False)\n--\n\n"
      "Answers one query dict as one line of `dexrot oracle` would, as a dict (never raises for bad input:\n"
      "an error answer has \"error\": {\"code\": ..., \"message\": ...}). Rationals in the answer are\n"
      "strings \"p/q\"; with fractions=True, fractions.Fraction (surds, id, op and error stay as printed)."};
  m.add_object("query", py::reinterpret_steal<py::object>(PyCFunction_NewEx(&query_def, nullptr, m.attr("__name__").ptr())));
  m.def("query_many", &query_many, py::arg("queries"), py::kw_only(), py::arg("fractions") = false,
        "[query(q, fractions=fractions) for q in queries], in one call: a planner's batch.");
  m.def("query_line", &query_line, py::arg("line"),
        "One JSON Lines query -> its answer line (no newline), byte for byte what `dexrot oracle` writes.");
  m.def("ops", [] { return dexrot::io::op_names(); }, "The sorted names of the oracle's ops.");
}
