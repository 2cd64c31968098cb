// oracle_test.cpp - the oracle protocol (SPEC 4, tools/io/ORACLE.md) and the
// JSON conversions: hand-checked exact answers per op, one test per error
// class, and the JSON Lines stream.
#include "dexrot/force_closure.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/small_rational.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>

#include <fcntl.h>
#include <poll.h>
#include <signal.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ios>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <thread>

namespace {

using nlohmann::json;
using dexrot::CppRational;
using dexrot::io::ErrorCode;
using dexrot::io::InputError;
using dexrot::Rational;
namespace io = dexrot::io;
using namespace dexrot::io::test;

json track_query() {
  json query = triangle_query("track");
  query["k"] = 1;
  return query;
}

// ---- motion ----

TEST(Motion, WorkedTriangleExactValues) {
  json a = ask(triangle_query("motion"));
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["op"], "motion");
  EXPECT_EQ(a["R"], json({"12/13", "5/13"}));
  EXPECT_EQ(a["u"], json({"215/507", "-365/1521"}));
  EXPECT_EQ(a["G"], json({"292/507", "172/169"}));
  EXPECT_EQ(a["X"], json({"215/507", "-365/1521"}));  // X is the image of v_0 = origin: X = u
  EXPECT_EQ(a["sP"], "71/117");
  EXPECT_EQ(a["sQ"], "73/468");
}

// The values above, checked against their definitions rather than trusted.
TEST(Motion, WorkedTriangleSatisfiesDefinitions) {
  json a = ask(triangle_query("motion"));
  Rational t = r("1/5"), c = q(a["R"][0]), s = q(a["R"][1]);
  EXPECT_EQ(c, (1 - t * t) / (1 + t * t));
  EXPECT_EQ(s, 2 * t / (1 + t * t));
  auto rot = [&](const V& v) { return V(c * v.x - s * v.y, s * v.x + c * v.y); };
  V u = pt(a["u"]), G = pt(a["G"]), X = pt(a["X"]);
  V P(r("1/3"), r("1")), Q(r("1"), r("0"));
  V v0(0, 0), v1(4, 0), v2(1, 3);
  V d2 = v0 - v2, d0 = v1 - v0;                          // edge directions of e_2 and e_0
  V n2(d2.y, -d2.x), n0(d0.y, -d0.x);                    // outward normals
  // P and Q lie on the moved edges, at the reported edge parameters.
  EXPECT_EQ(rot(v2 + q(a["sP"]) * d2) + u, P);
  EXPECT_EQ(rot(v0 + q(a["sQ"]) * d0) + u, Q);
  // G lies on both force lines (through P along R n_2, through Q along R n_0).
  EXPECT_EQ(dexrot::cross(G - P, rot(n2)), 0);
  EXPECT_EQ(dexrot::cross(G - Q, rot(n0)), 0);
  // X is the moved corner of e_2 and e_0, and XG is a diameter of circle(X, P, Q).
  EXPECT_EQ(X, rot(v0) + u);
  EXPECT_EQ(dexrot::dot(P - X, P - G), 0);
  EXPECT_EQ(dexrot::dot(Q - X, Q - G), 0);
}

TEST(Motion, ZeroRotationIsTheIdentity) {
  json query = triangle_query("motion");
  query["t"] = 0;
  json a = ask(query);
  EXPECT_EQ(a["R"], json({"1", "0"}));
  EXPECT_EQ(a["u"], json({"0", "0"}));
  EXPECT_EQ(a["sP"], "2/3");  // P = v_2 + (2/3)(v_0 - v_2)
  EXPECT_EQ(a["sQ"], "1/4");
}

// Issue 20 item 6: every op reads "backend" the same way, ops included.
TEST(Ops, EveryOpRefusesABadBackend) {
  for (const std::string& op : io::op_names())
    for (const json& backend : {json("FAST"), json(nullptr), json(1), json("double")}) {
      json query = {{"op", op}, {"backend", backend}};
      EXPECT_NE(expect_error(ask(query), "parse").find("\"backend\""), std::string::npos) << op << " with " << backend.dump();
    }
  EXPECT_FALSE(ask(json{{"op", "ops"}, {"backend", "mpq"}}).contains("error"));
}

// Issue 20 item 4: a NUL byte does not end the line's JSON.
TEST(Lines, ANulByteIsMalformedJson) {
  const std::string line("{\"op\":\"ops\"}\0garbage", 20);
  EXPECT_NE(expect_error(ask(line), "parse").find("NUL byte at byte 13"), std::string::npos);
  EXPECT_EQ(code_of(ask(std::string("{\"op\":\"ops\"}\0", 13))), "parse");
  EXPECT_EQ(code_of(ask(std::string("\0", 1))), "parse");
  EXPECT_FALSE(ask(R"({"op":"ops","id":"a\u0000b"})").contains("error"));  // the escape is JSON
}

TEST(Motion, CppBackendGivesTheSameAnswer) {
  json query = triangle_query("motion");
  json mpq = ask(query);
  query["backend"] = "cpp";
  EXPECT_EQ(ask(query), mpq);
  query["backend"] = "double";
  EXPECT_EQ(code_of(ask(query)), "parse");
}

// ---- track ----

TEST(Track, WorkedTriangleExactValues) {
  json a = ask(track_query());
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["op"], "track");
  EXPECT_EQ(a["u"], json({"215/507", "-365/1521"}));  // the motion fields are there too
  EXPECT_EQ(a["M"], json({"139/117", "293/117"}));
  EXPECT_EQ(a["sM"], "262/351");
  EXPECT_EQ(a["D"], json({"1/9", "-1/9"}));
  EXPECT_EQ(a["h2"], "8");  // dist((0,0), line through (4,0),(1,3))^2 = 12^2 / 18
}

TEST(Track, WorkedTriangleSatisfiesDefinitions) {
  json a = ask(track_query());
  Rational c = q(a["R"][0]), s = q(a["R"][1]);
  auto rot = [&](const V& v) { return V(c * v.x - s * v.y, s * v.x + c * v.y); };
  V u = pt(a["u"]), G = pt(a["G"]), X = pt(a["X"]), M = pt(a["M"]), D = pt(a["D"]);
  V v1(4, 0), v2(1, 3), d1 = v2 - v1, n1(d1.y, -d1.x);
  // M is on the moved e_1 at parameter sM, and GM is perpendicular to e_1.
  EXPECT_EQ(rot(v1 + q(a["sM"]) * d1) + u, M);
  EXPECT_EQ(dexrot::dot(M - G, rot(d1)), 0);
  // D is on the tracking force line and on the circle with diameter XG.
  EXPECT_EQ(dexrot::cross(D - G, rot(n1)), 0);
  EXPECT_EQ(dexrot::dot(D - X, D - G), 0);
  // Lemma 2: |DM|^2 = h2.
  EXPECT_EQ(dexrot::squared_length(D - M), q(a["h2"]));
}

