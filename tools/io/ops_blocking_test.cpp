// ops_blocking_test.cpp - the oracle ops regions, reach, decide, gait and
// containing_triangles (SPEC 3-4, tools/io/ORACLE.md) through the JSON Lines
// interface: hand-checked exact answers, defining properties checked with
// independent exact geometry written here (not the core's), every error class
// of each op, and the cpp backend against mpq.
//
// Queries are written as JSON text (json::parse) on purpose: nlohmann's brace
// initialisation turns a list of [string, x] pairs into an object.
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/io/testing.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <map>
#include <optional>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

namespace {

using nlohmann::json;
using dexrot::Rational;
namespace io = dexrot::io;
using namespace dexrot::io::test;

// ---------------------------------------------------------------- helpers --

json query(const std::string& text) { return json::parse(text); }

/// The answer to `text` with `field` set to `value`.
json ask_with(const std::string& text, const std::string& field, const json& value) {
  json q = query(text);
  q[field] = value;
  return ask(q);
}
json ask_without(const std::string& text, const std::string& field) {
  json q = query(text);
  q.erase(field);
  return ask(q);
}

V vec(long long x, long long y) { return {Rational(x), Rational(y)}; }

int sign(const Rational& x) { return x > 0 ? 1 : (x < 0 ? -1 : 0); }
Rational dot(const V& a, const V& b) { return a.x * b.x + a.y * b.y; }
Rational cross(const V& a, const V& b) { return a.x * b.y - a.y * b.x; }
Rational len2(const V& a) { return dot(a, a); }
V cmul(const V& a, const V& b) { return {a.x * b.x - a.y * b.y, a.x * b.y + a.y * b.x}; }
V conj(const V& a) { return {a.x, -a.y}; }
/// b is a positive multiple of a.
bool same_direction(const V& a, const V& b) { return cross(a, b) == 0 && dot(a, b) > 0; }

/// A polygon read back from a query, with the SPEC 1 conventions written out
/// again here (edge e runs from v_e to v_{e+1}, outward normal (d.y, -d.x)).
struct Shape {
  std::vector<V> v;
  std::size_t n() const { return v.size(); }
  V vertex(std::size_t a) const { return v[a % v.size()]; }
  V dir(std::size_t e) const { return vertex(e + 1) - vertex(e); }
  V normal(std::size_t e) const { return {dir(e).y, -dir(e).x}; }
  Rational param(std::size_t e, const V& p) const { return dot(p - vertex(e), dir(e)) / len2(dir(e)); }
  V point(std::size_t e, const Rational& s) const { return vertex(e) + s * dir(e); }
  V foot(std::size_t e, const V& p) const { return point(e, param(e, p)); }
  bool on_line(std::size_t e, const V& p) const { return cross(dir(e), p - vertex(e)) == 0; }
  bool on_edge(std::size_t e, const V& p) const {
    Rational s = param(e, p);
    return on_line(e, p) && s >= 0 && s <= 1;
  }
  Rational dist2(std::size_t e, const V& p) const {
    Rational c = cross(dir(e), p - vertex(e));
    return c * c / len2(dir(e));
  }
};

Shape shape_of(const json& polygon) {
  Shape s;
  for (const auto& p : polygon) s.v.push_back(vec(p.at(0).get<long long>(), p.at(1).get<long long>()));
  return s;
}

/// The intersection of the lines p + a u and q + b w (not parallel).
V meet(const V& p, const V& u, const V& qq, const V& w) {
  Rational a = cross(qq - p, w) / cross(u, w);
  return p + a * u;
}

/// tan(theta/2) = a + b sqrt(r) as the oracle writes it.
struct SurdT {
  Rational a, b, r;
};
SurdT surd(const json& t) { return {q(t.at("a")), q(t.at("b")), q(t.at("r"))}; }

/// A t^2 + B t + C = 0 exactly in Q(sqrt r) (r = 0 or not a rational square).
bool surd_is_root(const SurdT& t, const Rational& A, const Rational& B, const Rational& C) {
  Rational rational_part = A * (t.a * t.a + t.b * t.b * t.r) + B * t.a + C;
  Rational root_part = t.r == 0 ? Rational(0) : (2 * A * t.a * t.b + B * t.b);
  return rational_part == 0 && root_part == 0;
}

int surd_sign(const SurdT& t) {
  int sa = sign(t.a), sb = t.r == 0 ? 0 : sign(t.b);
  if (sb == 0) return sa;
  if (sa == 0 || sa == sb) return sb;
  return t.a * t.a > t.b * t.b * t.r ? sa : sb;
}

/// The half-angle tangent t of the rotation by arg z satisfies
/// (1 - t^2) z.y = 2 t z.x, i.e. z.y t^2 + 2 z.x t - z.y = 0.
bool surd_is_half_tangent_of(const SurdT& t, const V& z) { return surd_is_root(t, z.y, 2 * z.x, -z.y); }

// ---- exact angles: turns * 2pi + arg z, arg z in [0, 2pi) ----

struct Ang {
  V z;
  long long turns = 0;
};
Ang ang(const json& a) { return {pt(a.at("z")), a.at("turns").get<long long>()}; }

/// arg z in [0, pi).
bool upper(const V& z) { return z.y > 0 || (z.y == 0 && z.x > 0); }
int cmp_arg(const V& a, const V& b) {
  if (upper(a) != upper(b)) return upper(a) ? -1 : 1;
  return -sign(cross(a, b));
}
int cmp_ang(const Ang& a, const Ang& b) {
  if (a.turns != b.turns) return a.turns < b.turns ? -1 : 1;
  return cmp_arg(a.z, b.z);
}
/// The angle -a.
Ang negate(const Ang& a) {
  if (a.z.y == 0 && a.z.x > 0) return {a.z, -a.turns};
  return {conj(a.z), -a.turns - 1};
}
/// The angle a + phi for a step 0 < phi <= pi of direction w (w.y > 0, or w on
/// the negative real axis): it passes 2pi exactly when a was in [pi, 2pi) and
/// lands in [0, pi). (Written differently from the core's AngleValue sum.)
Ang add_step(const Ang& a, const V& w) {
  V z = cmul(a.z, w);
  return {z, a.turns + ((!upper(a.z) && upper(z)) ? 1 : 0)};
}
/// 0 < phi <= pi.
bool is_ccw_step(const V& w) { return w.y > 0 || (w.y == 0 && w.x < 0); }

/// The signed total of a gait answer after its steps 0..last (the answer
/// prints each step's rotation, not the running total: issue 11 item 9).
Ang total_after(const json& answer, std::size_t last) {
  const bool ccw = answer["sense"] == "ccw";
  Ang turned{vec(1, 0), 0};
  for (std::size_t n = 0; n <= last; ++n) {
    Ang rot = ang(answer["steps"][n]["rotation"]);
    turned = add_step(turned, ccw ? rot.z : conj(rot.z));
  }
  return ccw ? turned : negate(turned);
}

// ------------------------------------------- containing_triangles (brief) --

/// p lies in the closed triangle a, b, c (ccw).
bool in_triangle(const V& p, const V& a, const V& b, const V& c) {
  return cross(b - a, p - a) >= 0 && cross(c - b, p - b) >= 0 && cross(a - c, p - c) >= 0;
}

TEST(ContainingTriangles, TriangleContainsOnlyItself) {
  json a = ask(R"({"op":"containing_triangles","id":1,"polygon":[[0,0],[4,0],[2,4]]})");
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["count"], 1);
  EXPECT_EQ(a["minimal_count"], 1);
  EXPECT_EQ(a["least_area2"], "16");  // twice the area of base 4, height 4
  EXPECT_EQ(a["parallelogram"], false);
  EXPECT_EQ(a["rectangle"], false);
  ASSERT_EQ(a["triangles"].size(), 1u);
  const json& t = a["triangles"][0];
  EXPECT_EQ(t["edges"], json({0, 1, 2}));
  // [e0 ∩ e1, e1 ∩ e2, e2 ∩ e0] = [v1, v2, v0]
  EXPECT_EQ(t["vertices"], query(R"([["4","0"],["2","4"],["0","0"]])"));
  EXPECT_EQ(t["minimal"], true);
  EXPECT_EQ(t["least_area"], true);
}

// Quadrilateral (0,0),(4,0),(4,2),(1,3): lines e0 y = 0, e1 x = 4, e2 x + 3y = 10,
// e3 y = 3x. By hand: {0,1,3} -> (4,0),(4,12),(0,0), area2 48; {0,2,3} ->
// (10,0),(1,3),(0,0), area2 30; {0,1,2} misses (0,0) and {1,2,3} misses (0,0).
TEST(ContainingTriangles, QuadrilateralByHand) {
  json a = ask(R"({"op":"containing_triangles","polygon":[[0,0],[4,0],[4,2],[1,3]]})");
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["count"], 2);
  EXPECT_EQ(a["least_area2"], "30");
  ASSERT_EQ(a["triangles"].size(), 2u);
  EXPECT_EQ(a["triangles"][0]["edges"], json({0, 1, 3}));
  EXPECT_EQ(a["triangles"][0]["area2"], "48");
  EXPECT_EQ(a["triangles"][0]["least_area"], false);
  EXPECT_EQ(a["triangles"][1]["edges"], json({0, 2, 3}));
  EXPECT_EQ(a["triangles"][1]["vertices"], query(R"([["10","0"],["1","3"],["0","0"]])"));
  EXPECT_EQ(a["triangles"][1]["least_area"], true);
  Shape s = shape_of(query("[[0,0],[4,0],[4,2],[1,3]]"));
  for (const auto& t : a["triangles"]) {
    std::array<V, 3> c{pt(t["vertices"][0]), pt(t["vertices"][1]), pt(t["vertices"][2])};
    for (int m = 0; m < 3; ++m) {  // vertex m = line edges[m] ∩ line edges[m+1]
      EXPECT_TRUE(s.on_line(t["edges"][m].get<std::size_t>(), c[m]));
      EXPECT_TRUE(s.on_line(t["edges"][(m + 1) % 3].get<std::size_t>(), c[m]));
    }
    EXPECT_EQ(cross(c[1] - c[0], c[2] - c[0]), q(t["area2"]));
    for (const auto& p : s.v) EXPECT_TRUE(in_triangle(p, c[0], c[1], c[2]));
  }
}

TEST(ContainingTriangles, ParallelogramsHaveNone) {
  json sq = ask(R"({"op":"containing_triangles","polygon":[[0,0],[2,0],[2,2],[0,2]]})");
  EXPECT_EQ(sq["count"], 0);
  EXPECT_EQ(sq["rectangle"], true);
  EXPECT_EQ(sq["parallelogram"], true);
  EXPECT_FALSE(sq.contains("least_area2"));
  json para = ask(R"({"op":"containing_triangles","polygon":[[0,0],[2,0],[3,1],[1,1]]})");
  EXPECT_EQ(para["count"], 0);
  EXPECT_EQ(para["rectangle"], false);
  EXPECT_EQ(para["parallelogram"], true);  // S2.3: the exception is parallelograms, not only rectangles
}

