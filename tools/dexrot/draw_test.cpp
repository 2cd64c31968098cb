// draw_test.cpp - `dexrot draw`: the SVG is well formed and shows the expected
// labels and exact values for each op and for every corpus entry; bad input
// gets the oracle's error code and message.
#include "draw.hpp"

#include "dexrot/field.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using dexrot::tool::draw_svg;
using dexrot::tool::draw_svg_text;
using namespace dexrot::io::test;

/// Tags balance (a minimal XML check: every element closed in order, no stray '<' or '&').
::testing::AssertionResult well_formed(const std::string& svg) {
  if (svg.rfind("<svg", 0) != 0) return ::testing::AssertionFailure() << "does not start with <svg";
  std::string trimmed = svg.substr(0, svg.find_last_not_of(" \n") + 1);
  if (trimmed.size() < 6 || trimmed.compare(trimmed.size() - 6, 6, "</svg>") != 0)
    return ::testing::AssertionFailure() << "does not end with </svg>";
  std::vector<std::string> stack;
  std::size_t pos = 0;
  while ((pos = svg.find('<', pos)) != std::string::npos) {
    if (svg.compare(pos, 4, "<!--") == 0) {
      pos = svg.find("-->", pos);
      if (pos == std::string::npos) return ::testing::AssertionFailure() << "unclosed comment";
      continue;
    }
    std::size_t end = svg.find('>', pos);
    if (end == std::string::npos) return ::testing::AssertionFailure() << "unclosed tag at " << pos;
    std::string tag = svg.substr(pos + 1, end - pos - 1);
    if (tag.find('<') != std::string::npos) return ::testing::AssertionFailure() << "'<' inside a tag at " << pos;
    if (tag.empty()) return ::testing::AssertionFailure() << "empty tag";
    if (tag[0] == '/') {
      std::string name = tag.substr(1);
      if (stack.empty() || stack.back() != name)
        return ::testing::AssertionFailure() << "</" << name << "> does not close <" << (stack.empty() ? "" : stack.back()) << ">";
      stack.pop_back();
    } else if (tag.back() != '/') {
      stack.push_back(tag.substr(0, tag.find_first_of(" \n\t")));
    }
    pos = end + 1;
  }
  if (!stack.empty()) return ::testing::AssertionFailure() << "<" << stack.back() << "> never closed";
  for (std::size_t a = svg.find('&'); a != std::string::npos; a = svg.find('&', a + 1)) {
    std::string ent = svg.substr(a, 6);
    if (ent.rfind("&amp;", 0) && ent.rfind("&lt;", 0) && ent.rfind("&gt;", 0) && ent.rfind("&quot;", 0))
      return ::testing::AssertionFailure() << "unescaped & at " << a;
  }
  if (svg.find("nan") != std::string::npos && svg.find(">nan") != std::string::npos)
    return ::testing::AssertionFailure() << "nan in the output";
  return ::testing::AssertionSuccess();
}

bool has(const std::string& svg, const std::string& text) { return svg.find(text) != std::string::npos; }

void expect_oracle_error(const json& q, const std::string& code);

TEST(Draw, MotionShowsGripCentreCircleAndExactValues) {
  json q = triangle_query("motion");
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "G = (292/507, 172/169)")) << "the README's example G";
  EXPECT_TRUE(has(svg, "X = (215/507, -365/1521)"));
  EXPECT_TRUE(has(svg, "P and Q on the circle with diameter XG (exact check): yes"));
  EXPECT_TRUE(has(svg, "<circle class=\"circle\""));
  EXPECT_TRUE(has(svg, "class=\"moved\""));
  EXPECT_TRUE(has(svg, ">e0<") && has(svg, ">v2<"));
  EXPECT_TRUE(has(svg, "Legend"));
}

