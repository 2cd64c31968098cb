// adversarial_test.cpp - the reproducers of issue 11 (items 1-9) and the
// worst known query of each op, each with its expected bounded answer and a
// time bound (ctest label `adversarial`, tools/adversarial.sh). The process
// level reproducers (items 2, 3, 6, 7: read and write errors, verify's
// arguments and directories) are the ctest tests oracle_read_errors,
// oracle_write_errors, verify_rejects_bad_numbers and verify_unusable_dirs,
// which carry the same label.
//
// Bounds (tools/io/ORACLE.md, "Cost"): every query below answers, or is
// refused with too_large by the work budget, within `seconds` and
// `max_bytes`. The times are generous (about 3x the measured ones on the
// 2-vCPU reference machine, release build) so that a loaded machine passes and
// a lost bound (minutes, gigabytes) fails at once.
#include "dexrot/field.hpp"
#include "dexrot/io/budget.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/testing.hpp"

#include "draw.hpp"

#include <gtest/gtest.h>

#include <boost/multiprecision/gmp.hpp>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using Int = boost::multiprecision::mpz_int;
using Q = boost::multiprecision::mpq_rational;
namespace io = dexrot::io;
using namespace dexrot::io::test;

struct Timed {
  std::string line;  ///< the answer line
  double seconds = 0;
  json answer;
};

Timed ask_timed(const std::string& query_line) {
  auto start = std::chrono::steady_clock::now();
  Timed t;
  t.line = io::answer_line(query_line);
  t.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.answer = json::parse(t.line);
  return t;
}

std::string text(const Q& x) {
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  return denominator(x) == 1 ? numerator(x).str() : numerator(x).str() + "/" + denominator(x).str();
}

Int pow10(int e) {
  Int p(1);
  for (int k = 0; k < e; ++k) p *= 10;
  return p;
}

/// A strictly convex ccw n-gon with values of about `chars` characters, the
/// worst known shape for decide and containing_triangles: rational points of
/// the unit circle (half-angle tangents p/resolution at evenly spread
/// angles), scaled by 10^h and each coordinate rounded to a denominator of h
/// digits (pseudo-random, so the denominators share no factors), h = chars/3.
/// Every triple of its edges is tested by containing_triangles (1,360 of the
/// 4,960 triples of a 32-gon bound a containing triangle).
json big_polygon(int n, int chars, long long resolution = 1000) {
  const double pi = std::acos(-1.0);
  const int h = std::max(1, (chars - 2) / 3);
  const Int scale = pow10(h), low = pow10(h - 1);
  Int state(12345);
  auto next_denominator = [&] {
    state = (state * Int("6364136223846793005") + Int("1442695040888963407")) % (scale * 1000 + 7);
    return low + state % (scale - low);
  };
  json poly = json::array();
  for (int k = 0; k < n; ++k) {
    double theta = -pi + (2 * pi * (k + 0.5)) / n;
    Q t(Int(static_cast<long long>(std::llround(std::tan(theta / 2) * resolution))), Int(resolution));
    json p = json::array();
    for (const Q& v : {Q((1 - t * t) / (1 + t * t)), Q(2 * t / (1 + t * t))}) {
      Int d = next_denominator();
      Q x = v * Q(scale) * Q(d);
      Int r = boost::multiprecision::numerator(x) / boost::multiprecision::denominator(x);  // floor for x > 0, ceil below
      p.push_back(text(Q(r, d)));
    }
    poly.push_back(p);
  }
  return poly;
}

/// The characters of the longest coordinate of `poly`.
std::size_t longest(const json& poly) {
  std::size_t m = 0;
  for (const auto& p : poly)
    for (const auto& c : p) m = std::max(m, c.get<std::string>().size());
  return m;
}

