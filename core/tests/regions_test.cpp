// Tests of regions.hpp: candidate blocking regions (Definition 1, SPEC
// D1.regions) and candidate blocking distances (Definition 2, D2.distances).
#include "dexrot/regions.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <vector>

namespace {

using namespace dexrot;
using namespace dexrot::test;


template <class T>
class RegionsTest : public ::testing::Test {};
TYPED_TEST_SUITE(RegionsTest, Fields, FieldNames);

/// The defining condition of r2 at parameter s on e_j, evaluated directly.
template <class FT>
bool in_r2(const ConvexPolygon<FT>& p, std::size_t i, std::size_t j, std::size_t k, const FT& s) {
  if (s < FT(0) || s > FT(1)) return false;
  Point2<FT> V = p.edge_point(j, s);
  return p.on_edge(i, foot(V, p.edge_line(i))) && p.on_edge(k, foot(V, p.edge_line(k)));
}

// Acute triangle A(0,0), B(4,0), C(1,3); (i, j, k) = (AB, CA, BC). By hand:
// V = C + s (A - C) has foot (1-s, 0) on AB and BC-parameter 1 - s/3: all of
// CA qualifies. V1 = C, V2 = A; U1 = (1,0), U2 = A; W1 = C, W2 = (2,2).
TYPED_TEST(RegionsTest, AcuteTriangleWholeEdgeByHand) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {1, 3}});
  auto r = blocking_regions(tri, 0, 2, 1);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->r2.lo, FT(0));
  EXPECT_EQ(r->r2.hi, FT(1));
  EXPECT_EQ(r->V1, Point2<FT>(FT(1), FT(3)));
  EXPECT_EQ(r->V2, Point2<FT>(FT(0), FT(0)));
  EXPECT_EQ(r->U1, Point2<FT>(FT(1), FT(0)));
  EXPECT_EQ(r->U2, Point2<FT>(FT(0), FT(0)));
  EXPECT_EQ(r->W1, Point2<FT>(FT(1), FT(3)));
  EXPECT_EQ(r->W2, Point2<FT>(FT(2), FT(2)));
  EXPECT_EQ(r->delta12[0], FT(9));
  EXPECT_EQ(r->delta12[1], FT(0));
  EXPECT_EQ(r->delta23[0], FT(0));
  EXPECT_EQ(r->delta23[1], FT(8));
  EXPECT_EQ(r->r1_params[0], q<FT>(1, 4));
  EXPECT_EQ(r->r3_params[1], q<FT>(2, 3));
}

// Obtuse at B: A(0,0), B(4,0), C(5,2); (i, j, k) = (BC, CA, AB). V = C + s (A - C)
// = (5 - 5s, 2 - 2s): the foot on AB needs s >= 1/5, the foot on BC has
// parameter 1 - 9s/5, so s <= 5/9. r2 = [1/5, 5/9], clipped at both ends.
TYPED_TEST(RegionsTest, ClippedIntervalByHand) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {5, 2}});
  auto r = blocking_regions(tri, 1, 2, 0);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->r2.lo, q<FT>(1, 5));
  EXPECT_EQ(r->r2.hi, q<FT>(5, 9));
  EXPECT_EQ(r->V1, Point2<FT>(FT(4), q<FT>(8, 5)));
  EXPECT_EQ(r->V2, Point2<FT>(q<FT>(20, 9), q<FT>(8, 9)));
  EXPECT_EQ(r->U1, Point2<FT>(q<FT>(116, 25), q<FT>(32, 25)));
  EXPECT_EQ(r->U2, Point2<FT>(FT(4), FT(0)));  // B: the BC condition is tight at V2
  EXPECT_EQ(r->W1, Point2<FT>(FT(4), FT(0)));  // B: the AB condition is tight at V1
  EXPECT_EQ(r->W2, Point2<FT>(q<FT>(20, 9), FT(0)));
  EXPECT_EQ(r->delta12[0], q<FT>(64, 125));
  EXPECT_EQ(r->delta12[1], q<FT>(320, 81));
  EXPECT_EQ(r->delta23[0], q<FT>(64, 25));
  EXPECT_EQ(r->delta23[1], q<FT>(64, 81));
  // maximality, just outside either end
  EXPECT_FALSE(in_r2(tri, 1, 2, 0, FT(r->r2.lo - q<FT>(1, 1000))));
  EXPECT_FALSE(in_r2(tri, 1, 2, 0, FT(r->r2.hi + q<FT>(1, 1000))));
  EXPECT_TRUE(in_r2(tri, 1, 2, 0, r->r2.lo));
  EXPECT_TRUE(in_r2(tri, 1, 2, 0, r->r2.hi));
}