TEST(Track, LemmaTwoCentreDoesNotMove) {
  json query = track_query();
  query["t"] = "-1/3";
  EXPECT_EQ(ask(query)["D"], json({"1/9", "-1/9"}));
}

TEST(Track, CppBackendGivesTheSameAnswer) {
  json query = track_query();
  json mpq = ask(query);
  query["backend"] = "cpp";
  EXPECT_EQ(ask(query), mpq);
}

// ---- force_closure ----

/// The reported unresisted y is nonzero and y . w >= 0 for every reported wrench.
void expect_unresisted_is_valid(const json& a) {
  ASSERT_TRUE(a.contains("unresisted")) << a.dump();
  dexrot::Wrench<Rational> y{q(a["unresisted"][0]), q(a["unresisted"][1]), q(a["unresisted"][2])};
  EXPECT_TRUE(y[0] != 0 || y[1] != 0 || y[2] != 0);
  for (const auto& w : a["wrenches"]) {
    dexrot::Wrench<Rational> v{q(w[0]), q(w[1]), q(w[2])};
    EXPECT_GE(dexrot::dot3(y, v), 0) << w.dump();
  }
}

// Left finger low, right high, bottom left, top right: the two couples turn
// opposite ways, so equal weights balance them and the grip is force closure.
TEST(ForceClosure, FourFingersOnASquareCanBeForceClosure) {
  json a = ask(square_grip("1/2", "3/2", "1/2", "3/2"));
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["force_closure"], true);
  EXPECT_EQ(a["rank"], 3);
  EXPECT_FALSE(a.contains("unresisted"));
  // w = (f.x, f.y, det(c, f)), f = -n_e (inward normal, not normalized).
  EXPECT_EQ(a["wrenches"], json({{"2", "0", "-1"}, {"-2", "0", "3"}, {"0", "2", "1"}, {"0", "-2", "-3"}}));
}

// Both couples turn the same way: the torque (0, 0, 1) direction is unresisted.
TEST(ForceClosure, FourFingersWithBothCouplesAlikeAreNot) {
  json a = ask(square_grip("1/2", "3/2", "3/2", "1/2"));
  EXPECT_EQ(a["force_closure"], false);
  EXPECT_EQ(a["rank"], 3);
  expect_unresisted_is_valid(a);
}

TEST(ForceClosure, ThreeFingersNever) {
  json a = ask(triangle_three_fingers());
  EXPECT_EQ(a["force_closure"], false);
  EXPECT_EQ(a["rank"], 3);
  expect_unresisted_is_valid(a);
}

TEST(ForceClosure, RawContacts) {
  json one = ask({{"op", "force_closure"}, {"contacts", {raw_contact({0, 0}, {1, 0})}}});
  EXPECT_EQ(one["rank"], 1);
  EXPECT_EQ(one["unresisted"], json({"0", "0", "1"}));  // a pure torque about the origin
  json none = ask({{"op", "force_closure"}, {"contacts", json::array()}});
  EXPECT_EQ(none["rank"], 0);
  EXPECT_EQ(none["force_closure"], false);
  // The square grip given as raw contacts answers like the edge form.
  json raw = ask(raw_square_grip());
  EXPECT_EQ(raw["force_closure"], true);
  EXPECT_EQ(raw["wrenches"], ask(square_grip("1/2", "3/2", "1/2", "3/2"))["wrenches"]);
}

TEST(ForceClosure, BadContacts) {
  auto fc = [](json contacts, bool with_polygon = true) {
    json query = {{"op", "force_closure"}, {"contacts", std::move(contacts)}};
    if (with_polygon) query["polygon"] = square();
    return ask(query);
  };
  EXPECT_NE(expect_error(fc({edge_contact(0, {1, 1})}), "not_on_edge").find("contacts[0].point"), std::string::npos);
  expect_error(fc({edge_contact(0, {3, 0})}), "not_on_edge");  // on the edge line, past v_1
  expect_error(fc({edge_contact(4, {1, 0})}), "bad_index");
  expect_error(fc({raw_contact({0, 0}, {0, 0})}), "degenerate");
  expect_error(fc({edge_contact(0, {1, 0})}, false), "parse");  // an edge contact needs the polygon
  expect_error(fc({{{"edge", 0}, {"point", {1, 0}}, {"push", {0, 1}}}}), "parse");
  expect_error(fc({{{"point", {1, 0}}}}), "parse");
  expect_error(fc({1, 2}), "parse");
  expect_error(fc("none"), "parse");
  expect_error(fc(json(io::max_contacts + 1, edge_contact(0, {1, 0}))), "too_large");
}

// ---- the registry ----

TEST(Registry, BuiltInOpsAreListed) {
  json a = ask(R"({"op":"ops","id":7})");
  for (const char* name : {"motion", "track", "force_closure", "ops"}) {
    EXPECT_NE(std::find(a["ops"].begin(), a["ops"].end(), name), a["ops"].end()) << name;
    EXPECT_TRUE(io::has_op(name));
  }
  EXPECT_EQ(a["id"], 7);
}

TEST(Registry, RegisteredOpsAnswerAndTheirErrorsAreClassified) {
  io::register_op("test_echo", [](const json& query) { return json{{"x", query.at("x")}}; });
  io::register_op("test_no_solution", [](const json&) -> json { throw InputError(ErrorCode::no_solution, "none"); });
  io::register_op("test_throws", [](const json&) -> json { throw std::runtime_error("boom"); });
  io::register_op("test_divides_by_zero", [](const json&) { return json{{"q", dexrot::to_text(Rational(Rational(1) / Rational(0)))}}; });
  io::register_op("test_not_object", [](const json&) { return json::array(); });

  EXPECT_EQ(ask(R"({"op":"test_echo","x":[1],"id":"a"})"), json({{"op", "test_echo"}, {"x", {1}}, {"id", "a"}}));
  EXPECT_EQ(code_of(ask(R"({"op":"test_no_solution"})")), "no_solution");
  for (const char* op : {"test_throws", "test_divides_by_zero", "test_not_object"}) {
    json a = ask({{"op", op}, {"id", 3}});
    EXPECT_TRUE(io::is_internal_error(a)) << a.dump();
    EXPECT_EQ(a["id"], 3);
    EXPECT_EQ(a["op"], op);
  }
  EXPECT_NE(message_of(ask(R"({"op":"test_throws"})")).find("boom"), std::string::npos);
  EXPECT_FALSE(io::is_internal_error(ask(R"({"op":"test_echo","x":1})")));
  io::register_op("test_echo", [](const json&) { return json{{"replaced", true}}; });
  EXPECT_EQ(ask(R"({"op":"test_echo"})")["replaced"], true);
}