TEST(ContainingTriangles, Errors) {
  expect_error(ask(R"({"op":"containing_triangles"})"), "parse");
  expect_error(ask(R"({"op":"containing_triangles","polygon":[[0,0],[4,0],[2,"x"]]})"), "parse");
  expect_error(ask(R"({"op":"containing_triangles","polygon":[[0,0],[4,0],[2,4],[3,1]]})"), "not_convex");
  expect_error(ask(R"({"op":"containing_triangles","polygon":[[0,0],[2,4],[4,0]]})"), "not_ccw");
  json big = {{"op", "containing_triangles"}, {"polygon", json::array()}};
  for (int k = 0; k < 33; ++k) big["polygon"].push_back({k, k * k});
  expect_error(ask(big), "too_large");
  big["polygon"].erase(32);  // 32 vertices are allowed
  EXPECT_EQ(code_of(ask(big)), "");
}

// ---------------------------------------------------------------- regions --

/// A region field r1 / r2 / r3: an array of two points (SPEC 4); nullopt (and
/// a failure) for anything else.
std::optional<std::array<V, 2>> region(const json& field) {
  if (!field.is_array() || field.size() != 2 || !field[0].is_array() || !field[1].is_array()) {
    ADD_FAILURE() << "expected a region [[x, y], [x, y]], got " << field.dump();
    return std::nullopt;
  }
  return std::array<V, 2>{pt(field[0]), pt(field[1])};
}

/// Regions of (i, j, k) computed here from Definition 1: the closed interval of
/// parameters s on e_j whose feet on e_i and e_k lie on those closed edges.
struct Regions {
  Rational lo, hi;
  V U1, U2, V1, V2, W1, W2;
  std::array<Rational, 2> d12, d23;
};

std::optional<Regions> my_regions(const Shape& s, std::size_t i, std::size_t j, std::size_t k) {
  Rational lo(0), hi(1);
  for (std::size_t m : {i, k}) {
    // foot parameter on e_m of v_j + x d_j: f0 + x f1
    Rational f0 = s.param(m, s.vertex(j)), f1 = dot(s.dir(j), s.dir(m)) / len2(s.dir(m));
    if (f1 == 0) {
      if (f0 < 0 || f0 > 1) return std::nullopt;
      continue;
    }
    Rational x0 = -f0 / f1, x1 = (1 - f0) / f1;
    if (x1 < x0) std::swap(x0, x1);
    if (lo < x0) lo = x0;
    if (x1 < hi) hi = x1;
  }
  if (!(lo < hi)) return std::nullopt;
  Regions g;
  g.lo = lo;
  g.hi = hi;
  g.V1 = s.point(j, lo);
  g.V2 = s.point(j, hi);
  g.U1 = s.foot(i, g.V1);
  g.U2 = s.foot(i, g.V2);
  g.W1 = s.foot(k, g.V1);
  g.W2 = s.foot(k, g.V2);
  g.d12 = {s.dist2(i, g.V1), s.dist2(i, g.V2)};
  g.d23 = {s.dist2(k, g.V1), s.dist2(k, g.V2)};
  return g;
}

std::string regions_query(const std::string& polygon, int i, int j, int k) {
  return R"({"op":"regions","polygon":)" + polygon + R"(,"i":)" + std::to_string(i) + R"(,"j":)" +
         std::to_string(j) + R"(,"k":)" + std::to_string(k) + "}";
}

/// Definition 1 and 2 properties of an answer, independent of the values.
void expect_definition_one(const Shape& s, std::size_t i, std::size_t j, std::size_t k, const json& a) {
  auto r1 = region(a["r1"]), r2 = region(a["r2"]), r3 = region(a["r3"]);
  if (!r1 || !r2 || !r3) return;
  auto [U1, U2] = *r1;
  auto [V1, V2] = *r2;
  auto [W1, W2] = *r3;
  Rational lo = q(a["r2_params"][0]), hi = q(a["r2_params"][1]);
  EXPECT_LT(lo, hi);
  EXPECT_EQ(V1, s.point(j, lo));  // V1 is the end nearer v_j
  EXPECT_EQ(V2, s.point(j, hi));
  EXPECT_TRUE(s.on_edge(i, U1) && s.on_edge(i, U2));
  EXPECT_TRUE(s.on_edge(j, V1) && s.on_edge(j, V2));
  EXPECT_TRUE(s.on_edge(k, W1) && s.on_edge(k, W2));
  EXPECT_EQ(dot(V1 - U1, s.dir(i)), 0);  // U1V1 perpendicular to e_i
  EXPECT_EQ(dot(V2 - U2, s.dir(i)), 0);
  EXPECT_EQ(dot(V1 - W1, s.dir(k)), 0);  // V1W1 perpendicular to e_k
  EXPECT_EQ(dot(V2 - W2, s.dir(k)), 0);
  EXPECT_EQ(q(a["delta12"][0]), len2(V1 - U1));
  EXPECT_EQ(q(a["delta12"][1]), len2(V2 - U2));
  EXPECT_EQ(q(a["delta23"][0]), len2(V1 - W1));
  EXPECT_EQ(q(a["delta23"][1]), len2(V2 - W2));
  // maximal: just outside a clipped end, a foot leaves its edge
  Rational eps = r("1/1000000");
  auto inside = [&](const Rational& x) {
    V p = s.point(j, x);
    return x >= 0 && x <= 1 && s.on_edge(i, s.foot(i, p)) && s.on_edge(k, s.foot(k, p));
  };
  EXPECT_TRUE(inside(lo) && inside(hi) && inside((lo + hi) / 2));
  EXPECT_FALSE(inside(lo - eps));
  EXPECT_FALSE(inside(hi + eps));
}

// Obtuse at B: A(0,0), B(4,0), C(5,2); (i, j, k) = (BC, CA, AB) = (1, 2, 0).
// By hand: V = C + s (A - C) = (5 - 5s, 2 - 2s); its foot (5 - 5s, 0) is on AB
// iff s >= 1/5; its foot on BC has parameter ((1 - 5s) + 2 (2 - 2s))/5 =
// 1 - 9s/5 >= 0 iff s <= 5/9. V1 = (4, 8/5), V2 = (20/9, 8/9); U1 = B + (16/25)(1, 2),
// U2 = B; W1 = B, W2 = (20/9, 0); |U1V1|^2 = (16/25)^2 + (8/25)^2 = 64/125,
// |U2V2|^2 = (16/9)^2 + (8/9)^2 = 320/81, |V1W1|^2 = 64/25, |V2W2|^2 = 64/81.
TEST(Regions, ClippedAtBothEndsByHand) {
  const std::string text = regions_query("[[0,0],[4,0],[5,2]]", 1, 2, 0);
  json a = ask(text);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["exists"], true);
  EXPECT_EQ(a["r2_params"], json({"1/5", "5/9"}));
  EXPECT_EQ(a["r1"], query(R"([["116/25","32/25"],["4","0"]])"));
  EXPECT_EQ(a["r2"], query(R"([["4","8/5"],["20/9","8/9"]])"));
  EXPECT_EQ(a["r3"], query(R"([["4","0"],["20/9","0"]])"));
  EXPECT_EQ(a["delta12"], json({"64/125", "320/81"}));
  EXPECT_EQ(a["delta23"], json({"64/25", "64/81"}));
  expect_definition_one(shape_of(query("[[0,0],[4,0],[5,2]]")), 1, 2, 0, a);
}

// Acute A(0,0), B(4,0), C(2,4), (i, j, k) = (0, 1, 2): all of BC qualifies.
// V1 = B, V2 = C; U1 = B, U2 = (2, 0); W1 = foot of B on y = 2x = (4/5, 8/5), W2 = C.
TEST(Regions, WholeEdgeOfAnAcuteTriangleByHand) {
  json a = ask(regions_query("[[0,0],[4,0],[2,4]]", 0, 1, 2));
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["exists"], true);
  EXPECT_EQ(a["r2_params"], json({"0", "1"}));
  EXPECT_EQ(a["r1"], query(R"([["4","0"],["2","0"]])"));
  EXPECT_EQ(a["r2"], query(R"([["4","0"],["2","4"]])"));
  EXPECT_EQ(a["r3"], query(R"([["4/5","8/5"],["2","4"]])"));
  EXPECT_EQ(a["delta12"], json({"0", "16"}));
  EXPECT_EQ(a["delta23"], json({"64/5", "0"}));  // (16/5)^2 + (8/5)^2
}

// The region fields are arrays of two points, also when both points coincide:
// right triangle A(0,0), B(3,0), C(0,4), (i, j, k) = (AB, CA, BC): every V on CA
// has its foot on AB at A, so r1 = [A, A].
TEST(Regions, RegionsAreArraysOfTwoPoints) {
  json a = ask(regions_query("[[0,0],[3,0],[0,4]]", 0, 2, 1));
  ASSERT_EQ(code_of(a), "") << a.dump();
  for (const char* f : {"r1", "r2", "r3"}) {
    ASSERT_TRUE(a[f].is_array()) << f << ": " << a.dump();
    ASSERT_EQ(a[f].size(), 2u) << f;
    EXPECT_TRUE(a[f][0].is_array() && a[f][1].is_array()) << f;
  }
  EXPECT_EQ(a["r1"], query(R"([["0","0"],["0","0"]])"));
  EXPECT_EQ(a["r2"], query(R"([["0","4"],["0","0"]])"));
  EXPECT_EQ(a["delta12"], json({"16", "0"}));
  EXPECT_EQ(a["delta23"], json({"0", "144/25"}));  // dist(A, BC) = 12/5
}

TEST(Regions, ObtuseCornerHasNoRegion) {
  // angle at A obtuse: every point of CA but A has its foot on line AB beyond A
  json a = ask(regions_query("[[0,0],[4,0],[-1,2]]", 0, 2, 1));
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["exists"], false);
  EXPECT_FALSE(a.contains("r1"));
  EXPECT_FALSE(a.contains("delta12"));
}

/// Every triple of several polygons: the answer agrees with the regions
/// computed here, and satisfies Definition 1.
TEST(Regions, AgreeWithDefinitionOnManyPolygons) {
  const std::vector<std::string> polygons = {
      "[[0,0],[4,0],[1,3]]",        "[[0,0],[5,0],[6,3]]",          "[[0,0],[3,0],[0,4]]",
      "[[0,0],[10,0],[1,1]]",       "[[0,0],[6,0],[5,4],[-1,3]]",   "[[0,0],[2,0],[2,2],[0,2]]",
      "[[0,0],[4,0],[6,3],[2,6],[-1,3]]", "[[0,0],[2,0],[3,2],[2,4],[0,4],[-1,2]]"};
  int existing = 0, total = 0;
  for (const auto& p : polygons) {
    Shape s = shape_of(query(p));
    for (std::size_t i = 0; i < s.n(); ++i)
      for (std::size_t j = 0; j < s.n(); ++j)
        for (std::size_t k = 0; k < s.n(); ++k) {
          if (i == j || j == k || i == k) continue;
          SCOPED_TRACE(p + " " + std::to_string(i) + std::to_string(j) + std::to_string(k));
          ++total;
          json a = ask(regions_query(p, int(i), int(j), int(k)));
          ASSERT_EQ(code_of(a), "") << a.dump();
          auto mine = my_regions(s, i, j, k);
          ASSERT_EQ(a["exists"], mine.has_value());
          if (!mine) continue;
          ++existing;
          EXPECT_EQ(q(a["r2_params"][0]), mine->lo);
          EXPECT_EQ(q(a["r2_params"][1]), mine->hi);
          auto r1 = region(a["r1"]), r3 = region(a["r3"]);
          ASSERT_TRUE(r1 && r3);
          auto [U1, U2] = *r1;
          auto [W1, W2] = *r3;
          EXPECT_EQ(U1, mine->U1);
          EXPECT_EQ(U2, mine->U2);
          EXPECT_EQ(W1, mine->W1);
          EXPECT_EQ(W2, mine->W2);
          EXPECT_EQ(q(a["delta12"][0]), mine->d12[0]);
          EXPECT_EQ(q(a["delta12"][1]), mine->d12[1]);
          EXPECT_EQ(q(a["delta23"][0]), mine->d23[0]);
          EXPECT_EQ(q(a["delta23"][1]), mine->d23[1]);
          expect_definition_one(s, i, j, k, a);
        }
  }
  EXPECT_GT(existing, 20);
  EXPECT_LT(existing, total);
}

