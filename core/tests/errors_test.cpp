// Tests of errors.hpp: each precondition of the polygon, the grip, the
// tracking edge and parse_rational (SPEC 1) is reported as its own Violation,
// with the message the oracle passes on.
#include "dexrot/errors.hpp"
#include "dexrot/tracking.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace {

using namespace dexrot;
using namespace dexrot::test;

template <class T>
class ErrorsTest : public ::testing::Test {};
TYPED_TEST_SUITE(ErrorsTest, Fields, FieldNames);

/// The violation f throws (its message in *message), or nullopt.
std::optional<Violation> violation_of(const std::function<void()>& f, std::string* message = nullptr) {
  try {
    f();
  } catch (const PreconditionError& e) {
    if (message) *message = e.what();
    return e.violation();
  }
  return std::nullopt;
}

TYPED_TEST(ErrorsTest, PolygonPreconditions) {
  using FT = TypeParam;
  auto make = [](std::vector<std::pair<long long, long long>> vs) {
    return [vs] {
      std::vector<Point2<FT>> v;
      for (auto [x, y] : vs) v.push_back(pt<FT>(x, y));
      (void)ConvexPolygon<FT>(v);
    };
  };
  std::string m;
  EXPECT_EQ(violation_of(make({{0, 0}, {1, 0}}), &m), Violation::degenerate);
  EXPECT_EQ(m, "a polygon needs at least 3 vertices, got 2");
  EXPECT_EQ(violation_of(make({{0, 0}, {0, 0}, {1, 1}})), Violation::degenerate);          // a repeated vertex
  EXPECT_EQ(violation_of(make({{0, 0}, {1, 0}, {2, 0}, {1, 1}})), Violation::degenerate);  // collinear
  EXPECT_EQ(violation_of(make({{0, 0}, {4, 0}, {1, 1}, {0, 4}})), Violation::not_convex);  // reflex at (1, 1)
  EXPECT_EQ(violation_of(make({{0, 0}, {0, 4}, {4, 0}}), &m), Violation::not_ccw);
  EXPECT_EQ(m, "the polygon is convex but clockwise; list its vertices counterclockwise");
  EXPECT_EQ(violation_of(make({{0, 0}, {4, 0}, {0, 4}})), std::nullopt);
}

TYPED_TEST(ErrorsTest, GripAndTrackingPreconditions) {
  using FT = TypeParam;
  auto sq = poly<FT>({{0, 0}, {4, 0}, {4, 4}, {0, 4}});
  auto grip = [&](long long i, long long j, Point2<FT> P, Point2<FT> Q) {
    return [=, &sq] { (void)Grip<FT>(sq, i, j, P, Q); };
  };
  EXPECT_EQ(violation_of(grip(0, 4, pt<FT>(1, 0), pt<FT>(0, 1))), Violation::bad_index);  // out of range
  EXPECT_EQ(violation_of(grip(0, 0, pt<FT>(1, 0), pt<FT>(2, 0))), Violation::bad_index);  // i == j
  EXPECT_EQ(violation_of(grip(0, 2, pt<FT>(1, 0), pt<FT>(1, 4))), Violation::parallel_edges);
  std::string m;
  EXPECT_EQ(violation_of(grip(0, 3, pt<FT>(5, 0), pt<FT>(0, 1)), &m), Violation::not_on_edge);
  EXPECT_EQ(m, "P is not on the closed edge e_i");
  EXPECT_EQ(violation_of(grip(0, 3, pt<FT>(1, 0), pt<FT>(0, 1))), std::nullopt);
  Grip<FT> g(sq, 0, 3, pt<FT>(1, 0), pt<FT>(0, 1));
  EXPECT_EQ(violation_of([&] { check_tracking_edge(g, 3); }), Violation::bad_index);  // k == j
  EXPECT_EQ(violation_of([&] { check_tracking_edge(g, 1); }), std::nullopt);
}

TYPED_TEST(ErrorsTest, MalformedRational) {
  using FT = TypeParam;
  std::string m;
  EXPECT_EQ(violation_of([] { (void)parse_rational<FT>("1/0"); }, &m), Violation::malformed_rational);
  EXPECT_EQ(m, "bad rational \"1/0\": zero denominator");
  EXPECT_EQ(violation_of([] { (void)parse_rational<FT>("0x10"); }), Violation::malformed_rational);
  EXPECT_EQ(violation_of([] { (void)parse_rational<FT>("-3/4"); }), std::nullopt);
}

TEST(Errors, ViolationNames) {
  EXPECT_EQ(violation_name(Violation::malformed_rational), "malformed_rational");
  EXPECT_EQ(violation_name(Violation::not_on_edge), "not_on_edge");
  PreconditionError e(Violation::parallel_edges, "m");
  EXPECT_EQ(e.violation(), Violation::parallel_edges);
  EXPECT_EQ(std::string(e.what()), "m");
  const std::invalid_argument& base = e;  // a precondition is a caller's bad argument
  EXPECT_EQ(std::string(base.what()), "m");
}

}  // namespace