// A core precondition thrown through an op is answered with its protocol code
// (io/errors.hpp: protocol_code) and the core's message.
TEST(Registry, CorePreconditionsAnswerTheirProtocolCode) {
  using dexrot::PreconditionError;
  using dexrot::Violation;
  for (Violation v : {Violation::malformed_rational, Violation::degenerate, Violation::not_convex, Violation::not_ccw,
                      Violation::bad_index, Violation::parallel_edges, Violation::not_on_edge}) {
    io::register_op("test_precondition", [v](const json&) -> json { throw PreconditionError(v, "core says no"); });
    json a = ask({{"op", "test_precondition"}, {"id", 4}});
    const std::string want = v == Violation::malformed_rational ? "parse" : std::string(dexrot::violation_name(v));
    EXPECT_EQ(code_of(a), want) << a.dump();
    EXPECT_EQ(message_of(a), "core says no");
    EXPECT_EQ(a["id"], 4);
    EXPECT_EQ(io::code_name(io::protocol_code(v)), want);
    InputError as_input(PreconditionError(v, "m"));
    EXPECT_EQ(io::code_name(as_input.code()), want);
    EXPECT_EQ(std::string(as_input.what()), "m");
  }
  for (io::ErrorCode c : io::error_codes) EXPECT_EQ(io::code_named(io::code_name(c)), c);
  EXPECT_EQ(io::code_named("internal"), std::nullopt);
}

// ---- one test per error class ----

TEST(Errors, Parse) {
  expect_error(ask(R"({"op": "motion",)"), "parse");           // malformed JSON
  expect_error(ask(R"({"op":"ops"} {"op":"ops"})"), "parse");  // two values on one line
  for (const char* not_object : {"[1, 2]", "42", "\"motion\"", "null"}) expect_error(ask(not_object), "parse");
  expect_error(ask(""), "parse");
  expect_error(ask(" \t "), "parse");
  expect_error(ask(R"({"id":1})"), "parse");  // no op
  expect_error(ask(R"({"op":5})"), "parse");

  json query = triangle_query("motion");
  query["t"] = 0.2;  // a float
  std::string msg = expect_error(ask(query), "parse");
  EXPECT_NE(msg.find("\"t\""), std::string::npos) << msg;
  EXPECT_NE(msg.find("\"1/3\""), std::string::npos) << msg;
  expect_error(ask(R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":1e0})"), "parse");

  query = triangle_query("motion");
  query.erase("t");
  EXPECT_NE(expect_error(ask(query), "parse").find("missing field \"t\""), std::string::npos);

  auto with = [](const char* field, json value) {
    json query = triangle_query("motion");
    query[field] = std::move(value);
    return ask(query);
  };
  EXPECT_NE(expect_error(with("i", "2"), "parse").find("\"i\""), std::string::npos);  // a string index
  expect_error(with("i", 2.0), "parse");
  expect_error(with("i", true), "parse");
  EXPECT_NE(expect_error(with("P", "x"), "parse").find("\"P\""), std::string::npos);
  expect_error(with("P", {1, 2, 3}), "parse");
  EXPECT_NE(expect_error(with("P", {"1/3", true}), "parse").find("P[1]"), std::string::npos);
  expect_error(with("polygon", {{"a", 1}}), "parse");
  EXPECT_NE(expect_error(with("polygon", {{0, 0}, {4, 0}, {1, "x"}}), "parse").find("polygon[2][1]"), std::string::npos);
  for (json bad : {json(true), json(nullptr), json::array({1}), json::object(), json("1/0"), json("abc"), json(" 1"),
                   json("0x10"), json(""), json("1e3")})
    expect_error(with("t", bad), "parse");
}

TEST(Errors, NotConvex) {
  auto motion_on = [](json polygon) {
    json query = triangle_query("motion");
    query["polygon"] = std::move(polygon);
    return ask(query);
  };
  expect_error(motion_on({{0, 0}, {4, 0}, {1, 1}, {0, 4}}), "not_convex");  // reflex vertex at (1,1)
  // The convex pentagon (0,0),(2,0),(3,2),(1,3),(-1,2) visited as a pentagram.
  expect_error(motion_on({{0, 0}, {3, 2}, {-1, 2}, {2, 0}, {1, 3}}), "not_convex");
}

TEST(Errors, NotCcw) {
  json query = triangle_query("motion");
  query["polygon"] = {{0, 0}, {1, 3}, {4, 0}};
  expect_error(ask(query), "not_ccw");
}

TEST(Errors, Degenerate) {
  auto motion_on = [](json polygon) {
    json query = triangle_query("motion");
    query["polygon"] = std::move(polygon);
    return ask(query);
  };
  expect_error(motion_on({{0, 0}, {4, 0}, {4, 0}, {1, 3}}), "degenerate");  // repeated vertex
  expect_error(motion_on({{0, 0}, {2, 0}, {4, 0}, {1, 3}}), "degenerate");  // three collinear
  expect_error(motion_on({{0, 0}, {4, 0}}), "degenerate");                  // two vertices
  expect_error(motion_on(json::array()), "degenerate");
}

TEST(Errors, NotOnEdge) {
  json query = triangle_query("motion");
  query["P"] = {1, 1};  // off the line y = 3x
  std::string msg = expect_error(ask(query), "not_on_edge");
  EXPECT_NE(msg.find("e_2 runs from (1, 3) to (0, 0)"), std::string::npos) << msg;
  query["P"] = {2, 6};  // on the line y = 3x, beyond v_2 = (1, 3)
  expect_error(ask(query), "not_on_edge");
  query = triangle_query("motion");
  query["Q"] = {5, 0};  // on the line of e_0, beyond v_1
  expect_error(ask(query), "not_on_edge");
}

TEST(Errors, ParallelEdges) {
  json query = {{"op", "motion"}, {"polygon", square()}, {"i", 0}, {"j", 2},
                {"P", {1, 0}},    {"Q", {1, 2}},       {"t", "1/2"}};
  expect_error(ask(query), "parallel_edges");
}

TEST(Errors, BadIndex) {
  auto with = [](const char* field, json value) {
    json query = track_query();
    query[field] = std::move(value);
    return ask(query);
  };
  expect_error(with("i", 5), "bad_index");
  expect_error(with("i", -1), "bad_index");
  expect_error(with("i", 0), "bad_index");  // i == j
  expect_error(with("k", 2), "bad_index");  // k == i
  expect_error(with("k", 0), "bad_index");  // k == j
  expect_error(with("k", 3), "bad_index");
  expect_error(with("i", json(std::uint64_t(18446744073709551615ull))), "bad_index");
}

TEST(Errors, Unsupported) {
  json a = ask(R"({"op":"frobnicate","id":{"n":1}})");
  std::string msg = expect_error(a, "unsupported");
  EXPECT_NE(msg.find("motion"), std::string::npos) << msg;  // lists what is supported
  EXPECT_EQ(a["id"], json({{"n", 1}}));
  EXPECT_EQ(a["op"], "frobnicate");
}

