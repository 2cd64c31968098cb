// Tests of surd.hpp and events.hpp: exact surds, the contact parameters as
// trigonometric-affine forms, and the first event of the tracking motion
// (SPEC 3). Every test runs over both rational backends.
#include "dexrot/events.hpp"
#include "dexrot/surd.hpp"

#include "test_support.hpp"

#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <vector>

namespace {

using namespace dexrot;
using namespace dexrot::test;

template <class FT>
FT pow2_inverse(int e) {
  FT x(1);
  for (int m = 0; m < e; ++m) x /= 2;
  return x;
}

template <class T>
class SurdTest : public ::testing::Test {};
template <class T>
class EventsTest : public ::testing::Test {};
TYPED_TEST_SUITE(SurdTest, Fields, FieldNames);
TYPED_TEST_SUITE(EventsTest, Fields, FieldNames);

// ------------------------------------------------------------------ surds --

TYPED_TEST(SurdTest, NormalisesRationalSquares) {
  using FT = TypeParam;
  Surd<FT> x(q<FT>(1), q<FT>(2), q<FT>(9, 4));  // 1 + 2 * 3/2 = 4
  ASSERT_TRUE(x.is_rational());
  EXPECT_EQ(*x.rational(), q<FT>(4));
  EXPECT_EQ(x.radicand(), q<FT>(0));
  Surd<FT> y(q<FT>(1), q<FT>(1), q<FT>(2));
  EXPECT_FALSE(y.is_rational());
  EXPECT_THROW(Surd<FT>(q<FT>(0), q<FT>(1), q<FT>(-2)), std::domain_error);
}

// Issue 11 item 5: one value, one printed form. sqrt 2 - 1 written with the
// radicand 2 * 53^4 (reach on the right isosceles triangle scaled by 53 gave
// {"a":"-1","b":"1/2809","r":"15780962"}) must come out as -1 + sqrt 2.
TYPED_TEST(SurdTest, CanonicalFormIsAFunctionOfTheValue) {
  using FT = TypeParam;
  Surd<FT> scaled(q<FT>(-1), q<FT>(1, 2809), q<FT>(15780962));
  EXPECT_EQ(scaled.rational_part(), q<FT>(-1));
  EXPECT_EQ(scaled.coefficient(), q<FT>(1));
  EXPECT_EQ(scaled.radicand(), q<FT>(2));
  Surd<FT> eighth(q<FT>(0), q<FT>(-1, 3), q<FT>(8, 9));  // -sqrt(8)/9 = -(2/9) sqrt 2
  EXPECT_EQ(eighth.coefficient(), q<FT>(-2, 9));
  EXPECT_EQ(eighth.radicand(), q<FT>(2));
  // A square of a prime beyond the trial divisors, found by the exact square root of the cofactor.
  using Int = std::decay_t<decltype(boost::multiprecision::numerator(FT()))>;
  Int big("1000000007");
  Surd<FT> hidden(q<FT>(1), FT(Int(1), big), FT(Int(3) * big * big));
  EXPECT_EQ(hidden.coefficient(), q<FT>(1));
  EXPECT_EQ(hidden.radicand(), q<FT>(3));
  // A radicand with a rational non-integer part: sqrt(3/8) = (1/4) sqrt 6.
  Surd<FT> frac(q<FT>(0), q<FT>(1), q<FT>(3, 8));
  EXPECT_EQ(frac.coefficient(), q<FT>(1, 4));
  EXPECT_EQ(frac.radicand(), q<FT>(6));
  // Arithmetic keeps an operand's radicand; canonical() prints the value's form.
  Surd<FT> sum = Surd<FT>(q<FT>(0), q<FT>(1), q<FT>(2)) + Surd<FT>(q<FT>(0), q<FT>(1), q<FT>(8));  // 3 sqrt 2
  EXPECT_EQ(sum.canonical().coefficient(), q<FT>(3));
  EXPECT_EQ(sum.canonical().radicand(), q<FT>(2));
  EXPECT_EQ(sum.text(), "0 + 3*sqrt(2)");
}

// Property: a + b sqrt(r) written as a + (b/k) sqrt(r k^2) for any integer k
// (random, 1 to 62 bits, so mostly with prime factors far beyond the trial
// divisors) and any r (random, with square factors) has the same parts.
TYPED_TEST(SurdTest, CanonicalFormIgnoresHowTheRadicandIsScaled) {
  using FT = TypeParam;
  using Int = std::decay_t<decltype(boost::multiprecision::numerator(FT()))>;
  std::mt19937_64 rng(11);
  int irrational = 0;
  for (int trial = 0; trial < 300; ++trial) {
    FT a(Int(static_cast<long long>(rng() % 2001) - 1000), Int(static_cast<long long>(rng() % 97 + 1)));
    FT b(Int(static_cast<long long>(rng() % 2001) - 1000), Int(static_cast<long long>(rng() % 97 + 1)));
    Int rn = Int(rng() % 5000 + 1) * Int(rng() % 50 + 1) * Int(rng() % 50 + 1);
    FT r(rn, Int(rng() % 30 + 1));
    Int k = Int(rng() >> (rng() % 62)) + 1;
    Surd<FT> x(a, b, r), y(a, FT(b / FT(k)), FT(r * FT(k) * FT(k)));
    EXPECT_EQ(y.rational_part(), x.rational_part());
    EXPECT_EQ(y.coefficient(), x.coefficient()) << x << " vs " << y << " (k = " << k << ")";
    EXPECT_EQ(y.radicand(), x.radicand()) << x << " vs " << y << " (k = " << k << ")";
    irrational += !x.is_rational();
  }
  EXPECT_GT(irrational, 200);
}

TYPED_TEST(SurdTest, ArithmeticInOneField) {
  using FT = TypeParam;
  Surd<FT> r2(q<FT>(0), q<FT>(1), q<FT>(2)), r8(q<FT>(0), q<FT>(1), q<FT>(8));
  // sqrt(8) * sqrt(2) = 4: different representations of one field
  Surd<FT> p = r8 * r2;
  ASSERT_TRUE(p.is_rational());
  EXPECT_EQ(*p.rational(), q<FT>(4));
  EXPECT_EQ(r8 - r2 - r2, Surd<FT>(0));
  Surd<FT> x(q<FT>(3), q<FT>(-5, 7), q<FT>(11));
  Surd<FT> n = x * x.conjugate();
  ASSERT_TRUE(n.is_rational());
  EXPECT_EQ(*n.rational(), q<FT>(9) - q<FT>(25, 49) * q<FT>(11));
  Surd<FT> y(q<FT>(-2, 3), q<FT>(4), q<FT>(11));
  EXPECT_EQ((x / y) * y, x);
  EXPECT_EQ(x / x, Surd<FT>(1));
  EXPECT_THROW(x / Surd<FT>(0), std::domain_error);
  Surd<FT> r3(q<FT>(0), q<FT>(1), q<FT>(3));
  EXPECT_THROW(r2 + r3, std::domain_error);  // Q(sqrt 2) and Q(sqrt 3) differ
  EXPECT_THROW(r2 * r3, std::domain_error);
}

TYPED_TEST(SurdTest, SignAndCompareKnownValues) {
  using FT = TypeParam;
  Surd<FT> sqrt2(q<FT>(0), q<FT>(1), q<FT>(2));
  EXPECT_LT(Surd<FT>(q<FT>(7, 5)), sqrt2);
  EXPECT_LT(sqrt2, Surd<FT>(q<FT>(3, 2)));
  EXPECT_EQ(Surd<FT>(q<FT>(-7, 5), q<FT>(1), q<FT>(2)).sign(), Sign::positive);
  EXPECT_EQ(Surd<FT>(q<FT>(3, 2), q<FT>(-1), q<FT>(2)).sign(), Sign::positive);
  EXPECT_EQ(Surd<FT>(q<FT>(-3, 2), q<FT>(1), q<FT>(2)).sign(), Sign::negative);
  // different radicands: 1 + sqrt 2 = 2.414.. < sqrt 6 = 2.449..
  Surd<FT> a(q<FT>(1), q<FT>(1), q<FT>(2)), b(q<FT>(0), q<FT>(1), q<FT>(6));
  EXPECT_EQ(compare(a, b), Comparison::smaller);
  EXPECT_EQ(compare(b, a), Comparison::larger);
  // 3 - sqrt 2 = 1.5857.. > sqrt(5/2) = 1.5811..
  Surd<FT> c(q<FT>(3), q<FT>(-1), q<FT>(2)), d(q<FT>(0), q<FT>(1), q<FT>(5, 2));
  EXPECT_EQ(compare(c, d), Comparison::larger);
  // equal values written with different radicands: -1 + sqrt(8)/2 == -1 + sqrt 2
  EXPECT_EQ(compare(Surd<FT>(q<FT>(-1), q<FT>(1, 2), q<FT>(8)), Surd<FT>(q<FT>(-1), q<FT>(1), q<FT>(2))),
            Comparison::equal);
  // opposite-sign parts that cancel exactly across radicands: sqrt(18) - 3 sqrt(2) = 0 vs 0
  EXPECT_EQ(compare(Surd<FT>(q<FT>(0), q<FT>(1), q<FT>(18)), Surd<FT>(q<FT>(0), q<FT>(3), q<FT>(2))),
            Comparison::equal);
}

TYPED_TEST(SurdTest, CompareAgreesWithRationalBrackets) {
  using FT = TypeParam;
  std::mt19937 rng(12345);
  std::uniform_int_distribution<int> num(-30, 30), den(1, 9), rad(1, 40);
  auto rnd = [&] { return Surd<FT>(q<FT>(num(rng), den(rng)), q<FT>(num(rng), den(rng)), q<FT>(rad(rng), den(rng))); };
  int decided = 0;
  for (int trial = 0; trial < 400; ++trial) {
    Surd<FT> x = rnd(), y = rnd();
    Comparison c = compare(x, y);
    EXPECT_EQ(compare(y, x), -c);
    EXPECT_EQ(compare(x - Surd<FT>(x.rational_part()), Surd<FT>(0)),
              x.coefficient() == 0 ? Comparison::equal
                                   : (x.coefficient() > 0 ? Comparison::larger : Comparison::smaller));
    // Shrink rational brackets until they separate (or give up: a tie).
    for (int e = 4; e <= 120; e += 4) {
      auto [xl, xh] = bracket(x, pow2_inverse<FT>(e));
      auto [yl, yh] = bracket(y, pow2_inverse<FT>(e));
      ASSERT_LE(xl, xh);
      ASSERT_LE(FT(xh - xl), pow2_inverse<FT>(e));
      if (xh < yl) {
        EXPECT_EQ(c, Comparison::smaller) << x << " vs " << y;
        ++decided;
        break;
      }
      if (yh < xl) {
        EXPECT_EQ(c, Comparison::larger) << x << " vs " << y;
        ++decided;
        break;
      }
      if (e == 120) {
        EXPECT_EQ(c, Comparison::equal) << x << " vs " << y;
      }
    }
  }
  EXPECT_GT(decided, 350);
}

TYPED_TEST(SurdTest, QuadraticRoots) {
  using FT = TypeParam;
  auto check_roots = [](const FT& A, const FT& B, const FT& C, std::size_t expected) {
    QuadraticRoots<FT> qr = quadratic_roots(A, B, C);
    ASSERT_FALSE(qr.identically_zero);
    ASSERT_EQ(qr.roots.size(), expected) << A << " " << B << " " << C;
    for (std::size_t m = 0; m < qr.roots.size(); ++m) {
      const Surd<FT>& t = qr.roots[m].value;
      EXPECT_EQ(Surd<FT>(A) * t * t + Surd<FT>(B) * t + Surd<FT>(C), Surd<FT>(0));
      EXPECT_EQ((Surd<FT>(2 * A) * t + Surd<FT>(B)).sign(), qr.roots[m].slope);
      if (m > 0) {
        EXPECT_LT(qr.roots[m - 1].value, t);
      }
    }
  };
  check_roots(q<FT>(1), q<FT>(0), q<FT>(-2), 2);       // +-sqrt 2
  check_roots(q<FT>(-3), q<FT>(1), q<FT>(5, 2), 2);    // A < 0
  check_roots(q<FT>(1), q<FT>(-3), q<FT>(2), 2);       // rational roots 1, 2
  check_roots(q<FT>(1), q<FT>(1), q<FT>(1), 0);        // no real root
  check_roots(q<FT>(0), q<FT>(2), q<FT>(-3), 1);       // linear
  check_roots(q<FT>(0), q<FT>(0), q<FT>(5), 0);        // nonzero constant
  QuadraticRoots<FT> dbl = quadratic_roots(q<FT>(4), q<FT>(-4), q<FT>(1));
  ASSERT_EQ(dbl.roots.size(), 1u);
  EXPECT_EQ(dbl.roots[0].multiplicity, 2);
  EXPECT_EQ(dbl.roots[0].slope, Sign::zero);
  EXPECT_EQ(dbl.roots[0].value, Surd<FT>(q<FT>(1, 2)));
  EXPECT_TRUE(quadratic_roots(q<FT>(0), q<FT>(0), q<FT>(0)).identically_zero);
  QuadraticRoots<FT> two = quadratic_roots(q<FT>(1), q<FT>(-3), q<FT>(2));
  EXPECT_EQ(two.roots[0].value, Surd<FT>(q<FT>(1)));
  EXPECT_EQ(two.roots[1].value, Surd<FT>(q<FT>(2)));
}

TYPED_TEST(SurdTest, ExtendedOrder) {
  using FT = TypeParam;
  using E = ExtendedSurd<FT>;
  E big(Surd<FT>(q<FT>(1000000))), small(Surd<FT>(q<FT>(-1000000))), s2(Surd<FT>(q<FT>(0), q<FT>(1), q<FT>(2)));
  EXPECT_LT(E::minus_infinity(), small);
  EXPECT_LT(small, s2);
  EXPECT_LT(s2, big);
  EXPECT_LT(big, E::plus_infinity());
  EXPECT_EQ(E::plus_infinity(), E::plus_infinity());
  EXPECT_EQ(-E::plus_infinity(), E::minus_infinity());
  EXPECT_EQ(compare(-s2, E(Surd<FT>(q<FT>(0), q<FT>(-1), q<FT>(2)))), Comparison::equal);
  EXPECT_EQ(E::minus_infinity().sign(), Sign::negative);
}

// ----------------------------------------------- random grip configurations --

template <class FT>
std::vector<ConvexPolygon<FT>> test_polygons() {
  return {
      poly<FT>({{0, 0}, {4, 0}, {2, 4}}),            // isosceles, acute
      poly<FT>({{0, 0}, {4, 0}, {1, 3}}),            // acute
      poly<FT>({{0, 0}, {5, 0}, {6, 3}}),            // obtuse at v1
      poly<FT>({{0, 0}, {3, 0}, {0, 4}}),            // right angle at v0
      poly<FT>({{0, 0}, {10, 0}, {1, 1}}),           // flat, obtuse
      poly<FT>({{0, 0}, {6, 0}, {5, 4}, {-1, 3}}),   // quadrilateral
      poly<FT>({{0, 0}, {4, 0}, {5, 3}, {1, 4}}),    // quadrilateral
      poly<FT>({{0, 0}, {4, 0}, {6, 3}, {2, 6}, {-1, 3}}),  // pentagon
  };
}

template <class FT>
struct Config {
  ConvexPolygon<FT> poly;
  std::size_t i, j, k;
  Point2<FT> P, Q;
  Grip<FT> grip() const { return Grip<FT>(poly, static_cast<long long>(i), static_cast<long long>(j), P, Q); }
};

/// Deterministic random grips whose tracking contact starts on e_k.
template <class FT>
std::vector<Config<FT>> random_configs(int wanted, unsigned seed) {
  std::mt19937 rng(seed);
  auto polys = test_polygons<FT>();
  std::vector<Config<FT>> out;
  for (int guard = 0; static_cast<int>(out.size()) < wanted && guard < 100 * wanted; ++guard) {
    const auto& p = polys[std::uniform_int_distribution<std::size_t>(0, polys.size() - 1)(rng)];
    std::uniform_int_distribution<std::size_t> edge(0, p.size() - 1);
    std::size_t i = edge(rng), j = edge(rng), k = edge(rng);
    if (i == j || k == i || k == j || p.edges_parallel(i, j)) continue;
    auto param = [&] {
      int d = std::uniform_int_distribution<int>(1, 8)(rng);
      return q<FT>(std::uniform_int_distribution<int>(0, d)(rng), d);
    };
    Config<FT> c{p, i, j, k, p.edge_point(i, param()), p.edge_point(j, param())};
    if (c.P == c.Q) continue;
    try {
      (void)all_candidate_events(c.grip(), k, Sense::ccw);
    } catch (const PreconditionError& e) {
      if (e.violation() == Violation::not_on_edge) continue;
      throw;
    }
    out.push_back(c);
  }
  return out;
}

/// s_P, s_Q, s_M from the exact core at a rational half-angle tangent.
template <class FT>
std::array<FT, 3> core_params(const Grip<FT>& g, std::size_t k, const FT& t) {
  Pose<FT> pose = g.pose_at(t);
  return {g.s_P(pose), g.s_Q(pose), tracking_state(g, k, pose).s_M};
}

/// sign of det(R n, Q - P) at a rational t: zero iff the blocked condition holds.
template <class FT>
Sign blocked_sign(const Grip<FT>& g, std::size_t edge, const FT& t) {
  Rotation<FT> R = rotation_from_half_tangent(t);
  return sign_of(cross(R.apply(g.polygon().outward_normal(edge)), g.Q() - g.P()));
}

int contact_index(Contact c) { return c == Contact::P ? 0 : (c == Contact::Q ? 1 : 2); }

TYPED_TEST(EventsTest, ContactFormsReproduceTheCore) {
  using FT = TypeParam;
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> num(-40, 40), den(1, 13);
  for (const auto& c : random_configs<FT>(60, 1)) {
    Grip<FT> g = c.grip();
    ContactForms<FT> f = contact_forms(g, c.k);
    for (int s = 0; s < 5; ++s) {
      FT t = q<FT>(num(rng), den(rng));
      Pose<FT> pose = g.pose_at(t);
      TrackingState<FT> st = tracking_state(g, c.k, pose);
      EXPECT_EQ(f.s_P.at(pose.R), g.s_P(pose));
      EXPECT_EQ(f.s_Q.at(pose.R), g.s_Q(pose));
      EXPECT_EQ(f.s_M.at(pose.R), st.s_M);
      // the lifted coordinate layer (used over surds) agrees with the core too
      Pose<FT> lifted = grip_pose(g, pose.R);
      EXPECT_EQ(lifted.u, pose.u);
      ContactSnapshot<FT> snap = contact_snapshot(g, c.k, pose);
      EXPECT_EQ(snap.G, st.G);
      EXPECT_EQ(snap.M, st.M);
      EXPECT_EQ(snap.s_M, st.s_M);
      EXPECT_EQ(snap.s_P, g.s_P(pose));
    }
    // theta = pi (no rational half-angle tangent): rotation (-1, 0)
    Pose<FT> half = g.pose_for(Rotation<FT>{FT(-1), FT(0)});
    EXPECT_EQ(f.s_P.at_pi(), g.s_P(half));
    EXPECT_EQ(f.s_M.at_pi(), tracking_state(g, c.k, half).s_M);
  }
}

/// Each candidate's defining condition holds exactly at its surd parameter.
TYPED_TEST(EventsTest, CandidatesSatisfyTheirConditionExactly) {
  using FT = TypeParam;
  int leaves = 0, blocked = 0, irrational = 0;
  for (const auto& c : random_configs<FT>(60, 2)) {
    Grip<FT> g = c.grip();
    ContactForms<FT> f = contact_forms(g, c.k);
    const TrigForm<FT>* form[3] = {&f.s_P, &f.s_Q, &f.s_M};
    for (Sense sense : {Sense::ccw, Sense::cw}) {
      const Sign sigma = sense_sign(sense);
      for (const auto& ev : all_candidate_events(g, c.k, sense)) {
        // in the motion's half turn: t in [0, +inf] (ccw) or [-inf, 0] (cw)
        EXPECT_NE(ev.t.sign(), -sigma);
        if (ev.t.is_finite() && !ev.t.value.is_rational()) ++irrational;
        Pose<Surd<FT>> pose = event_pose(g, ev.t);
        ContactSnapshot<Surd<FT>> snap = contact_snapshot(g, c.k, pose);
        if (ev.kind == EventKind::leaves) {
          ++leaves;
          Surd<FT> end(ev.end);
          Surd<FT> s[3] = {snap.s_P, snap.s_Q, snap.s_M};
          EXPECT_EQ(s[contact_index(ev.contact)], end);
          EXPECT_EQ(form[contact_index(ev.contact)]->at(pose.R.c, pose.R.s), end);
        } else {
          ++blocked;
          ASSERT_TRUE(ev.rotation.has_value());
          const Vec2<FT>& z = *ev.rotation;
          // arg z is the rotation: (cos, sin) is a positive multiple of z
          EXPECT_EQ(pose.R.c * Surd<FT>(z.y) - pose.R.s * Surd<FT>(z.x), Surd<FT>(0));
          EXPECT_GT(pose.R.c * Surd<FT>(z.x) + pose.R.s * Surd<FT>(z.y), Surd<FT>(0));
          const Point2<FT>& target = ev.kind == EventKind::blocked_j ? g.Q() : g.P();
          EXPECT_EQ(snap.G.x, Surd<FT>(target.x));
          EXPECT_EQ(snap.G.y, Surd<FT>(target.y));
          ASSERT_TRUE(ev.angle.has_value());
          AngleValue<FT> pi{Vec2<FT>(FT(-1), FT(0)), 0};
          if (sense == Sense::ccw) {
            EXPECT_LT(AngleValue<FT>::zero(), *ev.angle);
            EXPECT_LE(*ev.angle, pi);
          } else {
            EXPECT_LT(*ev.angle, AngleValue<FT>::zero());
            EXPECT_LE(-pi, *ev.angle);
          }
          // the contacts stay on their body lines at the surd pose (sanity of the pose)
          Point2<Surd<FT>> pb = pose.to_body(lift<Surd<FT>>(g.P()));
          EXPECT_EQ(cross(lift<Surd<FT>>(c.poly.direction(c.i)), pb - lift<Surd<FT>>(c.poly.vertex(c.i))),
                    Surd<FT>(0));
        }
      }
    }
  }
  EXPECT_GT(leaves, 20);
  EXPECT_GT(blocked, 100);
  EXPECT_GT(irrational, 50);
}

/// first_event against an independent exact scan of the motion at rational t:
/// nothing happens strictly before the event, and each listed event really
/// happens there (the contact is outside its edge just after, the blocked
/// determinant changes sign).
TYPED_TEST(EventsTest, FirstEventAgreesWithExactScan) {
  using FT = TypeParam;
  const FT width = pow2_inverse<FT>(40);
  int kinds[4] = {0, 0, 0, 0};
  int starts = 0;
  for (const auto& c : random_configs<FT>(80, 3)) {
    Grip<FT> g = c.grip();
    for (Sense sense : {Sense::ccw, Sense::cw}) {
      const Sign sigma = sense_sign(sense);
      TrackingEvent<FT> ev = first_event(g, c.k, sense);
      ++kinds[static_cast<int>(ev.kind)];
      ASSERT_FALSE(ev.events.empty());
      ASSERT_TRUE(ev.t.is_finite()) << "theta = +-pi can never be first";
      EXPECT_EQ(ev.kind == EventKind::tie, ev.events.size() > 1);
      for (const auto& e : ev.events) EXPECT_EQ(e.t, ev.t);
      // every other candidate comes strictly later
      for (const auto& other : all_candidate_events(g, c.k, sense))
        EXPECT_NE(compare_along(other.t, ev.t, sense), Comparison::smaller);
      FT before, after;
      if (ev.at_start) {
        ++starts;
        for (const auto& e : ev.events) EXPECT_EQ(e.kind, EventKind::leaves);
        after = to_int(sigma) * width;
      } else {
        ASSERT_EQ(ev.t.sign(), sigma);
        auto [lo, hi] = bracket(ev.t.value, width);
        before = sense == Sense::ccw ? FT(lo - width) : FT(hi + width);
        after = sense == Sense::ccw ? FT(hi + width) : FT(lo - width);
        ASSERT_EQ(sign_of(before), sigma);
        Sign bj = blocked_sign(g, c.i, before), bi = blocked_sign(g, c.j, before);
        for (int m = 1; m <= 16; ++m) {
          FT t = before * m / 16;
          auto s = core_params(g, c.k, t);
          for (int x = 0; x < 3; ++x) {
            EXPECT_GE(s[x], FT(0)) << "contact " << x << " left before the event";
            EXPECT_LE(s[x], FT(1)) << "contact " << x << " left before the event";
          }
          EXPECT_EQ(blocked_sign(g, c.i, t), bj);
          EXPECT_EQ(blocked_sign(g, c.j, t), bi);
          EXPECT_NE(bj, Sign::zero);
          EXPECT_NE(bi, Sign::zero);
        }
        for (const auto& e : ev.events) {
          if (e.kind == EventKind::blocked_j) {
            EXPECT_EQ(blocked_sign(g, c.i, after), -bj);
          }
          if (e.kind == EventKind::blocked_i) {
            EXPECT_EQ(blocked_sign(g, c.j, after), -bi);
          }
        }
      }
      auto s_after = core_params(g, c.k, after);
      for (const auto& e : ev.events) {
        if (e.kind != EventKind::leaves) continue;
        const FT& s = s_after[contact_index(e.contact)];
        if (e.end == 0)
          EXPECT_LT(s, FT(0));
        else
          EXPECT_GT(s, FT(1));
      }
    }
  }
  EXPECT_GT(kinds[static_cast<int>(EventKind::blocked_j)] + kinds[static_cast<int>(EventKind::blocked_i)], 20);
  EXPECT_GT(kinds[static_cast<int>(EventKind::leaves)], 20);
  EXPECT_GT(starts, 0);
}

/// Every leaves candidate (not only the first event) is its contact's first
/// exit: inside [0, 1] just before, outside through the named end just after;
/// for t = +-inf "after" is theta just beyond +-pi (t of the other sign, large).
TYPED_TEST(EventsTest, EveryLeaveCandidateIsAnExit) {
  using FT = TypeParam;
  const FT width = pow2_inverse<FT>(40);
  const FT huge = FT(1) / width;
  int checked = 0, at_infinity = 0;
  for (const auto& c : random_configs<FT>(80, 4)) {
    Grip<FT> g = c.grip();
    for (Sense sense : {Sense::ccw, Sense::cw}) {
      const Sign sigma = sense_sign(sense);
      for (const auto& e : all_candidate_events(g, c.k, sense)) {
        if (e.kind != EventKind::leaves) continue;
        FT before, after;
        if (e.t.is_infinite()) {
          ++at_infinity;
          before = to_int(sigma) * huge;
          after = -to_int(sigma) * huge;
        } else if (e.t.sign() == Sign::zero) {
          before = FT(0);
          after = to_int(sigma) * width;
        } else {
          auto [lo, hi] = bracket(e.t.value, width);
          before = sense == Sense::ccw ? FT(lo - width) : FT(hi + width);
          after = sense == Sense::ccw ? FT(hi + width) : FT(lo - width);
        }
        const int x = contact_index(e.contact);
        FT sb = core_params(g, c.k, before)[x], sa = core_params(g, c.k, after)[x];
        EXPECT_GE(sb, FT(0));
        EXPECT_LE(sb, FT(1));
        if (e.end == 0)
          EXPECT_LT(sa, FT(0)) << e.t;
        else
          EXPECT_GT(sa, FT(1)) << e.t;
        ++checked;
      }
    }
  }
  EXPECT_GT(checked, 100);
  EXPECT_GT(at_infinity, 0);
}

// --------------------------------------------------------- hand-made cases --

// Right isosceles triangle A(0,0), B(2,0), C(0,2); P = (1,0) on AB (e0),
// Q = (0,1) on CA (e2), tracking on BC (e1). By hand: s_P = (cos - sin)/2,
// s_Q = 1 - (sin + cos)/2, s_M = (1 + sin)/2. Blocked_j needs tan = 1
// (theta = pi/4) -- exactly when s_P = 0: the right angle at X makes G = Q
// coincide with P reaching X. So ccw ends in a tie {blocked_j, P leaves at
// s = 0} at t = tan(pi/8) = sqrt 2 - 1; cw mirrors it: {blocked_i, Q leaves at
// s = 1} at t = 1 - sqrt 2. s_M touches 1 at theta = pi/2 and turns back: no
// leave of R in the ccw half turn.
TYPED_TEST(EventsTest, RightIsoscelesTieByHand) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {2, 0}, {0, 2}});
  Grip<FT> g(tri, 0, 2, pt<FT>(1, 0), pt<FT>(0, 1));
  ContactForms<FT> f = contact_forms(g, 1);
  EXPECT_EQ(f.s_P.alpha, FT(0));
  EXPECT_EQ(f.s_P.beta, q<FT>(1, 2));
  EXPECT_EQ(f.s_P.gamma, q<FT>(-1, 2));
  EXPECT_EQ(f.s_M.alpha, q<FT>(1, 2));
  EXPECT_EQ(f.s_M.beta, FT(0));
  EXPECT_EQ(f.s_M.gamma, q<FT>(1, 2));

  TrackingEvent<FT> ccw = first_event(g, 1, Sense::ccw);
  EXPECT_EQ(ccw.kind, EventKind::tie);
  ASSERT_EQ(ccw.events.size(), 2u);
  EXPECT_EQ(ccw.events[0].kind, EventKind::blocked_j);
  EXPECT_EQ(ccw.events[1].kind, EventKind::leaves);
  EXPECT_EQ(ccw.events[1].contact, Contact::P);
  EXPECT_EQ(ccw.events[1].end, 0);
  ASSERT_TRUE(ccw.t.is_finite());
  EXPECT_EQ(ccw.t.value, Surd<FT>(q<FT>(-1), q<FT>(1), q<FT>(2)));  // sqrt 2 - 1
  ASSERT_TRUE(ccw.rotation.has_value());
  EXPECT_EQ(cross(*ccw.rotation, pt<FT>(1, 1)), FT(0));
  EXPECT_GT(dot(*ccw.rotation, pt<FT>(1, 1)), FT(0));
  EXPECT_EQ(*ccw.angle, AngleValue<FT>::from_direction(pt<FT>(1, 1)));
  EXPECT_FALSE(ccw.at_start);
  EXPECT_FALSE(ccw.start_blocked_j);
  // |z|^2 = 8 is not a square: no rational pose; the surd pose is exact
  EXPECT_FALSE(blocked_pose(g, ccw).has_value());
  ContactSnapshot<Surd<FT>> snap = contact_snapshot(g, 1, event_pose(g, ccw));
  EXPECT_EQ(snap.G.x, Surd<FT>(0));
  EXPECT_EQ(snap.G.y, Surd<FT>(1));
  EXPECT_EQ(snap.s_P, Surd<FT>(0));
  EXPECT_EQ(snap.s_Q, Surd<FT>(q<FT>(1), q<FT>(-1, 2), q<FT>(2)));    // 1 - sqrt(2)/2
  EXPECT_EQ(snap.s_M, Surd<FT>(q<FT>(1, 2), q<FT>(1, 4), q<FT>(2)));  // (1 + sqrt(2)/2)/2

  // the touch: s_M(pi/2) = 1, a double root, and no R candidate
  EXPECT_EQ(f.s_M.at(Rotation<FT>{FT(0), FT(1)}), FT(1));
  QuadraticRoots<FT> touch = quadratic_roots(FT(f.s_M.alpha - f.s_M.beta - 1), FT(2 * f.s_M.gamma),
                                             FT(f.s_M.alpha + f.s_M.beta - 1));
  ASSERT_EQ(touch.roots.size(), 1u);
  EXPECT_EQ(touch.roots[0].multiplicity, 2);
  for (const auto& e : all_candidate_events(g, 1, Sense::ccw)) EXPECT_NE(e.contact == Contact::R && e.kind == EventKind::leaves, true);

  TrackingEvent<FT> cw = first_event(g, 1, Sense::cw);
  EXPECT_EQ(cw.kind, EventKind::tie);
  ASSERT_EQ(cw.events.size(), 2u);
  EXPECT_EQ(cw.events[0].kind, EventKind::blocked_i);
  EXPECT_EQ(cw.events[1].kind, EventKind::leaves);
  EXPECT_EQ(cw.events[1].contact, Contact::Q);
  EXPECT_EQ(cw.events[1].end, 1);
  EXPECT_EQ(cw.t.value, Surd<FT>(q<FT>(1), q<FT>(-1), q<FT>(2)));  // 1 - sqrt 2
  EXPECT_EQ(*cw.angle, -AngleValue<FT>::from_direction(pt<FT>(1, 1)));  // -pi/4
}

