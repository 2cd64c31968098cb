// containing_test - the edge triangles of section 2.3 (core/containing.hpp and
// the oracle op containing_triangles): hand-checked examples, then properties
// over gen_polygon: every reported triangle contains the polygon (exact
// orientation tests), the list is complete (brute force over all triples
// against an independent containment test), and "minimal" / "least_area" mean
// what containing.hpp says.
#include "props.hpp"

#include "dexrot/containing.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_containing.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/claims/generators.hpp"

#include <gtest/gtest.h>
#include <rapidcheck.h>

#include <map>

using namespace dexrot;
using namespace dexrot::claims;

namespace {

std::vector<Pt> pts(std::initializer_list<std::pair<Q, Q>> list) {
  std::vector<Pt> out;
  for (const auto& [x, y] : list) out.emplace_back(x, y);
  return out;
}

std::vector<EdgeTriangle<Q>> tris_of(const std::vector<Pt>& v) { return containing_triangles(ConvexPolygon<Q>(v)); }

// ------------------------------------------------------------ hand examples

TEST(Containing, TriangleHasExactlyItself) {
  auto v = pts({{0, 0}, {4, 0}, {1, 3}});
  auto t = tris_of(v);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].edges, (std::array<std::size_t, 3>{0, 1, 2}));
  // vertices [e0∩e1, e1∩e2, e2∩e0] = [v1, v2, v0]
  EXPECT_EQ(t[0].vertices[0], v[1]);
  EXPECT_EQ(t[0].vertices[1], v[2]);
  EXPECT_EQ(t[0].vertices[2], v[0]);
  EXPECT_EQ(t[0].area2, Q(12));
  EXPECT_TRUE(t[0].minimal);
  EXPECT_TRUE(t[0].least_area);
  ConvexPolygon<Q> p(v);
  EXPECT_FALSE(is_parallelogram(p));
  EXPECT_FALSE(is_rectangle(p));
}

TEST(Containing, SquareAndRectangleHaveNone) {
  for (const auto& v : {pts({{0, 0}, {1, 0}, {1, 1}, {0, 1}}), pts({{0, 0}, {3, 0}, {3, 1}, {0, 1}}),
                        pts({{0, 0}, {2, 1}, {1, 3}, {-1, 2}})}) {  // the last is a tilted square
    ConvexPolygon<Q> p(v);
    EXPECT_TRUE(is_rectangle(p));
    EXPECT_TRUE(is_parallelogram(p));
    EXPECT_TRUE(containing_triangles(p).empty());
  }
}

TEST(Containing, SlantedParallelogramHasNone) {
  // The printed statement's counterexample: not a rectangle, yet no edge triangle.
  ConvexPolygon<Q> p(pts({{0, 0}, {1, 0}, {2, 1}, {1, 1}}));
  EXPECT_TRUE(is_parallelogram(p));
  EXPECT_FALSE(is_rectangle(p));
  EXPECT_TRUE(containing_triangles(p).empty());
}

TEST(Containing, TrapezoidHasOne) {
  // A = (0,0), B = (4,0), C = (3,2), D = (1,2): normals n0 = (0,-4), n1 = (2,1),
  // n2 = (0,2), n3 = (-2,1). (0,1,2) and (0,2,3) hold the antiparallel pair
  // n0, n2; (1,2,3) has all normals in the upper half-plane (the legs meet
  // above, at (2,4), and the region is unbounded below). Only (0,1,3) remains:
  // the triangle over the base with apex (2,4).
  auto t = tris_of(pts({{0, 0}, {4, 0}, {3, 2}, {1, 2}}));
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].edges, (std::array<std::size_t, 3>{0, 1, 3}));
  EXPECT_EQ(t[0].vertices[0], Pt(Q(4), Q(0)));
  EXPECT_EQ(t[0].vertices[1], Pt(Q(2), Q(4)));
  EXPECT_EQ(t[0].vertices[2], Pt(Q(0), Q(0)));
  EXPECT_EQ(t[0].area2, Q(16));
  EXPECT_TRUE(t[0].minimal);
  EXPECT_TRUE(t[0].least_area);
  ConvexPolygon<Q> p(pts({{0, 0}, {4, 0}, {3, 2}, {1, 2}}));
  EXPECT_FALSE(is_parallelogram(p));
}