/// The 13-14-15 triangle scaled by 10^e with the fingers at the midpoints of
/// AB and CA (ORACLE.md's gait example), asking for 1000 turns in at most
/// `steps` robust steps.
json big_gait(int e, int steps) {
  Int s = pow10(e);
  auto v = [&](long long x, long long y, long long d = 1) {
    return json::array({text(Q(Int(x) * s, Int(d))), text(Q(Int(y) * s, Int(d)))});
  };
  return {{"op", "gait"},         {"polygon", json::array({v(0, 0), v(14, 0), v(5, 12)})}, {"edges", {0, 2, 1}},
          {"P", v(7, 0)},         {"Q", v(5, 12, 2)},                          {"angle", {{"t", "1"}, {"turns", 1000}}},
          {"max_steps", steps}};
}

/// Expects the answer within the bounds; returns it.
json expect_bounded(const json& query, double seconds, std::size_t max_bytes, const char* what) {
  Timed t = ask_timed(query.dump());
  EXPECT_LE(t.seconds, seconds) << what << ": " << t.line.substr(0, 300);
  EXPECT_LE(t.line.size(), max_bytes) << what;
  EXPECT_NE(code_of(t.answer), "internal") << what << ": " << t.line.substr(0, 300);
  std::cout << "[ adversarial ] " << what << ": estimate " << io::work_estimate(query.value("op", ""), query)
            << " units, " << t.line.size() << " bytes in " << t.seconds << " s"
            << (code_of(t.answer).empty() ? "" : " (" + code_of(t.answer) + ")") << "\n";
  return t.answer;
}

/// Expects a quick too_large from the work budget.
void expect_budget_refusal(const json& query, const char* what) {
  json a = expect_bounded(query, 1.0, 4096, what);
  EXPECT_EQ(code_of(a), "too_large") << what << ": " << a.dump().substr(0, 300);
  EXPECT_NE(message_of(a).find("work budget"), std::string::npos) << message_of(a);
}

// ---- item 1: a '\r' just past the 1 MiB cap ----

TEST(Adversarial, Item1CarriageReturnPastTheCapIsTooLarge) {
  const std::string head = R"({"op":"ops","id":1)";
  std::string exact = head + std::string(io::max_line_bytes - head.size() - 1, ' ') + "}";  // 1 MiB of content
  std::istringstream in(exact + "\r\n" + exact + "\rx\n" + exact + " \r\n" + "{\"op\":\"ops\",\"id\":2}\n");
  std::ostringstream out;
  ASSERT_TRUE(io::run_oracle(in, out).ok());
  std::vector<json> answers;
  std::istringstream lines(out.str());
  for (std::string l; std::getline(lines, l);) answers.push_back(json::parse(l));
  ASSERT_EQ(answers.size(), 4u);
  EXPECT_EQ(code_of(answers[0]), "") << answers[0].dump();     // exactly 1 MiB + "\r\n": answered
  EXPECT_EQ(code_of(answers[1]), "too_large");                 // byte 1,048,577 is '\r' (then "x"): over
  EXPECT_EQ(code_of(answers[2]), "too_large");                 // 1 MiB + 1 byte, then "\r\n": over
  EXPECT_EQ(answers[3]["id"], 2);                           // the stream goes on
}

// ---- item 4: draw's nesting guard ----

TEST(Adversarial, Item4DrawRefusesDeepNesting) {
  const std::vector<std::string> inputs{
      "{\"op\":\"ops\",\"id\":" + std::string(70000, '[') + std::string(70000, ']') + "}",
      "{\"input\":{\"op\":\"ops\"},\"witness\":" + std::string(70000, '{') + "}"};
  for (const std::string& input : inputs) {
    try {
      dexrot::tool::draw_svg_text(input);
      ADD_FAILURE() << "drew a 70,000-level document";
    } catch (const dexrot::io::InputError& e) {
      EXPECT_EQ(e.code(), dexrot::io::ErrorCode::too_large) << e.what();
    }
  }
}

// ---- item 5: one printed form per surd ----

