// core_bench - what exactness costs: the exact core on both backends against
// a plain double foil of the same Lemma 1 computation, and the oracle's
// per-query cost.
#include "dexrot/friction.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/claims/claims.hpp"
#include "dexrot/tracking.hpp"

#include <benchmark/benchmark.h>

#include <cmath>

using namespace dexrot;

namespace {

template <class FT>
struct Fixture {
  ConvexPolygon<FT> tri{{{FT(0), FT(0)}, {FT(4), FT(0)}, {FT(1), FT(3)}}};
  Grip<FT> grip{tri, 2, 0, Point2<FT>(FT(1) / FT(3), FT(1)), Point2<FT>(FT(1), FT(0))};
  FT t = FT(1) / FT(5);
};

template <class FT>
void BM_pose_at(benchmark::State& state) {
  Fixture<FT> f;
  for (auto _ : state) benchmark::DoNotOptimize(f.grip.pose_at(f.t));
}
BENCHMARK(BM_pose_at<Rational>)->Name("pose_at/mpq_rational");
BENCHMARK(BM_pose_at<CppRational>)->Name("pose_at/cpp_rational");

template <class FT>
void BM_tracking_state(benchmark::State& state) {
  Fixture<FT> f;
  for (auto _ : state) benchmark::DoNotOptimize(tracking_state(f.grip, 1, f.grip.pose_at(f.t)));
}
BENCHMARK(BM_tracking_state<Rational>)->Name("tracking_state/mpq_rational");
BENCHMARK(BM_tracking_state<CppRational>)->Name("tracking_state/cpp_rational");

// The foil: the same 2x2 solve of Lemma 1 in double (what a floating-point
// planner does). Not used by dexrot for any answer.
void BM_pose_at_double(benchmark::State& state) {
  double nix = -3, niy = -1, ci = 0, njx = 0, njy = -4, cj = 0, Px = 1.0 / 3, Py = 1, Qx = 1, Qy = 0, t = 0.2;
  for (auto _ : state) {
    double d = 1 + t * t, c = (1 - t * t) / d, s = 2 * t / d;
    double ax = c * nix - s * niy, ay = s * nix + c * niy, bx = c * njx - s * njy, by = s * njx + c * njy;
    double r1 = ax * Px + ay * Py - ci, r2 = bx * Qx + by * Qy - cj, det = ax * by - ay * bx;
    benchmark::DoNotOptimize((r1 * by - r2 * ay) / det);
    benchmark::DoNotOptimize((ax * r2 - bx * r1) / det);
    benchmark::DoNotOptimize(t += 1e-9);
  }
}
BENCHMARK(BM_pose_at_double)->Name("pose_at/double_foil");

// Force closure per call on the square's four-finger grip (ORACLE.md): the
// frictionless test (4 wrenches) beside the frictional one (mu = 1/2 on every
// contact: 8 cone-edge wrenches), and the critical coefficient of the square's
// offset two-finger grip (mu* = 1/2) and of a triangle's three-finger grip.
template <class FT>
std::vector<PointContact<FT>> square_grip() {
  auto c = [](int x2, int y2, int dx, int dy) {
    return PointContact<FT>{Point2<FT>(FT(x2) / FT(2), FT(y2) / FT(2)), Vec2<FT>{FT(dx), FT(dy)}};
  };
  return {c(0, 1, 2, 0), c(4, 3, -2, 0), c(1, 0, 0, 2), c(3, 4, 0, -2)};
}

template <class FT>
void BM_force_closure_frictionless(benchmark::State& state) {
  auto c = square_grip<FT>();
  for (auto _ : state) benchmark::DoNotOptimize(is_force_closure(c));
}
BENCHMARK(BM_force_closure_frictionless<Rational>)->Name("force_closure/frictionless/mpq_rational");

template <class FT>
void BM_force_closure_frictional(benchmark::State& state) {
  auto c = square_grip<FT>();
  std::vector<FT> mu(c.size(), FT(1) / FT(2));
  for (auto _ : state) benchmark::DoNotOptimize(is_force_closure(c, mu));
}
BENCHMARK(BM_force_closure_frictional<Rational>)->Name("force_closure/frictional_mu_1_2/mpq_rational");

template <class FT>
void BM_critical_friction_pair(benchmark::State& state) {
  auto c = square_grip<FT>();
  c.resize(2);
  for (auto _ : state) benchmark::DoNotOptimize(critical_friction(c));
}
BENCHMARK(BM_critical_friction_pair<Rational>)->Name("critical_friction/square_pair/mpq_rational");

template <class FT>
void BM_critical_friction_triangle(benchmark::State& state) {
  std::vector<PointContact<FT>> c{{Point2<FT>(FT(1), FT(0)), Vec2<FT>{FT(0), FT(4)}},
                                  {Point2<FT>(FT(3), FT(1)), Vec2<FT>{FT(-3), FT(-3)}},
                                  {Point2<FT>(FT(1) / FT(3), FT(1)), Vec2<FT>{FT(3), FT(-1)}}};
  for (auto _ : state) benchmark::DoNotOptimize(critical_friction(c));
}
BENCHMARK(BM_critical_friction_triangle<Rational>)->Name("critical_friction/triangle_three/mpq_rational");

void BM_oracle_track(benchmark::State& state) {
  const std::string line =
      R"({"op":"track","polygon":[[0,0],[4,0],[1,3]],"i":2,"j":0,"k":1,"P":["1/3",1],"Q":[1,0],"t":"1/5"})";
  for (auto _ : state) benchmark::DoNotOptimize(io::answer_line(line));
}
BENCHMARK(BM_oracle_track)->Name("oracle/track_query");

void BM_polygon_validation(benchmark::State& state) {
  std::vector<Point2<Rational>> v;
  const int pts[][2] = {{4, 0}, {3, 3}, {0, 4}, {-3, 3}, {-4, 0}, {-3, -3}, {0, -4}, {3, -3}};
  for (auto& p : pts) v.emplace_back(Rational(p[0]), Rational(p[1]));
  for (auto _ : state) benchmark::DoNotOptimize(ConvexPolygon<Rational>(v));
}
BENCHMARK(BM_polygon_validation)->Name("polygon_validation/octagon");

void BM_claim_case(benchmark::State& state) {
  const auto& claims = claims::all_claims();
  const claims::Claim& c = claims[static_cast<std::size_t>(state.range(0))];
  state.SetLabel(c.label());
  std::uint64_t seed = 0;
  for (auto _ : state) {
    claims::PrngSource src(seed++);
    benchmark::DoNotOptimize(claims::run_case(c, src));
  }
}
BENCHMARK(BM_claim_case)->DenseRange(0, static_cast<int>(claims::all_claims().size()) - 1);

}  // namespace
