// harness.cpp - see harness.hpp.
#include "harness.hpp"

#include "fdp_source.hpp"

#include "dexrot/field.hpp"
#include "dexrot/io/oracle.hpp"

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <iostream>

namespace dexrot::fuzz {

using claims::Claim;
using claims::Outcome;

void fail(std::string_view harness, std::string_view what, const json& query, const claims::Choices* choices) {
  std::cerr << "\n==== dexrot fuzz finding (" << harness << "): " << what << "\n";
  if (!query.is_null())
    std::cerr << "oracle query (paste into `dexrot oracle`):\n"
              << query.dump(-1, ' ', false, json::error_handler_t::replace) << "\n";
  if (choices) {
    std::cerr << "generator choices (claims::ReplaySource):";
    for (auto c : *choices) std::cerr << ' ' << c;
    std::cerr << "\n";
  }
  std::cerr << std::flush;
  std::abort();
}

std::vector<const Claim*> holding_claims_of(std::string_view harness, std::initializer_list<std::string_view> groups) {
  std::vector<const Claim*> out;
  for (const auto& c : claims::all_claims())
    for (std::string_view g : groups)
      if (c.group == g && c.found == claims::Found::holds) out.push_back(&c);
  if (out.empty()) fail(harness, "the registry has no holding reading in the harness's groups");
  return out;
}

void run_claim_group(std::string_view harness, const std::vector<const Claim*>& claims, const std::uint8_t* data,
                     std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  FdpSource src(fdp);
  const Claim& claim = *claims[src.pick(claims.size())];
  json query;
  try {
    query = claim.generate(src);
  } catch (const std::exception& e) {
    fail(harness, claim.label() + ": the generator threw: " + e.what(), json(), &src.drawn());
  }
  Outcome o;
  try {
    o = claim.check(query);
  } catch (const std::exception& e) {
    fail(harness, claim.label() + ": the check threw on a generated query (never rejected): " + e.what(), query,
         &src.drawn());
  }
  if (!o.hypothesis) return;
  if (!o.holds) fail(harness, claim.label() + " does not hold; witness: " + o.witness.dump(), query, &src.drawn());
  if (!o.witness.contains("oracle")) return;
  json answer = io::answer(query);
  if (answer.contains("error"))
    fail(harness, claim.label() + ": the oracle rejects a query that meets the hypothesis: " + answer.dump(), query,
         &src.drawn());
  for (const auto& [field, value] : o.witness["oracle"].items()) {
    if (!answer.contains(field) || answer[field] != value)
      fail(harness,
           claim.label() + ": the oracle's \"" + field + "\" is " + (answer.contains(field) ? answer[field].dump() : "missing") +
               " but the check computed " + value.dump(),
           query, &src.drawn());
  }
}

bool is_known_error_code(std::string_view code) { return io::code_named(code).has_value(); }

namespace {

// ---- the answer schema (fields of ORACLE.md and tools/io/ops_*.cpp) ----

/// A rational in the answer's canonical text: "p/q" in lowest terms, or "p".
bool is_rational(const json& v) {
  if (!v.is_string()) return false;
  const std::string& s = v.get_ref<const std::string&>();
  if (s.empty() || s.size() > 100000) return false;
  try {
    return to_text(parse_rational<Rational>(s)) == s;  // the core's parse: no input limit
  } catch (const PreconditionError&) {  // malformed_rational
    return false;
  }
}
/// An array whose every element passes `ok`.
template <class Ok>
bool is_array_of(const json& v, Ok ok) {
  if (!v.is_array()) return false;
  for (const auto& x : v)
    if (!ok(x)) return false;
  return true;
}
bool is_rationals(const json& v, std::size_t n) { return v.is_array() && v.size() == n && is_array_of(v, is_rational); }
bool is_point(const json& v) { return is_rationals(v, 2); }
bool is_point_pair(const json& v) { return v.is_array() && v.size() == 2 && is_point(v[0]) && is_point(v[1]); }
bool is_count(const json& v) { return v.is_number_unsigned() || (v.is_number_integer() && v.get<std::int64_t>() >= 0); }
bool is_angle(const json& v) {
  return v.is_object() && v.contains("z") && is_point(v["z"]) && v.contains("turns") && v["turns"].is_number_integer();
}
bool is_triple(const json& v) { return v.is_array() && v.size() == 3 && is_array_of(v, is_count); }
bool is_surd(const json& v) {
  if (v.is_string()) return v == "inf" || v == "-inf";
  return v.is_object() && v.contains("a") && v.contains("b") && v.contains("r") && is_rational(v["a"]) &&
         is_rational(v["b"]) && is_rational(v["r"]);
}
bool is_event_name(const json& v) {
  return v == "blocked_j" || v == "blocked_i" || v == "leaves" || v == "tie";
}

/// What a field must be: its test and the words of a finding.
struct FieldKind {
  bool (*ok)(const json&);
  const char* what;
};

struct Checker {
  const json& a;
  std::string problem;
  void need(const char* field, bool (*ok)(const json&), const char* what) {
    if (!problem.empty()) return;
    if (!a.contains(field)) problem = std::string("missing field \"") + field + "\"";
    else if (!ok(a[field])) problem = std::string("field \"") + field + "\" is not " + what + ": " + a[field].dump().substr(0, 200);
  }
  void opt(const char* field, bool (*ok)(const json&), const char* what) {
    if (a.contains(field)) need(field, ok, what);
  }
  void need(const char* field, const FieldKind& kind) { need(field, kind.ok, kind.what); }
  void opt(const char* field, const FieldKind& kind) { opt(field, kind.ok, kind.what); }
  void expect(bool ok, const std::string& what) {
    if (problem.empty() && !ok) problem = what;
  }
};

bool is_bool(const json& v) { return v.is_boolean(); }
bool is_array(const json& v) { return v.is_array(); }
bool is_rational_pair(const json& v) { return is_rationals(v, 2); }
bool is_rational_field(const json& v) { return is_rational(v); }
bool is_point_field(const json& v) { return is_point(v); }
bool is_sense_or_null(const json& v) { return v.is_null() || v == "ccw" || v == "cw"; }
bool is_contact(const json& v) { return v == "P" || v == "Q" || v == "R"; }
bool is_end(const json& v) { return v == 0 || v == 1; }
bool is_strings(const json& v) { return is_array_of(v, [](const json& x) { return x.is_string(); }); }
bool is_wrench(const json& v) { return is_rationals(v, 3); }
bool is_wrenches(const json& v) { return is_array_of(v, is_wrench); }
bool is_triples(const json& v) { return is_array_of(v, is_triple); }

/// The field kinds most answers use: a test and the words a finding names it by.
const FieldKind a_boolean{is_bool, "a boolean"}, a_count{is_count, "a count"}, a_rational{is_rational_field, "a rational"},
    a_point{is_point_field, "a point"}, two_rationals{is_rational_pair, "two rationals"}, an_array{is_array, "an array"};

void motion_fields(Checker& c) {
  c.need("u", a_point);
  c.need("R", is_rational_pair, "[cos, sin]");
  c.need("G", a_point);
  c.need("X", a_point);
  c.need("sP", a_rational);
  c.need("sQ", a_rational);
}

}  // namespace

std::string answer_problem(const json& a) {
  if (!a.is_object()) return "the answer is not a JSON object";
  if (a.contains("error")) {
    const json& e = a["error"];
    if (!e.is_object() || !e.contains("code") || !e["code"].is_string() || !e.contains("message") ||
        !e["message"].is_string())
      return "malformed error object: " + e.dump().substr(0, 200);
    const std::string& code = e["code"].get_ref<const std::string&>();
    if (code == io::internal_code) return "internal error (a bug): " + e["message"].get<std::string>();
    if (!is_known_error_code(code)) return "unknown error code \"" + code + "\"";
    return "";
  }
  if (!a.contains("op") || !a["op"].is_string()) return "a successful answer without its \"op\"";
  const std::string& op = a["op"].get_ref<const std::string&>();
  Checker c{a, ""};
  if (op == "motion") {
    motion_fields(c);
  } else if (op == "track") {
    motion_fields(c);
    c.need("M", a_point);
    c.need("sM", a_rational);
    c.need("D", a_point);
    c.need("h2", a_rational);
  } else if (op == "force_closure") {
    c.need("force_closure", a_boolean);
    c.need("rank", a_count);
    c.need("wrenches", is_wrenches, "a list of wrenches");
    c.opt("unresisted", is_wrench, "a wrench");
    if (c.problem.empty()) {
      c.expect(a["rank"].get<std::int64_t>() <= 3, "rank above 3");
      c.expect(a.contains("unresisted") == !a["force_closure"].get<bool>(), "unresisted iff not force closure");
    }
    c.opt("cone_wrenches", [](const json& v) {
      return is_array_of(v, [](const json& w) { return is_wrenches(w) && !w.empty() && w.size() <= 2; });
    }, "a list of 1 or 2 wrenches per contact");
  } else if (op == "critical_friction") {
    c.need("kind", [](const json& v) { return v == "none" || v == "rational" || v == "algebraic"; }, "none/rational/algebraic");
    c.need("candidates", a_count);
    c.need("upper", a_rational);
    if (c.problem.empty() && a["kind"] != "none") {
      c.need("force_closure_at_mu_star", a_boolean);
      if (a["kind"] == "rational") c.need("mu_star", a_rational);
      else {
        c.need("polynomial", [](const json& v) { return v.is_array() && v.size() >= 2 && v.size() <= 4 && is_rationals(v, v.size()); },
               "2 to 4 integer coefficients");
        c.need("interval", two_rationals);
      }
    }
  } else if (op == "regions") {
    c.need("exists", a_boolean);
    if (c.problem.empty() && a["exists"].get<bool>()) {
      c.need("r1", is_point_pair, "two points");
      c.need("r2", is_point_pair, "two points");
      c.need("r3", is_point_pair, "two points");
      c.need("r2_params", two_rationals);
      c.need("delta12", two_rationals);
      c.need("delta23", two_rationals);
    }
  } else if (op == "reach") {
    c.need("event", is_event_name, "an event name");
    c.need("t", is_surd, "a surd or +-inf");
    c.need("at_start", a_boolean);
    c.need("start_blocked_j", a_boolean);
    c.need("start_blocked_i", a_boolean);
    c.need("events", an_array);
    c.need("towards_Q", is_sense_or_null, "a sense or null");
    c.need("towards_P", is_sense_or_null, "a sense or null");
    c.opt("rotation", is_point_field, "a direction");
    c.opt("angle", is_angle, "an angle");
    if (c.problem.empty() && a["event"] == "leaves") {
      c.need("contact", is_contact, "P, Q or R");
      c.need("end", is_end, "0 or 1");
    }
    if (c.problem.empty() && (a["event"] == "blocked_j" || a["event"] == "blocked_i"))
      c.need("rotation", is_point_field, "a direction");
    if (c.problem.empty()) c.expect(!a["events"].empty(), "no events listed");
    if (c.problem.empty()) c.expect((a["event"] == "tie") == (a["events"].size() > 1), "tie iff several events");
  } else if (op == "decide") {
    c.need("robust", a_boolean);
    c.need("cycle", is_triples, "a list of edge triples");
    c.need("triples", a_count);
    c.need("n", a_count);
    c.need("max_iterations", a_count);
    if (c.problem.empty()) c.expect(a["robust"].get<bool>() == !a["cycle"].empty(), "robust iff a cycle is given");
  } else if (op == "gait") {
    c.need("sense", is_sense_or_null, "a sense");
    c.need("reached", a_boolean);
    c.need("total", is_angle, "an angle");
    c.need("steps", an_array);
    if (c.problem.empty())
      c.expect(a["reached"].get<bool>() || (a.contains("reason") && a.contains("stop") && a["stop"].is_string()),
               "not reached, and no stop code and reason");
  } else if (op == "containing_triangles") {
    c.need("triangles", an_array);
    c.need("count", a_count);
    c.need("minimal_count", a_count);
    c.need("parallelogram", a_boolean);
    c.need("rectangle", a_boolean);
    if (c.problem.empty()) c.expect(a["count"] == a["triangles"].size(), "count differs from the triangles listed");
  } else if (op == "robust") {
    c.need("verdict", [](const json& v) { return v == "robust" || v == "zero_length" || v == "not_robust" || v == "undecided"; },
           "a verdict");
    c.need("rounds", a_count);
    c.need("fixpoint", a_boolean);
    c.need("printed_hypothesis", a_boolean);
    c.need("survivors", an_array);
    c.need("basis", is_strings, "a list of radicands");
    c.need("n", a_count);
    if (c.problem.empty()) {
      const bool empty = a["verdict"] == "not_robust";
      c.expect(empty == a.contains("longest_chain") || a["empty_round"] == 0, "longest_chain iff not robust");
      c.expect(empty == !a["empty_round"].is_null(), "empty_round iff not robust");
      c.expect(!empty || a["survivors"].empty(), "not robust with survivors");
    }
  } else if (op == "ops") {
    c.need("ops", is_strings, "a list of names");
  } else {
    return "a successful answer for the unknown op \"" + op.substr(0, 64) + "\"";
  }
  return c.problem;
}

}  // namespace dexrot::fuzz
