// generators_test - the generators produce what they promise: valid strictly
// convex ccw polygons (checked independently by CGAL), rational-length normals
// for the Pythagorean family, triangles with the requested angle kinds.
#include "props.hpp"

#include "dexrot/claims/generators.hpp"

#include <CGAL/boost_mp.h>
#include <CGAL/Simple_cartesian.h>
#include <CGAL/Polygon_2_algorithms.h>

#include <gtest/gtest.h>
#include <rapidcheck.h>

using namespace dexrot;
using namespace dexrot::claims;

namespace {

using K = CGAL::Simple_cartesian<Q>;

bool cgal_strictly_convex_ccw(const std::vector<Pt>& v) {
  std::vector<K::Point_2> p;
  for (const auto& x : v) p.emplace_back(x.x, x.y);
  if (!CGAL::is_convex_2(p.begin(), p.end(), K()) || !CGAL::is_simple_2(p.begin(), p.end(), K())) return false;
  if (CGAL::orientation_2(p.begin(), p.end(), K()) != CGAL::COUNTERCLOCKWISE) return false;
  for (std::size_t a = 0; a < p.size(); ++a)  // strict: no three consecutive collinear
    if (CGAL::collinear(p[a], p[(a + 1) % p.size()], p[(a + 2) % p.size()])) return false;
  return true;
}

bool is_rational_square(const Q& x) {
  auto n = boost::multiprecision::numerator(x), d = boost::multiprecision::denominator(x);
  auto rn = boost::multiprecision::sqrt(n), rd = boost::multiprecision::sqrt(d);
  return rn * rn == n && rd * rd == d;
}

TEST(Generators, HullPolygonsAreValid) {
  EXPECT_TRUE(rc::check("hull polygons", [] {
    ReplaySource src(dexrot::props::any_choices());
    auto v = gen_hull_polygon(src);
    RC_ASSERT(cgal_strictly_convex_ccw(v));
    RC_ASSERT_FALSE(!ConvexPolygon<Q>(v).size());
    RC_CLASSIFY(v.size() > 3, "more than 3 vertices");
  }));
}

TEST(Generators, PythagoreanPolygonsHaveRationalNormals) {
  std::size_t bigger = 0;
  EXPECT_TRUE(rc::check("pythagorean polygons", [&] {
    ReplaySource src(dexrot::props::any_choices());
    auto v = gen_pythagorean_polygon(src);
    RC_ASSERT(cgal_strictly_convex_ccw(v));
    ConvexPolygon<Q> poly(v);
    for (std::size_t e = 0; e < poly.size(); ++e) RC_ASSERT(is_rational_square(squared_length(poly.outward_normal(e))));
    bigger += v.size() > 3;
  }));
  EXPECT_GT(bigger, 0u) << "corner cutting never ran";
}

TEST(Generators, TrianglesHaveTheRequestedAngles) {
  const AngleKind kinds[] = {AngleKind::acute, AngleKind::right, AngleKind::obtuse};
  for (AngleKind a : kinds)
    for (AngleKind b : kinds) {
      if (a != AngleKind::acute && b != AngleKind::acute) continue;
      for (std::size_t c = 0; c < dexrot::props::case_count(); ++c) {
        PrngSource src = dexrot::props::case_source("Generators.TrianglesHaveTheRequestedAngles", c);
        auto t = gen_triangle(src, a, b);
        ASSERT_TRUE(cgal_strictly_convex_ccw(t));
        EXPECT_EQ(angle_kind(t[2], t[0], t[1]), a);
        EXPECT_EQ(angle_kind(t[0], t[1], t[2]), b);
      }
    }
  std::size_t obtuse_c = 0;
  for (std::size_t c = 0; c < dexrot::props::case_count(); ++c) {
    PrngSource src = dexrot::props::case_source("Generators.TrianglesObtuseC", c);
    auto t = gen_triangle(src, AngleKind::acute, AngleKind::acute, AngleKind::obtuse);
    obtuse_c += angle_kind(t[1], t[2], t[0]) == AngleKind::obtuse;
  }
  EXPECT_GT(obtuse_c, 0u);
}

TEST(Generators, ChoiceZeroIsTheSimplestInstance) {
  ReplaySource src({});
  auto v = gen_hull_polygon(src);
  ASSERT_EQ(v.size(), 3u);
  EXPECT_EQ(v[0], Pt(Q(0), Q(0)));
  EXPECT_EQ(v[1], Pt(Q(1), Q(0)));
  EXPECT_EQ(v[2], Pt(Q(0), Q(1)));
}

TEST(Generators, EdgeChoicesAreDistinctAndNotParallel) {
  for (std::size_t c = 0; c < dexrot::props::case_count(); ++c) {
    PrngSource src = dexrot::props::case_source("Generators.EdgeChoices", c);
    ConvexPolygon<Q> poly(gen_polygon(src));
    EdgeChoice e = gen_edges(src, poly);
    EXPECT_NE(e.i, e.j);
    EXPECT_NE(e.k, e.i);
    EXPECT_NE(e.k, e.j);
    EXPECT_FALSE(poly.edges_parallel(e.i, e.j));
  }
}

}  // namespace
