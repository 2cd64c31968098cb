// side_by_side - each op of the oracle's hot path on every number type, in
// one Google Benchmark run (bench/README.md, "Speed"): motion (Lemma 1: polygon and
// grip validation, the pose at t, G, X, sP, sQ), track (motion plus Lemma 2's
// tracking state) and orientation (ordinary and degenerate inputs) on
// mpq_rational, cpp_rational, SmallRational (the oracle's default), CGAL's
// Epeck (orientation only: the core templates on Epeck::FT meet an ambiguous
// square(), CGAL's and ours, by argument-dependent lookup) and plain double (the core templates instantiated on double: the
// foil, never used for an answer); then the oracle end to end, one JSON line
// in, one JSON line out, per backend.
#include <CGAL/boost_mp.h>  // number-type traits for Boost.Multiprecision (NOTES.md)
#include <CGAL/Exact_predicates_exact_constructions_kernel.h>

#include "dexrot/grip.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/small_rational.hpp"
#include "dexrot/tracking.hpp"

#include <benchmark/benchmark.h>

#include <cstdint>
#include <random>
#include <string>
#include <vector>

using namespace dexrot;

namespace {

using Epeck = CGAL::Epeck;
using EFT = Epeck::FT;

/// n / d in the type (double: the nearest double).
template <class FT>
FT frac(std::int64_t n, std::int64_t d) {
  return FT(n) / FT(d);
}

// ---- motion and track on the triangle of the oracle's benchmark queries ----

/// The 64 rotations t = a/b (a in -9..9, b in 1..20) cycled through.
template <class FT>
std::vector<FT> rotations() {
  std::mt19937_64 rng(1);
  std::vector<FT> t;
  for (int k = 0; k < 64; ++k) t.push_back(frac<FT>(static_cast<int>(rng() % 19) - 9, 1 + static_cast<int>(rng() % 20)));
  return t;
}

/// What motion computes per query: the validated polygon and grip (the
/// fingers P = (1/2, 3/2) on edge 2 and Q = (1, 0) on edge 0, exact in double
/// too), the pose at t and the out fields u, R, G, X, sP, sQ.
template <class FT>
Grip<FT> make_grip() {
  ConvexPolygon<FT> tri({{FT(0), FT(0)}, {FT(4), FT(0)}, {FT(1), FT(3)}});
  return Grip<FT>(tri, 2, 0, Point2<FT>(frac<FT>(1, 2), frac<FT>(3, 2)), Point2<FT>(FT(1), FT(0)));
}

/// motion's out fields at the pose (G, X, sP, sQ), kept from the optimizer.
template <class FT>
void motion_fields(const Grip<FT>& grip, const Pose<FT>& pose) {
  benchmark::DoNotOptimize(grip.grip_centre(pose));
  benchmark::DoNotOptimize(grip.corner(pose));
  benchmark::DoNotOptimize(grip.s_P(pose));
  benchmark::DoNotOptimize(grip.s_Q(pose));
}

/// motion's work per query; track's adds the tracking edge check and the tracking state.
template <class FT, bool track>
void grip_op(benchmark::State& state) {
  auto t = rotations<FT>();
  std::size_t k = 0;
  for (auto _ : state) {
    Grip<FT> grip = make_grip<FT>();
    if constexpr (track) check_tracking_edge(grip, 1);
    Pose<FT> pose = grip.pose_at(t[k++ % t.size()]);
    motion_fields(grip, pose);
    if constexpr (track) benchmark::DoNotOptimize(tracking_state(grip, 1, pose));
  }
}

template <class FT>
void BM_motion(benchmark::State& state) {
  grip_op<FT, false>(state);
}

template <class FT>
void BM_track(benchmark::State& state) {
  grip_op<FT, true>(state);
}

// ---- orientation ----

/// 256 triples of points with numerators and denominators below 2^20
/// (NOTES.md's "ordinary" inputs), or below 2^bits for the "wide" ones (32:
/// homogeneous entries near 2^62, SmallRational's stage 2 or its filter; 40:
/// its interval filter, interval_filter.hpp); degenerate: c = 2b - a,
/// exactly collinear.
struct Triple {
  std::int64_t n[6], d[6];
};
std::vector<Triple> triples(bool degenerate, int bits = 20) {
  std::mt19937_64 rng(degenerate ? 3 : 2);
  const std::uint64_t range = std::uint64_t(1) << bits;
  auto num = [&] { return static_cast<std::int64_t>(rng() % range) - static_cast<std::int64_t>(range / 2); };
  auto den = [&] { return 1 + static_cast<std::int64_t>(rng() % range); };
  std::vector<Triple> out;
  while (out.size() < 256) {
    Triple t;
    for (int i = 0; i < 6; ++i) t.n[i] = num(), t.d[i] = den();
    if (degenerate) {  // c = 2b - a (s = 2): exact in every exact type
      Rational c[2];
      for (int i = 0; i < 2; ++i) c[i] = 2 * (Rational(t.n[2 + i]) / t.d[2 + i]) - Rational(t.n[i]) / t.d[i];
      bool fits = true;
      for (int i = 0; i < 2; ++i) {
        fits = fits && abs(numerator(c[i])) < (std::int64_t(1) << 62) && denominator(c[i]) < (std::int64_t(1) << 62);
        if (fits) t.n[4 + i] = numerator(c[i]).convert_to<std::int64_t>(), t.d[4 + i] = denominator(c[i]).convert_to<std::int64_t>();
      }
      if (!fits) continue;
    }
    out.push_back(t);
  }
  return out;
}

template <class FT>
std::vector<std::array<Point2<FT>, 3>> core_points(bool degenerate, int bits = 20) {
  std::vector<std::array<Point2<FT>, 3>> out;
  for (const Triple& t : triples(degenerate, bits)) {
    std::array<Point2<FT>, 3> p;
    for (int i = 0; i < 3; ++i) p[i] = {frac<FT>(t.n[2 * i], t.d[2 * i]), frac<FT>(t.n[2 * i + 1], t.d[2 * i + 1])};
    out.push_back(p);
  }
  return out;
}

template <class FT>
void BM_orientation(benchmark::State& state) {
  auto pts = core_points<FT>(state.range(0) == 1, state.range(0) > 1 ? static_cast<int>(state.range(0)) : 20);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = pts[k++ % pts.size()];
    benchmark::DoNotOptimize(orientation(p[0], p[1], p[2]));
  }
}