TEST(Adversarial, Item5ScaledTriangleSurdIsCanonical) {
  for (const char* k : {"1", "53", "1000000007", "123456789012345678901"}) {
    const Q s{Int(std::string(k))};
    auto v = [&](long long x, long long y) { return json::array({text(Q(x) * s), text(Q(y) * s)}); };
    json q = {{"op", "reach"}, {"polygon", json::array({v(0, 0), v(2, 0), v(0, 2)})}, {"i", 0}, {"j", 2}, {"k", 1},
              {"P", v(1, 0)},  {"Q", v(0, 1)},                           {"sense", "ccw"}};
    json a = expect_bounded(q, 1.0, 4096, "reach, right isosceles scaled");
    EXPECT_EQ(a["t"], json::parse(R"({"a":"-1","b":"1","r":"2"})")) << "scaled by " << k;
  }
}

// ---- item 8: ids echoed as written ----

TEST(Adversarial, Item8IdsComeBackDigitForDigit) {
  for (const char* id : {"18446744073709551616", "18446744073709551617", "1E2", "-0", "1.50"}) {
    std::string line = io::answer_line(std::string(R"({"op":"ops","id":)") + id + "}");
    EXPECT_NE(line.find(std::string("\"id\":") + id + ","), std::string::npos) << line;
  }
}

// ---- item 9: the three reproducers of the issue ----

// 3,150 bytes: 13-14-15 triangle scaled by 10^500, 1024 steps. Before: one
// 1.06 GB line after 246 s (3.84 GB peak memory).
// Now: within the default budget, about 5.5 MB in 0.6 s (the answer is linear
// in the steps, and the total's z stays primitive).
TEST(Adversarial, Item9GaitScaledBy10To500) {
  json q = big_gait(500, 1024);
  EXPECT_LT(q.dump().size(), 4000u);
  json a = expect_bounded(q, 5.0, 8u << 20, "gait 13-14-15 x 10^500, 1024 steps");
  ASSERT_EQ(code_of(a), "") << a.dump().substr(0, 300);
  EXPECT_EQ(a["steps"].size(), 1024u);
  EXPECT_EQ(a["total"], ask_timed(big_gait(0, 1024).dump()).answer["total"]);  // the scale does not matter
  EXPECT_LT(a["total"].dump().size(), 2000u);
}

// Before: a 49 MB answer in 27 s.
TEST(Adversarial, Item9ContainingTriangles32GonOf510Characters) {
  json poly = big_polygon(32, 510);
  EXPECT_GE(longest(poly), 500u);
  expect_budget_refusal({{"op", "containing_triangles"}, {"polygon", poly}},
                        "containing_triangles 32-gon, 510-character values");
}

// Before: 26 s (305 s on cpp).
TEST(Adversarial, Item9Decide24GonOf511Characters) {
  json poly = big_polygon(24, 511);
  EXPECT_GE(longest(poly), 500u);
  for (const char* backend : {"mpq", "cpp"})
    expect_budget_refusal({{"op", "decide"}, {"polygon", poly}, {"backend", backend}},
                          "decide 24-gon, 511-character values");
}

// ---- the worst known query of each op within the default budget ----

TEST(Adversarial, WorstDecideWithinTheBudget) {
  json a = expect_bounded({{"op", "decide"}, {"polygon", big_polygon(24, 150)}}, 6.0, 1u << 20,
                          "decide 24-gon, 150 chars");
  EXPECT_EQ(code_of(a), "") << a.dump().substr(0, 300);
}

TEST(Adversarial, WorstContainingTrianglesWithinTheBudget) {
  json a = expect_bounded({{"op", "containing_triangles"}, {"polygon", big_polygon(32, 70)}}, 6.0, 8u << 20,
                          "containing_triangles 32-gon, 70 chars");
  EXPECT_EQ(code_of(a), "") << a.dump().substr(0, 300);
}