TEST(Errors, TooLarge) {
  json query = triangle_query("motion");
  query["t"] = std::string(600, '7') + "/3";
  expect_error(ask(query), "too_large");
  query["t"] = "1" + std::string(511, '0');  // exactly at the limit of 512 characters
  EXPECT_EQ(code_of(ask(query)), "");
  query["polygon"] = json(10001, {0, 0});
  expect_error(ask(query), "too_large");
  expect_error(ask(R"({"op":"ops","id":")" + std::string(io::max_line_bytes, 'x') + "\"}"), "too_large");
  expect_error(ask(std::string(100, '[') + std::string(100, ']')), "too_large");
}

// ---- numbers ----

TEST(Numbers, DecimalAndIntegerInput) {
  auto text = [](const json& v) { return dexrot::to_text(io::rational_from_json<Rational>(v, "x")); };
  EXPECT_EQ(text("0.125"), "1/8");
  EXPECT_EQ(text("-.5"), "-1/2");
  EXPECT_EQ(text("12."), "12");
  EXPECT_EQ(text("+7"), "7");
  EXPECT_EQ(text("6/4"), "3/2");
  EXPECT_EQ(text("-0/5"), "0");
  EXPECT_EQ(text(5), "5");
  EXPECT_EQ(text(-3), "-3");
  EXPECT_EQ(text(json(std::uint64_t(18446744073709551615ull))), "18446744073709551615");
  EXPECT_EQ(text(json(std::int64_t(-9223372036854775807 - 1))), "-9223372036854775808");
  EXPECT_EQ(dexrot::to_text(io::rational_from_json<CppRational>("0.125", "x")), "1/8");
}

// dexrot::parse_rational reads digit runs with a leading zero as octal (core
// bug, reported); json_io must still give the decimal value.
TEST(Numbers, LeadingZerosAreDecimal) {
  auto text = [](const json& v) { return dexrot::to_text(io::rational_from_json<Rational>(v, "x")); };
  EXPECT_EQ(text("0.010"), "1/100");
  EXPECT_EQ(text("0.08"), "2/25");
  EXPECT_EQ(text("007"), "7");
  EXPECT_EQ(text("010/012"), "5/6");
  EXPECT_EQ(text("-00.090"), "-9/100");
  EXPECT_EQ(dexrot::to_text(io::rational_from_json<CppRational>("0.09", "x")), "9/100");
  EXPECT_EQ(text("0." + std::string(509, '0') + "1"), "1/1" + std::string(510, '0'));  // 512 characters
  try {
    io::rational_from_json<Rational>("1/00", "x");
    FAIL() << "zero denominator accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), ErrorCode::parse);
  }
}

// The input limit is io's reader's (the core's parse_rational has none).
TEST(Numbers, LengthLimit) {
  const std::string long_text(600, '1');
  try {
    io::rational_from_json<dexrot::SmallRational>(long_text, "x");
    FAIL() << "600 characters accepted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.code(), ErrorCode::too_large);
    EXPECT_EQ(std::string(e.what()), "field \"x\": rational has 600 characters; the limit is 512");
  }
  EXPECT_EQ(dexrot::to_text(io::rational_from_json<Rational>(std::string(io::max_rational_chars, '1'), "x")),
            std::string(io::max_rational_chars, '1'));
  EXPECT_THROW(io::rational_from_json<Rational>(std::string(io::max_rational_chars + 1, '1'), "x"), InputError);
}

TEST(Numbers, DecimalThroughTheOracle) {
  json query = triangle_query("motion");
  query["t"] = 0;
  query["Q"] = {"0.5", 0};  // sQ = 0.5 / 4
  EXPECT_EQ(ask(query)["sQ"], "1/8");
}

TEST(Numbers, IndicesAndOutput) {
  EXPECT_EQ(io::index_from_json(2, "i"), 2);
  for (json bad : {json("2"), json(2.0), json(true), json(nullptr)}) {
    try {
      io::index_from_json(bad, "i");
      ADD_FAILURE() << bad.dump();
    } catch (const InputError& e) {
      EXPECT_EQ(e.code(), ErrorCode::parse);
    }
  }
  EXPECT_EQ(io::to_json(V(r("1/2"), r("-6/2"))), json({"1/2", "-3"}));
  EXPECT_EQ(io::polygon_from_json<CppRational>(square()).size(), 4u);
}

// ---- the stream ----

TEST(Stream, OneAnswerPerLineInOrder) {
  const std::string good = triangle_query("motion").dump();
  json tracked = track_query();
  tracked["id"] = {1, 2};
  std::istringstream in(R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5","id":1})"
                        "\n"
                        "{\"op\": \"motion\", \"id\": 2, \"t\": \n"  // malformed
                        "\n"                                        // blank
                        R"({"op":"nope","id":"x"})"
                        "\n" +
                        tracked.dump() + "\r\n" +  // CRLF
                        "[1]\n" +
                        good);  // last line without newline
  std::ostringstream out;
  io::run_oracle(in, out);
  std::istringstream answers(out.str());
  std::vector<json> a;
  for (std::string line; std::getline(answers, line);) a.push_back(json::parse(line));
  ASSERT_EQ(a.size(), 7u) << out.str();
  EXPECT_EQ(a[0]["id"], 1);
  EXPECT_EQ(a[0]["sP"], "71/117");
  EXPECT_EQ(code_of(a[1]), "parse");
  EXPECT_EQ(code_of(a[2]), "parse");
  EXPECT_EQ(code_of(a[3]), "unsupported");
  EXPECT_EQ(a[3]["id"], "x");
  EXPECT_EQ(a[4]["id"], json({1, 2}));
  EXPECT_EQ(a[4]["h2"], "8");
  EXPECT_EQ(code_of(a[5]), "parse");
  json expected = a[0];
  expected.erase("id");
  EXPECT_EQ(a[6], expected);  // bad lines before it left no trace
}

TEST(Stream, OverlongLineIsSkippedNotSplit) {
  std::istringstream in(std::string(io::max_line_bytes + 10, ' ') + "\n" + R"({"op":"ops","id":9})" + "\n");
  std::ostringstream out;
  io::run_oracle(in, out);
  std::istringstream answers(out.str());
  std::string first, second, extra;
  ASSERT_TRUE(std::getline(answers, first));
  ASSERT_TRUE(std::getline(answers, second));
  EXPECT_FALSE(std::getline(answers, extra));
  EXPECT_EQ(code_of(json::parse(first)), "too_large");
  EXPECT_EQ(json::parse(second)["id"], 9);
}

TEST(Stream, EmptyInputGivesNoAnswers) {
  std::istringstream in("");
  std::ostringstream out;
  io::run_oracle(in, out);
  EXPECT_EQ(out.str(), "");
}

// ---- lines at the length limit (issue 11.1) ----

/// {"op":"ops","id":"xx...x"}: exactly `bytes` bytes.
std::string ops_query_of_size(std::size_t bytes) {
  const std::string head = R"({"op":"ops","id":")", tail = "\"}";
  return head + std::string(bytes - head.size() - tail.size(), 'x') + tail;
}