// Isosceles A(0,0), B(4,0), C(2,4); P = (5/2, 0) on AB (e0), Q = (1, 2) on CA
// (e2), tracking on BC (e1). By hand (X = A): s_P = 5/8 cos - 5/16 sin,
// s_Q = 1 - cos/2 - 3/8 sin, s_M = 2/5 + 5/8 sin.
// blocked_j: z = (Q-P) conj(n_0) = (-8, -6); ccw takes (8, 6): cos 4/5, sin
// 3/5, t = 1/3, where s_P = 5/16, s_Q = 3/8, s_M = 31/40 (all inside; s_M
// leaves only at sin = 24/25 > 3/5): the first ccw event is blocked_j alone.
// blocked_i: z = (Q-P) conj(n_2) = (10, -5); cw takes it as is:
// theta = -atan(1/2), t = 2 - sqrt 5, s_M = 2/5 - sqrt(5)/8 > 0.
TYPED_TEST(EventsTest, IsoscelesCcwCwPairByHand) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {2, 4}});
  Grip<FT> g(tri, 0, 2, Point2<FT>(q<FT>(5, 2), FT(0)), pt<FT>(1, 2));
  ContactForms<FT> f = contact_forms(g, 1);
  EXPECT_EQ(f.s_M.alpha, q<FT>(2, 5));
  EXPECT_EQ(f.s_M.beta, FT(0));
  EXPECT_EQ(f.s_M.gamma, q<FT>(5, 8));
  EXPECT_EQ(f.s_P.beta, q<FT>(5, 8));
  EXPECT_EQ(f.s_P.gamma, q<FT>(-5, 16));

  TrackingEvent<FT> ccw = first_event(g, 1, Sense::ccw);
  EXPECT_EQ(ccw.kind, EventKind::blocked_j);
  ASSERT_EQ(ccw.events.size(), 1u);
  EXPECT_EQ(ccw.t, ExtendedSurd<FT>(Surd<FT>(q<FT>(1, 3))));
  ASSERT_TRUE(ccw.rotation.has_value());
  EXPECT_EQ(*ccw.rotation, pt<FT>(8, 6));
  std::optional<Pose<FT>> pose = blocked_pose(g, ccw);
  ASSERT_TRUE(pose.has_value());
  EXPECT_EQ(pose->R.c, q<FT>(4, 5));
  EXPECT_EQ(pose->R.s, q<FT>(3, 5));
  EXPECT_EQ(pose->R, rotation_from_half_tangent(q<FT>(1, 3)));
  TrackingState<FT> st = tracking_state(g, 1, *pose);
  EXPECT_EQ(st.G, g.Q());
  EXPECT_EQ(g.s_P(*pose), q<FT>(5, 16));
  EXPECT_EQ(g.s_Q(*pose), q<FT>(3, 8));
  EXPECT_EQ(st.s_M, q<FT>(31, 40));

  TrackingEvent<FT> cw = first_event(g, 1, Sense::cw);
  EXPECT_EQ(cw.kind, EventKind::blocked_i);
  ASSERT_EQ(cw.events.size(), 1u);
  EXPECT_EQ(cw.t.value, Surd<FT>(q<FT>(2), q<FT>(-1), q<FT>(5)));
  EXPECT_EQ(*cw.rotation, pt<FT>(10, -5));
  EXPECT_EQ(cw.angle->turns, -1);  // theta in (-pi, 0)
  EXPECT_FALSE(blocked_pose(g, cw).has_value());  // |z|^2 = 125
  ContactSnapshot<Surd<FT>> snap = contact_snapshot(g, 1, event_pose(g, cw));
  EXPECT_EQ(snap.G.x, Surd<FT>(q<FT>(5, 2)));  // G = P
  EXPECT_EQ(snap.G.y, Surd<FT>(0));
  EXPECT_EQ(snap.s_M, Surd<FT>(q<FT>(2, 5), q<FT>(-1, 8), q<FT>(5)));
}