TEST(Regions, Errors) {
  const std::string ok = regions_query("[[0,0],[4,0],[2,4]]", 0, 1, 2);
  ASSERT_EQ(code_of(ask(ok)), "");
  expect_error(ask_without(ok, "k"), "parse");
  expect_error(ask_without(ok, "polygon"), "parse");
  expect_error(ask_with(ok, "i", "0"), "parse");     // a string index
  expect_error(ask_with(ok, "j", 1.0), "parse");     // a float index
  expect_error(ask_with(ok, "k", true), "parse");
  expect_error(ask_with(ok, "polygon", query("[[0,0],[4,0]]")), "degenerate");
  expect_error(ask_with(ok, "polygon", query("[[0,0],[2,4],[4,0]]")), "not_ccw");
  expect_error(ask(regions_query("[[0,0],[4,0],[2,4]]", 0, 0, 2)), "bad_index");  // i == j
  expect_error(ask(regions_query("[[0,0],[4,0],[2,4]]", 0, 1, 1)), "bad_index");  // j == k
  expect_error(ask(regions_query("[[0,0],[4,0],[2,4]]", 2, 1, 2)), "bad_index");  // i == k
  expect_error(ask(regions_query("[[0,0],[4,0],[2,4]]", 0, 1, 3)), "bad_index");  // out of range
  expect_error(ask(regions_query("[[0,0],[4,0],[2,4]]", -1, 1, 2)), "bad_index");
}

// ------------------------------------------------------------------ reach --

const std::string right_isosceles_reach =
    R"({"op":"reach","polygon":[[0,0],[2,0],[0,2]],"i":0,"j":2,"k":1,"P":[1,0],"Q":[0,1],"sense":"ccw"})";

// Right isosceles A(0,0), B(2,0), C(0,2), fingers at the midpoints P = (1,0) of
// AB (e0) and Q = (0,1) of CA (e2), tracking on BC (e1). blocked_j needs R n_0 ||
// Q - P: z = (Q - P) conj(n_0) = (-1 + i)(-2i) = (2, 2), theta = pi/4. At that
// pose the body contacts are p_b, q_b with q_b - p_b perpendicular to e0 and of
// length |PQ| = sqrt 2, p_b on AB, q_b on CA: p_b = A, q_b = (0, sqrt 2). So P
// reaches its end s = 0 at the same instant: a tie at t = tan(pi/8) = sqrt 2 - 1.
TEST(Reach, RightIsoscelesMidpointsTieByHand) {
  json a = ask(right_isosceles_reach);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["event"], "tie");
  EXPECT_EQ(a["t"], query(R"({"a":"-1","b":"1","r":"2"})"));
  EXPECT_EQ(a["rotation"], json({"2", "2"}));
  EXPECT_EQ(a["angle"], query(R"({"z":["1","1"],"turns":0})"));  // primitive direction
  ASSERT_EQ(a["events"].size(), 2u);
  EXPECT_EQ(a["events"][0]["event"], "blocked_j");
  EXPECT_EQ(a["events"][1]["event"], "leaves");
  EXPECT_EQ(a["events"][1]["contact"], "P");
  EXPECT_EQ(a["events"][1]["end"], 0);
  EXPECT_EQ(a["events"][1]["t"], a["t"]);
  EXPECT_FALSE(a["events"][1].contains("angle"));  // its t is irrational
  EXPECT_FALSE(a.contains("contact"));             // only for a single leaves event
  EXPECT_EQ(a["at_start"], false);
  EXPECT_EQ(a["start_blocked_j"], false);
  EXPECT_EQ(a["start_blocked_i"], false);
  EXPECT_EQ(a["towards_Q"], "ccw");
  EXPECT_EQ(a["towards_P"], "cw");
  // defining properties
  V z = pt(a["rotation"]), P = vec(1, 0), Q = vec(0, 1), n0 = vec(0, -2);
  EXPECT_EQ(cross(cmul(z, n0), Q - P), 0);              // R n_i parallel to Q - P
  EXPECT_TRUE(same_direction(cmul(z, vec(0, 1)), Q - P));  // R maps q_b - p_b = (0, sqrt 2) onto Q - P
  SurdT t = surd(a["t"]);
  EXPECT_TRUE(surd_is_half_tangent_of(t, z));
  EXPECT_TRUE(surd_is_root(t, Rational(1), Rational(2), Rational(-1)));  // tan(pi/8): t^2 + 2t - 1 = 0
  EXPECT_EQ(surd_sign(t), 1);
}

/// `query_text` with every coordinate of "polygon", "P" and "Q" multiplied by k (decimal text).
json scaled_query(const std::string& query_text, const std::string& k) {
  json qy = query(query_text);
  Rational factor = r(k.c_str());
  auto scale = [&](json& p) {
    for (auto& c : p) c = dexrot::to_text(Rational(q(c) * factor));
  };
  for (auto& v : qy["polygon"]) scale(v);
  scale(qy["P"]);
  scale(qy["Q"]);
  return qy;
}

/// The surds of a reach answer: "t" and each event's "t".
std::vector<json> reach_surds(const json& a) {
  std::vector<json> out{a["t"]};
  for (const auto& e : a["events"]) out.push_back(e["t"]);
  return out;
}

// Issue 11 item 5: scaled by 53 the right isosceles triangle printed sqrt 2 - 1
// as {"a":"-1","b":"1/2809","r":"15780962"}.
TEST(Reach, ScaledBy53PrintsTheSameSurd) {
  json a = ask(scaled_query(right_isosceles_reach, "53"));
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["t"], query(R"({"a":"-1","b":"1","r":"2"})"));
  EXPECT_EQ(reach_surds(a), reach_surds(ask(right_isosceles_reach)));
}

// Property: reach on random triangles and on the same triangles scaled by a
// random integer k (up to 40 bits: mostly with a prime factor beyond every
// trial divisor) prints identical surds, for every edge assignment and sense.
TEST(Reach, SurdsAreIdenticalUnderAnyIntegerScaling) {
  std::mt19937_64 rng(53);
  int compared = 0, irrational = 0;
  for (int trial = 0; trial < 60; ++trial) {
    std::array<V, 3> v;
    for (auto& p : v) p = vec(static_cast<long long>(rng() % 41) - 20, static_cast<long long>(rng() % 41) - 20);
    Rational area = cross(v[1] - v[0], v[2] - v[0]);
    if (area == 0) continue;
    if (area < 0) std::swap(v[1], v[2]);
    std::string k = std::to_string((rng() >> 24) + 2);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j) {
        if (i == j) continue;
        int kk = 3 - i - j;
        V P = v[i] + Rational(1, 2) * (v[(i + 1) % 3] - v[i]);
        V Q = v[j] + Rational(1, 3) * (v[(j + 1) % 3] - v[j]);
        json poly = json::array();
        for (const auto& p : v) poly.push_back({dexrot::to_text(p.x), dexrot::to_text(p.y)});
        for (const char* sense : {"ccw", "cw"}) {
          json qy = {{"op", "reach"}, {"polygon", poly}, {"i", i}, {"j", j}, {"k", kk}, {"sense", sense},
                     {"P", {dexrot::to_text(P.x), dexrot::to_text(P.y)}},
                     {"Q", {dexrot::to_text(Q.x), dexrot::to_text(Q.y)}}};
          json a = ask(qy);
          if (code_of(a) != "") continue;
          json b = ask(scaled_query(qy.dump(), k));
          ASSERT_EQ(code_of(b), "") << b.dump();
          EXPECT_EQ(reach_surds(b), reach_surds(a)) << qy.dump() << " scaled by " << k;
          ++compared;
          for (const auto& t : reach_surds(a)) irrational += t.is_object() && t["r"] != "0";
        }
      }
  }
  EXPECT_GT(compared, 100);
  EXPECT_GT(irrational, 50);
}

// The mirror image: cw ends in {blocked_i, Q leaves at s = 1} at t = 1 - sqrt 2, angle -pi/4.
TEST(Reach, RightIsoscelesMidpointsClockwiseMirror) {
  json a = ask_with(right_isosceles_reach, "sense", "cw");
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["event"], "tie");
  EXPECT_EQ(a["t"], query(R"({"a":"1","b":"-1","r":"2"})"));
  EXPECT_EQ(a["rotation"], json({"2", "-2"}));
  EXPECT_EQ(a["angle"], query(R"({"z":["1","-1"],"turns":-1})"));  // -2pi + 7pi/4
  ASSERT_EQ(a["events"].size(), 2u);
  EXPECT_EQ(a["events"][0]["event"], "blocked_i");
  EXPECT_EQ(a["events"][1]["contact"], "Q");
  EXPECT_EQ(a["events"][1]["end"], 1);
  V z = pt(a["rotation"]), P = vec(1, 0), Q = vec(0, 1), n2 = vec(-2, 0);
  EXPECT_EQ(cross(cmul(z, n2), Q - P), 0);  // R n_j parallel to Q - P
  EXPECT_EQ(surd_sign(surd(a["t"])), -1);
  EXPECT_TRUE(surd_is_half_tangent_of(surd(a["t"]), z));
}

const std::string isosceles_reach =
    R"({"op":"reach","polygon":[[0,0],[4,0],[2,4]],"i":0,"j":2,"k":1,"P":["5/2",0],"Q":[1,2],"sense":"ccw"})";

// Isosceles A(0,0), B(4,0), C(2,4); P = (5/2, 0) on e0, Q = (1, 2) on e2 (CA),
// tracking on e1. z_i = (Q - P) conj(n_0) = (-3/2 + 2i)(4i) = (-8, -6); ccw needs
// sin > 0: (8, 6), cos 4/5, sin 3/5, t = 6/(10 + 8) = 1/3. The motion at t = 1/3
// puts G exactly on Q with every contact inside its edge.
TEST(Reach, IsoscelesBlockedJIsRationalByHand) {
  json a = ask(isosceles_reach);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["event"], "blocked_j");
  EXPECT_EQ(a["t"], query(R"({"a":"1/3","b":"0","r":"0"})"));
  EXPECT_EQ(a["rotation"], json({"8", "6"}));
  EXPECT_EQ(a["angle"], query(R"({"z":["4","3"],"turns":0})"));
  ASSERT_EQ(a["events"].size(), 1u);
  EXPECT_EQ(a["events"][0]["event"], "blocked_j");
  EXPECT_EQ(a["towards_Q"], "ccw");
  V z = pt(a["rotation"]), P(r("5/2"), r("0")), Q = vec(1, 2), n0 = vec(0, -4);
  EXPECT_EQ(cross(cmul(z, n0), Q - P), 0);
  // cross-check with the track op at the reported t
  json tr = query(isosceles_reach);
  tr["op"] = "track";
  tr["t"] = "1/3";
  json b = ask(tr);
  ASSERT_EQ(code_of(b), "") << b.dump();
  EXPECT_EQ(pt(b["G"]), Q);
  EXPECT_EQ(b["R"], json({"4/5", "3/5"}));
  for (const char* s : {"sP", "sQ", "sM"}) {
    EXPECT_GE(q(b[s]), 0) << s;
    EXPECT_LE(q(b[s]), 1) << s;
  }
  EXPECT_EQ(b["sP"], "5/16");
  EXPECT_EQ(b["sQ"], "3/8");
  EXPECT_EQ(b["sM"], "31/40");
}