std::vector<json> run_lines(const std::string& input) {
  std::istringstream in(input);
  std::ostringstream out;
  io::run_oracle(in, out);
  std::istringstream answers(out.str());
  std::vector<json> a;
  for (std::string line; std::getline(answers, line);) a.push_back(json::parse(line));
  return a;
}

// The '\r' at byte max_line_bytes + 1 was the last byte kept of an overlong
// line, so it was stripped as a line end and the cut line was answered.
TEST(Stream, CarriageReturnPastTheLimitIsContent) {
  const std::string full = ops_query_of_size(io::max_line_bytes);
  std::vector<json> a = run_lines(full + "\rmore\n" + R"({"op":"ops","id":9})" + "\n");
  ASSERT_EQ(a.size(), 2u);
  EXPECT_EQ(code_of(a[0]), "too_large") << a[0].dump().substr(0, 200);
  EXPECT_EQ(a[1]["id"], 9);
  a = run_lines(full + "\r\r\n");  // the first '\r' is content: max_line_bytes + 1 bytes
  ASSERT_EQ(a.size(), 1u);
  EXPECT_EQ(code_of(a[0]), "too_large");
}

TEST(Stream, LimitCountsContentNotTheLineEnd) {
  const std::string full = ops_query_of_size(io::max_line_bytes);
  for (const std::string& end : {std::string("\r\n"), std::string("\n"), std::string("\r"), std::string()}) {
    std::vector<json> a = run_lines(full + end);
    ASSERT_EQ(a.size(), 1u);
    EXPECT_EQ(code_of(a[0]), "") << "line end of " << end.size() << " bytes";
    EXPECT_EQ(a[0]["id"].get<std::string>().size(), io::max_line_bytes - 20);
  }
  for (const std::string& extra : {std::string(" "), std::string("x"), std::string(" \r")}) {
    std::vector<json> a = run_lines(full + extra + "\n" + R"({"op":"ops","id":9})" + "\r\n");
    ASSERT_EQ(a.size(), 2u);
    EXPECT_EQ(code_of(a[0]), "too_large");
    EXPECT_EQ(a[1]["id"], 9);
  }
}

// ---- read and write errors (issue 11.2, 11.3) ----

/// Gives `text`, then throws what a failing std::filebuf throws.
class FailingInput : public std::streambuf {
 public:
  explicit FailingInput(std::string text) : text_(std::move(text)) {
    setg(text_.data(), text_.data(), text_.data() + text_.size());
  }

 protected:
  int_type underflow() override { throw std::ios_base::failure("basic_filebuf::underflow error reading the file"); }

 private:
  std::string text_;
};

/// Accepts `room` bytes, then fails.
class FullOutput : public std::streambuf {
 public:
  explicit FullOutput(std::size_t room) : room_(room) {}
  std::string written;

 protected:
  int_type overflow(int_type c) override {
    if (traits_type::eq_int_type(c, traits_type::eof())) return traits_type::not_eof(c);
    if (written.size() >= room_) return traits_type::eof();
    written.push_back(traits_type::to_char_type(c));
    return c;
  }

 private:
  std::size_t room_;
};

TEST(Stream, ReadErrorEndsTheRunWithAMessage) {
  FailingInput buf(R"({"op":"ops","id":1})" "\n" R"({"op":"ops","id")");
  std::istream in(&buf);
  std::ostringstream out;
  io::StreamEnd end = io::run_oracle(in, out);
  EXPECT_EQ(end.kind, io::StreamEnd::Kind::read_error);
  EXPECT_EQ(end.answers, 1u);
  EXPECT_NE(end.message.find("cannot read line 2"), std::string::npos) << end.message;
  EXPECT_NE(end.message.find("underflow error"), std::string::npos) << end.message;
  EXPECT_EQ(json::parse(out.str())["id"], 1);
}

TEST(Stream, WriteErrorStopsReading) {
  std::istringstream in(R"({"op":"ops","id":1})" "\n" R"({"op":"ops","id":2})" "\n" R"({"op":"ops","id":3})" "\n");
  const std::string first = io::answer_line(R"({"op":"ops","id":1})") + "\n";
  FullOutput buf(first.size() + 5);
  std::ostream out(&buf);
  io::StreamEnd end = io::run_oracle(in, out);
  EXPECT_EQ(end.kind, io::StreamEnd::Kind::write_error);
  EXPECT_EQ(end.answers, 1u);
  EXPECT_NE(end.message.find("cannot write the answer to line 2"), std::string::npos) << end.message;
  EXPECT_EQ(buf.written.substr(0, first.size()), first);
  std::string rest;
  std::getline(in, rest);
  EXPECT_EQ(rest, R"({"op":"ops","id":3})");  // line 3 was not read
  EXPECT_TRUE(io::run_oracle(in, out).kind == io::StreamEnd::Kind::eof);  // nothing left to answer
}

TEST(Stream, EndsCleanlyAtEof) {
  std::istringstream in(R"({"op":"ops"})" "\n\n");
  std::ostringstream out;
  io::StreamEnd end = io::run_oracle(in, out);
  EXPECT_TRUE(end.ok());
  EXPECT_EQ(end.answers, 2u);
  EXPECT_EQ(end.message, "");
}

/// A pipe; both ends closed at the end of the scope.
struct Pipe {
  int fd[2] = {-1, -1};
  Pipe() { EXPECT_EQ(::pipe(fd), 0); }
  ~Pipe() {
    close_read();
    close_write();
  }
  void close_read() {
    if (fd[0] >= 0) ::close(fd[0]);
    fd[0] = -1;
  }
  void close_write() {
    if (fd[1] >= 0) ::close(fd[1]);
    fd[1] = -1;
  }
};

/// A file holding `text`, open for reading at its start (unlinked).
int file_with(const std::string& text) {
  char name[] = "/tmp/oracle_test_XXXXXX";
  int fd = ::mkstemp(name);
  EXPECT_GE(fd, 0);
  ::unlink(name);
  EXPECT_EQ(::write(fd, text.data(), text.size()), static_cast<ssize_t>(text.size()));
  ::lseek(fd, 0, SEEK_SET);
  return fd;
}

TEST(StreamFd, AnswersLikeRunOracle) {
  const std::string input = R"({"op":"ops","id":1})" "\n" "[1]\r\n" R"({"op":"ops","id":18446744073709551616})";
  int in = file_with(input);
  Pipe out;
  io::StreamEnd end = io::run_oracle_fd(in, out.fd[1]);
  ::close(in);
  out.close_write();
  EXPECT_TRUE(end.ok()) << end.message;
  EXPECT_EQ(end.answers, 3u);
  std::string got;
  char buf[4096];
  for (ssize_t n; (n = ::read(out.fd[0], buf, sizeof buf)) > 0;) got.append(buf, static_cast<std::size_t>(n));
  std::istringstream in_stream(input);
  std::ostringstream expected;
  io::run_oracle(in_stream, expected);
  EXPECT_EQ(got, expected.str());
}