TEST(Draw, TrackShowsTrackingFingerAndD) {
  json q = {{"op", "track"}, {"polygon", triangle()}, {"i", 2}, {"j", 0}, {"k", 1},
            {"P", {"1/3", 1}}, {"Q", {1, 0}}, {"t", "1/5"}, {"id", 7}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "G = (292/507, 172/169)"));
  EXPECT_TRUE(has(svg, ">M<") || has(svg, " M<") || has(svg, ">M "));
  EXPECT_TRUE(has(svg, "D on the circle: yes"));
  EXPECT_TRUE(has(svg, "h2 = "));
  EXPECT_TRUE(has(svg, "(id 7)"));
}

TEST(Draw, ReachNamesTheEvent) {
  // G reaches Q (blocked_j) at a rational pose (|z|^2 a rational square).
  json q = {{"op", "reach"}, {"polygon", {{0, 0}, {4, 0}, {0, 3}}}, {"i", 2}, {"j", 1}, {"k", 0},
            {"P", {"0", "3/2"}}, {"Q", {"1", "9/4"}}, {"sense", "ccw"}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "blocked_j: G reaches Q"));
  EXPECT_TRUE(has(svg, "event pose: rational (blocked_pose), drawn exactly"));
  EXPECT_TRUE(has(svg, "class=\"sense\""));
  // L3.blocking/first_blocked: contact P leaves first (a surd pose, drawn approximately).
  json l = {{"op", "reach"}, {"polygon", {{0, 0}, {2, 0}, {3, 1}}}, {"i", 0}, {"j", 2}, {"k", 1},
            {"P", {1, 0}}, {"Q", {"3/2", "1/2"}}, {"sense", "cw"}};
  svg = draw_svg(l);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "leaves: contact P leaves e0 at v1"));
  EXPECT_TRUE(has(svg, "event pose: rational, drawn exactly")) << "t = -1/3 is rational";
  // L4.reach/towards_Q: blocked_i at an irrational pose (t = -1 + sqrt(2)).
  json s = {{"op", "reach"}, {"polygon", json::parse(R"([[0,1],[0,0],[1,1]])")}, {"i", 1}, {"j", 0}, {"k", 2},
            {"P", {"1/2", "1/2"}}, {"Q", {0, 0}}, {"sense", "ccw"}};
  svg = draw_svg(s);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "blocked_i: G reaches P"));
  EXPECT_TRUE(has(svg, "t = tan(theta/2) = -1 + sqrt(2)"));
  EXPECT_TRUE(has(svg, "R' = (1 - 1/2*sqrt(2), 1/2*sqrt(2))"));
  EXPECT_TRUE(has(svg, "decimal approximation"));
}

TEST(Draw, RegionsShowsR1R2R3AndPerpendiculars) {
  json q = {{"op", "regions"}, {"polygon", json::parse("[[0,0],[6,0],[5,4],[1,4]]")}, {"i", 2}, {"j", 0}, {"k", 1}};
  ASSERT_TRUE(dexrot::io::answer(q).value("exists", false));
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  for (const char* label : {">U1<", ">U2<", ">V1<", ">V2<", ">W1<", ">W2<", "class=\"r1\"", "class=\"r2\"",
                            "class=\"r3\"", "class=\"perp\""})
    EXPECT_TRUE(has(svg, label)) << label;
  EXPECT_TRUE(has(svg, "V1 = (1, 0)   V2 = (5, 0)"));
  EXPECT_TRUE(has(svg, "W1 = (97/17, 20/17)   W2 = (101/17, 4/17)"));
  EXPECT_TRUE(has(svg, "delta23 = [|V1W1|^2, |V2W2|^2] = [400/17, 16/17]"));
  // A triple without regions is drawn too.
  json none = {{"op", "regions"}, {"polygon", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}, {"i", 0}, {"j", 1}, {"k", 2}};
  if (!dexrot::io::answer(none).value("exists", true)) EXPECT_TRUE(has(draw_svg(none), "exists: false"));
}

