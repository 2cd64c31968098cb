// orientation_cases.hpp - the orientation test inputs, shared by the exact
// filter's tests (core/tests/small_rational_test.cpp: the filtered sign is
// mpq's) and the floating-point foil (fuzz/float_orientation_test.cpp: the
// same triples defeat plain double, so those tests are not vacuous).
//
// Exact rationals only, no floating point (tools/check_layers.sh): random
// values around the fast path's 64-bit boundaries, and three families of
// degenerate or near-degenerate triples. Each family draws one triple from an
// rng and the round number, with its orientation sign known by construction;
// a family's run is its seed and kRounds rounds.
#pragma once

#include "dexrot/field.hpp"
#include "dexrot/vec2.hpp"

#include <cstdint>
#include <functional>
#include <limits>
#include <random>
#include <string>
#include <vector>

namespace dexrot::cases {

constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();

inline Rational mpq_of(std::int64_t n, std::int64_t d) { return Rational(n) / Rational(d); }

/// Values near every boundary the fast path has: 0, +-1, 2^31, 2^32, 2^53,
/// 2^62, INT64_MAX, INT64_MIN, random 64-bit, and values beyond 64 bits.
inline std::int64_t pick_int(std::mt19937_64& rng) {
  static const std::vector<std::int64_t> edges = {0, 1, -1, 2, 3, (1LL << 31) - 1, 1LL << 31, 1LL << 32,
                                                  (1LL << 32) + 1, 1LL << 53, (1LL << 53) + 1, 1LL << 62,
                                                  kMax, kMax - 1, kMin, kMin + 1, -kMax, 3037000499LL,
                                                  3037000500LL, 6700417, 641};
  switch (rng() % 4) {
    case 0: return edges[rng() % edges.size()];
    case 1: return static_cast<std::int64_t>(rng() % 41) - 20;
    case 2: return static_cast<std::int64_t>(rng()) >> (rng() % 64);
    default: return static_cast<std::int64_t>(rng());
  }
}

inline Rational pick_rational(std::mt19937_64& rng) {
  std::int64_t n = pick_int(rng), d = pick_int(rng);
  if (d == 0) d = 1;
  Rational q = Rational(n) / Rational(d);
  if (rng() % 8 == 0) q *= Rational(pick_int(rng) | 1) * Rational(kMax);  // beyond 64 bits
  if (rng() % 8 == 0) q /= Rational(kMax - 2);
  return q;
}

/// A triple and orientation(a, b, c), known by construction.
struct OrientationCase {
  Point2<Rational> a, b, c;
  Orientation sign = Orientation::collinear;
};

// The draws below are sequenced statements (function arguments have no
// evaluation order), so every compiler draws the same triples.

/// a + s (b - a) for a rational s: exactly collinear (sign 0), coordinates
/// from 2^-60 to 2^62 (integers, fractions near 2^53, big values).
inline OrientationCase collinear_case(std::mt19937_64& rng, int round) {
  Rational scale = round % 3 == 0 ? Rational(1) / Rational(1LL << 60) : round % 3 == 1 ? Rational(1LL << 40) : Rational(1);
  Rational ax = Rational(pick_int(rng) >> 2) * scale, ay = Rational(pick_int(rng) >> 2) * scale;
  auto step = [&](std::int64_t den_bound) {  // (pick_int >> k) / d, d in 1..den_bound
    std::int64_t d = static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(den_bound)) + 1;
    std::int64_t n = pick_int(rng);
    return mpq_of(n >> (rng() % 40), d);
  };
  Rational dx = step(97), dy = step(89);
  std::int64_t s_den = static_cast<std::int64_t>(rng() % 13) + 1;
  Rational s = mpq_of(static_cast<std::int64_t>(rng() % 2001) - 1000, s_den);
  return {{ax, ay}, {ax + dx, ay + dy}, {ax + s * dx, ay + s * dy}, Orientation::collinear};
}

/// a = 0, b around (2^52, 2^52) and c = s b moved off the line by eps =
/// +-1 / (2^k m) (k < 62, m <= 1000) in x (odd rounds, sign -sign(eps)) or y
/// (even rounds, sign +sign(eps)): tiny signed offsets on coordinates around
/// 2^52, where the double determinant rounds to 0 or flips.
inline OrientationCase near_degenerate_case(std::mt19937_64& rng, int round) {
  std::int64_t base = (std::int64_t(1) << 52) + static_cast<std::int64_t>(rng() % 1000);
  Rational bx(base), by(base + 1 + static_cast<std::int64_t>(rng() % 7));
  Rational s = mpq_of(static_cast<std::int64_t>(rng() % 5) + 2, 1);
  Rational m(1 + rng() % 1000);
  Rational eps = Rational(1) / Rational(std::int64_t(1) << (rng() % 62)) / m;
  int eps_sign = 1;
  if (rng() % 2) eps = -eps, eps_sign = -1;
  bool in_x = round % 2;
  return {{Rational(0), Rational(0)},
          {bx, by},
          {s * bx + (in_x ? eps : Rational(0)), s * by + (in_x ? Rational(0) : eps)},
          sign_from_int(in_x ? -eps_sign : eps_sign)};
}

