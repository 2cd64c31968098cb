// fast_diff - differential: the fast exact field SmallRational
// (core small_rational.hpp) against plain mpq_rational.
//
// The bytes choose rationals around every boundary of the fast path (0, +-1,
// 2^31, 2^32, 2^53, 2^62, INT64_MAX, INT64_MIN, random 64-bit, beyond 64
// bits), then a program of field operations over four registers run on both
// types side by side, the filtered orientation of three register points, and
// a motion or track query on a triangle built from the registers, answered
// with "backend": "fast" and "mpq". Findings (abort): a value, comparison,
// sign or text that differs from mpq; a non-canonical SmallRational (big
// while it fits 64 bits, or not in lowest terms); a different orientation;
// oracle answers that differ (errors included) or an ill-typed fast answer.
#include "fdp_source.hpp"
#include "harness.hpp"

#include "dexrot/io/oracle.hpp"
#include "dexrot/small_rational.hpp"

#include <array>
#include <cstdint>
#include <limits>
#include <numeric>
#include <string>

namespace {

using dexrot::fuzz::json;
using Q = dexrot::Rational;
using F = dexrot::SmallRational;

constexpr std::string_view kHarness = "fast_diff";
constexpr std::int64_t kMax = std::numeric_limits<std::int64_t>::max();
constexpr std::int64_t kMin = std::numeric_limits<std::int64_t>::min();

std::int64_t boundary_int(dexrot::fuzz::FdpSource& src) {
  static constexpr std::array<std::int64_t, 16> edges = {
      0, 1, 2, (1LL << 31) - 1, 1LL << 31, 1LL << 32, (1LL << 32) + 1, 3037000499LL, 3037000500LL, 1LL << 53,
      (1LL << 53) + 1, 1LL << 62, kMax - 1, kMax, 6700417, 641};
  std::int64_t v;
  switch (src.draw(3)) {
    case 0: v = static_cast<std::int64_t>(src.draw(40)); break;
    case 1: v = edges[src.draw(edges.size() - 1)]; break;
    case 2: v = static_cast<std::int64_t>(src.draw(std::numeric_limits<std::uint64_t>::max()) >> src.draw(63)); break;
    default: return src.coin() ? kMin : kMin + static_cast<std::int64_t>(src.draw(3));
  }
  return src.coin() ? -v : v;
}

Q boundary_rational(dexrot::fuzz::FdpSource& src) {
  std::int64_t n = boundary_int(src), d = boundary_int(src);
  Q q = Q(n) / Q(d == 0 ? 1 : d);
  if (src.draw(7) == 0) q *= Q(boundary_int(src)) * Q(kMax);  // beyond 64 bits
  return q;
}

void check_same(const F& f, const Q& q, const std::string& what) {
  if (f.to_mpq() != q)
    dexrot::fuzz::fail(kHarness, what + ": fast " + f.text() + ", mpq " + dexrot::to_text(q));
  if (f.text() != dexrot::to_text(q)) dexrot::fuzz::fail(kHarness, what + ": text " + f.text() + " vs " + dexrot::to_text(q));
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  bool fits = abs(numerator(q)) <= kMax && denominator(q) <= kMax;
  if (f.is_small() != fits) dexrot::fuzz::fail(kHarness, what + ": not canonical (small/big) " + f.text());
  if (f.is_small() && (f.small_den() <= 0 || std::gcd(f.small_num(), f.small_den()) != (f.small_num() == 0 ? f.small_den() : 1)))
    dexrot::fuzz::fail(kHarness, what + ": not in lowest terms");
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  dexrot::fuzz::FdpSource src(fdp);
  std::array<Q, 4> q;
  std::array<F, 4> f;
  for (std::size_t r = 0; r < q.size(); ++r) {
    q[r] = boundary_rational(src);
    f[r] = F(q[r]);
    check_same(f[r], q[r], "conversion");
  }
  // A program over the registers: r[x] = r[y] op r[z].
  static const char* names[] = {"+", "-", "*", "/", "neg"};
  for (std::uint64_t step = 0, steps = src.draw(12); step < steps; ++step) {
    auto x = src.draw(3), y = src.draw(3), z = src.draw(3), op = src.draw(4);
    std::string what = "r" + std::to_string(y) + " " + names[op] + " r" + std::to_string(z) + " with r" +
                       std::to_string(y) + " = " + f[y].text() + ", r" + std::to_string(z) + " = " + f[z].text();
    if ((f[y] < f[z]) != (q[y] < q[z]) || (f[y] == f[z]) != (q[y] == q[z]) || dexrot::sign_of(f[y]) != dexrot::sign_of(q[y]))
      dexrot::fuzz::fail(kHarness, "comparison differs: " + what);
    switch (op) {
      case 0: f[x] = f[y] + f[z], q[x] = q[y] + q[z]; break;
      case 1: f[x] = f[y] - f[z], q[x] = q[y] - q[z]; break;
      case 2: f[x] = f[y] * f[z], q[x] = q[y] * q[z]; break;
      case 3:
        if (q[z] == 0) continue;
        f[x] = f[y] / f[z], q[x] = q[y] / q[z];
        break;
      default: f[x] = -f[y], q[x] = -q[y]; break;
    }
    check_same(f[x], q[x], what);
  }
  // The filtered orientation against the exact mpq one.
  auto fp = [&](std::size_t a, std::size_t b) { return dexrot::Point2<F>{f[a], f[b]}; };
  auto qp = [&](std::size_t a, std::size_t b) { return dexrot::Point2<Q>{q[a], q[b]}; };
  std::array<std::size_t, 6> ix;
  for (auto& i : ix) i = src.draw(3);
  if (dexrot::orientation(fp(ix[0], ix[1]), fp(ix[2], ix[3]), fp(ix[4], ix[5])) !=
      dexrot::orientation(qp(ix[0], ix[1]), qp(ix[2], ix[3]), qp(ix[4], ix[5])))
    dexrot::fuzz::fail(kHarness, "orientation differs on (" + f[ix[0]].text() + ", " + f[ix[1]].text() + "), (" +
                                     f[ix[2]].text() + ", " + f[ix[3]].text() + "), (" + f[ix[4]].text() + ", " +
                                     f[ix[5]].text() + ")");
  // motion / track on the triangle (x0, y0), (x0 + a, y0), (x0 + b, y0 + c),
  // fingers on edges 2 (at lambda) and 0 (at mu): valid when a, c > 0 and
  // lambda, mu in [0, 1]; otherwise both backends must give the same error.
  auto text = [](const Q& v) { return dexrot::to_text(v); };
  Q x0 = q[0], y0 = q[1], a = abs(q[2]) + 1, b = q[3], c = abs(q[0] - q[1]) + 1;
  Q lambda = Q(static_cast<long>(src.draw(8))) / 8, mu = Q(static_cast<long>(src.draw(8))) / 8;
  json query = {{"op", src.coin() ? "track" : "motion"},
                {"polygon", {{text(x0), text(y0)}, {text(x0 + a), text(y0)}, {text(x0 + b), text(y0 + c)}}},
                {"i", 2},
                {"j", 0},
                {"k", 1},
                {"P", {text(x0 + b - lambda * b), text(y0 + c - lambda * c)}},
                {"Q", {text(x0 + mu * a), text(y0)}},
                {"t", text(q[src.draw(3)])}};
  json qf = query, qm = query;
  qf["backend"] = "fast";
  qm["backend"] = "mpq";
  json af = dexrot::io::answer(qf), am = dexrot::io::answer(qm), ad = dexrot::io::answer(query);
  std::string problem = dexrot::fuzz::answer_problem(af);
  if (!problem.empty()) dexrot::fuzz::fail(kHarness, "fast answer: " + problem, qf, &src.drawn());
  if (af != am || ad != af)
    dexrot::fuzz::fail(kHarness, "the oracle differs\nfast: " + af.dump() + "\nmpq: " + am.dump(), qm, &src.drawn());
  return 0;
}