// A rational tie checked against the core's own rational pose. Right
// triangle A(0,0), B(3,0), C(0,4); P = (3/4, 0) on AB (e0), Q = (15/8, 3/2) on
// BC (e1), tracking on CA (e2), which is perpendicular to AB: when G reaches P
// (blocked_i), M = the foot of P on CA = A, the end of e2, and R moves on out.
// (Found by an exhaustive search of small configurations.) ccw: tie
// {blocked_i, R leaves at s = 1} at t = 1/7.
TYPED_TEST(EventsTest, RightAngleAtTrackingEdgeTie) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {3, 0}, {0, 4}});
  Grip<FT> g(tri, 0, 1, Point2<FT>(q<FT>(3, 4), FT(0)), Point2<FT>(q<FT>(15, 8), q<FT>(3, 2)));
  TrackingEvent<FT> ev = first_event(g, 2, Sense::ccw);
  EXPECT_EQ(ev.kind, EventKind::tie);
  ASSERT_EQ(ev.events.size(), 2u);
  EXPECT_EQ(ev.events[0].kind, EventKind::blocked_i);
  EXPECT_EQ(ev.events[1].kind, EventKind::leaves);
  EXPECT_EQ(ev.events[1].contact, Contact::R);
  EXPECT_EQ(ev.events[1].end, 1);
  EXPECT_EQ(ev.t, ExtendedSurd<FT>(Surd<FT>(q<FT>(1, 7))));
  std::optional<Pose<FT>> pose = blocked_pose(g, ev);
  ASSERT_TRUE(pose.has_value());
  EXPECT_EQ(pose->R, rotation_from_half_tangent(q<FT>(1, 7)));
  TrackingState<FT> st = tracking_state(g, 2, *pose);
  EXPECT_EQ(st.G, g.P());
  EXPECT_EQ(st.s_M, FT(1));
  EXPECT_EQ(st.M, pose->to_plane(tri.vertex(0)));  // M is the plane image of A
  // just after, R is beyond A
  EXPECT_GT(tracking_state(g, 2, g.pose_at(q<FT>(1, 7) + q<FT>(1, 1000))).s_M, FT(1));
}