TEST(Draw, ContainingTrianglesDrawsEachTriangle) {
  json q = {{"op", "containing_triangles"}, {"polygon", {{0, 0}, {4, 0}, {5, 2}, {2, 4}, {-1, 2}}}};
  json ans = dexrot::io::answer(q);
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  std::size_t count = ans["count"].get<std::size_t>();
  ASSERT_GT(count, 0u);
  for (std::size_t a = 0; a < count; ++a) EXPECT_TRUE(has(svg, "T" + std::to_string(a) + " edges")) << a;
  EXPECT_TRUE(has(svg, "class=\"tri c0\""));
}

TEST(Draw, GaitDrawsStepsWithFingers) {
  json q = {{"op", "gait"}, {"polygon", json::parse(R"([["-3", "-1"], ["5/3", "-1"], ["1/3", "3/2"]])")}, {"edges", {2, 0, 1}},
            {"P", json::parse(R"(["-13/6", "-3/8"])")}, {"Q", json::parse(R"(["-13/6", "-1"])")},
            {"angle", json::parse(R"({"z": ["0", "-2"], "turns": -1})")},
            {"mode", "robust"}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "step 0:"));
  EXPECT_TRUE(has(svg, ">f1") || has(svg, " f1<") || has(svg, "f1 = "));
  EXPECT_TRUE(has(svg, "reached: no"));
  EXPECT_TRUE(has(svg, "blocked_j"));
}

/// The values of attribute `attr` of the first element at or after `from` (a ";" list).
std::vector<std::string> animate_values(const std::string& svg, std::size_t from, const std::string& attr) {
  std::size_t a = svg.find("attributeName=\"" + attr + "\"", from);
  std::size_t v = svg.find("values=\"", a);
  std::string list = svg.substr(v + 8, svg.find('"', v + 8) - v - 8);
  std::vector<std::string> out;
  for (std::size_t b = 0, e; b <= list.size(); b = e + 1) {
    e = std::min(list.find(';', b), list.size());
    out.push_back(list.substr(b, e - b));
  }
  return out;
}