// cw: z_j = (Q - P) conj(n_2), n_2 = (-4, 2): (-3/2 + 2i)(-4 - 2i) = (10, -5), kept
// as is (sin < 0): t solves -5 t^2 + 20 t + 5 = 0 with t < 0: t = 2 - sqrt 5.
TEST(Reach, IsoscelesBlockedIClockwiseIsASurd) {
  json a = ask_with(isosceles_reach, "sense", "cw");
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["event"], "blocked_i");
  EXPECT_EQ(a["t"], query(R"({"a":"2","b":"-1","r":"5"})"));
  EXPECT_EQ(a["rotation"], json({"10", "-5"}));
  EXPECT_EQ(a["angle"], query(R"({"z":["2","-1"],"turns":-1})"));
  V z = pt(a["rotation"]), P(r("5/2"), r("0")), Q = vec(1, 2), n2 = vec(-4, 2);
  EXPECT_EQ(cross(cmul(z, n2), Q - P), 0);
  EXPECT_TRUE(surd_is_half_tangent_of(surd(a["t"]), z));
  EXPECT_EQ(surd_sign(surd(a["t"])), -1);
}

// A rational tie: right triangle A(0,0), B(3,0), C(0,4); P = (3/4, 0) on AB (e0),
// Q = (15/8, 3/2) on BC (e1), tracking on CA (e2), perpendicular to AB. When G
// reaches P, M = foot of P on CA = A, the end of e2: {blocked_i, R leaves at 1}.
// blocked_i: z = (Q - P) conj(n_1), n_1 = (4, 3): (9/8 + 3/2 i)(4 - 3i) = (9, 21/8),
// a multiple of (24, 7) with |(24, 7)| = 25: t = 7/(25 + 24) = 1/7.
TEST(Reach, RightTriangleRationalTieWithTrackingContact) {
  const std::string text =
      R"({"op":"reach","polygon":[[0,0],[3,0],[0,4]],"i":0,"j":1,"k":2,"P":["3/4",0],"Q":["15/8","3/2"],"sense":"ccw"})";
  json a = ask(text);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["event"], "tie");
  EXPECT_EQ(a["t"], query(R"({"a":"1/7","b":"0","r":"0"})"));
  ASSERT_EQ(a["events"].size(), 2u);
  EXPECT_EQ(a["events"][0]["event"], "blocked_i");
  EXPECT_EQ(a["events"][1]["event"], "leaves");
  EXPECT_EQ(a["events"][1]["contact"], "R");
  EXPECT_EQ(a["events"][1]["end"], 1);
  V z = pt(a["rotation"]), P(r("3/4"), r("0")), Q(r("15/8"), r("3/2")), n1 = vec(4, 3);
  EXPECT_EQ(cross(cmul(z, n1), Q - P), 0);  // R n_j parallel to Q - P
  EXPECT_TRUE(is_ccw_step(z));
  // t = 1/7: cos = 48/50, sin = 14/50, so z must be a positive multiple of (24, 7)
  EXPECT_TRUE(same_direction(z, vec(24, 7)));
  json tr = query(text);
  tr["op"] = "track";
  tr["t"] = "1/7";
  json b = ask(tr);
  ASSERT_EQ(code_of(b), "") << b.dump();
  EXPECT_EQ(pt(b["G"]), P);   // blocked_i: G at P
  EXPECT_EQ(b["sM"], "1");    // R at the end of e2
  tr["t"] = "1001/7000";      // just after: R has left e2
  EXPECT_GT(q(ask(tr)["sM"]), 1);
  tr["t"] = "999/7000";       // just before: all contacts inside
  json c = ask(tr);
  for (const char* s : {"sP", "sQ", "sM"}) {
    EXPECT_GE(q(c[s]), 0) << s;
    EXPECT_LE(q(c[s]), 1) << s;
  }
}

// PQ perpendicular to e0 at the start (P = (1,0), Q = (1,2)): G = Q already.
// The start is ignored; blocked_j recurs only at pi, so something else comes first.
TEST(Reach, StartBlockedIsFlaggedNotReported) {
  const std::string text =
      R"({"op":"reach","polygon":[[0,0],[4,0],[2,4]],"i":0,"j":2,"k":1,"P":[1,0],"Q":[1,2],"sense":"ccw"})";
  for (const char* sense : {"ccw", "cw"}) {
    json a = ask_with(text, "sense", sense);
    ASSERT_EQ(code_of(a), "") << a.dump();
    EXPECT_EQ(a["start_blocked_j"], true);
    EXPECT_EQ(a["start_blocked_i"], false);
    EXPECT_EQ(a["towards_Q"], nullptr);  // the start is that configuration
    EXPECT_EQ(a["at_start"], false);
    EXPECT_NE(a["event"], "blocked_j");
    ASSERT_TRUE(a["t"].is_object()) << a.dump();
    EXPECT_EQ(surd_sign(surd(a["t"])), std::string(sense) == "ccw" ? 1 : -1);
  }
}

// P = B = (4,0), the end s = 1 of e0, Q = (1,2): cw pushes s_P above 1 at once.
TEST(Reach, LeavesAtTheStart) {
  json a = ask(R"({"op":"reach","polygon":[[0,0],[4,0],[2,4]],"i":0,"j":2,"k":1,"P":[4,0],"Q":[1,2],"sense":"cw"})");
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["event"], "leaves");
  EXPECT_EQ(a["contact"], "P");
  EXPECT_EQ(a["end"], 1);
  EXPECT_EQ(a["at_start"], true);
  EXPECT_EQ(a["t"], query(R"({"a":"0","b":"0","r":"0"})"));
  EXPECT_EQ(a["angle"], query(R"({"z":["1","0"],"turns":0})"));
  EXPECT_FALSE(a.contains("rotation"));
}

TEST(Reach, Errors) {
  const std::string ok = isosceles_reach;
  ASSERT_EQ(code_of(ask(ok)), "");
  // parse
  expect_error(ask_without(ok, "sense"), "parse");
  expect_error(ask_with(ok, "sense", "up"), "parse");
  expect_error(ask_with(ok, "sense", "CCW"), "parse");
  expect_error(ask_with(ok, "sense", 1), "parse");
  expect_error(ask_without(ok, "k"), "parse");
  expect_error(ask_without(ok, "P"), "parse");
  expect_error(ask_with(ok, "k", "1"), "parse");
  expect_error(ask_with(ok, "P", query(R"([2.5, 0])")), "parse");
  expect_error(ask_with(ok, "Q", query(R"([1, 2, 3])")), "parse");
  expect_error(ask_with(ok, "backend", "gmp"), "parse");
  // bad_index
  expect_error(ask_with(ok, "k", 0), "bad_index");  // k == i
  expect_error(ask_with(ok, "k", 2), "bad_index");  // k == j
  expect_error(ask_with(ok, "k", 3), "bad_index");
  expect_error(ask_with(ok, "j", 0), "bad_index");  // i == j
  expect_error(ask_with(ok, "i", 7), "bad_index");
  // not_on_edge: P off e0; then a tracking foot off e_k (flat triangle: G = (10, -8),
  // its foot on BC has parameter -4/41)
  std::string m = expect_error(ask_with(ok, "P", query(R"(["5/2", 1])")), "not_on_edge");
  EXPECT_NE(m.find("P"), std::string::npos) << m;
  m = expect_error(
      ask(R"({"op":"reach","polygon":[[0,0],[10,0],[1,1]],"i":0,"j":2,"k":1,"P":[10,0],"Q":[1,1],"sense":"ccw"})"),
      "not_on_edge");
  EXPECT_NE(m.find("-4/41"), std::string::npos) << m;
  // parallel_edges: opposite sides of a square
  expect_error(
      ask(R"({"op":"reach","polygon":[[0,0],[2,0],[2,2],[0,2]],"i":0,"j":2,"k":1,"P":[1,0],"Q":[1,2],"sense":"ccw"})"),
      "parallel_edges");
  // degenerate: P == Q at the shared vertex of e_i and e_j
  json same = query(ok);
  same["P"] = {0, 0};
  same["Q"] = {0, 0};
  expect_error(ask(same), "degenerate");
}

// ----------------------------------------------------------------- decide --

using Triple = std::array<std::size_t, 3>;

/// The Lemma 5 link graph computed here from Definitions 1, 2 and the rule of
/// decide.hpp: (i, j, k) -> (j, k, l) when e_j, e_k are not parallel, both
/// regions exist and the closed ranges delta23(i, j, k), delta12(j, k, l) meet
/// in a positive distance (0 would put both fingers on a vertex).
struct MyGraph {
  Shape s;
  std::map<Triple, Regions> nodes;

  explicit MyGraph(Shape shape) : s(std::move(shape)) {
    for (std::size_t i = 0; i < s.n(); ++i)
      for (std::size_t j = 0; j < s.n(); ++j)
        for (std::size_t k = 0; k < s.n(); ++k)
          if (i != j && j != k && i != k)
            if (auto g = my_regions(s, i, j, k)) nodes.emplace(Triple{i, j, k}, *g);
  }

  static std::array<Rational, 2> sorted(const std::array<Rational, 2>& x) {
    return x[1] < x[0] ? std::array<Rational, 2>{x[1], x[0]} : x;
  }

  bool link(const Triple& a, const Triple& b) const {
    if (b[0] != a[1] || b[1] != a[2] || b[2] == a[1] || b[2] == a[2]) return false;
    if (cross(s.dir(a[1]), s.dir(a[2])) == 0) return false;
    auto ia = nodes.find(a), ib = nodes.find(b);
    if (ia == nodes.end() || ib == nodes.end()) return false;
    auto x = sorted(ia->second.d23), y = sorted(ib->second.d12);
    Rational hi = x[1] < y[1] ? x[1] : y[1];
    return !(x[1] < y[0]) && !(y[1] < x[0]) && hi > 0;
  }

  /// Successors in the choice rule's order: l = k+1, k+2, ... mod n, skipping j.
  std::vector<Triple> successors(const Triple& t) const {
    std::vector<Triple> out;
    for (std::size_t step = 1; step < s.n(); ++step) {
      std::size_t l = (t[2] + step) % s.n();
      if (l != t[1] && link(t, Triple{t[1], t[2], l})) out.push_back(Triple{t[1], t[2], l});
    }
    return out;
  }

  /// A cycle exists iff peeling off nodes without successors leaves something.
  bool has_cycle() const {
    std::set<Triple> alive;
    for (const auto& [t, g] : nodes) alive.insert(t);
    for (bool changed = true; changed;) {
      changed = false;
      for (auto it = alive.begin(); it != alive.end();) {
        bool any = false;
        for (const auto& n : successors(*it)) any |= alive.count(n) > 0;
        if (!any) {
          it = alive.erase(it);
          changed = true;
        } else {
          ++it;
        }
      }
    }
    return !alive.empty();
  }