// Start blocked: P = (1,0), Q = (1,2) in the same triangle, PQ perpendicular
// to e0, so G = Q at the start. The next blocked_j is at theta = +-pi exactly
// (t = +-inf), but blocked_i comes first in both senses.
TYPED_TEST(EventsTest, StartBlockedGivesBlockedAtPi) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {2, 4}});
  Grip<FT> g(tri, 0, 2, pt<FT>(1, 0), pt<FT>(1, 2));
  for (Sense sense : {Sense::ccw, Sense::cw}) {
    auto all = all_candidate_events(g, 1, sense);
    const EventCandidate<FT>* bj = nullptr;
    for (const auto& e : all)
      if (e.kind == EventKind::blocked_j) bj = &e;
    ASSERT_NE(bj, nullptr);
    EXPECT_EQ(bj->t, ExtendedSurd<FT>::infinity(sense_sign(sense)));
    ASSERT_TRUE(bj->rotation.has_value());
    EXPECT_EQ(bj->rotation->y, FT(0));
    EXPECT_LT(bj->rotation->x, FT(0));
    AngleValue<FT> pi{Vec2<FT>(FT(-1), FT(0)), 0};
    EXPECT_EQ(*bj->angle, sense == Sense::ccw ? pi : -pi);
    // at theta = pi, G is at Q again (exact, through the surd pose at t = inf)
    ContactSnapshot<Surd<FT>> snap = contact_snapshot(g, 1, event_pose(g, bj->t));
    EXPECT_EQ(snap.G.x, Surd<FT>(1));
    EXPECT_EQ(snap.G.y, Surd<FT>(2));
    TrackingEvent<FT> ev = first_event(g, 1, sense);
    EXPECT_TRUE(ev.start_blocked_j);
    EXPECT_FALSE(ev.start_blocked_i);
    EXPECT_TRUE(ev.t.is_finite());
    EXPECT_EQ(compare_along(ev.t, bj->t, sense), Comparison::smaller);
    EXPECT_NE(ev.kind, EventKind::blocked_j);
  }
}