TEST(Adversarial, WorstRobustWithinTheBudget) {
  json a = expect_bounded({{"op", "robust"}, {"polygon", big_polygon(24, 100)}}, 6.0, 4u << 20,
                          "robust 24-gon, 100 chars");
  EXPECT_EQ(code_of(a), "") << a.dump().substr(0, 300);
  // max_rounds 4096 counts 16 times the rounds (they are not always cut short by a fixpoint)
  expect_budget_refusal({{"op", "robust"}, {"polygon", big_polygon(24, 100)}, {"max_rounds", 4096}},
                        "robust 24-gon, 100 chars, 4096 rounds");
}

// Many rounds on few nodes: a near-square rectangle's lap is a translation by
// 2, so its chains die only after 2,000 rounds (the per-round term of the
// estimate; without it 4096 rounds were estimated at 7 ms and took 0.28 s).
TEST(Adversarial, RobustManyRoundsWithinTheBudget) {
  json a = expect_bounded(json::parse(R"({"op":"robust","polygon":[[0,0],[1001,0],[1001,1000],[0,1000]],"max_rounds":4096})"),
                          2.0, 1u << 20, "robust 1001 x 1000 rectangle, 4096 rounds");
  EXPECT_EQ(a["verdict"], "not_robust") << a.dump().substr(0, 300);
  EXPECT_EQ(a["empty_round"], 2001);
  EXPECT_GE(io::work_estimate("robust", json::parse(R"({"polygon":[[0,0],[1001,0],[1001,1000],[0,1000]],"max_rounds":4096})")),
            250000u);
}

// The near-square boxes a planner meets: the rounds jump across laps (phases),
// so a 10^9 + 1 by 10^9 rectangle (two billion rounds) is decided at once, with
// a longest chain of 2 x 10^9 steps in a few segments.
TEST(Adversarial, RobustHugeNearSquareRectangleAtOnce) {
  json a = expect_bounded(
      json::parse(R"({"op":"robust","polygon":[[0,0],[1000000001,0],[1000000001,1000000000],[0,1000000000]]})"), 1.0,
      1u << 16, "robust (10^9 + 1) x 10^9 rectangle");
  EXPECT_EQ(a["verdict"], "not_robust") << a.dump().substr(0, 300);
  EXPECT_EQ(a["empty_round"], 2000000001u);
  EXPECT_EQ(a["longest_chain"]["steps"], 2000000000u);
  EXPECT_LE(a["longest_chain"]["segments"].size(), 8u);
  EXPECT_FALSE(a["longest_chain"].contains("positions"));
  EXPECT_GE(a["phases"].size(), 1u);
}

TEST(Adversarial, WorstGaitWithinTheBudget) {
  json a = expect_bounded(big_gait(0, 1024), 10.0, 4u << 20, "gait 13-14-15, 1024 steps");
  EXPECT_EQ(code_of(a), "") << a.dump().substr(0, 300);
  EXPECT_EQ(a["steps"].size(), 1024u);
}

// Slip mode (issue 19 item 2): each step stopped short of an irrational event
// moves the carried contacts by a rotation whose half-angle tangent is the
// simplest rational within 2^-32 of the event, so the values grow by a bounded
// number of characters per step (the dyadic stop of before added about 29;
// a rotation of height h adds about 2h to a point, so some growth per stopped
// step is inherent to an exact rational stop). The estimate grows like
// steps^2.5 and is compared with the time on the worst admitted query.
json slip_gait(int steps) {
  json q = json::parse(R"({"op":"gait","polygon":[[0,0],[3,0],[1,2]],"edges":[0,1,2],"P":["1","0"],"Q":["2","1"],)"
                       R"("angle":{"z":["0","1"],"turns":100},"mode":"slip"})");
  q["max_steps"] = steps;
  return q;
}