  struct Walk {
    std::vector<Triple> chain;
    bool repeated = false;
  };
  Walk walk(const Triple& start) const {
    Walk w{{start}, false};
    std::set<Triple> seen{start};
    while (true) {
      auto next = successors(w.chain.back());
      if (next.empty()) return w;
      w.chain.push_back(next.front());
      if (!seen.insert(next.front()).second) {
        w.repeated = true;
        return w;
      }
    }
  }
};

Triple triple(const json& t) { return {t.at(0).get<std::size_t>(), t.at(1).get<std::size_t>(), t.at(2).get<std::size_t>()}; }

/// The whole decide answer against the graph built here.
void expect_decide_matches(const std::string& polygon) {
  SCOPED_TRACE(polygon);
  json a = ask(R"({"op":"decide","polygon":)" + polygon + "}");
  ASSERT_EQ(code_of(a), "") << a.dump();
  MyGraph g(shape_of(query(polygon)));
  EXPECT_EQ(a["n"], g.s.n());
  EXPECT_EQ(a["triples"], g.nodes.size());
  EXPECT_EQ(a["robust"], g.has_cycle());
  const json& cycle = a["cycle"];
  EXPECT_EQ(cycle.empty(), !g.has_cycle());
  std::set<Triple> distinct;
  for (std::size_t m = 0; m < cycle.size(); ++m) {
    Triple t = triple(cycle[m]), next = triple(cycle[(m + 1) % cycle.size()]);
    distinct.insert(t);
    EXPECT_TRUE(g.link(t, next)) << cycle.dump();
  }
  EXPECT_EQ(distinct.size(), cycle.size());
  // walk: from the first start (in lexicographic order) whose walk repeats
  std::size_t max_iterations = 0;
  std::optional<MyGraph::Walk> first;
  for (const auto& [t, r] : g.nodes) {
    MyGraph::Walk w = g.walk(t);
    if (!w.repeated) continue;
    max_iterations = std::max(max_iterations, w.chain.size() - 1);
    if (!first) first = w;
  }
  EXPECT_EQ(a["max_iterations"], max_iterations);
  ASSERT_EQ(a.contains("walk"), first.has_value());
  if (!first) return;
  const json& walk = a["walk"];
  EXPECT_EQ(walk["repeated"], true);
  ASSERT_EQ(walk["chain"].size(), first->chain.size());
  for (std::size_t m = 0; m < first->chain.size(); ++m) EXPECT_EQ(triple(walk["chain"][m]), first->chain[m]);
  EXPECT_EQ(walk["iterations"], first->chain.size() - 1);
}

// Acute integer triangle A(0,0), B(4,0), C(2,3) (apex angle cos = 10/26). By
// hand for the link (0,1,2) -> (1,2,0): r2(0,1,2) is all of BC (V = (4 - 2s, 3s)
// has foot (4 - 2s, 0) on AB and foot parameter (5 - 5s)/13 on CA), and
// delta23(0,1,2) = [dist(B, CA)^2, dist(C, CA)^2] = [144/13, 0]; r2(1,2,0) is all
// of CA and delta12(1,2,0) = [dist(C, BC)^2, dist(A, BC)^2] = [0, 144/13]: they
// overlap in [0, 144/13]. Likewise around the triangle: robust, a 3-cycle.
TEST(Decide, AcuteTriangleIsRobustWithAThreeCycle) {
  const std::string polygon = "[[0,0],[4,0],[2,3]]";
  json a = ask(R"({"op":"decide","id":"acute","polygon":)" + polygon + "}");
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["robust"], true);
  EXPECT_EQ(a["n"], 3);
  EXPECT_EQ(a["triples"], 6);  // every ordered triple of an acute triangle
  ASSERT_EQ(a["cycle"].size(), 3u);
  EXPECT_EQ(a["cycle"], query("[[0,1,2],[1,2,0],[2,0,1]]"));
  EXPECT_EQ(a["walk"]["chain"], query("[[0,1,2],[1,2,0],[2,0,1],[0,1,2]]"));
  EXPECT_EQ(a["walk"]["iterations"], 3);
  EXPECT_EQ(a["max_iterations"], 3);
  json r012 = ask(regions_query(polygon, 0, 1, 2)), r120 = ask(regions_query(polygon, 1, 2, 0));
  EXPECT_EQ(r012["r2_params"], json({"0", "1"}));
  EXPECT_EQ(r012["delta23"], json({"144/13", "0"}));
  EXPECT_EQ(r120["delta12"], json({"0", "144/13"}));
  expect_decide_matches(polygon);
}

// Obtuse at B: only two triples have regions and they do not link.
TEST(Decide, ObtuseTriangleIsNotRobust) {
  json a = ask(R"({"op":"decide","polygon":[[0,0],[4,0],[5,2]]})");
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["robust"], false);
  EXPECT_EQ(a["cycle"], json::array());
  EXPECT_EQ(a["triples"], 2);
  EXPECT_EQ(a["max_iterations"], 0);
  EXPECT_FALSE(a.contains("walk"));
  expect_decide_matches("[[0,0],[4,0],[5,2]]");
}

TEST(Decide, SquareHasAFourCycle) {
  json a = ask(R"({"op":"decide","polygon":[[0,0],[2,0],[2,2],[0,2]]})");
  EXPECT_EQ(a["robust"], true);
  EXPECT_EQ(a["cycle"], query("[[0,1,2],[1,2,3],[2,3,0],[3,0,1]]"));
  expect_decide_matches("[[0,0],[2,0],[2,2],[0,2]]");
}

TEST(Decide, AgreesWithTheGraphBuiltHere) {
  for (const char* p : {"[[0,0],[4,0],[2,4]]", "[[0,0],[3,0],[0,4]]", "[[0,0],[10,0],[1,1]]", "[[0,0],[14,0],[5,12]]",
                        "[[0,0],[4,0],[4,1],[0,1]]", "[[0,0],[2,0],[3,1],[1,1]]", "[[0,0],[6,0],[5,4],[-1,3]]",
                        "[[0,0],[4,0],[6,3],[2,6],[-1,3]]", "[[0,0],[2,0],[3,2],[2,4],[0,4],[-1,2]]",
                        "[[0,0],[5,0],[7,2],[6,5],[2,6],[-1,3]]"})
    expect_decide_matches(p);
}

TEST(Decide, Errors) {
  expect_error(ask(R"({"op":"decide"})"), "parse");
  expect_error(ask(R"({"op":"decide","polygon":"triangle"})"), "parse");
  expect_error(ask(R"({"op":"decide","polygon":[[0,0],[4,0],[2,0.5]]})"), "parse");
  expect_error(ask(R"({"op":"decide","polygon":[[0,0],[4,0],[2,4],[3,3]]})"), "not_convex");
  expect_error(ask(R"({"op":"decide","polygon":[[0,0],[2,4],[4,0]]})"), "not_ccw");
  expect_error(ask(R"({"op":"decide","polygon":[[0,0],[4,0],[8,0]]})"), "degenerate");
  // more than 24 vertices: too_large (points on a parabola are strictly convex)
  json big = {{"op", "decide"}, {"polygon", json::array()}};
  for (int k = 0; k < 25; ++k) big["polygon"].push_back({k, k * k});
  std::string m = expect_error(ask(big), "too_large");
  EXPECT_NE(m.find("24"), std::string::npos) << m;
  big["polygon"].erase(24);
  json ok = ask(big);
  ASSERT_EQ(code_of(ok), "") << ok.dump();
  EXPECT_EQ(ok["n"], 24);
}

// ------------------------------------------------------------------- gait --

/// Every step of a gait answer against the rules of section 2.2, checked with
/// the geometry written here: finger roles and hand-over, fixed fingers on their
/// edges, the pusher at the foot of the grip centre, the blocked end
/// configuration (Definition 1), rigidity, and the rotations summing to the total.
/// Returns the number of steps checked.
std::size_t expect_valid_gait(const json& q, const json& a) {
  const Shape s = shape_of(q["polygon"]);
  std::array<std::size_t, 3> e{q["edges"][0].get<std::size_t>(), q["edges"][1].get<std::size_t>(),
                               q["edges"][2].get<std::size_t>()};
  V P = pt(q["P"]), Q = pt(q["Q"]);
  const bool ccw = a["sense"] == "ccw";
  Ang turned{vec(1, 0), 0};  // magnitude of the total so far
  const json& steps = a["steps"];
  for (std::size_t n = 0; n < steps.size(); ++n) {
    SCOPED_TRACE("step " + std::to_string(n));
    const json& st = steps[n];
    const int free = static_cast<int>(n % 4);
    EXPECT_EQ(st["free"], free);
    const json &f0 = st["fixed"][0], &f1 = st["fixed"][1], &pu = st["pusher"];
    EXPECT_EQ(f0["finger"], (free + 1) % 4);
    EXPECT_EQ(f1["finger"], (free + 2) % 4);
    EXPECT_EQ(pu["finger"], (free + 3) % 4);
    EXPECT_EQ(f0["edge"], e[0]);
    EXPECT_EQ(f1["edge"], e[1]);
    EXPECT_EQ(pu["edge"], e[2]);
    EXPECT_EQ(pt(f0["point"]), P);  // hand-over: the previous end_contacts[1], [2]
    EXPECT_EQ(pt(f1["point"]), Q);
    EXPECT_TRUE(s.on_edge(e[0], P));
    EXPECT_TRUE(s.on_edge(e[1], Q));
    // the pusher sits at the foot of the grip centre G on e_c: concurrent force lines
    V G = meet(P, s.normal(e[0]), Q, s.normal(e[1]));
    EXPECT_EQ(pt(pu["point"]), s.foot(e[2], G));
    EXPECT_TRUE(s.on_edge(e[2], pt(pu["point"])));
    EXPECT_EQ(st["equilibrium_start"], true);
    const bool partial = st["partial"].get<bool>();
    EXPECT_EQ(st["event"] == "partial", partial);
    if (!st.contains("rotation")) {  // the gait stopped here: no blocked_j
      EXPECT_EQ(n + 1, steps.size());
      EXPECT_EQ(a["reached"], false);
      break;
    }
    Ang rot = ang(st["rotation"]);
    // one step turns by 0 < phi <= pi in the gait's sense
    EXPECT_EQ(rot.turns, ccw ? 0 : -1);
    V w = ccw ? rot.z : conj(rot.z);
    EXPECT_TRUE(is_ccw_step(w)) << st["rotation"].dump();
    turned = add_step(turned, w);
    EXPECT_FALSE(st.contains("total")) << "the running total is not repeated per step";
    if (!st.contains("end_contacts")) {  // irrational blocked pose: the gait stops
      EXPECT_EQ(n + 1, steps.size());
      break;
    }
    V E0 = pt(st["end_contacts"][0]), E1 = pt(st["end_contacts"][1]), E2 = pt(st["end_contacts"][2]);
    EXPECT_TRUE(s.on_edge(e[0], E0));
    EXPECT_TRUE(s.on_edge(e[1], E1));
    EXPECT_TRUE(s.on_edge(e[2], E2));
    // rigid motion: the fixed fingers keep their distance, and the step's rotation
    // maps the body vector E0 - E1 onto the plane vector P - Q
    EXPECT_EQ(len2(E0 - E1), len2(P - Q));
    EXPECT_TRUE(same_direction(cmul(rot.z, E0 - E1), P - Q));
    V Gb = meet(E0, s.normal(e[0]), E1, s.normal(e[1]));
    EXPECT_EQ(E2, s.foot(e[2], Gb));
    EXPECT_EQ(st["equilibrium_end"], true);
    if (partial) {
      EXPECT_EQ(n + 1, steps.size());
      break;
    }
    // blocked (Definition 1): G at the second fixed finger, E0E1 perpendicular to
    // e_a, and the pusher at the foot of E1 on e_c
    EXPECT_EQ(Gb, E1);
    EXPECT_EQ(dot(E0 - E1, s.dir(e[0])), 0);
    EXPECT_EQ(dot(E2 - E1, s.dir(e[2])), 0);
    e = {e[1], e[2], e[0]};
    P = E1;
    Q = E2;
  }
  EXPECT_EQ(cmp_ang(ang(a["total"]), ccw ? turned : negate(turned)), 0);
  return steps.size();
}