// Obtuse angle at A between e_i = AB and e_j = CA: every point of CA but A
// has its foot on line AB beyond A. r2 = {A}: a single point, so no region.
TYPED_TEST(RegionsTest, ObtuseCornerHasNoRegion) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {-1, 2}});
  auto iv = r2_interval(tri, 0, 2, 1);
  ASSERT_TRUE(iv.has_value());
  EXPECT_EQ(iv->lo, FT(1));
  EXPECT_EQ(iv->hi, FT(1));
  EXPECT_FALSE(blocking_regions(tri, 0, 2, 1).has_value());
}

// e_j perpendicular to e_i: the foot parameter is constant along e_j.
// Square: e1 (right side) has its feet at v1 on e0 and at v2 on e2: all of e1.
// Pentagon with e2 vertical at x = 3: its feet on e0 = [0,2] x {0} sit at
// parameter 3/2: empty.
TYPED_TEST(RegionsTest, PerpendicularEdgesGiveConstantFoot) {
  using FT = TypeParam;
  auto sq = poly<FT>({{0, 0}, {2, 0}, {2, 2}, {0, 2}});
  auto r = blocking_regions(sq, 0, 1, 2);
  ASSERT_TRUE(r.has_value());
  EXPECT_EQ(r->r2.lo, FT(0));
  EXPECT_EQ(r->r2.hi, FT(1));
  EXPECT_EQ(r->delta12[0], FT(0));
  EXPECT_EQ(r->delta12[1], FT(4));
  EXPECT_EQ(r->delta23[0], FT(4));
  EXPECT_EQ(r->delta23[1], FT(0));
  auto pent = poly<FT>({{0, 0}, {2, 0}, {3, 1}, {3, 3}, {0, 3}});
  EXPECT_FALSE(r2_interval(pent, 0, 2, 3).has_value());
  EXPECT_FALSE(blocking_regions(pent, 0, 2, 3).has_value());
}