/// The world-frame animation of a gait (issue 19 item 6): in every frame, every
/// finger shown touches the body's boundary there (the pixels are rounded to
/// 0.01, so within 0.02 px), and the body is rigid (its side lengths equal the
/// first frame's within the same rounding). Exact arithmetic on the decimals.
void expect_fingers_on_the_body(const std::string& svg) {
  using R = dexrot::Rational;
  auto dec = [](const std::string& t) { return dexrot::parse_rational<R>(t); };
  auto point = [&](const std::string& xy) {
    std::size_t c = xy.find(',');
    return std::make_pair(dec(xy.substr(0, c)), dec(xy.substr(c + 1)));
  };
  std::size_t at = svg.find("class=\"anim-body\"");
  ASSERT_NE(at, std::string::npos) << "no animation";
  std::vector<std::vector<std::pair<R, R>>> frames;
  for (const auto& f : animate_values(svg, at, "points")) {
    std::vector<std::pair<R, R>> pts;
    for (std::size_t b = 0, e; b < f.size(); b = e + 1) {
      e = std::min(f.find(' ', b), f.size());
      pts.push_back(point(f.substr(b, e - b)));
    }
    frames.push_back(pts);
  }
  ASSERT_GT(frames.size(), 8u);
  const R tol(2, 100);
  auto len2 = [](const std::pair<R, R>& a, const std::pair<R, R>& b) {
    R dx = b.first - a.first, dy = b.second - a.second;
    return R(dx * dx + dy * dy);
  };
  for (const auto& f : frames)
    for (std::size_t e = 0; e < f.size(); ++e) {
      // |sqrt(l) - sqrt(l0)| <= 2 tol  <=>  (l - l0)^2 <= 4 tol^2 (sqrt(l) + sqrt(l0))^2 <= 8 tol^2 (l + l0)... checked as
      // |l - l0| <= 4 tol (sqrt(l) + sqrt(l0)) with sqrt bounded by l + 1.
      R l = len2(f[e], f[(e + 1) % f.size()]), l0 = len2(frames[0][e], frames[0][(e + 1) % f.size()]);
      R d = l - l0;
      EXPECT_LE(R(d < 0 ? R(-d) : d), R(R(4) * tol * (l + l0 + R(2)))) << "body not rigid";
    }
  std::size_t shown = 0;
  // The hand holds: between two frames at most one finger that touches in both moves (the pusher); the
  // fixed ones stay where they are, across a hand-over too (a wrong world pose would move them).
  std::vector<std::size_t> moved(frames.size(), 0);
  for (std::size_t g = svg.find("class=\"anim-finger\""); g != std::string::npos; g = svg.find("class=\"anim-finger\"", g + 1)) {
    auto vis = animate_values(svg, g, "opacity"), cx = animate_values(svg, g, "cx"), cy = animate_values(svg, g, "cy");
    for (std::size_t i = 0; i + 1 < frames.size() && vis.size() == frames.size(); ++i)
      if (vis[i] == "1" && vis[i + 1] == "1") {
        R dx = dec(cx[i + 1]) - dec(cx[i]), dy = dec(cy[i + 1]) - dec(cy[i]);
        if (R(dx * dx + dy * dy) > R(4) * tol * tol) ++moved[i];
      }
    ASSERT_EQ(vis.size(), frames.size());
    ASSERT_EQ(cx.size(), frames.size());
    for (std::size_t i = 0; i < frames.size(); ++i) {
      if (vis[i] != "1") continue;
      ++shown;
      R x = dec(cx[i]), y = dec(cy[i]);
      bool on = false;  // distance to some side's line <= tol, and within the side's extent (+ tol)
      const auto& f = frames[i];
      for (std::size_t e = 0; e < f.size() && !on; ++e) {
        const auto &a = f[e], &b = f[(e + 1) % f.size()];
        R dx = b.first - a.first, dy = b.second - a.second, l2 = R(dx * dx + dy * dy);
        R cross = dx * (y - a.second) - dy * (x - a.first), along = dx * (x - a.first) + dy * (y - a.second);
        on = cross * cross <= tol * tol * l2 * R(4) && along >= R(-R(2) * tol * l2) && along <= l2 + R(2) * tol * l2;
      }
      EXPECT_TRUE(on) << "frame " << i << ": a finger at (" << cx[i] << ", " << cy[i] << ") off the body";
    }
  }
  EXPECT_GT(shown, 3 * frames.size() / 2) << "three fingers touch in each frame";
  for (std::size_t i = 0; i < moved.size(); ++i) EXPECT_LE(moved[i], 1u) << "frames " << i << " -> " << i + 1;
}

TEST(Draw, GaitWorldFrameAnimatesTheBodyInAFixedHand) {
  // The 13-14-15 triangle (rational lengths), 12 blocked steps.
  json q = json::parse(R"({"op":"gait","polygon":[[0,0],[14,0],[5,12]],"edges":[0,2,1],"P":[7,0],"Q":["5/2",6],
                           "angle":{"turns":3,"z":[1,0]},"mode":"robust","max_steps":40})");
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "world frame, steps 0.."));
  expect_fingers_on_the_body(svg);
  // A slip gait (rational poses just short of irrational events).
  json s = json::parse(R"({"op":"gait","polygon":[["-2","5"],["-5","-2"],["0","-6"]],"edges":[0,1,2],"P":["-41/10","1/10"],
                           "Q":["-9/4","-21/5"],"angle":{"t":"1"},"mode":"slip","max_steps":12})");
  svg = draw_svg(s);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "mode = slip"));
  expect_fingers_on_the_body(svg);
}

