// backend_diff - differential: the oracle on GMP's mpq_rational against the
// same code on Boost's cpp_rational and on SmallRational ("backend": "mpq" /
// "cpp" / "fast", the default). They must agree exactly, field for field and
// digit for digit, errors included.
//
// The bytes pick any claim's generator (every op of SPEC 4 is covered) and
// decode its query (FdpSource); then they may move the whole instance by a
// similarity x -> s R x + v with big rationals (s > 0, R a rational rotation:
// convexity, orientation, contacts on edges and senses are kept) and replace
// the rotation t by a big rational, so the backends meet numbers far beyond
// what the generators draw. Findings (abort): answers differ; an answer is
// ill-typed or an internal error (harness.cpp: answer_problem).
#include "fdp_source.hpp"
#include "harness.hpp"

#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/claims/generators.hpp"

namespace {

using dexrot::fuzz::json;
using Q = dexrot::Rational;

constexpr std::string_view kHarness = "backend_diff";

struct Similarity {
  Q s;
  dexrot::Rotation<Q> R;
  dexrot::Vec2<Q> v;
  json point(const json& p) const {
    auto x = dexrot::io::point_from_json<Q>(p, "point");
    return dexrot::io::to_json(dexrot::Vec2<Q>(s * R.apply(x) + v));
  }
  json direction(const json& d) const {
    auto x = dexrot::io::point_from_json<Q>(d, "push");
    return dexrot::io::to_json(dexrot::Vec2<Q>(s * R.apply(x)));
  }
};

Q big(dexrot::fuzz::FdpSource& src, int bits) { return dexrot::parse_rational<Q>(src.rational(bits)); }

void move(json& q, const Similarity& m) {
  if (q.contains("polygon"))
    for (auto& p : q["polygon"]) p = m.point(p);
  for (const char* f : {"P", "Q"})
    if (q.contains(f)) q[f] = m.point(q[f]);
  if (q.contains("contacts"))
    for (auto& c : q["contacts"]) {
      if (c.contains("point")) c["point"] = m.point(c["point"]);
      if (c.contains("push")) c["push"] = m.direction(c["push"]);
    }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  FuzzedDataProvider fdp(data, size);
  dexrot::fuzz::FdpSource src(fdp);
  const auto& claims = dexrot::claims::all_claims();
  const auto& claim = claims[src.pick(claims.size())];
  json q;
  try {
    q = claim.generate(src);
    if (src.coin()) {  // a big similarity
      int bits = 1 + static_cast<int>(src.draw(61));
      Q s = big(src, bits);
      if (s < 0) s = -s;
      if (s == 0) s = 1;
      Similarity m{s, dexrot::rotation_from_half_tangent(big(src, bits)), {big(src, bits), big(src, bits)}};
      move(q, m);
    }
    if (q.contains("t") && src.coin()) q["t"] = src.rational(1 + static_cast<int>(src.draw(61)));
  } catch (const std::exception& e) {
    dexrot::fuzz::fail(kHarness, claim.label() + ": decoding threw: " + e.what(), q, &src.drawn());
  }
  json qm = q, qc = q, qf = q;
  qm["backend"] = "mpq";
  qc["backend"] = "cpp";
  qf["backend"] = "fast";
  json a = dexrot::io::answer(qm), b = dexrot::io::answer(qc), f = dexrot::io::answer(qf);
  std::string problem = dexrot::fuzz::answer_problem(a);
  if (!problem.empty()) dexrot::fuzz::fail(kHarness, "mpq answer: " + problem, qm, &src.drawn());
  if (a != b)
    dexrot::fuzz::fail(kHarness, "the backends disagree\nmpq: " + a.dump() + "\ncpp: " + b.dump(), qm, &src.drawn());
  if (a != f)
    dexrot::fuzz::fail(kHarness, "the backends disagree\nmpq: " + a.dump() + "\nfast: " + f.dump(), qm, &src.drawn());
  return 0;
}