void BM_orientation_epeck(benchmark::State& state) {
  std::vector<std::array<Epeck::Point_2, 3>> pts;
  for (const Triple& t : triples(state.range(0) == 1, state.range(0) > 1 ? static_cast<int>(state.range(0)) : 20)) {
    std::array<Epeck::Point_2, 3> p;
    for (int i = 0; i < 3; ++i)
      p[i] = Epeck::Point_2(frac<EFT>(t.n[2 * i], t.d[2 * i]), frac<EFT>(t.n[2 * i + 1], t.d[2 * i + 1]));
    pts.push_back(p);
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& p = pts[k++ % pts.size()];
    benchmark::DoNotOptimize(CGAL::orientation(p[0], p[1], p[2]));
  }
}

// ---- the oracle end to end: a JSON line in, a JSON line out ----

std::vector<std::string> query_lines(const char* op, const char* backend) {
  std::mt19937_64 rng(4);
  std::vector<std::string> lines;
  for (int k = 0; k < 64; ++k) {
    std::string t = std::to_string(static_cast<int>(rng() % 19) - 9) + "/" + std::to_string(1 + rng() % 20);
    lines.push_back(std::string("{\"op\":\"") + op + "\",\"id\":" + std::to_string(k) +
                    ",\"polygon\":[[0,0],[4,0],[1,3]],\"i\":2,\"j\":0,\"P\":[\"1/3\",1],\"Q\":[1,0],\"t\":\"" + t +
                    "\"" + (std::string(op) == "track" ? ",\"k\":1" : "") +
                    (*backend ? std::string(",\"backend\":\"") + backend + "\"" : "") + "}");
  }
  return lines;
}

void BM_oracle(benchmark::State& state, const char* op, const char* backend) {
  auto lines = query_lines(op, backend);
  std::size_t k = 0;
  for (auto _ : state) benchmark::DoNotOptimize(io::answer_line(lines[k++ % lines.size()]));
}

}  // namespace

BENCHMARK(BM_motion<double>)->Name("motion/double");
BENCHMARK(BM_motion<SmallRational>)->Name("motion/fast");
BENCHMARK(BM_motion<Rational>)->Name("motion/mpq");
BENCHMARK(BM_motion<CppRational>)->Name("motion/cpp");

BENCHMARK(BM_track<double>)->Name("track/double");
BENCHMARK(BM_track<SmallRational>)->Name("track/fast");
BENCHMARK(BM_track<Rational>)->Name("track/mpq");
BENCHMARK(BM_track<CppRational>)->Name("track/cpp");

BENCHMARK(BM_orientation<double>)->Name("orientation/double")->ArgName("degenerate")->Arg(0)->Arg(1);
BENCHMARK(BM_orientation<SmallRational>)->Name("orientation/fast")->ArgName("degenerate")->Arg(0)->Arg(1);
BENCHMARK(BM_orientation<Rational>)->Name("orientation/mpq")->ArgName("degenerate")->Arg(0)->Arg(1);
BENCHMARK(BM_orientation<CppRational>)->Name("orientation/cpp")->ArgName("degenerate")->Arg(0)->Arg(1);
BENCHMARK(BM_orientation_epeck)->Name("orientation/epeck")->ArgName("degenerate")->Arg(0)->Arg(1);
// Args 32, 40: ordinary (not degenerate) inputs with parts below 2^32, 2^40.
BENCHMARK(BM_orientation<SmallRational>)->Name("orientation_wide/fast")->ArgName("bits")->Arg(32)->Arg(40);
BENCHMARK(BM_orientation_epeck)->Name("orientation_wide/epeck")->ArgName("bits")->Arg(32)->Arg(40);

BENCHMARK_CAPTURE(BM_oracle, motion_fast, "motion", "")->Name("oracle/motion/fast");
BENCHMARK_CAPTURE(BM_oracle, motion_mpq, "motion", "mpq")->Name("oracle/motion/mpq");
BENCHMARK_CAPTURE(BM_oracle, motion_cpp, "motion", "cpp")->Name("oracle/motion/cpp");
BENCHMARK_CAPTURE(BM_oracle, track_fast, "track", "")->Name("oracle/track/fast");
BENCHMARK_CAPTURE(BM_oracle, track_mpq, "track", "mpq")->Name("oracle/track/mpq");
BENCHMARK_CAPTURE(BM_oracle, track_cpp, "track", "cpp")->Name("oracle/track/cpp");