TEST(Draw, GaitOnIrrationalLengthsIsDrawnFromTheField) {
  // (0,0),(7,0),(2,5): lengths 7, 5 sqrt 2, sqrt 29; a start inside W_inf of (0, 1, 2) (the midpoint of e1):
  // the robust gait runs in the field of the lengths (gait_field.hpp); 12 blocked steps, and the body is back
  // at its start pose (two reflection laps).
  json q = json::parse(R"({"op":"gait","polygon":[[0,0],[7,0],[2,5]],"edges":[1,2,0],"P":["9/2","5/2"],
                           "Q":["43/29","215/58"],"angle":{"turns":-2,"z":[1,0]},"mode":"robust","max_steps":40})");
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "irrational edge lengths"));
  EXPECT_TRUE(has(svg, "sqrt(29)"));  // exact values printed
  EXPECT_TRUE(has(svg, "body pose after step 11 = rotation (1, 0), translation (0, 0)"));
  expect_fingers_on_the_body(svg);
}

TEST(Draw, DecidePrintsTheCycle) {
  json q = {{"op", "decide"}, {"polygon", json::parse(R"([["-1", "0"], ["1", "-4"], ["4", "-2"], ["0", "0"]])")}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "robust: true"));
  EXPECT_TRUE(has(svg, "cycle: ("));
}

TEST(Draw, RobustTriangleShowsSurvivalSetsAndCertificate) {
  // The 3-4-5 triangle: W_inf = (1, 3) on e1 for (0, 1, 2), a reflection lap with invariant (1, 3).
  json q = {{"op", "robust"}, {"polygon", {{0, 0}, {3, 0}, {0, 4}}}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "verdict: robust (at the fixpoint"));
  EXPECT_TRUE(has(svg, "rounds = 7   fixpoint = true   empty_round = null"));
  EXPECT_TRUE(has(svg, "(0, 1, 2): W = (1, 3)")) << "a legend line per node, exact";
  EXPECT_TRUE(has(svg, "(0, 2, 1): W = (2, 4)"));
  EXPECT_TRUE(has(svg, "cycle certificate: (0, 1, 2) -&gt; (1, 2, 0) -&gt; (2, 0, 1) -&gt; (0, 1, 2)"));
  EXPECT_TRUE(has(svg, "invariant = (1, 3)"));
  EXPECT_TRUE(has(svg, "printed_hypothesis = true"));
  EXPECT_TRUE(has(svg, "chain_hypothesis = true"));
  EXPECT_TRUE(has(svg, "<line class=\"wset c0\""));
  EXPECT_TRUE(has(svg, "<line class=\"invariant\""));
  EXPECT_FALSE(has(svg, "longest chain:"));
  EXPECT_TRUE(has(svg, ">e1<"));
}

TEST(Draw, RobustRectangleShowsTheLongestChain) {
  json q = {{"op", "robust"}, {"polygon", {{0, 0}, {2, 0}, {2, 1}, {0, 1}}}};
  json ans = dexrot::io::answer(q);
  ASSERT_EQ(ans.value("verdict", ""), "not_robust");
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "verdict: not_robust"));
  EXPECT_TRUE(has(svg, "empty_round = 3"));
  EXPECT_TRUE(has(svg, "longest chain: " + std::to_string(ans["longest_chain"]["steps"].get<int>()) + " steps"));
  EXPECT_TRUE(has(svg, "triples: (0, 1, 2) -&gt; (1, 2, 3) -&gt; (2, 3, 0)"));
  EXPECT_TRUE(has(svg, "p0 = 0, p1 = 1, p2 = 1"));
  EXPECT_TRUE(has(svg, "rotation: z = (-1, 0), turns = -1"));  // a primitive direction
  EXPECT_TRUE(has(svg, "<line class=\"chain\""));
  EXPECT_TRUE(has(svg, ">p0<") && has(svg, ">p2<"));
  EXPECT_TRUE(has(svg, "cycle certificate: none"));
  EXPECT_FALSE(has(svg, "class=\"wset")) << "no survivors to draw";
}