/// Definition 1 holds for every region of every triple of several polygons:
/// U1V1, U2V2 perpendicular to e_i, V1W1, V2W2 perpendicular to e_k, all six
/// points on their closed edges, V1 nearer v_j; the interval is maximal and
/// agrees with the defining condition sampled at s = m/64; the distances are
/// the squared distances to the lines and the range contains every sampled
/// distance of r2 (Definition 2 through squares).
TYPED_TEST(RegionsTest, DefinitionOneAndTwoOnManyPolygons) {
  using FT = TypeParam;
  std::vector<ConvexPolygon<FT>> polys = {
      poly<FT>({{0, 0}, {4, 0}, {1, 3}}),          poly<FT>({{0, 0}, {5, 0}, {6, 3}}),
      poly<FT>({{0, 0}, {3, 0}, {0, 4}}),          poly<FT>({{0, 0}, {10, 0}, {1, 1}}),
      poly<FT>({{0, 0}, {6, 0}, {5, 4}, {-1, 3}}), poly<FT>({{0, 0}, {4, 0}, {5, 3}, {1, 4}}),
      poly<FT>({{0, 0}, {4, 0}, {6, 3}, {2, 6}, {-1, 3}}),
      poly<FT>({{0, 0}, {7, 1}, {9, 4}, {6, 8}, {1, 7}, {-2, 3}}),
  };
  int exists = 0, missing = 0, clipped = 0;
  for (const auto& p : polys) {
    const std::size_t n = p.size();
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t j = 0; j < n; ++j)
        for (std::size_t k = 0; k < n; ++k) {
          if (i == j || j == k || i == k) continue;
          auto r = blocking_regions(p, i, j, k);
          auto iv = r2_interval(p, i, j, k);
          EXPECT_EQ(r.has_value(), iv.has_value() && iv->lo < iv->hi);
          for (int m = 0; m <= 64; ++m) {
            FT s = q<FT>(m, 64);
            bool inside = iv && !(s < iv->lo) && !(iv->hi < s);
            EXPECT_EQ(in_r2(p, i, j, k, s), inside) << i << j << k << " s=" << s;
          }
          if (!r) {
            ++missing;
            continue;
          }
          ++exists;
          Vec2<FT> di = p.direction(i), dk = p.direction(k);
          EXPECT_EQ(dot(r->V1 - r->U1, di), FT(0));
          EXPECT_EQ(dot(r->V2 - r->U2, di), FT(0));
          EXPECT_EQ(dot(r->V1 - r->W1, dk), FT(0));
          EXPECT_EQ(dot(r->V2 - r->W2, dk), FT(0));
          EXPECT_TRUE(p.on_edge(i, r->U1) && p.on_edge(i, r->U2));
          EXPECT_TRUE(p.on_edge(j, r->V1) && p.on_edge(j, r->V2));
          EXPECT_TRUE(p.on_edge(k, r->W1) && p.on_edge(k, r->W2));
          EXPECT_LT(squared_length(r->V1 - p.vertex(j)), squared_length(r->V2 - p.vertex(j)));
          EXPECT_EQ(r->r1_params[0], p.edge_parameter(i, r->U1));
          EXPECT_EQ(r->r3_params[1], p.edge_parameter(k, r->W2));
          EXPECT_EQ(r->delta12[0], squared_distance(r->V1, p.edge_line(i)));
          EXPECT_EQ(r->delta12[1], squared_distance(r->V2, p.edge_line(i)));
          EXPECT_EQ(r->delta23[0], squared_distance(r->V1, p.edge_line(k)));
          EXPECT_EQ(r->delta23[1], squared_distance(r->V2, p.edge_line(k)));
          // maximality: just outside an end that is not an end of e_j fails
          const FT eps = q<FT>(1, 1000);
          if (r->r2.lo > FT(0)) {
            ++clipped;
            EXPECT_FALSE(in_r2(p, i, j, k, FT(r->r2.lo - eps)));
          }
          if (r->r2.hi < FT(1)) {
            ++clipped;
            EXPECT_FALSE(in_r2(p, i, j, k, FT(r->r2.hi + eps)));
          }
          EXPECT_TRUE(in_r2(p, i, j, k, r->r2.lo));
          EXPECT_TRUE(in_r2(p, i, j, k, r->r2.hi));
          // Definition 2: every V of r2 has its distances in the ranges; the
          // signed distance (times |d|) is affine along r2 and of one sign.
          for (int m = 0; m <= 8; ++m) {
            FT s = r->r2.lo + (r->r2.hi - r->r2.lo) * q<FT>(m, 8);
            Point2<FT> V = p.edge_point(j, s);
            EXPECT_TRUE(in_distance_range(r->delta12, squared_distance(V, p.edge_line(i))));
            EXPECT_TRUE(in_distance_range(r->delta23, squared_distance(V, p.edge_line(k))));
            EXPECT_GE(cross(di, V - p.vertex(i)), FT(0));  // inside: left of the ccw edge
          }
        }
  }
  EXPECT_GT(exists, 20);
  EXPECT_GT(missing, 5);
  EXPECT_GT(clipped, 5);
}

TYPED_TEST(RegionsTest, DistanceRangeEitherOrder) {
  using FT = TypeParam;
  std::array<FT, 2> up{FT(1), FT(4)}, down{FT(4), FT(1)};
  for (const auto& r : {up, down}) {
    EXPECT_TRUE(in_distance_range(r, FT(1)));
    EXPECT_TRUE(in_distance_range(r, FT(4)));
    EXPECT_TRUE(in_distance_range(r, q<FT>(5, 2)));
    EXPECT_FALSE(in_distance_range(r, q<FT>(999, 1000)));
    EXPECT_FALSE(in_distance_range(r, q<FT>(4001, 1000)));
  }
  std::array<FT, 2> point{FT(2), FT(2)};
  EXPECT_TRUE(in_distance_range(point, FT(2)));
  EXPECT_FALSE(in_distance_range(point, q<FT>(2001, 1000)));
}

TYPED_TEST(RegionsTest, BadIndices) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {1, 3}});
  auto code_of = [&](long long i, long long j, long long k) -> std::optional<Violation> {
    try {
      (void)blocking_regions(tri, i, j, k);
    } catch (const PreconditionError& e) {
      return e.violation();
    }
    return std::nullopt;  // no error
  };
  EXPECT_EQ(code_of(0, 1, 3), Violation::bad_index);
  EXPECT_EQ(code_of(-1, 1, 2), Violation::bad_index);
  EXPECT_EQ(code_of(0, 0, 2), Violation::bad_index);
  EXPECT_EQ(code_of(0, 1, 0), Violation::bad_index);
  EXPECT_EQ(code_of(1, 2, 2), Violation::bad_index);
  EXPECT_EQ(code_of(0, 1, 2), std::nullopt);  // valid
}

}  // namespace
