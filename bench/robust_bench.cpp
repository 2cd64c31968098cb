// robust_bench - the cost of the exact robust-rotation decision (SPEC 2d):
// StepGraph construction (all candidate blocking regions and Lemma 5 step
// maps) plus survive() (the survival sets to their fixpoint or emptiness,
// and the cycle-certificate search), against the number n of vertices, on
// two families of rational polygons:
//
//  tangential  polygons circumscribing the unit circle: edge e_k lies on the
//              line n_k . x = |n_k| with n_k = (1 - t_k^2, 2 t_k), |n_k| =
//              1 + t_k^2. Edge lengths are tan(half gap) sums, and tan of the
//              half gap between the normals of t, t' is (t' - t)/(1 + t t'):
//              every edge length is rational, the RootBasis has one class
//              (the mpq fast path of the sign test never brackets).
//  circle      the points (R (1 - t^2)/(1 + t^2), R 2t/(1 + t^2)) of the
//              same t_k on the circle of radius R, rounded to integers:
//              general rational polygons whose edge lengths are square
//              roots in up to n square classes.
//
// For n >= 5 both families are decided at round 1 or 2 (almost no valid
// step: at obtuse corners the feet of the finger positions fall off the
// neighbouring edges), so they measure mostly the graph construction. Two
// more families keep a robust answer for every n and exercise the fixpoint
// iteration and the certificate search:
//
//  rounded_triangle  an acute triangle T plus (Minkowski sum) 1/2 K, K the
//              tangential (n - 3)-gon above (n = 4: a segment parallel to an
//              edge of T, n = 5: a segment in another direction): T with its
//              corners rounded. With T = (0,0),(14,0),(5,12) (sides 14, 15,
//              13) and the segment (3,4) every edge length is rational; with
//              T = (0,0),(16,0),(4,12) (sides 16, 12 sqrt2, 4 sqrt10) they lie
//              in three square classes.
//
// The t_k: x_k = (2k + 1 - n)/n uniform in (-1, 1) and t_k = 5/4 x_k/(1 - x_k^2),
// a rational stand-in for tan(pi x_k / 2) with the same pole, so the normal
// angles 2 arctan t_k spread around the circle (every gap, the wrap-around
// included, below pi; checked exactly). No floating point anywhere: the
// inputs are exact and so is every step.
#include "dexrot/long_chain.hpp"

#include <benchmark/benchmark.h>

#include <algorithm>
#include <array>
#include <stdexcept>
#include <string>
#include <vector>

using namespace dexrot;