TEST(Adversarial, WorstSlipGaitWithinTheBudget) {
  int steps = 1;
  while (io::work_estimate("gait", slip_gait(steps + 1)) <= io::default_budget) ++steps;
  EXPECT_GE(steps, 64);
  const std::uint64_t estimate = io::work_estimate("gait", slip_gait(steps));
  // one unit is about a microsecond: three times the estimate, as for every bound here
  json a = expect_bounded(slip_gait(steps), 3.0 * static_cast<double>(estimate) / 1e6, 8u << 20,
                          "slip gait, one-digit triangle, the most steps the default budget admits");
  ASSERT_EQ(code_of(a), "") << a.dump().substr(0, 300);
  ASSERT_EQ(a["steps"].size(), static_cast<std::size_t>(steps));
  // Values grow by at most 16 characters per step (measured: about 15; the
  // dyadic stop of before: about 29, 2320 characters here).
  std::size_t shorts = 0, longest = 0;
  for (const auto& st : a["steps"]) {
    shorts += st.contains("stopped_short");
    for (const auto& p : st["end_contacts"])
      for (const auto& c : p) longest = std::max(longest, c.get<std::string>().size());
  }
  EXPECT_GE(shorts, static_cast<std::size_t>(steps) / 2);
  EXPECT_LE(longest, 30 + 16 * static_cast<std::size_t>(steps));
  expect_budget_refusal(slip_gait(steps + 1), "slip gait, one step more");
  json at_max = slip_gait(1024);
  at_max["budget"] = io::max_budget;
  expect_budget_refusal(at_max, "slip gait, 1024 steps, the largest budget");
}

// The constant-work ops on the largest polygon a line holds.
TEST(Adversarial, WorstConstantOpsOnTheLargestPolygon) {
  json poly = big_polygon(10000, 40, 1000000);
  json motion = {{"op", "motion"}, {"polygon", poly}, {"i", 0}, {"j", 2500}, {"t", "1/3"}};
  motion["P"] = poly[0];
  motion["Q"] = poly[2500];
  std::string line = motion.dump();
  EXPECT_LE(line.size(), io::max_line_bytes);
  EXPECT_GE(line.size(), io::max_line_bytes / 2);
  for (const char* op : {"motion", "track", "reach", "regions"}) {
    json q = motion;
    q["op"] = op;
    q["k"] = 5000;
    q["sense"] = "ccw";
    expect_bounded(q, 5.0, 1u << 16, op);
  }
}

// ---- the budget field ----

TEST(Budget, FieldIsReadAndChecked) {
  json q = {{"op", "decide"}, {"polygon", big_polygon(24, 300)}};
  const std::uint64_t need = io::work_estimate("decide", q);
  EXPECT_GT(need, io::default_budget);
  json refused = ask_timed(q.dump()).answer;
  EXPECT_EQ(code_of(refused), "too_large");
  EXPECT_NE(message_of(refused).find("over the budget of " + std::to_string(io::default_budget) + " (the default"),
            std::string::npos)
      << message_of(refused);
  q["budget"] = need - 1;
  EXPECT_NE(message_of(ask_timed(q.dump()).answer).find("(field \"budget\")"), std::string::npos);
  for (const json& bad : {json(0), json(-5), json("1000"), json(1.5), json(io::max_budget + 1)}) {
    q["budget"] = bad;
    EXPECT_EQ(code_of(ask_timed(q.dump()).answer), "parse") << bad.dump();
  }
  // The estimate reads sizes only: the same for both backends, before any parsing.
  json cpp = q;
  cpp["backend"] = "cpp";
  EXPECT_EQ(io::work_estimate("decide", cpp), need);
  // Every op's estimate of a small query is far below the default budget (a
  // gait without max_steps runs 64 steps, each counted at the cost of the
  // field of the edge lengths: a twentieth).
  for (const char* op : {"motion", "track", "reach", "regions", "force_closure", "ops", "decide", "robust",
                         "containing_triangles", "gait"})
    EXPECT_LT(io::work_estimate(op, json::parse(R"({"polygon":[[0,0],[4,0],[1,3]]})")),
              io::default_budget / (std::string(op) == "gait" ? 20 : 100))
        << op;
}

}  // namespace