/// The interior angle of a triangle at the vertex shared by edges a and b, as a
/// direction: (prev - V) conj(next - V).
V interior_angle(const Shape& s, std::size_t a, std::size_t b) {
  std::size_t v = (a + 1) % 3 == b ? b : a;  // e_a ends where e_b starts, or the reverse
  V x = s.vertex(v);
  return cmul(s.vertex(v + 2) - x, conj(s.vertex(v + 1) - x));
}

/// T.step_angle: every step after the first starts blocked, so it turns by the
/// interior angle at the vertex of its two fixed edges.
void expect_step_angles(const json& q, const json& a) {
  const Shape s = shape_of(q["polygon"]);
  const bool ccw = a["sense"] == "ccw";
  for (std::size_t n = 1; n < a["steps"].size(); ++n) {
    const json& st = a["steps"][n];
    if (st["partial"] == true || !st.contains("rotation")) continue;
    V z = pt(st["rotation"]["z"]);
    V d = interior_angle(s, st["fixed"][0]["edge"].get<std::size_t>(), st["fixed"][1]["edge"].get<std::size_t>());
    EXPECT_TRUE(same_direction(ccw ? z : conj(z), d)) << "step " << n << ": " << st["rotation"].dump();
  }
}

// The 13-14-15 triangle A(0,0), B(14,0), C(5,12): acute, every edge has a
// rational length, so every blocked pose is rational once |PQ| is. Edges
// (0, 2, 1), P = (7,0) and Q = (5/2, 6) the midpoints of AB and CA.
// Step 0 by hand: z = (Q - P) conj(n_0) = (-9/2 + 6i)(14i) = (-84, -63); ccw:
// (84, 63), cos 4/5, sin 3/5. |PQ| = 15/2; blocked: p_b on AB, q_b on CA
// (y = 12x/5) with q_b - p_b vertical of length 15/2: q_b = (25/8, 15/2), p_b =
// (25/8, 0); the pusher goes to the foot of q_b on BC (parameter 167/200):
// (1297/200, 501/50). At the start G = (7, 33/8) (normals x = 7 and Q + a(-12, 5)),
// whose foot on BC is its midpoint (19/2, 6). The request 2pi + pi/2 ends after
// the step whose total first reaches it.
const std::string gait_1415 =
    R"({"op":"gait","polygon":[[0,0],[14,0],[5,12]],"edges":[0,2,1],"P":[7,0],"Q":["5/2",6],"angle":{"t":"1","turns":1}})";

TEST(Gait, AcutePythagoreanTriangleRobustByHand) {
  json q = query(gait_1415);
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["sense"], "ccw");
  EXPECT_EQ(a["reached"], true);
  EXPECT_FALSE(a.contains("reason"));
  const json& s0 = a["steps"][0];
  EXPECT_EQ(s0["event"], "blocked_j");
  EXPECT_EQ(s0["rotation"], query(R"({"z":["4","3"],"turns":0})"));  // (84, 63) as a primitive vector
  EXPECT_EQ(s0["pusher"]["point"], json({"19/2", "6"}));
  EXPECT_EQ(s0["end_contacts"], query(R"([["25/8","0"],["25/8","15/2"],["1297/200","501/50"]])"));
  EXPECT_EQ(expect_valid_gait(q, a), 8u);
  expect_step_angles(q, a);
  // step 0 turns atan(3/4) (= angle B), then the interior angles C, B, A, C, B,
  // A, C (cos 33/65, 3/5, 5/13; C + B + A = pi): after step 6 the total is
  // 2pi + B < 2pi + pi/2, after step 7 it is 2pi + B + C > 2pi + pi/2
  EXPECT_TRUE(same_direction(pt(a["steps"][1]["rotation"]["z"]), vec(33, 56)));
  EXPECT_TRUE(same_direction(pt(a["steps"][2]["rotation"]["z"]), vec(3, 4)));
  EXPECT_TRUE(same_direction(pt(a["steps"][3]["rotation"]["z"]), vec(5, 12)));
  Ang request{vec(0, 2), 1};
  EXPECT_GE(cmp_ang(ang(a["total"]), request), 0);
  EXPECT_LT(cmp_ang(total_after(a, 6), request), 0);
  EXPECT_EQ(cmp_ang(total_after(a, a["steps"].size() - 1), ang(a["total"])), 0);
  EXPECT_EQ(a["total"]["turns"], 1);
  // after two rounds of C, B, A (2 pi) the blocked configuration repeats exactly
  EXPECT_EQ(a["steps"][6]["end_contacts"], s0["end_contacts"]);
}

// Issue 11 item 9: the answer grows linearly with the steps (it repeated the
// running total, whose z grew with every step: quadratic), and the angles do
// not depend on the scale of the input (z is a primitive integer vector).
TEST(Gait, AnswerGrowsLinearlyWithTheSteps) {
  json q = query(gait_1415);
  q["angle"] = query(R"({"t":"1","turns":1000})");
  q["max_steps"] = 128;
  const std::size_t short_size = io::answer_line(q.dump()).size();
  q["max_steps"] = 1024;
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump().substr(0, 300);
  ASSERT_EQ(a["steps"].size(), 1024u);
  EXPECT_LE(a.dump().size(), 9 * short_size);  // 8x the steps (quadratic: about 64x)
  EXPECT_EQ(cmp_ang(total_after(a, 1023), ang(a["total"])), 0);
  EXPECT_LE(a["total"].dump().size(), 2000u);  // the sum of 1024 angles, reduced
}

TEST(Gait, AnglesDoNotDependOnTheScale) {
  json base = query(gait_1415), big = base;
  base["angle"] = big["angle"] = query(R"({"t":"1","turns":3})");
  const Rational k = r("1000000000000000000000000000000000000000000000000001/7");
  for (auto& v : big["polygon"])
    for (auto& c : v) c = dexrot::to_text(Rational(q(c) * k));
  for (const char* f : {"P", "Q"})
    for (auto& c : big[f]) c = dexrot::to_text(Rational(q(c) * k));
  json a = ask(base), b = ask(big);
  ASSERT_EQ(code_of(b), "") << b.dump().substr(0, 300);
  EXPECT_EQ(b["total"], a["total"]);
  ASSERT_EQ(b["steps"].size(), a["steps"].size());
  for (std::size_t n = 0; n < a["steps"].size(); ++n) EXPECT_EQ(b["steps"][n]["rotation"], a["steps"][n]["rotation"]);
}

// Exact mode stops the last step part way: step 0 turns atan(3/4), step 1 the
// rest of pi/2, whose direction is (3, 4) (so (4,3)(3,4) = (0, 25)).
TEST(Gait, ExactModeStopsAtTheRequest) {
  json q = query(gait_1415);
  q["mode"] = "exact";
  q["angle"] = {{"t", "1"}};
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["reached"], true);
  ASSERT_EQ(a["steps"].size(), 2u);
  const json& last = a["steps"][1];
  EXPECT_EQ(last["partial"], true);
  EXPECT_EQ(last["event"], "partial");
  EXPECT_TRUE(same_direction(pt(last["rotation"]["z"]), vec(3, 4)));
  Ang total = ang(a["total"]);
  EXPECT_EQ(total.turns, 0);
  EXPECT_TRUE(same_direction(total.z, vec(0, 1)));  // exactly pi/2
  expect_valid_gait(q, a);
  // the same request in robust mode overshoots: step 1 ends blocked at angle C
  q["mode"] = "robust";
  json b = ask(q);
  ASSERT_EQ(b["steps"].size(), 2u);
  EXPECT_EQ(b["steps"][1]["event"], "blocked_j");
  EXPECT_GT(cmp_ang(ang(b["total"]), Ang{vec(0, 1), 0}), 0);
}

// A.four_finger_gait on irrational edge lengths (issue 19 item 1): the
// triangle (0,0), (7,0), (2,5) (sides 7, 5 sqrt 2, sqrt 29) is robust with the
// invariant interval (5 sqrt 2 - sqrt 29, 7) on e1; its start V = (9/2, 5/2)
// (the midpoint of e1, arc length 5/2 sqrt 2) with W its foot on e2. The
// gait runs in the field of the lengths: 100 blocked steps, never "irrational".
// Step 0 by hand: the end contacts E0 on e1 (x + y = 7), E1 on e2 (y = 5x/2)
// at parameter 1 - 5 sqrt(58)/58, E2 its foot on e0; E0 - E1 = 35 sqrt(58)/116
// (1, 1) is perpendicular to e1 and |E0 - E1|^2 = 35525/3364 = |P - Q|^2.
TEST(Gait, RobustOnIrrationalLengthsRunsInTheFieldOfTheLengths) {
  json q = query(
      R"({"op":"gait","polygon":[[0,0],[7,0],[2,5]],"edges":[1,2,0],"P":["9/2","5/2"],"Q":["43/29","215/58"],"angle":{"z":["1","0"],"turns":-20},"max_steps":100})");
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump().substr(0, 300);
  EXPECT_EQ(a["stop"], "step_limit") << a["reason"];
  ASSERT_EQ(a["steps"].size(), 100u);
  const json& s0 = a["steps"][0];
  EXPECT_EQ(s0["rotation"], query(R"({"z":["3","-7"],"turns":-1})"));
  EXPECT_EQ(s0["end_contacts"],
            query(R"x([["2 + 15/116*sqrt(58)","5 - 15/116*sqrt(58)"],["2 - 5/29*sqrt(58)","5 - 25/58*sqrt(58)"],["2 - 5/29*sqrt(58)","0"]])x"));
  std::size_t irrational = 0;
  for (std::size_t n = 0; n < a["steps"].size(); ++n) {
    const json& st = a["steps"][n];
    EXPECT_EQ(st["event"], "blocked_j") << "step " << n;
    ASSERT_TRUE(st.contains("end_contacts")) << "step " << n;
    for (const auto& p : st["end_contacts"])
      for (const auto& c : p) irrational += c.get<std::string>().find("sqrt") != std::string::npos;
    if (n == 0) continue;  // hand-over: the fixed fingers are the previous end contacts 1 and 2
    EXPECT_EQ(st["fixed"][0]["point"], a["steps"][n - 1]["end_contacts"][1]) << "step " << n;
    EXPECT_EQ(st["fixed"][1]["point"], a["steps"][n - 1]["end_contacts"][2]) << "step " << n;
  }
  EXPECT_GT(irrational, 100u);
  expect_step_angles(q, a);  // every later step turns by an interior angle (a rational direction)
  // A quadrilateral with sides 2 sqrt 5, sqrt 29, sqrt 29, sqrt 26 (robust: invariant
  // [sqrt(29)/4, 29 sqrt 5 - 45/4 sqrt 29] on e1, whose foot on e2 is the vertex (7, 6)).
  json quad = ask(query(
      R"({"op":"gait","polygon":[[1,3],[5,1],[7,6],[2,8]],"edges":[1,2,0],"P":["19/3","13/3"],"Q":["7","6"],"angle":{"z":["1","0"],"turns":-1000},"max_steps":100})"));
  EXPECT_EQ(quad["stop"], "step_limit") << quad.dump().substr(0, 300);
  EXPECT_EQ(quad["steps"].size(), 100u);
}