TEST(StreamFd, ClosedOrDirectoryInputIsAReadError) {
  Pipe out;
  int closed = ::dup(0);
  ::close(closed);
  io::StreamEnd end = io::run_oracle_fd(closed, out.fd[1]);
  EXPECT_EQ(end.kind, io::StreamEnd::Kind::read_error);
  EXPECT_NE(end.message.find("Bad file descriptor"), std::string::npos) << end.message;
  int dir = ::open("/", O_RDONLY);
  ASSERT_GE(dir, 0);
  end = io::run_oracle_fd(dir, out.fd[1]);
  ::close(dir);
  EXPECT_EQ(end.kind, io::StreamEnd::Kind::read_error);
  EXPECT_NE(end.message.find("Is a directory"), std::string::npos) << end.message;
  EXPECT_THROW(io::read_all_fd(closed), std::system_error);
}

TEST(StreamFd, FullDiskIsAWriteError) {
  int full = ::open("/dev/full", O_WRONLY);
  if (full < 0) GTEST_SKIP() << "no /dev/full";
  int in = file_with(R"({"op":"ops"})" "\n" R"({"op":"ops"})" "\n");
  io::StreamEnd end = io::run_oracle_fd(in, full);
  ::close(in);
  ::close(full);
  EXPECT_EQ(end.kind, io::StreamEnd::Kind::write_error);
  EXPECT_EQ(end.answers, 0u);
  EXPECT_NE(end.message.find("No space left on device"), std::string::npos) << end.message;
}

TEST(StreamFd, GoneReaderIsAWriteErrorWhenSigpipeIsIgnored) {
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  ASSERT_EQ(::sigaction(SIGPIPE, &ignore, &old), 0);
  Pipe out;
  out.close_read();
  int in = file_with(R"({"op":"ops"})" "\n");
  io::StreamEnd end = io::run_oracle_fd(in, out.fd[1]);
  ::close(in);
  ::sigaction(SIGPIPE, &old, nullptr);
  EXPECT_EQ(end.kind, io::StreamEnd::Kind::write_error);
  EXPECT_NE(end.message.find("Broken pipe"), std::string::npos) << end.message;
}

// Issue 20 item 5: stdin a file never blocks, so the answers go out in 64 KiB
// blocks, not one flush per answer; when the reader goes after 100000 bytes
// the answers counted are those write(2) took whole, not the ones flushed.
TEST(StreamFd, WriteErrorCountsTheAnswersTheReaderGotWhole) {
  struct sigaction ignore {}, old {};
  ignore.sa_handler = SIG_IGN;
  ASSERT_EQ(::sigaction(SIGPIPE, &ignore, &old), 0);
  std::string input;
  for (int n = 1; n <= 30000; ++n) input += R"({"op":"ops","id":)" + std::to_string(n) + "}\n";
  int in = file_with(input);
  Pipe out;
  std::string got;
  std::thread reader([&] {
    char data[4096];
    while (got.size() < 100000) {
      ssize_t n = ::read(out.fd[0], data, std::min<std::size_t>(sizeof data, 100000 - got.size()));
      if (n <= 0) break;
      got.append(data, static_cast<std::size_t>(n));
    }
    out.close_read();
  });
  io::StreamEnd end = io::run_oracle_fd(in, out.fd[1]);
  reader.join();
  ::close(in);
  ::sigaction(SIGPIPE, &old, nullptr);
  const auto whole = static_cast<std::size_t>(std::count(got.begin(), got.end(), '\n'));
  const std::size_t answer_bytes = got.find('\n') + 1;
  ASSERT_EQ(end.kind, io::StreamEnd::Kind::write_error);
  EXPECT_GT(whole, 100u);
  EXPECT_GE(end.answers, whole);                                 // every answer the reader got
  EXPECT_LE(end.answers, whole + (1 << 16) / answer_bytes + 2);  // and at most a pipe buffer more
  EXPECT_NE(end.message.find("cannot write the answer to line " + std::to_string(end.answers + 1) + ": Broken pipe"),
            std::string::npos)
      << end.message;
}

// A non-blocking stdout whose reader is slow: write(2) says EAGAIN; the
// answers are waited on, not dropped.
TEST(StreamFd, NonBlockingOutputIsWaitedOn) {
  const std::size_t lines = 3000;  // about 500 KB of answers, several pipe buffers
  std::string input;
  for (std::size_t n = 0; n < lines; ++n) input += R"({"op":"ops","id":)" + std::to_string(n) + "}\n";
  int in = file_with(input);
  Pipe out;
  ASSERT_EQ(::fcntl(out.fd[1], F_SETFL, ::fcntl(out.fd[1], F_GETFL) | O_NONBLOCK), 0);
  std::string got;
  std::thread reader([&] {
    std::this_thread::sleep_for(std::chrono::milliseconds(200));  // the pipe fills up first
    char buf[1024];
    for (ssize_t n; (n = ::read(out.fd[0], buf, sizeof buf)) > 0;) {
      got.append(buf, static_cast<std::size_t>(n));
      if (got.size() % 65536 < 1024) std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
  });
  io::StreamEnd end = io::run_oracle_fd(in, out.fd[1]);
  out.close_write();
  reader.join();
  ::close(in);
  EXPECT_TRUE(end.ok()) << end.message;
  EXPECT_EQ(end.answers, lines);
  EXPECT_EQ(static_cast<std::size_t>(std::count(got.begin(), got.end(), '\n')), lines);
  EXPECT_EQ(got.substr(got.rfind('\n', got.size() - 2) + 1), io::answer_line(R"({"op":"ops","id":2999})") + "\n");
}

// ---- the id comes back as written (issue 11.8) ----

std::string id_text_in(const std::string& answer) {
  std::size_t at = answer.find("\"id\":");
  if (at == std::string::npos) return "<no id>";
  // The answers below put "id" before "op" and other keys, or last.
  std::size_t end = answer.find(",\"op\":", at);
  if (end == std::string::npos) end = answer.size() - 1;
  return answer.substr(at + 5, end - at - 5);
}

TEST(Ids, NumbersComeBackDigitForDigit) {
  for (const char* id : {"18446744073709551616", "18446744073709551617", "-9223372036854775809", "1E2", "1e2",
                         "100.0", "1.50", "-0", "0.1", "123456789012345678901234567890", "7", "-3", "2.5e-3"}) {
    std::string line = std::string(R"({"op":"ops","id":)") + id + "}";
    EXPECT_EQ(id_text_in(io::answer_line(line)), id) << line;
    line = std::string(R"({"id": )") + id + R"( , "op":"nope"})";  // an error answer, spaces around
    EXPECT_EQ(id_text_in(io::answer_line(line)), id) << line;
  }
  EXPECT_NE(io::answer_line(R"({"op":"ops","id":18446744073709551616})"),
            io::answer_line(R"({"op":"ops","id":18446744073709551617})"));
}

TEST(Ids, StructuredIdsComeBackAsWrittenWithoutSpaces) {
  EXPECT_EQ(id_text_in(io::answer_line(R"({"op":"ops","id": {"b" : 1E2, "a":[ 18446744073709551616 , "x \u0041\"}" ]} })")),
            R"({"b":1E2,"a":[18446744073709551616,"x \u0041\"}"]})");
  EXPECT_EQ(id_text_in(io::answer_line(R"({"op":"ops","id":"caf\u00e9"})")), R"("caf\u00e9")");
  EXPECT_EQ(id_text_in(io::answer_line(R"({"op":"ops","id":"é"})")), R"("é")");
  EXPECT_EQ(id_text_in(io::answer_line("{\"op\":\"ops\",\"id\":\t[true,\r\nnull, false]}")), "[true,null,false]");
  // The last of repeated keys, as nlohmann keeps; an escaped key; ids nested elsewhere are not the id.
  EXPECT_EQ(id_text_in(io::answer_line(R"({"id":1E0,"op":"ops","id":2E0})")), "2E0");
  EXPECT_EQ(id_text_in(io::answer_line(R"({"op":"ops","\u0069d":3E0})")), "3E0");
  EXPECT_EQ(id_text_in(io::answer_line(R"({"x":{"id":5E0},"op":"ops","y":["id",6],"id":7E0})")), "7E0");
  EXPECT_EQ(id_text_in(io::answer_line("\xEF\xBB\xBF{\"op\":\"ops\",\"id\":8E0}")), "8E0");
}