namespace {

using FT = Rational;

std::vector<FT> parameters(int n) {
  std::vector<FT> t;
  for (int k = 0; k < n; ++k) {
    FT x(2 * k + 1 - n, n);
    t.push_back(FT(5, 4) * x / (FT(1) - x * x));
  }
  return t;
}

Vec2<FT> normal_of(const FT& t) { return {FT(1) - t * t, FT(2) * t}; }

/// Every consecutive normal gap (with the wrap-around) strictly between 0 and pi.
void check_gaps(const std::vector<FT>& t) {
  for (std::size_t k = 0; k < t.size(); ++k)
    if (sign_of(cross(normal_of(t[k]), normal_of(t[(k + 1) % t.size()]))) != Sign::positive)
      throw std::logic_error("robust_bench: a normal gap is not below pi");
}

ConvexPolygon<FT> tangential_polygon(int n) {
  const std::vector<FT> t = parameters(n);
  check_gaps(t);
  std::vector<Point2<FT>> v;
  for (int k = 0; k < n; ++k) {  // v_k = line k-1 meets line k
    const FT &ta = t[(k + n - 1) % n], &tb = t[k];
    Vec2<FT> a = normal_of(ta), b = normal_of(tb);
    FT ca = FT(1) + ta * ta, cb = FT(1) + tb * tb, det = cross(a, b);
    v.emplace_back((ca * b.y - cb * a.y) / det, (a.x * cb - b.x * ca) / det);
  }
  return ConvexPolygon<FT>(v);
}

/// The nearest integer (halves up), exactly.
FT round_to_integer(const FT& x) {
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  auto num = numerator(x) * 2 + denominator(x), den = denominator(x) * 2;  // floor((2 num + den) / (2 den))
  auto q = decltype(num)(num / den);
  if (q * den > num) q -= 1;  // truncation went up (negative num)
  return FT(q);
}

ConvexPolygon<FT> circle_polygon(int n, int* radius) {
  const std::vector<FT> t = parameters(n);
  check_gaps(t);
  for (int R = 4 * n;; R *= 2) {  // the first radius at which the rounded points stay strictly convex
    std::vector<Point2<FT>> v;
    for (const FT& tk : t) {
      FT d = FT(1) + tk * tk;
      v.emplace_back(round_to_integer(FT(R) * (FT(1) - tk * tk) / d), round_to_integer(FT(R) * FT(2) * tk / d));
    }
    try {
      ConvexPolygon<FT> p(v);
      *radius = R;
      return p;
    } catch (const PreconditionError&) {
      if (R > (1 << 20)) throw;
    }
  }
}

/// The edges of the tangential m-gon (m >= 3) as vectors, counterclockwise.
std::vector<Vec2<FT>> tangential_edges(int m) {
  ConvexPolygon<FT> K = tangential_polygon(m);
  std::vector<Vec2<FT>> e;
  for (int k = 0; k < m; ++k) e.push_back(K.direction(static_cast<std::size_t>(k)));
  return e;
}

/// T + 1/2 K with n vertices: the edge vectors of both sorted by direction,
/// parallel ones of one direction merged.
ConvexPolygon<FT> rounded_triangle(int n, const std::array<Point2<FT>, 3>& T, const Vec2<FT>& segment) {
  const FT eps(1, 2);
  std::vector<Vec2<FT>> e;
  for (std::size_t k = 0; k < 3; ++k) e.push_back(T[(k + 1) % 3] - T[k]);
  const int m = n - 3;
  if (m == 1) {
    Vec2<FT> s = (eps / FT(4)) * e[0];  // parallel to e_0: lengthens it, adds one edge
    e.push_back(s);
    e.push_back(-s);
  } else if (m == 2) {
    e.push_back(eps * segment);
    e.push_back(-(eps * segment));
  } else if (m >= 3) {
    for (const auto& d : tangential_edges(m)) e.push_back(eps * d);
  }
  std::stable_sort(e.begin(), e.end(),
                   [](const Vec2<FT>& a, const Vec2<FT>& b) { return compare_arg(a, b) == Comparison::smaller; });
  std::vector<Vec2<FT>> f;
  auto same_direction = [](const Vec2<FT>& a, const Vec2<FT>& b) {
    return sign_of(cross(a, b)) == Sign::zero && sign_of(dot(a, b)) == Sign::positive;
  };
  for (const auto& d : e) {
    if (!f.empty() && same_direction(f.back(), d))
      f.back() = f.back() + d;
    else
      f.push_back(d);
  }
  if (f.size() > 1 && same_direction(f.back(), f.front())) {
    f.front() = f.front() + f.back();
    f.pop_back();
  }
  std::vector<Point2<FT>> v;
  Point2<FT> p = T[0];
  for (const auto& d : f) {
    v.push_back(p);
    p = p + d;
  }
  ConvexPolygon<FT> poly(v);
  if (poly.size() != static_cast<std::size_t>(n)) throw std::logic_error("robust_bench: rounded triangle lost a vertex");
  return poly;
}

ConvexPolygon<FT> rounded_rational(int n) {
  return rounded_triangle(n, {Point2<FT>(FT(0), FT(0)), Point2<FT>(FT(14), FT(0)), Point2<FT>(FT(5), FT(12))},
                          Vec2<FT>(FT(3), FT(4)));
}
ConvexPolygon<FT> rounded_irrational(int n) {
  return rounded_triangle(n, {Point2<FT>(FT(0), FT(0)), Point2<FT>(FT(16), FT(0)), Point2<FT>(FT(4), FT(12))},
                          Vec2<FT>(FT(1), FT(2)));
}

enum class Family { tangential, circle, rounded_rational, rounded_irrational };

ConvexPolygon<FT> make_polygon(Family family, int n, int* radius) {
  switch (family) {
    case Family::tangential: return tangential_polygon(n);
    case Family::circle: return circle_polygon(n, radius);
    case Family::rounded_rational: return rounded_rational(n);
    case Family::rounded_irrational: return rounded_irrational(n);
  }
  throw std::logic_error("robust_bench: unknown family");
}

void decide(benchmark::State& state, Family family) {
  const int n = static_cast<int>(state.range(0));
  int radius = 0;
  const ConvexPolygon<FT> poly = make_polygon(family, n, &radius);
  std::size_t nodes = 0, links = 0, rounds = 0, classes = 0;
  RobustVerdict verdict = RobustVerdict::undecided;
  bool certificate = false;
  for (auto _ : state) {
    StepGraph<FT> g(poly);
    SurvivalResult<FT> res = survive(g);
    benchmark::DoNotOptimize(res.verdict);
    nodes = g.nodes().size();
    links = g.links().size();
    rounds = res.rounds;
    classes = g.basis().size();
    verdict = res.verdict;
    certificate = res.cycle && res.cycle->positive_length;
  }
  if ((family == Family::tangential || family == Family::rounded_rational) && classes != 1)
    state.SkipWithError("a rational-length family produced an irrational edge length");
  state.counters["nodes"] = static_cast<double>(nodes);
  state.counters["links"] = static_cast<double>(links);
  state.counters["rounds"] = static_cast<double>(rounds);
  state.counters["classes"] = static_cast<double>(classes);  // square classes of the edge lengths (1 = all rational)
  state.counters["robust"] = verdict == RobustVerdict::robust ? 1 : 0;
  state.counters["cycle_cert"] = certificate ? 1 : 0;
  if (radius) state.counters["R"] = radius;
  state.SetLabel(std::string(verdict_name(verdict)));
}

/// survive() alone on a prebuilt StepGraph: the share of the decision that
/// is the survival iteration and the certificate search.
void survive_only(benchmark::State& state, Family family) {
  const int n = static_cast<int>(state.range(0));
  int radius = 0;
  const StepGraph<FT> g(make_polygon(family, n, &radius));
  std::size_t rounds = 0;
  for (auto _ : state) {
    SurvivalResult<FT> res = survive(g);
    benchmark::DoNotOptimize(res.verdict);
    rounds = res.rounds;
  }
  state.counters["nodes"] = static_cast<double>(g.nodes().size());
  state.counters["links"] = static_cast<double>(g.links().size());
  state.counters["rounds"] = static_cast<double>(rounds);
}

void BM_decide_tangential(benchmark::State& state) { decide(state, Family::tangential); }
void BM_decide_circle(benchmark::State& state) { decide(state, Family::circle); }
void BM_decide_rounded_rational(benchmark::State& state) { decide(state, Family::rounded_rational); }
void BM_decide_rounded_irrational(benchmark::State& state) { decide(state, Family::rounded_irrational); }

void BM_survive_tangential(benchmark::State& state) { survive_only(state, Family::tangential); }
void BM_survive_circle(benchmark::State& state) { survive_only(state, Family::circle); }
void BM_survive_rounded_rational(benchmark::State& state) { survive_only(state, Family::rounded_rational); }
void BM_survive_rounded_irrational(benchmark::State& state) { survive_only(state, Family::rounded_irrational); }

void sizes(benchmark::internal::Benchmark* b) {
  for (int n : {3, 4, 5, 6, 8, 10, 12, 16, 20, 24}) b->Arg(n);
  b->Unit(benchmark::kMillisecond);
}

BENCHMARK(BM_decide_tangential)->Name("robust_decision/tangential_rational_lengths")->Apply(sizes);
BENCHMARK(BM_decide_circle)->Name("robust_decision/circle_irrational_lengths")->Apply(sizes);
BENCHMARK(BM_decide_rounded_rational)->Name("robust_decision/rounded_triangle_rational_lengths")->Apply(sizes);
BENCHMARK(BM_decide_rounded_irrational)->Name("robust_decision/rounded_triangle_irrational_lengths")->Apply(sizes);

BENCHMARK(BM_survive_tangential)->Name("survive_only/tangential_rational_lengths")->Apply(sizes);
BENCHMARK(BM_survive_circle)->Name("survive_only/circle_irrational_lengths")->Apply(sizes);
BENCHMARK(BM_survive_rounded_rational)->Name("survive_only/rounded_triangle_rational_lengths")->Apply(sizes);
BENCHMARK(BM_survive_rounded_irrational)->Name("survive_only/rounded_triangle_irrational_lengths")->Apply(sizes);

/// The near-square box (10^k + 1) x 10^k against its digits k: the plain
/// iteration (before: 2 10^k + 1 rounds, only up to k = 3 here) against the
/// rounds accelerated across laps (after: survival_phase.hpp), each with the
/// compact longest chain of 2 10^k steps.
void near_square(benchmark::State& state, bool accelerate) {
  const int k = static_cast<int>(state.range(0));
  FT w(1);
  for (int i = 0; i < k; ++i) w *= 10;
  const StepGraph<FT> g(ConvexPolygon<FT>({{FT(0), FT(0)}, {w + 1, FT(0)}, {w + 1, w}, {FT(0), w}}));
  SurvivalLimits lim;
  lim.accelerate = accelerate;
  lim.max_rounds = 1u << 22;
  std::size_t rounds = 0, computed = 0, steps = 0;
  for (auto _ : state) {
    SurvivalResult<FT> res = survive(g, lim);
    auto lc = compact_longest_chain(g, res);
    benchmark::DoNotOptimize(lc);
    rounds = res.rounds;
    computed = res.explicit_rounds;
    steps = lc ? lc->steps : 0;
  }
  if (FT(steps) != FT(2) * w) state.SkipWithError("the longest chain is not 2 w steps");
  state.counters["rounds"] = static_cast<double>(rounds);
  state.counters["computed"] = static_cast<double>(computed);
}
void BM_near_square_plain(benchmark::State& state) { near_square(state, false); }
void BM_near_square_phases(benchmark::State& state) { near_square(state, true); }

BENCHMARK(BM_near_square_plain)->Name("near_square_box/plain_rounds")->DenseRange(1, 3)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_near_square_phases)->Name("near_square_box/phases")->DenseRange(1, 12, 1)->Unit(benchmark::kMillisecond);

}  // namespace