/// Points (x0 + t kx) / Dx, (y0 + t ky) / Dy for t = 0, 1, s: exactly
/// collinear (affine in t), with numerators up to +-top (reached exactly),
/// denominators up to top and tiny steps k, so the homogeneous entries are
/// near top^2 and double's differences cancel; every even round moves c by
/// one unit of its last place (off = +-1 / Dy), which double cannot see: the
/// sign is then sign(kx) sign(off) (b - a = (kx / Dx, ky / Dy), Dx > 0).
inline OrientationCase near_the_top_case(std::int64_t top, std::mt19937_64& rng, int round) {
  const std::int64_t dens[] = {1, 3, top, top - 1, top / 2 + 1, (top >> 10) + 1};
  auto den = [&] { return rng() % 2 ? dens[rng() % 6] : top - static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(top / 2)); };
  std::int64_t dx = den(), dy = den();
  std::int64_t kx = static_cast<std::int64_t>(rng() % 2001) - 1000, ky = static_cast<std::int64_t>(rng() % 2001) - 1000;
  std::int64_t s = static_cast<std::int64_t>(rng() % 9) + 2;  // t = 0, 1, s: the extreme numerator at t = 0 or s
  auto start = [&](std::int64_t k) {  // x0 with x0, x0 + k, x0 + s k all within +-top, often at the edge
    std::int64_t span = s * (k < 0 ? -k : k);
    switch (rng() % 3) {
      case 0: return k <= 0 ? top : -top;                   // x0 = +-top
      case 1: return k <= 0 ? -top + span : top - span;     // x0 + s k = +-top
      default: return static_cast<std::int64_t>(rng() % static_cast<std::uint64_t>(top)) - top / 2;
    }
  };
  std::int64_t x0 = start(kx), y0 = start(ky);
  int off_sign = round % 2 ? 0 : rng() % 2 ? 1 : -1;
  return {{mpq_of(x0, dx), mpq_of(y0, dy)},
          {mpq_of(x0 + kx, dx), mpq_of(y0 + ky, dy)},
          {mpq_of(x0 + s * kx, dx), mpq_of(y0 + s * ky, dy) + mpq_of(off_sign, dy)},
          sign_from_int(kx) * sign_from_int(off_sign)};
}

/// One family's run: kRounds draws from an rng seeded with `seed`.
struct OrientationFamily {
  std::string name;
  std::uint64_t seed;
  std::function<OrientationCase(std::mt19937_64&, int round)> draw;
  static constexpr int kRounds = 20000;

  std::vector<OrientationCase> triples() const {
    std::mt19937_64 rng(seed);
    std::vector<OrientationCase> out;
    out.reserve(kRounds);
    for (int round = 0; round < kRounds; ++round) out.push_back(draw(rng, round));
    return out;
  }
};

inline OrientationFamily collinear_family() { return {"collinear", 7, collinear_case}; }
inline OrientationFamily near_degenerate_family() { return {"near_degenerate", 11, near_degenerate_case}; }
/// Entries near 2^126 (top = INT64_MAX: the 512-bit stage); parts up to 2^31,
/// entries up to 2^62 (the limit of the two-word stage) and just beyond it.
inline OrientationFamily near_the_top_family(std::int64_t top, std::uint64_t seed) {
  return {"near_the_top(" + std::to_string(top) + ")", seed,
          [top](std::mt19937_64& rng, int round) { return near_the_top_case(top, rng, round); }};
}
inline OrientationFamily near_the_int64_top() { return near_the_top_family(kMax, 17); }
inline OrientationFamily near_the_2_31_top() { return near_the_top_family(std::int64_t(1) << 31, 23); }
inline OrientationFamily beyond_the_2_31_top() { return near_the_top_family((std::int64_t(1) << 31) + 1, 29); }

/// Every family above: the exact filter must get each sign right, and plain
/// double gets more than a tenth of each family's signs wrong.
inline std::vector<OrientationFamily> degenerate_families() {
  return {collinear_family(), near_degenerate_family(), near_the_int64_top(), near_the_2_31_top(),
          beyond_the_2_31_top()};
}

}  // namespace dexrot::cases