// Slip mode (the paper's non-robust algorithm): from a start that the robust
// gait cannot use, the fingers are reassigned at every event - including
// contacts about to slide off, some stopped just short of an irrational event -
// and the total is exactly the request.
TEST(Gait, SlipModeReassignsAtEveryEventAndStopsAtTheRequest) {
  json q = query(
      R"({"op":"gait","polygon":[["-2","1/4"],["1","-2"],["1","3/2"]],"edges":[0,1,2],"P":["-1/2","-7/8"],"Q":["1","-1/4"],"angle":{"z":["0","2"],"turns":1},"mode":"slip","max_steps":48})");
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["reached"], true);
  std::size_t leaves = 0, shorts = 0, zero = 0;
  for (const auto& st : a["steps"]) {
    leaves += st["event"] == "leaves";
    shorts += st.contains("stopped_short");
    zero += same_direction(pt(st["rotation"]["z"]), vec(1, 0));
    EXPECT_TRUE(st.contains("end_contacts"));
  }
  EXPECT_GT(leaves, 0u);
  EXPECT_GT(shorts, 0u);
  EXPECT_GT(zero, 0u);
  EXPECT_EQ(a["steps"].back()["event"], "partial");
  Ang total = ang(a["total"]);
  EXPECT_EQ(total.turns, 1);
  EXPECT_TRUE(same_direction(total.z, vec(0, 1)));  // exactly 2 pi + pi/2
  // The robust gait from the same start stops at once (G reaches P first).
  q["mode"] = "robust";
  EXPECT_EQ(ask(q)["reached"], false);
}

TEST(Gait, SlipModeIsParsedAndBadModesAreNot) {
  json q = query(R"({"op":"gait","polygon":[[0,0],[14,0],[5,12]],"edges":[0,2,1],"P":[7,0],"Q":["5/2",6],"angle":{"t":"1"},"mode":"slip"})");
  EXPECT_EQ(code_of(ask(q)), "");
  q["mode"] = "slippy";
  EXPECT_EQ(code_of(ask(q)), "parse");
}

// The slip policy (A.four_finger_gait [non_robust_planned], MODEL.md section
// 13): on the obtuse triangle of the corpus witness, pushing every step to its
// first event leaves a contact at B = (3, -1) (acute) and the gait is stuck;
// 9/10 of the possible slip per step reaches pi/2 exactly, every step ending
// strictly before its event.
TEST(Gait, SlipFractionIsThePlannersChoiceOfSlip) {
  json q = query(
      R"({"op":"gait","polygon":[["-3","-1"],["3","-1"],["0","5/4"]],"edges":[0,1,2],"P":["-3/5","-1"],"Q":["6/5","7/20"],"angle":{"z":["0","1"]},"mode":"slip","max_steps":48})");
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["reached"], false);
  EXPECT_EQ(a["stop"], "stuck");
  EXPECT_EQ(a["steps"][0]["end_contacts"][1], query(R"(["3","-1"])"));  // the contact stuck at B
  q["slip_fraction"] = "9/10";
  json b = ask(q);
  ASSERT_EQ(code_of(b), "") << b.dump();
  EXPECT_EQ(b["reached"], true);
  EXPECT_TRUE(same_direction(ang(b["total"]).z, vec(0, 1)));
  for (const auto& st : b["steps"])
    if (st["event"] != "partial") EXPECT_FALSE(same_direction(pt(st["rotation"]["z"]), vec(1, 0)));  // every step moves
  q["slip_fraction"] = "1";  // the default policy, written out
  EXPECT_EQ(ask(q), a);
  for (const char* bad : {"0", "-1/2", "3/2", "x"}) {
    q["slip_fraction"] = bad;
    expect_error(ask(q), "parse");
  }
  q["slip_fraction"] = "1/2";
  q["mode"] = "robust";  // a slip policy without slip
  expect_error(ask(q), "parse");
}

// Clockwise: edges in ccw order (0, 1, 2), a negative request -(2pi + pi/2).
TEST(Gait, ClockwiseRequest) {
  json q = query(
      R"({"op":"gait","polygon":[[0,0],[14,0],[5,12]],"edges":[0,1,2],"P":[7,0],"Q":["19/2",6],"angle":{"t":"-1","turns":-1}})");
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["sense"], "cw");
  EXPECT_EQ(a["reached"], true);
  EXPECT_GE(expect_valid_gait(q, a), 2u);
  expect_step_angles(q, a);
  Ang request{vec(0, -2), -2};  // -4pi + 3pi/2
  EXPECT_LE(cmp_ang(ang(a["total"]), request), 0);
  std::size_t n = a["steps"].size();
  EXPECT_GT(cmp_ang(total_after(a, n - 2), request), 0);
}

// The 3-4-5 right triangle A(0,0), B(4,0), C(0,3); edges (0, 2, 1), P = (1,0),
// Q = (0, 3/4). Step 0: z = (-1 + 3/4 i)(4i) = (-3, -4) -> (3, 4); the right
// angle at X = A makes p_b reach A exactly when G reaches Q (a tie, as in the
// right isosceles case): end_contacts[0] = A, q_b = (0, |PQ|) = (0, 5/4). The
// gait goes on (blocked_j is in the tie) and the steps turn by C, B, A.
TEST(Gait, RightPythagoreanTriangleWithATie) {
  json q = query(
      R"({"op":"gait","polygon":[[0,0],[4,0],[0,3]],"edges":[0,2,1],"P":[1,0],"Q":[0,"3/4"],"angle":{"t":"1000"}})");
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["reached"], true);
  ASSERT_EQ(expect_valid_gait(q, a), 4u);
  expect_step_angles(q, a);
  EXPECT_EQ(a["steps"][0]["event"], "tie");
  EXPECT_EQ(a["steps"][0]["rotation"], query(R"({"z":["3","4"],"turns":0})"));
  EXPECT_EQ(a["steps"][0]["end_contacts"][0], json({"0", "0"}));
  EXPECT_EQ(a["steps"][0]["end_contacts"][1], json({"0", "5/4"}));
  EXPECT_TRUE(same_direction(pt(a["steps"][1]["rotation"]["z"]), vec(3, 4)));  // C
  EXPECT_TRUE(same_direction(pt(a["steps"][2]["rotation"]["z"]), vec(4, 3)));  // B
  EXPECT_TRUE(same_direction(pt(a["steps"][3]["rotation"]["z"]), vec(0, 1)));  // A
  // total = atan(4/3) + pi: direction -(3, 4), beyond the request 2 atan(1000) < pi
  EXPECT_TRUE(same_direction(pt(a["total"]["z"]), vec(-3, -4)));
  EXPECT_EQ(a["total"]["turns"], 0);
}

TEST(Gait, StopsAndSaysWhy) {
  // step limit
  json q = query(gait_1415);
  q["max_steps"] = 3;
  json a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["reached"], false);
  EXPECT_EQ(a["steps"].size(), 3u);
  EXPECT_NE(a["reason"].get<std::string>().find("step limit"), std::string::npos) << a["reason"];
  EXPECT_EQ(a["stop"], "step_limit");
  expect_valid_gait(q, a);
  // an irrational blocked pose (|PQ|^2 = 85/16 is not a square) no longer
  // stops the gait: step 0 ends in the field Q(sqrt 85) (E1 - E0 vertical of
  // length sqrt(85)/4, E1 on 3x + 4y = 12, E2 its foot on the y axis), and
  // step 1 stops because Q leaves its edge
  q = query(R"({"op":"gait","polygon":[[0,0],[4,0],[0,3]],"edges":[0,1,2],"P":["3/2",0],"Q":[1,"9/4"],"angle":{"t":"1"}})");
  a = ask(q);
  ASSERT_EQ(code_of(a), "") << a.dump();
  EXPECT_EQ(a["reached"], false);
  ASSERT_EQ(a["steps"].size(), 2u);
  EXPECT_EQ(a["steps"][0]["end_contacts"],
            query(R"x([["4 - 1/3*sqrt(85)","0"],["4 - 1/3*sqrt(85)","1/4*sqrt(85)"],["0","1/4*sqrt(85)"]])x"));
  EXPECT_EQ(a["stop"], "leaves") << a["reason"];
  // G reaches the first fixed finger as R leaves: a tie that includes blocked_i
  // (the typed stop code says so; the words name both events)
  q = query(R"({"op":"gait","polygon":[[0,0],[4,0],[0,3]],"edges":[0,1,2],"P":[1,0],"Q":[1,"9/4"],"angle":{"t":"1"}})");
  a = ask(q);
  EXPECT_EQ(a["reached"], false);
  EXPECT_NE(a["reason"].get<std::string>().find("blocked_i"), std::string::npos) << a["reason"];
  EXPECT_EQ(a["stop"], "tie");
  EXPECT_FALSE(a["steps"][0].contains("rotation"));
  // a contact leaves: contact named
  q = query(R"({"op":"gait","polygon":[[0,0],[4,0],[0,3]],"edges":[0,1,2],"P":["1/2",0],"Q":["1/2","21/8"],"angle":{"t":"1"}})");
  a = ask(q);
  EXPECT_EQ(a["reached"], false);
  EXPECT_EQ(a["steps"][0]["event"], "leaves");
  EXPECT_EQ(a["steps"][0]["contact"], "P");
  // the pusher's foot is off its edge: no step at all
  q = query(R"({"op":"gait","polygon":[[0,0],[4,0],[0,3]],"edges":[0,1,2],"P":["1/2",0],"Q":["7/2","3/8"],"angle":{"t":"1"}})");
  a = ask(q);
  EXPECT_EQ(a["reached"], false);
  EXPECT_EQ(a["steps"].size(), 0u);
  EXPECT_NE(a["reason"].get<std::string>().find("off its edge"), std::string::npos) << a["reason"];
  EXPECT_EQ(a["stop"], "pusher_off_edge");
  // a zero request is reached at once
  q = query(gait_1415);
  q["angle"] = {{"z", {1, 0}}};
  a = ask(q);
  EXPECT_EQ(a["reached"], true);
  EXPECT_EQ(a["steps"].size(), 0u);
  EXPECT_EQ(a["total"], query(R"({"z":["1","0"],"turns":0})"));
}