TEST(Containing, HexagonHasTheTwoAlternateTriangles) {
  // Integer hexagon with opposite sides parallel: normals in six directions,
  // opposite ones antiparallel, so only the alternate triples (0,2,4), (1,3,5) work.
  auto v = pts({{2, 0}, {4, 2}, {4, 4}, {2, 4}, {0, 2}, {0, 0}});
  ConvexPolygon<Q> p(v);
  auto t = containing_triangles(p);
  ASSERT_EQ(t.size(), 2u);
  EXPECT_EQ(t[0].edges, (std::array<std::size_t, 3>{0, 2, 4}));
  EXPECT_EQ(t[1].edges, (std::array<std::size_t, 3>{1, 3, 5}));
  // e0: (2,0)->(4,2) line y = x - 2; e2: y = 4; e4: (0,2)->(0,0) x = 0.
  EXPECT_EQ(t[0].vertices[0], Pt(Q(6), Q(4)));
  EXPECT_EQ(t[0].vertices[1], Pt(Q(0), Q(4)));
  EXPECT_EQ(t[0].vertices[2], Pt(Q(0), Q(-2)));
  EXPECT_EQ(t[0].area2, Q(36));
  EXPECT_EQ(t[1].area2, Q(36));
  EXPECT_TRUE(t[0].minimal && t[1].minimal && t[0].least_area && t[1].least_area);
}

TEST(Containing, CutSquareHasOne) {
  // A square with one corner cut: only the cut edge with the bottom and left
  // edges, (0, 2, 4), works (the other triples hold an antiparallel pair or
  // leave a gap of at least pi).
  auto v = pts({{0, 0}, {10, 0}, {10, 1}, {1, 10}, {0, 10}});
  ConvexPolygon<Q> p(v);
  auto t = containing_triangles(p);
  ASSERT_EQ(t.size(), 1u);
  EXPECT_EQ(t[0].edges, (std::array<std::size_t, 3>{0, 2, 4}));
  EXPECT_TRUE(t[0].minimal && t[0].least_area);
}

// ----------------------------------------------------------------- the op

TEST(ContainingOp, AnswersTheTrapezoid) {
  nlohmann::json q = {{"op", "containing_triangles"}, {"id", 7},
                      {"polygon", {{0, 0}, {4, 0}, {3, 2}, {1, 2}}}};
  for (const char* backend : {"mpq", "cpp"}) {
    q["backend"] = backend;
    nlohmann::json a = io::answer(q);
    ASSERT_FALSE(a.contains("error")) << a.dump();
    EXPECT_EQ(a.at("count"), 1);
    EXPECT_EQ(a.at("minimal_count"), 1);
    EXPECT_EQ(a.at("parallelogram"), false);
    EXPECT_EQ(a.at("rectangle"), false);
    EXPECT_EQ(a.at("least_area2"), "16");
    EXPECT_EQ(a.at("triangles")[0].at("edges"), nlohmann::json({0, 1, 3}));
    EXPECT_EQ(a.at("triangles")[0].at("vertices"), nlohmann::json::parse(R"([["4","0"],["2","4"],["0","0"]])"));
    EXPECT_EQ(a.at("triangles")[0].at("area2"), "16");
    EXPECT_EQ(a.at("triangles")[0].at("minimal"), true);
    EXPECT_EQ(a.at("triangles")[0].at("least_area"), true);
    EXPECT_EQ(a.at("id"), 7);
  }
}

TEST(ContainingOp, ParallelogramAndErrors) {
  nlohmann::json a = io::answer({{"op", "containing_triangles"}, {"polygon", {{0, 0}, {1, 0}, {2, 1}, {1, 1}}}});
  EXPECT_EQ(a.at("count"), 0);
  EXPECT_EQ(a.at("parallelogram"), true);
  EXPECT_EQ(a.at("rectangle"), false);
  EXPECT_FALSE(a.contains("least_area2"));
  EXPECT_EQ(io::error_code_of(io::answer({{"op", "containing_triangles"}})), "parse");
  EXPECT_EQ(io::error_code_of(io::answer({{"op", "containing_triangles"}, {"polygon", {{0, 0}, {0, 1}, {1, 0}}}})),
            "not_ccw");
  nlohmann::json big = nlohmann::json::array();
  for (std::size_t k = 0; k <= io::max_containing_vertices; ++k) big.push_back({k, k * k});
  EXPECT_EQ(io::error_code_of(io::answer({{"op", "containing_triangles"}, {"polygon", big}})), "too_large");
}

// ------------------------------------------------------------- properties

/// Independent containment: the closed triangle bounded by the three edge
/// lines a, b, c contains the polygon. Computed from scratch: the three pairwise
/// intersections (when some pair is parallel there is no triangle), oriented
/// ccw, and every polygon vertex inside by orientation tests.
bool brute_contains(const ConvexPolygon<Q>& p, std::size_t a, std::size_t b, std::size_t c) {
  if (p.edges_parallel(a, b) || p.edges_parallel(b, c) || p.edges_parallel(c, a)) return false;
  std::array<Pt, 3> t{intersect(p.edge_line(a), p.edge_line(b)), intersect(p.edge_line(b), p.edge_line(c)),
                      intersect(p.edge_line(c), p.edge_line(a))};
  Orientation o = orientation(t[0], t[1], t[2]);
  if (o == Orientation::collinear) return false;  // concurrent lines
  if (o == Orientation::right_turn) std::swap(t[1], t[2]);
  for (const auto& v : p.vertices())
    if (!triangle_contains(t, v)) return false;
  return true;
}