// P at X = A (the corner of e0 and e2): s_P = -5/8 sin theta. ccw: P leaves
// at once (s'(0) < 0). cw: s_P > 0 on (-pi, 0) and comes back to 0 exactly at
// theta = -pi with s'(-pi) = 5/8 > 0, i.e. moving out as theta decreases: the
// leave candidate of P is t = -inf.
TYPED_TEST(EventsTest, LeaveAtExactlyPi) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {2, 4}});
  Grip<FT> g(tri, 0, 2, pt<FT>(0, 0), pt<FT>(1, 2));
  ContactForms<FT> f = contact_forms(g, 1);
  EXPECT_EQ(f.s_P.alpha, FT(0));
  EXPECT_EQ(f.s_P.beta, FT(0));
  EXPECT_EQ(f.s_P.gamma, q<FT>(-5, 8));
  TrackingEvent<FT> ccw = first_event(g, 1, Sense::ccw);
  EXPECT_TRUE(ccw.at_start);
  EXPECT_EQ(ccw.kind, EventKind::leaves);
  EXPECT_EQ(ccw.contact, Contact::P);
  bool found = false;
  for (const auto& e : all_candidate_events(g, 1, Sense::cw)) {
    if (e.kind == EventKind::leaves && e.contact == Contact::P) {
      found = true;
      EXPECT_EQ(e.t, ExtendedSurd<FT>::minus_infinity());
      EXPECT_EQ(e.end, 0);
      AngleValue<FT> pi{Vec2<FT>(FT(-1), FT(0)), 0};
      ASSERT_TRUE(e.angle.has_value());
      EXPECT_EQ(*e.angle, -pi);
      ContactSnapshot<Surd<FT>> snap = contact_snapshot(g, 1, event_pose(g, e.t));
      EXPECT_EQ(snap.s_P, Surd<FT>(0));
    }
  }
  EXPECT_TRUE(found);
  EXPECT_TRUE(first_event(g, 1, Sense::cw).t.is_finite());  // something else ends it earlier
}