TEST(Gait, AngleObjects) {
  // {"z": [x, y], "turns": k} = k 2pi + arg z with arg in [0, 2pi): z = (0, 1) is
  // pi/2 like {"t": "1"}, and (0, -1) with turns -1 is -pi/2 like {"t": "-1"}
  json a = ask(gait_1415), b = ask_with(gait_1415, "angle", query(R"({"z":[0,1],"turns":1})"));
  EXPECT_EQ(a["steps"], b["steps"]);
  json c = ask_with(gait_1415, "angle", query(R"({"t":"-1"})"));
  json d = ask_with(gait_1415, "angle", query(R"({"z":[0,-1],"turns":-1})"));
  EXPECT_EQ(c["sense"], "cw");
  EXPECT_EQ(c, d);
  json e = ask_with(gait_1415, "angle", query(R"({"z":[0,-1]})"));  // 3pi/2, ccw
  EXPECT_EQ(e["sense"], "ccw");
}

// The unit square along its cycle of consecutive edges (a Lemma 5 cycle with
// an identity lap, survival.hpp): four blocked quarter turns per lap, and the
// fixed fingers come back to where they started after one lap.
TEST(Gait, SquareAlongAFourEdgeSequence) {
  json a = ask(query(R"({"op":"gait","polygon":[[0,0],[1,0],[1,1],[0,1]],"edges":[1,2,3,0],)"
                     R"("P":["1","1/3"],"Q":["1","1"],"angle":{"t":"0","turns":-2},"mode":"robust","max_steps":8})"));
  ASSERT_EQ(code_of(a), "") << a.dump();
  ASSERT_EQ(a["steps"].size(), 8u) << a.dump();
  EXPECT_TRUE(a["reached"].get<bool>());
  // Each block comes exactly as a contact reaches a corner (a tie with leaves
  // P, R): on closed edges that is still the blocked configuration.
  for (const auto& st : a["steps"]) {
    EXPECT_EQ(st["event"], "tie") << st.dump();
    EXPECT_NE(st["tied"].get<std::string>().find("blocked_j"), std::string::npos) << st.dump();
  }
  EXPECT_EQ(a["steps"][4]["fixed"][0]["point"], a["steps"][0]["fixed"][0]["point"]);
  EXPECT_EQ(a["steps"][4]["fixed"][0]["edge"], 1);
  EXPECT_EQ(a["steps"][2]["pusher"]["edge"], 1);  // step 2 pushes on the sequence's element 4 mod 4 = e_1
}

TEST(Gait, Errors) {
  const std::string ok = gait_1415;
  ASSERT_EQ(code_of(ask(ok)), "");
  // parse
  expect_error(ask_without(ok, "edges"), "parse");
  expect_error(ask_without(ok, "angle"), "parse");
  expect_error(ask_without(ok, "P"), "parse");
  expect_error(ask_with(ok, "edges", query("[0,2]")), "parse");
  // A cyclic sequence may be longer than three (polygons); on a triangle a
  // fourth edge repeats one inside a window of three.
  expect_error(ask_with(ok, "edges", query("[0,2,1,0]")), "bad_index");
  expect_error(ask_with(ok, "edges", "021"), "parse");
  expect_error(ask_with(ok, "edges", query(R"([0,"2",1])")), "parse");
  expect_error(ask_with(ok, "angle", "1"), "parse");
  expect_error(ask_with(ok, "angle", query(R"({"turns":1})")), "parse");
  expect_error(ask_with(ok, "angle", query(R"({"t":0.5})")), "parse");
  expect_error(ask_with(ok, "angle", query(R"({"t":"1/0"})")), "parse");
  expect_error(ask_with(ok, "angle", query(R"({"z":[1]})")), "parse");
  expect_error(ask_with(ok, "angle", query(R"({"t":"1","turns":"1"})")), "parse");
  expect_error(ask_with(ok, "angle", query(R"({"t":"1","turns":1001})")), "parse");
  expect_error(ask_with(ok, "mode", "fast"), "parse");
  expect_error(ask_with(ok, "mode", 1), "parse");
  expect_error(ask_with(ok, "max_steps", 0), "parse");
  expect_error(ask_with(ok, "max_steps", -3), "parse");
  expect_error(ask_with(ok, "max_steps", "5"), "parse");
  // bad_index
  expect_error(ask_with(ok, "edges", query("[0,2,2]")), "bad_index");
  expect_error(ask_with(ok, "edges", query("[1,2,1]")), "bad_index");
  expect_error(ask_with(ok, "edges", query("[0,2,3]")), "bad_index");
  expect_error(ask_with(ok, "edges", query("[0,-1,1]")), "bad_index");
  // not_on_edge
  expect_error(ask_with(ok, "P", query("[7,1]")), "not_on_edge");
  expect_error(ask_with(ok, "Q", query("[3,6]")), "not_on_edge");
  // parallel_edges: opposite sides of a square
  expect_error(
      ask(R"({"op":"gait","polygon":[[0,0],[2,0],[2,2],[0,2]],"edges":[0,2,1],"P":[1,0],"Q":[1,2],"angle":{"t":"1"}})"),
      "parallel_edges");
  // degenerate: P == Q at the shared vertex; a zero angle direction
  json same = query(ok);
  same["P"] = {0, 0};
  same["Q"] = {0, 0};
  expect_error(ask(same), "degenerate");
  expect_error(ask_with(ok, "angle", query(R"({"z":[0,0]})")), "degenerate");
  // too_large: max_steps above 1024 (1024 itself is allowed)
  expect_error(ask_with(ok, "max_steps", 1025), "too_large");
  EXPECT_EQ(code_of(ask_with(ok, "max_steps", 1024)), "");
}

// angle.turns must be an integer in -1000..1000 however it is written: JSON
// integers beyond int64 (read as uint64) or at INT64_MIN must not wrap around.
TEST(Gait, HugeTurnsAreRejectedNotWrapped) {
  expect_error(ask_with(gait_1415, "angle", query(R"({"t":"1","turns":18446744073709551615})")), "parse");
  expect_error(ask_with(gait_1415, "angle", query(R"({"t":"1","turns":-9223372036854775808})")), "parse");
  expect_error(ask_with(gait_1415, "angle", query(R"({"t":"1","turns":9223372036854775807})")), "parse");
  EXPECT_EQ(ask_with(gait_1415, "angle", query(R"({"t":"1","turns":1000})"))["sense"], "ccw");
  EXPECT_EQ(ask_with(gait_1415, "angle", query(R"({"t":"1","turns":-1000})"))["sense"], "cw");
}

// Square, edges (0, 1, 2): steps 0 and 1 are fine, step 2 would fix fingers on
// the parallel edges e2, e0. A larger step limit must not turn an answer with
// steps into an error: the gait stops and says why (or the edges are refused
// whatever the limit).
TEST(Gait, ParallelFixedEdgesInALaterStep) {
  const std::string text =
      R"({"op":"gait","polygon":[[0,0],[2,0],[2,2],[0,2]],"edges":[0,1,2],"P":["1/2",0],"Q":[2,0],"angle":{"t":"-1","turns":-1}})";
  json two = ask_with(text, "max_steps", 2), three = ask_with(text, "max_steps", 3);
  if (code_of(two) == "parallel_edges") {
    EXPECT_EQ(code_of(three), "parallel_edges");
    return;
  }
  ASSERT_EQ(code_of(two), "") << two.dump();
  ASSERT_EQ(two["steps"].size(), 2u);
  ASSERT_EQ(code_of(three), "") << three.dump();
  EXPECT_EQ(three["reached"], false);
  ASSERT_GE(three["steps"].size(), 2u);
  EXPECT_EQ(three["steps"][0], two["steps"][0]);
  EXPECT_EQ(three["steps"][1], two["steps"][1]);
  EXPECT_NE(three["reason"].get<std::string>().find("parallel"), std::string::npos) << three["reason"];
  EXPECT_EQ(three["stop"], "parallel_fixed");
  expect_valid_gait(query(text), three);
}

// --------------------------------------------------------------- backends --

TEST(BlockingBackends, CppGivesByteIdenticalAnswers) {
  const std::vector<std::string> queries = {
      right_isosceles_reach,
      isosceles_reach,
      R"({"op":"reach","polygon":[[0,0],[4,0],[2,4]],"i":0,"j":2,"k":1,"P":["5/2",0],"Q":[1,2],"sense":"cw"})",
      R"({"op":"reach","polygon":[[0,0],[3,0],[0,4]],"i":0,"j":1,"k":2,"P":["3/4",0],"Q":["15/8","3/2"],"sense":"ccw"})",
      R"({"op":"reach","polygon":[[0,0],[10,0],[1,1]],"i":0,"j":2,"k":1,"P":[10,0],"Q":[1,1],"sense":"ccw"})",
      regions_query("[[0,0],[4,0],[5,2]]", 1, 2, 0),
      regions_query("[[0,0],[4,0],[-1,2]]", 0, 2, 1),
      regions_query("[[0,0],[4,0],[6,3],[2,6],[-1,3]]", 1, 2, 4),
      R"({"op":"decide","polygon":[[0,0],[4,0],[2,3]]})",
      R"({"op":"decide","polygon":[[0,0],[5,0],[7,2],[6,5],[2,6],[-1,3]]})",
      R"({"op":"decide","polygon":[[0,0],[4,0],[2,4],[3,3]]})",
      gait_1415,
      R"({"op":"gait","polygon":[[0,0],[4,0],[0,3]],"edges":[0,2,1],"P":[1,0],"Q":[0,"3/4"],"angle":{"t":"1000"},"mode":"exact"})",
      R"({"op":"gait","polygon":[[0,0],[14,0],[5,12]],"edges":[0,1,2],"P":[7,0],"Q":["19/2",6],"angle":{"t":"-1"},"mode":"exact"})",
      R"({"op":"containing_triangles","polygon":[[0,0],[4,0],[4,2],[1,3]]})",
      R"({"op":"containing_triangles","polygon":[[0,0],[4,0],[6,3],[2,6],[-1,3]]})",
  };
  for (const auto& text : queries) {
    json q = query(text);
    q["id"] = 7;
    std::string mpq = io::answer_line(q.dump());
    q["backend"] = "cpp";
    EXPECT_EQ(io::answer_line(q.dump()), mpq) << text;
    q["backend"] = "mpq";
    EXPECT_EQ(io::answer_line(q.dump()), mpq) << text;
  }
}

// ----------------------------------------------------------------- stream --

TEST(BlockingStream, NewOpsAreRegisteredAndBadLinesDoNotStopTheStream) {
  json ops = ask(R"({"op":"ops"})")["ops"];
  for (const char* name : {"regions", "reach", "decide", "gait", "containing_triangles"})
    EXPECT_NE(std::find(ops.begin(), ops.end(), name), ops.end()) << name;
  std::istringstream in(isosceles_reach + "\n" + R"({"op":"gait","id":2})" + "\n" + regions_query("[[0,0],[4,0],[5,2]]", 1, 2, 0) + "\n");
  std::ostringstream out;
  io::run_oracle(in, out);
  std::istringstream lines(out.str());
  std::string line;
  std::vector<json> answers;
  while (std::getline(lines, line)) answers.push_back(json::parse(line));
  ASSERT_EQ(answers.size(), 3u);
  EXPECT_EQ(answers[0]["event"], "blocked_j");
  EXPECT_EQ(code_of(answers[1]), "parse");
  EXPECT_EQ(answers[1]["id"], 2);
  EXPECT_EQ(answers[2]["exists"], true);
}

}  // namespace