/// Closed triangle `inner` inside closed triangle `outer` (both ccw).
bool tri_inside(const std::array<Pt, 3>& inner, const std::array<Pt, 3>& outer) {
  for (const auto& v : inner)
    if (!triangle_contains(outer, v)) return false;
  return true;
}

TEST(ContainingProps, SoundCompleteAndMinimal) {
  std::size_t with_some = 0, with_several = 0;
  EXPECT_TRUE(rc::check("containing triangles", [&] {
    ReplaySource src(dexrot::props::any_choices());
    ConvexPolygon<Q> p(gen_polygon(src));
    auto t = containing_triangles(p);
    const std::size_t n = p.size();
    // Sound: each contains every vertex, is ccw with positive area, and its
    // vertices are the pairwise intersections of its lines.
    std::map<std::array<std::size_t, 3>, std::size_t> listed;
    for (std::size_t k = 0; k < t.size(); ++k) {
      const auto& x = t[k];
      RC_ASSERT(x.edges[0] < x.edges[1]);
      RC_ASSERT(x.edges[1] < x.edges[2]);
      RC_ASSERT(x.edges[2] < n);
      RC_ASSERT(sign_of(x.area2) == Sign::positive);
      RC_ASSERT(x.area2 == cross(x.vertices[1] - x.vertices[0], x.vertices[2] - x.vertices[0]));
      for (const auto& v : p.vertices()) RC_ASSERT(triangle_contains(x.vertices, v));
      for (int s = 0; s < 3; ++s) {
        // vertex s lies on the lines of edges s and s+1 of the triple
        RC_ASSERT(sign_of(cross(p.direction(x.edges[s]), x.vertices[s] - p.vertex(x.edges[s]))) == Sign::zero);
        RC_ASSERT(sign_of(cross(p.direction(x.edges[(s + 1) % 3]), x.vertices[s] - p.vertex(x.edges[(s + 1) % 3]))) ==
                  Sign::zero);
      }
      listed[x.edges] = k;
    }
    RC_ASSERT(listed.size() == t.size());  // no duplicates
    // Complete: a triple is listed iff brute force finds a containing triangle.
    for (std::size_t a = 0; a < n; ++a)
      for (std::size_t b = a + 1; b < n; ++b)
        for (std::size_t c = b + 1; c < n; ++c)
          RC_ASSERT(brute_contains(p, a, b, c) == (listed.count({a, b, c}) == 1));
    // Minimal by inclusion, least area.
    Q least;
    for (std::size_t k = 0; k < t.size(); ++k)
      if (k == 0 || t[k].area2 < least) least = t[k].area2;
    for (std::size_t k = 0; k < t.size(); ++k) {
      bool contains_other = false;
      for (std::size_t s = 0; s < t.size(); ++s)
        if (s != k && tri_inside(t[s].vertices, t[k].vertices)) contains_other = true;
      RC_ASSERT(t[k].minimal == !contains_other);
      // containing.hpp: no edge-triangle lies inside another, so all are minimal.
      RC_ASSERT(t[k].minimal);
      RC_ASSERT(t[k].least_area == (t[k].area2 == least));
    }
    with_several += t.size() >= 2;
    // The corrected statement of SPEC 2, directly.
    RC_ASSERT(t.empty() == is_parallelogram(p));
    with_some += !t.empty();
    RC_CLASSIFY(n == 3, "triangle");
    RC_CLASSIFY(n >= 5, "n >= 5");
  }));
  EXPECT_GT(with_some, 0u);
  EXPECT_GT(with_several, 0u) << "the inclusion test was never exercised on two triangles";
}

TEST(ContainingProps, BackendsAgree) {
  for (std::size_t c = 0; c < dexrot::props::case_count(); ++c) {
    PrngSource src = dexrot::props::case_source("ContainingProps.BackendsAgree", c);
    nlohmann::json q = {{"op", "containing_triangles"}, {"polygon", io::to_json(gen_polygon(src))}};
    nlohmann::json a = io::answer(q);
    q["backend"] = "cpp";
    nlohmann::json b = io::answer(q);
    ASSERT_FALSE(a.contains("error")) << a.dump();
    EXPECT_EQ(a, b);
  }
}

}  // namespace