// Start at a vertex, first derivative decides. P = B = (4,0) (s_P = 1) on
// AB, Q = (1,2): s_P = cos - sin/8. ccw: s_P decreases (stays); cw: it exceeds
// 1 at once -> leaves P through end 1 at theta = 0.
TYPED_TEST(EventsTest, StartAtVertexLeavesByFirstDerivative) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {2, 4}});
  Grip<FT> g(tri, 0, 2, pt<FT>(4, 0), pt<FT>(1, 2));
  ContactForms<FT> f = contact_forms(g, 1);
  EXPECT_EQ(f.s_P.at_start(), FT(1));
  EXPECT_EQ(f.s_P.gamma, q<FT>(-1, 8));
  TrackingEvent<FT> cw = first_event(g, 1, Sense::cw);
  EXPECT_EQ(cw.kind, EventKind::leaves);
  EXPECT_EQ(cw.contact, Contact::P);
  EXPECT_EQ(cw.end, 1);
  EXPECT_TRUE(cw.at_start);
  EXPECT_EQ(cw.t, ExtendedSurd<FT>(Surd<FT>(0)));
  EXPECT_EQ(*cw.angle, AngleValue<FT>::zero());
  TrackingEvent<FT> ccw = first_event(g, 1, Sense::ccw);
  EXPECT_FALSE(ccw.at_start);
  EXPECT_EQ(ccw.t.sign(), Sign::positive);
}