TEST(Draw, RobustIrrationalTriangle) {
  // Edge lengths 4, 3 sqrt(2), sqrt(10): the survival sets' ends leave Q.
  json q = {{"op", "robust"}, {"polygon", triangle()}};
  std::string svg;
  ASSERT_NO_THROW(svg = draw_svg(q));
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "sqrt(10)"));
  EXPECT_TRUE(has(svg, "(0, 1, 2): W = (3*sqrt(2) - sqrt(10), 4)"));
  EXPECT_TRUE(has(svg, "basis (radicands r_c) = [1, 2, 10]"));
  EXPECT_TRUE(has(svg, "|d_1| = 3*sqrt(2)"));
  EXPECT_TRUE(has(svg, "invariant = (3*sqrt(2) - sqrt(10), 4)"));
  EXPECT_TRUE(has(svg, "<line class=\"wset c5\""));
}

TEST(Draw, RobustSquareUsesLanesPerEdge) {
  // 16 nodes keep W = (0, 1): four lanes on each edge, coloured by lane.
  json q = {{"op", "robust"}, {"polygon", {{0, 0}, {1, 0}, {1, 1}, {0, 1}}}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "verdict: robust"));
  EXPECT_TRUE(has(svg, "16 of 24 nodes non-empty"));
  EXPECT_TRUE(has(svg, "(3, 2, 1): W = (0, 1)"));
  EXPECT_TRUE(has(svg, "<line class=\"wset c3\""));
  EXPECT_FALSE(has(svg, "<line class=\"wset c4\"")) << "colour = lane when more than 8 nodes are drawn";
  EXPECT_FALSE(has(svg, "not drawn"));
}

TEST(Draw, RobustRoundLimitAndBadInput) {
  // Two rounds reach no fixpoint; the cycle certificate still decides.
  json q = {{"op", "robust"}, {"polygon", {{0, 0}, {3, 0}, {0, 4}}}, {"max_rounds", 2}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "robust (no fixpoint within the round limit, but a cycle certificate"));
  EXPECT_TRUE(has(svg, "rounds = 2   fixpoint = false"));
  EXPECT_TRUE(has(svg, "max_rounds = 2"));
  q["max_rounds"] = 0;
  expect_oracle_error(q, "parse");
  const auto ops = dexrot::tool::drawable_ops();
  EXPECT_TRUE(std::is_sorted(ops.begin(), ops.end()));
  EXPECT_NE(std::find(ops.begin(), ops.end(), "robust"), ops.end());
}

TEST(Draw, ForceClosureDrawsContacts) {
  json q = {{"op", "force_closure"}, {"polygon", triangle()},
            {"contacts", {{{"edge", 0}, {"point", {2, 0}}}, {{"edge", 1}, {"point", {"5/2", "3/2"}}},
                          {{"edge", 2}, {"point", {"1/2", "3/2"}}}}}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "force closure: no"));
  EXPECT_FALSE(has(svg, "conearrow\""));
}

// With friction the contacts' cones are drawn and the verdict is the frictional one.
TEST(Draw, ForceClosureDrawsFrictionCones) {
  json q = {{"op", "force_closure"}, {"polygon", square()},
            {"contacts", {{{"edge", 3}, {"point", {0, "1/2"}}, {"mu", "1"}}, {{"edge", 1}, {"point", {2, "3/2"}}, {"mu", "1"}}}}};
  std::string svg = draw_svg(q);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "force closure: yes"));
  EXPECT_TRUE(has(svg, "mu = 1"));
  EXPECT_TRUE(has(svg, "class=\"conearrow\""));
  q["contacts"][0]["mu"] = "1/2";
  EXPECT_TRUE(has(draw_svg(q), "force closure: no"));
}

