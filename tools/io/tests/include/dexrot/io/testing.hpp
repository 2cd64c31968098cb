// testing.hpp - what the oracle-level tests share (tools/io, tools/dexrot,
// properties, fuzz; target dexrot_io_testing): asking the oracle (SPEC 4),
// reading an answer's error, the exact rationals and points of queries and
// answers, the fixtures of the worked examples (ORACLE.md), and reading the
// JSON files of the corpus. The core's own tests have core/tests/test_support.hpp.
#pragma once

#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <cstddef>
#include <filesystem>
#include <fstream>
#include <string>
#include <utility>

namespace dexrot::io::test {

using nlohmann::json;
using V = Vec2<Rational>;

// ---- asking the oracle ----

/// The answer line the oracle writes for `query` (one JSON Lines round trip).
inline std::string ask_line(const json& query) { return answer_line(query.dump()); }
/// The answer to `query`, parsed.
inline json ask(const json& query) { return json::parse(ask_line(query)); }
/// The answer to a line of text, taken as it is (malformed or not).
inline json ask(const std::string& line) { return json::parse(answer_line(line)); }
inline json ask(const char* line) { return ask(std::string(line)); }

/// The error code of an answer ("" when it is not an error).
inline std::string code_of(const json& answer) { return error_code_of(answer); }
/// The error message of an answer ("" when it is not an error).
inline std::string message_of(const json& answer) {
  return answer.contains("error") ? answer["error"]["message"].get<std::string>() : std::string();
}
/// Expects an error answer with this code; returns its message.
inline std::string expect_error(const json& answer, const std::string& code) {
  EXPECT_EQ(code_of(answer), code) << answer.dump();
  return message_of(answer);
}

// ---- exact values ----

/// A rational literal: r("1/5").
inline Rational r(const char* text) { return parse_rational<Rational>(text); }
/// A rational of an answer ("p/q") or of a query (also a JSON integer).
inline Rational q(const json& v) {
  if (v.is_number_integer()) return Rational(v.get<long long>());
  return parse_rational<Rational>(v.get<std::string>());  // answers may exceed the input limit: the core has none
}
/// A point [x, y] of an answer or a query.
inline V pt(const json& v) { return {q(v.at(0)), q(v.at(1))}; }

// ---- fixtures ----

/// The worked triangle (0,0),(4,0),(1,3).
inline json triangle() { return {{0, 0}, {4, 0}, {1, 3}}; }
/// The square [0,2]^2.
inline json square() { return {{0, 0}, {2, 0}, {2, 2}, {0, 2}}; }

/// The worked example of op `op` (motion, track): the triangle with P = (1/3, 1)
/// on e_2 (the side from (1,3) to (0,0), on y = 3x), Q = (1, 0) on e_0 and
/// t = tan(theta/2) = 1/5.
inline json triangle_query(const std::string& op) {
  return {{"op", op},           {"polygon", triangle()},
          {"i", 2},             {"j", 0},
          {"P", {"1/3", 1}},    {"Q", {1, 0}},
          {"t", "1/5"}};
}

/// A force_closure contact on edge `edge` at `point`.
inline json edge_contact(int edge, json point) { return {{"edge", edge}, {"point", std::move(point)}}; }
/// A force_closure contact given as a point and its push direction.
inline json raw_contact(json point, json push) { return {{"point", std::move(point)}, {"push", std::move(push)}}; }

/// force_closure on the square with one finger per side, at the given offsets along x / y.
inline json square_grip(const char* left_y, const char* right_y, const char* bottom_x, const char* top_x) {
  return {{"op", "force_closure"},
          {"polygon", square()},
          {"contacts",
           {edge_contact(3, {0, left_y}), edge_contact(1, {2, right_y}), edge_contact(0, {bottom_x, 0}),
            edge_contact(2, {top_x, 2})}}};
}
/// square_grip("1/2", "3/2", "1/2", "3/2") given as raw contacts.
inline json raw_square_grip() {
  return {{"op", "force_closure"},
          {"contacts",
           {raw_contact({0, "1/2"}, {2, 0}), raw_contact({2, "3/2"}, {-2, 0}), raw_contact({"1/2", 0}, {0, 2}),
            raw_contact({"3/2", 2}, {0, -2})}}};
}
/// force_closure on the triangle with one finger per side (never force closure).
inline json triangle_three_fingers() {
  return {{"op", "force_closure"},
          {"polygon", triangle()},
          {"contacts", {edge_contact(0, {1, 0}), edge_contact(1, {3, 1}), edge_contact(2, {"1/3", 1})}}};
}

// ---- files ----

/// corpus/counterexamples (SPEC 5; DEXROT_CORPUS_DIR is set by the target).
inline std::filesystem::path counterexamples_dir() {
  return std::filesystem::path(DEXROT_CORPUS_DIR) / "counterexamples";
}

/// The JSON value in the file `path` (a corpus entry).
inline json read_json(const std::filesystem::path& path) {
  std::ifstream in(path);
  return json::parse(in);
}

}  // namespace dexrot::io::test