// Apart from the id's text, answers are nlohmann's compact dump, byte for byte.
TEST(Ids, AnswersAreOtherwiseUnchanged) {
  const std::vector<std::string> lines = {
      R"({"op":"ops","id":7})",
      R"({"op":"ops","id":{"a":[2,"x"],"b":1}})",  // ids written compact, keys sorted, numbers as nlohmann writes them
      R"({"op":"nope","id":"x"})",
      R"({"op":"motion","id":[1,2],"polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5"})",
      R"({"op":"motion","id":null,"polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":0.2})",
      R"({"op":"ops"})",
      R"({"op":"motion","t": )",
      "[1]",
  };
  for (const auto& line : lines) {
    std::string answer = io::answer_line(line);
    json parsed = json::parse(answer);
    EXPECT_EQ(answer, parsed.dump(-1, ' ', false, json::error_handler_t::replace)) << line;
  }
  json a = json::parse(io::answer_line(R"({"op":"motion","id":1E2,"polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5"})"));
  json expected = ask(triangle_query("motion"));
  expected["id"] = 100.0;
  EXPECT_EQ(a, expected);
}

// Junk of every kind gets one well-formed single-line answer.
TEST(Stream, AnswerLineNeverThrows) {
  const std::vector<std::string> junk = {
      std::string("\0", 1),
      "{\"op\":\"\xff\xfe\"}",                                  // invalid UTF-8
      "{\"op\":\"\\ud800\"}",                                   // lone surrogate
      R"({"op":"motion"})",                                     // no fields at all
      R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":1e999})",
      "{\"id\":" + std::string(63, '[') + std::string(63, ']') + ",\"op\":\"ops\"}",  // depth 64
      "{\"op\":\"" + std::string(1000, 'z') + "\xc3\xa9\"}",  // long op name, multibyte at the cut
      R"({"op":"track","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5","k":"1"})",
  };
  for (const auto& line : junk) {
    std::string out = io::answer_line(line);
    EXPECT_EQ(out.find('\n'), std::string::npos);
    json a = json::parse(out);
    ASSERT_TRUE(a.is_object());
    EXPECT_FALSE(io::is_internal_error(a)) << out;
  }
  EXPECT_EQ(json::parse(io::answer_line(junk[5]))["id"].size(), 1u);  // depth 64 is accepted
}


// ---- the cheaper stream (issue 10): grip cache, text answers, flushing ----

/// answer_line(line) in a thread of its own: no grip cached before it.
std::string fresh_answer(const std::string& line) {
  std::string out;
  std::thread([&] { out = io::answer_line(line); }).join();
  return out;
}

// The same bytes as the oracle wrote before answers were written as text and
// grips were cached (dexrot oracle at commit 2e4131d on these lines).
TEST(GripCache, AnswersAreTheBytesOfTheJsonDump) {
  const std::string motion = R"({"op":"motion","id":0,"polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"-5/19"})";
  const std::string track = R"({"op":"track","id":0,"polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"k":1,"P":["1/3",1],"Q":[1,0],"t":"-5/19"})";
  const std::string motion_answer = R"({"G":["121912/111747","5992/37249"],"R":["168/193","-95/193"],"X":["-10165/111747","206815/335241"],"id":0,"op":"motion","sP":"1423/1737","sQ":"2177/6948","u":["-10165/111747","206815/335241"]})";
  const std::string track_answer = R"({"D":["1/9","-1/9"],"G":["121912/111747","5992/37249"],"M":["4927/1737","1121/1737"],"R":["168/193","-95/193"],"X":["-10165/111747","206815/335241"],"h2":"8","id":0,"op":"track","sM":"2546/5211","sP":"1423/1737","sQ":"2177/6948","u":["-10165/111747","206815/335241"]})";
  for (int round = 0; round < 2; ++round) {  // a miss, then hits
    EXPECT_EQ(io::answer_line(motion), motion_answer);
    EXPECT_EQ(io::answer_line(track), track_answer);
  }
  // The in-process answer (JSON tree, no text sink) holds the same values.
  EXPECT_EQ(io::answer(json::parse(motion)), json::parse(motion_answer));
  EXPECT_EQ(io::answer(json::parse(track)), json::parse(track_answer));
  // Ids as written, and an id whose text is not nlohmann's (text path too).
  std::string with_id = motion;
  with_id.replace(with_id.find("\"id\":0"), 6, "\"id\": [1E2, \"a\\u0041\"]");
  std::string want = motion_answer;
  want.replace(want.find("\"id\":0"), 6, "\"id\":[1E2,\"a\\u0041\"]");
  EXPECT_EQ(io::answer_line(with_id), want);
}