TEST(Draw, EveryCorpusEntry) {
  namespace fs = std::filesystem;
  std::size_t files = 0, drawn = 0, refused = 0;
  for (const auto& f : fs::recursive_directory_iterator(counterexamples_dir())) {
    if (!f.is_regular_file() || f.path().extension() != ".json") continue;
    ++files;
    SCOPED_TRACE(f.path().string());
    std::ifstream in(f.path());
    std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    json entry = json::parse(text);
    std::string svg;
    ASSERT_NO_THROW(svg = draw_svg_text(text));  // every entry, a refused input included (issue 20 item 3)
    ++drawn;
    if (entry["witness"]["oracle"].contains("error_code")) {
      // The failure is the oracle's refusal of the input (L5.chain [any_pusher_start],
      // S2.3.polygon_gait [triangle_safe_start]): the refused input, the refusal said.
      EXPECT_TRUE(well_formed(svg));
      const std::string code = entry["witness"]["oracle"]["error_code"].get<std::string>();
      EXPECT_TRUE(has(svg, "the oracle refuses this input (" + code + ")")) << code;
      EXPECT_TRUE(has(svg, entry["claim"].get<std::string>() + " [" + entry["reading"].get<std::string>() + "]"));
      EXPECT_TRUE(has(svg, "on no edge") || has(svg, "M = (")) << "the contact off its edge is drawn";
      ++refused;
      continue;
    }
    ASSERT_NO_THROW(svg = draw_svg_text(text));
    EXPECT_TRUE(well_formed(svg));
    EXPECT_TRUE(has(svg, entry["claim"].get<std::string>() + " [" + entry["reading"].get<std::string>() + "]"));
    const std::string op = entry["input"]["op"].get<std::string>();
    if (op == "motion" || op == "track") EXPECT_TRUE(has(svg, "G = ("));
    if (op == "reach") {
      // The event the oracle recorded in the witness is named in the picture.
      std::string event = entry["witness"]["oracle"]["event"].get<std::string>();
      EXPECT_TRUE(has(svg, event + ":")) << event;
    }
    if (op == "gait") EXPECT_TRUE(has(svg, "step 0"));
  }
  EXPECT_GT(files, 0u) << "no corpus files under " << DEXROT_CORPUS_DIR;
  EXPECT_EQ(drawn, files);
  EXPECT_GT(refused, 0u);
  std::cout << "[ draw     ] " << drawn << " of " << files << " corpus entries drawn (" << refused
            << " refused inputs)\n";
}

// Issue 20 item 4: a NUL byte in the file is malformed JSON, as in an oracle line.
TEST(Draw, ANulByteIsMalformedJson) {
  try {
    draw_svg_text(std::string("{\"op\":\"ops\"}\0garbage", 20));
    ADD_FAILURE() << "no error";
  } catch (const dexrot::io::InputError& e) {
    EXPECT_EQ(e.code(), dexrot::io::ErrorCode::parse);
    EXPECT_NE(std::string(e.what()).find("NUL byte"), std::string::npos) << e.what();
  }
}

/// The InputError code and message of draw_svg(q), which must equal the oracle's.
void expect_oracle_error(const json& q, const std::string& code) {
  SCOPED_TRACE(q.dump());
  json ans = dexrot::io::answer(q);
  ASSERT_EQ(dexrot::io::error_code_of(ans), code);
  try {
    draw_svg(q);
    ADD_FAILURE() << "no error";
  } catch (const dexrot::io::InputError& e) {
    EXPECT_EQ(std::string(dexrot::io::code_name(e.code())), code);
    EXPECT_EQ(std::string(e.what()), ans["error"]["message"].get<std::string>());
  }
}