// Start at a vertex where s'(0) = 0: P = B = (4,0), Q = (4/5, 8/5) (PQ
// perpendicular to e2), s_P = cos theta: s''(0) = alpha - 1 = -1 turns it
// back inside in both senses: P does not leave at the start. The start is
// blocked_i (G = P = B), so the tracking contact starts at B too (s_M(0) = 0,
// s_M = 2/5 - 2/5 cos + 4/5 sin): it stays for ccw and leaves at once for cw.
TYPED_TEST(EventsTest, StartAtVertexSecondDerivativeInward) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {2, 4}});
  Grip<FT> g(tri, 0, 2, pt<FT>(4, 0), Point2<FT>(q<FT>(4, 5), q<FT>(8, 5)));
  ContactForms<FT> f = contact_forms(g, 1);
  EXPECT_EQ(f.s_P.alpha, FT(0));
  EXPECT_EQ(f.s_P.beta, FT(1));
  EXPECT_EQ(f.s_P.gamma, FT(0));
  EXPECT_EQ(f.s_M.at_start(), FT(0));
  EXPECT_EQ(f.s_M.gamma, q<FT>(4, 5));
  for (Sense sense : {Sense::ccw, Sense::cw}) {
    TrackingEvent<FT> ev = first_event(g, 1, sense);
    EXPECT_TRUE(ev.start_blocked_i);  // PQ perpendicular to e_j: G = P at the start
    for (const auto& e : all_candidate_events(g, 1, sense)) {
      if (e.kind == EventKind::leaves && e.contact == Contact::P) {
        EXPECT_EQ(e.t.sign(), sense_sign(sense));  // P leaves later (s = 0 at theta = +-pi/2), not at once
        EXPECT_EQ(e.end, 0);
      }
    }
    if (sense == Sense::ccw) {
      EXPECT_FALSE(ev.at_start);
      EXPECT_EQ(ev.t.sign(), Sign::positive);
    } else {
      EXPECT_TRUE(ev.at_start);
      EXPECT_EQ(ev.kind, EventKind::leaves);
      EXPECT_EQ(ev.contact, Contact::R);
      EXPECT_EQ(ev.end, 0);
    }
  }
}

