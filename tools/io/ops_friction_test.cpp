// ops_friction_test.cpp - the oracle's frictional force_closure and
// critical_friction (tools/io/ops_friction.hpp, ORACLE.md): exact answers on
// the textbook square grips, the error codes of the new fields, and the
// frictionless answers replayed byte for byte with "mu": "0" added.
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/ops_friction.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>

namespace {

using nlohmann::json;
namespace io = dexrot::io;

using namespace dexrot::io::test;

json with_mu(json contact, json mu) {
  contact["mu"] = std::move(mu);
  return contact;
}

/// The square's left finger at (0, 1/2) and right finger at (2, 3/2): Nguyen
/// gives force closure iff both mu exceed 1/2 (the segment's slope).
json offset_pair(json mu_left, json mu_right) {
  return {{"op", "force_closure"},
          {"polygon", square()},
          {"contacts", {with_mu(edge_contact(3, {0, "1/2"}), std::move(mu_left)),
                        with_mu(edge_contact(1, {2, "3/2"}), std::move(mu_right))}}};
}

TEST(FrictionOracle, SquareTwoFingersBelowAtAndAboveTheBoundary) {
  EXPECT_EQ(ask(offset_pair("1/2", "1/2"))["force_closure"], false);  // the boundary itself
  EXPECT_EQ(ask(offset_pair("499/1000", "1"))["force_closure"], false);
  EXPECT_EQ(ask(offset_pair("501/1000", "0.501"))["force_closure"], true);
  EXPECT_EQ(ask(offset_pair(3, 2))["force_closure"], true);
  json a = ask(offset_pair("1", "0"));  // the right finger frictionless
  EXPECT_EQ(a["force_closure"], false);
  // Left cone edges n +- mu n_perp, n = (2, 0) (not normalized), n_perp = (0, 2).
  EXPECT_EQ(a["cone_wrenches"][0], json({{"2", "2", "-1"}, {"2", "-2", "-1"}}));
  EXPECT_EQ(a["cone_wrenches"][1].size(), 1u);
  EXPECT_EQ(a["wrenches"], json({{"2", "0", "-1"}, {"-2", "0", "3"}}));
  ASSERT_TRUE(a.contains("unresisted"));
  for (const auto& cone : a["cone_wrenches"])
    for (const auto& w : cone) {
      dexrot::Rational dotp(0);
      for (int i = 0; i < 3; ++i)
        dotp += dexrot::parse_rational<dexrot::Rational>(a["unresisted"][i].get<std::string>()) *
                dexrot::parse_rational<dexrot::Rational>(w[i].get<std::string>());
      EXPECT_GE(dotp, 0);
    }
}

TEST(FrictionOracle, CriticalFrictionOfTheSquarePair) {
  json q = offset_pair(0, 0);
  q["op"] = "critical_friction";
  for (auto& c : q["contacts"]) c.erase("mu");
  json a = ask(q);
  ASSERT_EQ(io::error_code_of(a), "") << a.dump();
  EXPECT_EQ(a["kind"], "rational");
  EXPECT_EQ(a["mu_star"], "1/2");
  EXPECT_EQ(a["force_closure_at_mu_star"], false);
  q["backend"] = "cpp";
  json b = ask(q);
  EXPECT_EQ(b, a);
}

TEST(FrictionOracle, CriticalFrictionNoneAndZero) {
  json same_side = {{"op", "critical_friction"},
                    {"polygon", square()},
                    {"contacts", {edge_contact(0, {"1/2", 0}), edge_contact(0, {"3/2", 0})}}};
  EXPECT_EQ(ask(same_side)["kind"], "none");
  EXPECT_FALSE(ask(same_side).contains("mu_star"));
  json opposed = {{"op", "critical_friction"},
                  {"polygon", square()},
                  {"contacts", {edge_contact(3, {0, 1}), edge_contact(1, {2, 1})}}};
  json a = ask(opposed);
  EXPECT_EQ(a["kind"], "rational");
  EXPECT_EQ(a["mu_star"], "0");
  EXPECT_EQ(a["force_closure_at_mu_star"], false);
  json four = {{"op", "critical_friction"},
               {"polygon", square()},
               {"contacts", {edge_contact(3, {0, "1/2"}), edge_contact(1, {2, "3/2"}), edge_contact(0, {"1/2", 0}),
                             edge_contact(2, {"3/2", 2})}}};
  EXPECT_EQ(ask(four)["force_closure_at_mu_star"], true);
  EXPECT_EQ(ask(four)["mu_star"], "0");
}

/// A triangle grip whose mu* is irrational: the interval brackets it, the
/// polynomial changes sign across it, force closure flips across it.
TEST(FrictionOracle, AlgebraicCriticalCoefficientIsBracketed) {
  json q = {{"op", "critical_friction"},
            {"polygon", triangle()},
            {"contacts", {edge_contact(0, {2, 0}), edge_contact(1, {"7/2", "1/2"}), edge_contact(2, {"1/3", 1})}},
            {"width", "1/1000000"}};
  json a = ask(q);
  ASSERT_EQ(io::error_code_of(a), "") << a.dump();
  ASSERT_EQ(a["kind"], "algebraic") << a.dump();
  using R = dexrot::Rational;
  R lo = dexrot::parse_rational<R>(a["interval"][0].get<std::string>());
  R hi = dexrot::parse_rational<R>(a["interval"][1].get<std::string>());
  EXPECT_LE(hi - lo, R(1) / R(1000000));
  auto eval = [&](const R& x) {
    R v(0);
    for (std::size_t i = a["polynomial"].size(); i-- > 0;) v = v * x + dexrot::parse_rational<R>(a["polynomial"][i].get<std::string>());
    return v;
  };
  EXPECT_LT(eval(lo) * eval(hi), 0);
  // Irrational indeed: no candidate p/q of the rational root theorem (p | a_0,
  // q | a_n, small here) in the interval is a root.
  long long a0 = std::stoll(a["polynomial"][0].get<std::string>()), an = std::stoll(a["polynomial"].back().get<std::string>());
  for (long long p = 1; p <= (a0 < 0 ? -a0 : a0); ++p)
    for (long long d = 1; d <= an; ++d)
      if (a0 % p == 0 && an % d == 0 && lo < R(p) / R(d) && R(p) / R(d) < hi) EXPECT_NE(eval(R(p) / R(d)), 0);
  json fc = {{"op", "force_closure"}, {"polygon", q["polygon"]}, {"contacts", q["contacts"]}};
  for (auto& c : fc["contacts"]) c["mu"] = a["interval"][0];
  EXPECT_EQ(ask(fc)["force_closure"], false);
  for (auto& c : fc["contacts"]) c["mu"] = a["interval"][1];
  EXPECT_EQ(ask(fc)["force_closure"], true);
  EXPECT_EQ(a["force_closure_at_mu_star"], false);
}

TEST(FrictionOracle, ErrorsOfTheNewFields) {
  expect_error(ask(offset_pair("-1/2", "1")), "parse");     // negative
  EXPECT_NE(expect_error(ask(offset_pair("1", -1)), "parse").find("contacts[1].mu"), std::string::npos);
  expect_error(ask(offset_pair(0.5, "1")), "parse");         // a float: may be rounded
  expect_error(ask(offset_pair("sqrt2", "1")), "parse");     // not a rational
  expect_error(ask(offset_pair(true, "1")), "parse");
  expect_error(ask(offset_pair(json::array(), "1")), "parse");
  expect_error(ask(offset_pair("1/0", "1")), "parse");
  // mu on a raw contact with a zero push: its cone is undefined.
  expect_error(ask({{"op", "force_closure"}, {"contacts", {with_mu(raw_contact({0, 0}, {0, 0}), "1/2")}}}), "degenerate");
  // A contact with mu > 0 has two wrenches: at most 16 wrenches (the frictionless limit).
  json many = {{"op", "force_closure"}, {"polygon", square()},
               {"contacts", json(io::max_contacts / 2 + 1, with_mu(edge_contact(0, {1, 0}), "1"))}};
  expect_error(ask(many), "too_large");
  many["contacts"] = json(io::max_contacts / 2, with_mu(edge_contact(0, {1, 0}), "1"));
  EXPECT_EQ(ask(many)["force_closure"], false);
  json crit = {{"op", "critical_friction"}, {"polygon", square()}, {"contacts", {with_mu(edge_contact(0, {1, 0}), "1")}}};
  expect_error(ask(crit), "parse");  // critical_friction's contacts share the mu it searches
  crit["contacts"] = {raw_contact({0, 0}, {0, 0})};
  expect_error(ask(crit), "degenerate");
  crit["contacts"] = json(io::max_friction_contacts + 1, edge_contact(0, {1, 0}));
  expect_error(ask(crit), "too_large");
  crit["contacts"] = {raw_contact({std::string(41, '1'), 0}, {0, 1})};
  EXPECT_NE(expect_error(ask(crit), "too_large").find("40 characters"), std::string::npos);
  crit["contacts"] = {raw_contact({std::string(40, '1'), 0}, {0, 1})};
  EXPECT_EQ(ask(crit)["kind"], "none");
  json long_polygon = crit;
  long_polygon["polygon"] = {{0, 0}, {std::string(41, '2'), 0}, {0, 2}};
  long_polygon["contacts"] = {edge_contact(0, {1, 0})};
  expect_error(ask(long_polygon), "too_large");
  crit["contacts"] = {edge_contact(0, {1, 0})};
  crit["width"] = "0";
  expect_error(ask(crit), "parse");
  crit["width"] = "-1";
  expect_error(ask(crit), "parse");
  crit.erase("contacts");
  expect_error(ask(crit), "parse");
}

/// The frictionless force_closure queries of oracle_test.cpp (and more), each
/// replayed with "mu": "0" on every contact: the same answer, byte for byte.
TEST(FrictionOracle, FrictionlessAnswersAreByteIdenticalWithMuZero) {
  std::vector<json> queries = {
      square_grip("1/2", "3/2", "1/2", "3/2"),
      square_grip("1/2", "3/2", "3/2", "1/2"),
      triangle_three_fingers(),
      {{"op", "force_closure"}, {"contacts", {raw_contact({0, 0}, {1, 0})}}},
      {{"op", "force_closure"}, {"contacts", json::array()}},
      raw_square_grip(),
      {{"op", "force_closure"},
       {"contacts", {raw_contact({0, 0}, {1, 0}), raw_contact({1, 0}, {-1, 0}), raw_contact({0, 0}, {0, 1})}}},
  };
  for (json q : queries) {
    for (const char* backend : {"mpq", "cpp"}) {
      q["backend"] = backend;
      q["id"] = 42;
      std::string before = ask_line(q);
      json zero = q;
      for (auto& c : zero["contacts"]) c["mu"] = "0";
      EXPECT_EQ(ask_line(zero), before);
      for (auto& c : zero["contacts"]) c["mu"] = 0;  // a JSON integer zero
      EXPECT_EQ(ask_line(zero), before);
      EXPECT_FALSE(ask(zero).contains("cone_wrenches"));
    }
  }
}

TEST(FrictionOracle, OpIsListed) {
  json a = ask({{"op", "ops"}});
  auto ops = a["ops"].get<std::vector<std::string>>();
  EXPECT_NE(std::find(ops.begin(), ops.end(), "critical_friction"), ops.end());
}

}  // namespace