TEST(Draw, BadInputGetsTheOraclesError) {
  json base = triangle_query("motion");
  json q = base;
  q["polygon"] = {{0, 0}, {1, 3}, {4, 0}};
  expect_oracle_error(q, "not_ccw");
  q = base;
  q["polygon"] = {{0, 0}, {2, 0}, {1, 1}, {2, 2}, {0, 2}};
  expect_oracle_error(q, "not_convex");
  q = base;
  q["P"] = {5, 5};
  expect_oracle_error(q, "not_on_edge");
  q = base;
  q.erase("t");
  expect_oracle_error(q, "parse");
  q = base;
  q["t"] = 0.5;
  expect_oracle_error(q, "parse");
  q = base;
  q["i"] = 9;
  expect_oracle_error(q, "bad_index");
  q = base;
  q["op"] = "frobnicate";
  expect_oracle_error(q, "unsupported");
  expect_oracle_error(json::array({1, 2}), "parse");
  json r = {{"op", "reach"}, {"polygon", triangle()}, {"i", 2}, {"j", 0}, {"k", 1},
            {"P", {"1/3", 1}}, {"Q", {1, 0}}, {"sense", "sideways"}};
  expect_oracle_error(r, "parse");
  json g = {{"op", "gait"}, {"polygon", triangle()}, {"edges", {0, 1}}, {"P", {2, 0}}, {"Q", {"5/2", "3/2"}},
            {"angle", {{"t", "1"}}}};
  expect_oracle_error(g, "parse");
  // A corpus entry whose input is bad: the input's error.
  json entry = {{"claim", "X"}, {"reading", "y"}, {"input", q}};
  try {
    draw_svg(entry);
    ADD_FAILURE() << "no error";
  } catch (const dexrot::io::InputError& e) {
    EXPECT_EQ(e.code(), dexrot::io::ErrorCode::unsupported);
  }
}

TEST(Draw, MalformedJsonAndPictureLessOps) {
  try {
    draw_svg_text("{\"op\": ");
    ADD_FAILURE() << "no error";
  } catch (const dexrot::io::InputError& e) {
    EXPECT_EQ(e.code(), dexrot::io::ErrorCode::parse);
    EXPECT_EQ(std::string(e.what()).rfind("malformed JSON: ", 0), 0u) << e.what();
  }
  try {
    draw_svg(json{{"op", "ops"}});
    ADD_FAILURE() << "no error";
  } catch (const dexrot::io::InputError& e) {
    EXPECT_EQ(e.code(), dexrot::io::ErrorCode::unsupported);
  }
}

// A file nested 70,000 levels deep (in the id, or in a corpus entry's witness)
// overflowed the stack while the picture printed it: draw applies the
// oracle's nesting guard (issue 11.4).
TEST(Draw, DeepNestingIsTooLarge) {
  const std::string deep = std::string(70000, '[') + std::string(70000, ']');
  const std::string query = R"({"op":"motion","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"P":["1/3",1],"Q":[1,0],"t":"1/5")";
  for (const std::string& text : {query + ",\"id\":" + deep + "}",
                                  R"({"claim":"L1","reading":"r","input":)" + query + R"(},"witness":{"x":)" + deep + "}}"}) {
    try {
      draw_svg_text(text);
      ADD_FAILURE() << "no error";
    } catch (const dexrot::io::InputError& e) {
      EXPECT_EQ(e.code(), dexrot::io::ErrorCode::too_large);
      EXPECT_NE(std::string(e.what()).find("nested deeper than 64"), std::string::npos) << e.what();
    }
  }
  // At the limit it draws (64 levels in all, the query object included).
  const std::string ok = std::string(62, '[') + std::string(62, ']');
  EXPECT_TRUE(well_formed(draw_svg_text(query + ",\"id\":[" + ok + "]}")));
  EXPECT_THROW(draw_svg_text(query + ",\"id\":[[" + ok + "]]}"), dexrot::io::InputError);
}

TEST(Draw, StatementIsEscaped) {
  json entry = {{"claim", "L3.blocking"}, {"reading", "r"}, {"statement", "|PQ| < h_B & more"},
                {"input", {{"op", "decide"}, {"polygon", triangle()}}}};
  std::string svg = draw_svg(entry);
  EXPECT_TRUE(well_formed(svg));
  EXPECT_TRUE(has(svg, "|PQ| &lt; h_B &amp; more"));
}

}  // namespace