// Start at a vertex where s'(0) = 0 and s''(0) points out: quadrilateral
// v0(0,0) v1(6,0) v2(5,4) v3(-1,3), P = v0 on e0, Q = the foot of P on e2
// (-19/37, 114/37). X = lines e0, e2 = (-19, 0), alpha_P = -19/6 < 0 and
// s_P = alpha (1 - cos) <= 0: P leaves at once in both senses.
TYPED_TEST(EventsTest, StartAtVertexSecondDerivativeOutward) {
  using FT = TypeParam;
  auto quad = poly<FT>({{0, 0}, {6, 0}, {5, 4}, {-1, 3}});
  Point2<FT> Q(q<FT>(-19, 37), q<FT>(114, 37));
  ASSERT_TRUE(quad.on_edge(2, Q));
  for (std::size_t k : {std::size_t(1), std::size_t(3)}) {
    Grip<FT> g(quad, 0, 2, pt<FT>(0, 0), Q);
    ContactForms<FT> f = contact_forms(g, k);
    EXPECT_EQ(f.s_P.alpha, q<FT>(-19, 6));
    EXPECT_EQ(f.s_P.beta, q<FT>(19, 6));
    EXPECT_EQ(f.s_P.gamma, FT(0));
    FT sM0 = f.s_M.at_start();
    if (sM0 < FT(0) || sM0 > FT(1)) {
      EXPECT_THROW(first_event(g, k, Sense::ccw), PreconditionError);
      continue;
    }
    for (Sense sense : {Sense::ccw, Sense::cw}) {
      TrackingEvent<FT> ev = first_event(g, k, sense);
      EXPECT_TRUE(ev.at_start);
      bool p_leaves = false;
      for (const auto& e : ev.events) p_leaves |= e.kind == EventKind::leaves && e.contact == Contact::P && e.end == 0;
      EXPECT_TRUE(p_leaves);
    }
  }
}

TYPED_TEST(EventsTest, PreconditionErrors) {
  using FT = TypeParam;
  auto tri = poly<FT>({{0, 0}, {4, 0}, {2, 4}});
  auto code_of = [](auto&& f) -> std::optional<Violation> {
    try {
      f();
    } catch (const PreconditionError& e) {
      return e.violation();
    }
    return std::nullopt;  // no error
  };
  Grip<FT> g(tri, 0, 2, Point2<FT>(q<FT>(5, 2), FT(0)), pt<FT>(1, 2));
  EXPECT_EQ(code_of([&] { first_event(g, 0, Sense::ccw); }), Violation::bad_index);
  EXPECT_EQ(code_of([&] { first_event(g, 2, Sense::ccw); }), Violation::bad_index);
  EXPECT_EQ(code_of([&] { first_event(g, 3, Sense::cw); }), Violation::bad_index);
  // P == Q == A, the shared vertex of e0 and e2
  Grip<FT> same(tri, 0, 2, pt<FT>(0, 0), pt<FT>(0, 0));
  EXPECT_EQ(code_of([&] { first_event(same, 1, Sense::ccw); }), Violation::degenerate);
  // flat triangle: G = (10, -8), its foot on BC has parameter -4/41
  auto flat = poly<FT>({{0, 0}, {10, 0}, {1, 1}});
  Grip<FT> off(flat, 0, 2, pt<FT>(10, 0), pt<FT>(1, 1));
  EXPECT_EQ(tracking_state(off, 1, off.pose_at(FT(0))).s_M, q<FT>(-4, 41));
  EXPECT_EQ(code_of([&] { first_event(off, 1, Sense::ccw); }), Violation::not_on_edge);
  EXPECT_EQ(code_of([&] { first_event(g, 1, Sense::ccw); }), std::nullopt);  // valid: no error
}

}  // namespace
