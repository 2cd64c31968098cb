// backend_diff_test - the same core code on two independent exact backends
// (GMP's mpq through Boost, and Boost's own cpp_rational) and on the fast
// SmallRational (small_rational.hpp) gives identical answers, digit for digit.
#include "props.hpp"

#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/small_rational.hpp"
#include "dexrot/claims/claims.hpp"
#include "dexrot/tracking.hpp"

#include <gtest/gtest.h>

using namespace dexrot;
using namespace dexrot::claims;

namespace {

template <class FT>
json track_answer(const json& q) {
  Grip<FT> g = io::grip_from_query<FT>(q);
  auto pose = g.pose_at(io::rational_field<FT>(q, "t"));
  auto k = static_cast<std::size_t>(io::index_field(q, "k"));
  auto st = tracking_state(g, k, pose);
  return {{"u", io::to_json(pose.u)},  {"G", io::to_json(st.G)},   {"X", io::to_json(st.X)},
          {"sP", io::to_json(g.s_P(pose))}, {"sQ", io::to_json(g.s_Q(pose))}, {"M", io::to_json(st.M)},
          {"sM", io::to_json(st.s_M)}, {"D", io::to_json(st.D)},   {"h2", io::to_json(st.h2)}};
}

TEST(Backends, MpqAndCppRationalAgreeOnTrack) {
  const Claim* lemma2 = find_claim("L2.circle", "lemma2");  // generates track queries
  ASSERT_NE(lemma2, nullptr);
  std::size_t n = dexrot::props::case_count();
  for (std::size_t c = 0; c < n; ++c) {
    PrngSource src(c);
    json q = lemma2->generate(src);
    ASSERT_EQ(track_answer<Rational>(q), track_answer<CppRational>(q)) << q.dump();
  }
}

// The same track queries, and their motion twins, on the fast field and
// through the oracle's default backend ("fast") against "mpq".
TEST(Backends, MpqAndSmallRationalAgreeOnTrackAndMotion) {
  const Claim* lemma2 = find_claim("L2.circle", "lemma2");
  ASSERT_NE(lemma2, nullptr);
  std::size_t n = dexrot::props::case_count();
  for (std::size_t c = 0; c < n; ++c) {
    PrngSource src(c);
    json q = lemma2->generate(src);
    ASSERT_EQ(track_answer<Rational>(q), track_answer<SmallRational>(q)) << q.dump();
    for (const char* op : {"track", "motion"}) {
      json mpq = q, fast = q;
      mpq["op"] = fast["op"] = op;
      mpq["backend"] = "mpq";
      ASSERT_EQ(io::answer(mpq), io::answer(fast)) << fast.dump();
    }
  }
}

// Frictional force_closure and critical_friction (mu*, its polynomial and
// interval, closure at mu*) answer identically on both backends.
TEST(Backends, MpqAndCppRationalAgreeOnFriction) {
  std::size_t n = dexrot::props::case_count();
  std::size_t algebraic = 0;
  for (const char* label : {"F.two_finger", "F.monotone"}) {
    const Claim* claim = find_claim(label, std::string(label) == "F.two_finger" ? "nguyen" : "critical_switch");
    ASSERT_NE(claim, nullptr);
    for (std::size_t c = 0; c < n; ++c) {
      PrngSource src(c);
      json q = claim->generate(src);
      json mpq = io::answer(q);
      q["backend"] = "cpp";
      ASSERT_EQ(mpq, io::answer(q)) << q.dump();
      algebraic += mpq.value("kind", "") == "algebraic";
    }
  }
  EXPECT_GT(algebraic, 0u);
}

}  // namespace