TEST(GripCache, InterleavedRepeatsChangesAndErrorsGiveTheUncachedAnswers) {
  const std::string grip = R"("polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0])";
  const std::string other = R"("polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["2/3",2],"Q":[1,0])";
  auto line = [](const std::string& op, const std::string& fields, const std::string& rest) {
    return "{\"op\":\"" + op + "\"," + fields + "," + rest + "}";
  };
  struct Case {
    std::string line, code;  // code: "" for an answer, else the error code
    std::size_t hits, misses;  // cached_grip<SmallRational> (the default backend) counts this line adds
  };
  const std::vector<Case> cases = {
      {line("motion", grip, R"("t":"1/5")"), "", 0, 1},
      {line("motion", grip, R"("t":"-7/9")"), "", 1, 0},                       // a hit
      {line("motion", grip, R"("t":0.5)"), "parse", 1, 0},                     // an error after a hit (t)
      {line("motion", grip, R"("t":"3/7","id":9)"), "", 1, 0},                 // a hit after an error (t)
      {line("track", grip, R"("k":1,"t":"3/7")"), "", 1, 0},                   // motion's grip serves track
      {line("track", grip, R"("k":2,"t":"3/7")"), "bad_index", 1, 0},          // k == i after a hit
      {line("track", grip, R"("k":1,"t":"1/2","backend":"cpp")"), "", 0, 0},   // the cpp backend's own cache
      {line("motion", other, R"("t":"1/5")"), "", 0, 1},                       // a changed grip: a miss
      {line("motion", grip, R"("t":"1/5")"), "", 0, 1},                       // changed back: a miss
      // The same values with a float in them: a miss and the parse error (nlohmann's == says equal).
      {line("motion", R"("polygon":[[0,0],[4.0,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0])", R"("t":"1/5")"), "parse", 0, 1},
      {line("motion", grip, R"("t":"1/5")"), "", 0, 1},                       // rebuilt after an error in the grip
      {line("motion", R"("polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1.0],"Q":[1,0])", R"("t":"1/5")"), "parse", 0, 1},
      {line("motion", R"("polygon":[[0,0],[4,0],[1,3]],"i":2,"j":2,"P":["1/3",1],"Q":[1,0])", R"("t":"1/5")"), "bad_index", 0, 1},
      {line("motion", R"("polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1])", R"("t":"1/5")"), "parse", 0, 1},  // no Q
      {line("motion", R"("polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[2,1])", R"("t":"1/5")"), "not_on_edge", 0, 1},
      {line("motion", R"("polygon":[[0,0],[1,3],[4,0]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0])", R"("t":"1/5")"), "not_ccw", 0, 1},
      {line("motion", grip, R"("t":"1/5")"), "", 0, 1},
      {line("motion", grip, R"("t":"1/5")"), "", 1, 0},
  };
  std::thread([&] {  // a thread of its own: an empty cache at the start
    io::GripCacheCounts& counts = io::grip_cache_counts<dexrot::SmallRational>();
    for (const Case& c : cases) {
      const io::GripCacheCounts before = counts;
      const std::string got = io::answer_line(c.line);
      EXPECT_EQ(got, fresh_answer(c.line)) << c.line;
      EXPECT_EQ(code_of(json::parse(got)), c.code) << c.line << " -> " << got;
      EXPECT_EQ(counts.hits - before.hits, c.hits) << c.line;
      EXPECT_EQ(counts.misses - before.misses, c.misses) << c.line;
    }
  }).join();
}

// The key is the grip's values: spellings of one value share the entry, and
// a float never reads (nlohmann's 1 == 1.0 does not make a hit).
TEST(GripCache, KeyIsTheValues) {
  auto line = [](const std::string& P, const std::string& t) {
    return R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":)" + P + R"(,"Q":[1,0],"t":)" + t + "}";
  };
  struct Case {
    std::string line, code;
    std::size_t hits, misses;
  };
  const std::vector<Case> cases = {
      {line(R"(["1/3",1])", R"("1/5")"), "", 0, 1},
      {line(R"(["2/6","1"])", R"("1/5")"), "", 1, 0},           // the same values, spelt otherwise (fast path)
      {line(R"(["1/3", 1.0])", R"("1/5")"), "parse", 0, 1},      // a float: no hit, the parse error
      {line(R"(["1/3",1])", R"("1/5")"), "", 0, 1},              // rebuilt
      {line(R"(["0.33333",1])", R"("1/5")"), "not_on_edge", 0, 1},  // another value (JSON path: a decimal)
      {line(R"(["1/3",1])", R"("-2/5")"), "", 0, 1},
      {line(R"(["+1/3","01"])", R"("1/5")"), "", 1, 0},          // the JSON path's spellings hit too
  };
  std::thread([&] {
    io::GripCacheCounts& counts = io::grip_cache_counts<dexrot::SmallRational>();
    for (const Case& c : cases) {
      const io::GripCacheCounts before = counts;
      const std::string got = io::answer_line(c.line);
      EXPECT_EQ(got, fresh_answer(c.line)) << c.line;
      EXPECT_EQ(code_of(json::parse(got)), c.code) << c.line << " -> " << got;
      EXPECT_EQ(counts.hits - before.hits, c.hits) << c.line;
      EXPECT_EQ(counts.misses - before.misses, c.misses) << c.line;
    }
  }).join();
}

/// Reads one line from `fd` within `timeout_ms` (the line without '\n'); nullopt on timeout or EOF.
std::optional<std::string> read_line_within(int fd, int timeout_ms) {
  std::string line;
  const auto stop = std::chrono::steady_clock::now() + std::chrono::milliseconds(timeout_ms);
  for (;;) {
    auto left = std::chrono::duration_cast<std::chrono::milliseconds>(stop - std::chrono::steady_clock::now()).count();
    pollfd p{fd, POLLIN, 0};
    if (left <= 0 || ::poll(&p, 1, static_cast<int>(left)) <= 0) return std::nullopt;
    char c;
    if (::read(fd, &c, 1) != 1) return std::nullopt;
    if (c == '\n') return line;
    line.push_back(c);
  }
}

// An interactive caller: the input pipe stays open, each answer is read before
// the next query is sent (also when a partial next line is already waiting).
TEST(StreamFd, InteractiveCallerGetsEachAnswerAtOnce) {
  Pipe in, out;
  io::StreamEnd end;
  std::thread oracle([&] { end = io::run_oracle_fd(in.fd[0], out.fd[1]); });
  auto send = [&](const std::string& text) {
    ASSERT_EQ(::write(in.fd[1], text.data(), text.size()), static_cast<ssize_t>(text.size()));
  };
  const std::string q1 = triangle_query("motion").dump(), q2 = track_query().dump(), q3 = R"({"op":"ops","id":3})";
  send(q1 + "\n");
  EXPECT_EQ(read_line_within(out.fd[0], 10000), io::answer_line(q1));
  send(q2 + "\n" + q3.substr(0, 5));  // the next line's start comes with it
  EXPECT_EQ(read_line_within(out.fd[0], 10000), io::answer_line(q2));
  send(q3.substr(5) + "\n");
  EXPECT_EQ(read_line_within(out.fd[0], 10000), io::answer_line(q3));
  in.close_write();
  oracle.join();
  EXPECT_TRUE(end.ok()) << end.message;
  EXPECT_EQ(end.answers, 3u);
  EXPECT_EQ(read_line_within(out.fd[0], 1000), std::nullopt);  // nothing more
}

}  // namespace
