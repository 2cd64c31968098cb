// draw.cpp - `dexrot draw`: SVG pictures of oracle queries and corpus entries.
//
// ROUNDING. Drawings are the only place dexrot rounds, and only to draw. All
// geometry below is computed exactly (dexrot::Rational, or Surd<Rational> for
// poses that leave Q) by the core templates the oracle runs; the values
// printed in the picture are those exact values. Only the SVG coordinates are
// approximations: an exact rational is mapped exactly to pixel space and then
// written as a fixed-point decimal by integer division (round(x * 10^2)); a
// length that leaves Q (a circle's radius sqrt(|XG|^2)/2, the length used to
// normalise an arrow or a label offset, the b*sqrt(r) of a surd coordinate,
// the arc length sum c_c sqrt(r_c) of a survival set's end and the edge length
// it is divided by) is approximated by the integer square root of a scaled
// rational. No float or double is used anywhere.
//
// Pipeline (one file per stage, in tools/dexrot/draw/): the query is first
// answered by the oracle (dexrot::io::answer, here), so bad input is reported
// with exactly the oracle's code and message; then the op's builder
// (builders.hpp, ops_*.cpp) computes its geometry with the core and fills a
// Picture (scene.hpp: panels of primitives in world coordinates, a legend,
// exact values as text; text.hpp prints them, decimal.hpp rounds to draw); the
// SVG writer (svg.hpp) fits each panel's points into a viewBox (y flipped: SVG
// y points down), clips everything exactly to the panel (frame.hpp), and
// writes the SVG. This file is the entry point.
#include "draw.hpp"

#include "draw/builders.hpp"
#include "draw/svg.hpp"

#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"

#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace dexrot::tool {

using nlohmann::json;
using namespace drawing;

namespace {

/// The oracle's answer `ans`; throws its error as InputError.
json checked_answer(json ans) {
  std::string code = io::error_code_of(ans);
  if (code.empty()) return ans;
  std::string message = ans["error"].value("message", "");
  if (std::optional<io::ErrorCode> c = io::code_named(code)) throw io::InputError(*c, message);
  throw std::runtime_error(code + ": " + message);  // "internal": a bug in dexrot
}

std::string compact(const json& v) {
  std::string s = v.is_string() ? v.get<std::string>() : v.dump(-1, ' ', false, json::error_handler_t::replace);
  return s.size() > 300 ? s.substr(0, 300) + "..." : s;
}

}  // namespace

std::vector<std::string> drawable_ops() {
  return {"containing_triangles", "decide", "force_closure", "gait", "motion", "reach", "regions", "robust", "track"};
}

std::string draw_svg(const json& input) {
  const bool entry = input.is_object() && input.contains("input") && input["input"].is_object();
  const json& query = entry ? input["input"] : input;
  // A corpus entry whose failure is the oracle's refusal (witness.oracle.error_code)
  // is drawn as the refused input; any other refusal is draw's error.
  const json* refusal = entry && input.contains("witness") && input["witness"].is_object() &&
                                input["witness"].contains("oracle") && input["witness"]["oracle"].is_object() &&
                                input["witness"]["oracle"].contains("error_code") &&
                                input["witness"]["oracle"]["error_code"].is_string()
                            ? &input["witness"]["oracle"]["error_code"]
                            : nullptr;
  json answer = io::answer(query);
  if (refusal && (io::error_code_of(answer) != refusal->get<std::string>() || !io::code_named(io::error_code_of(answer))))
    refusal = nullptr;
  if (!refusal) answer = checked_answer(std::move(answer));  // not an object, no op, unknown op, bad fields: the oracle's error
  const std::string op = query.contains("op") && query["op"].is_string() ? query["op"].get<std::string>() : "?";
  Picture pic;
  if (refusal) pic = draw_refused(query, refusal->get<std::string>(), answer["error"].value("message", ""));
  else if (op == "motion" || op == "track") pic = draw_motion(query, op == "track");
  else if (op == "reach") pic = draw_reach(query);
  else if (op == "regions") pic = draw_regions(query);
  else if (op == "containing_triangles") pic = draw_containing(query);
  else if (op == "decide") pic = draw_decide(query);
  else if (op == "gait") pic = draw_gait(query, answer);
  else if (op == "force_closure") pic = draw_force_closure(query);
  else if (op == "robust") pic = draw_robust(query, answer);
  else {
    std::string ops;
    for (const auto& n : drawable_ops()) ops += (ops.empty() ? "" : ", ") + n;
    throw io::InputError(io::ErrorCode::unsupported, "op \"" + op + "\" has no picture; dexrot draw takes " + ops);
  }
  if (entry) {
    pic.title = input.value("claim", std::string("?")) + " [" + input.value("reading", std::string("?")) + "]";
    if (input.contains("statement") && input["statement"].is_string()) pic.subtitle.push_back(input["statement"].get<std::string>());
    pic.subtitle.push_back("op " + op + "; corpus counterexample" +
                           (input.contains("found_by") && input["found_by"].is_object() &&
                                    input["found_by"].contains("command") && input["found_by"]["command"].is_string()
                                ? "; found by: " + input["found_by"]["command"].get<std::string>()
                                : std::string()));
    if (input.contains("witness") && input["witness"].is_object())
      for (const auto& [key, value] : input["witness"].items()) pic.values.push_back("witness." + key + " = " + compact(value));
  } else {
    pic.title = "dexrot draw: op " + op + (query.contains("id") ? " (id " + compact(query["id"]) + ")" : "");
  }
  return render(pic);
}

std::string draw_svg_text(std::string_view text) {
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos)
    throw io::InputError(io::ErrorCode::parse, "empty input: expected one JSON object, such as {\"op\": \"track\", ...}");
  // The oracle's reader: the nesting guard (copying and printing deeper JSON
  // could overflow the stack), a NUL byte, malformed JSON.
  const json input = io::parse_json_text(text);
  return draw_svg(input);
}

}  // namespace dexrot::tool