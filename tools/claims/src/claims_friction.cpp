// claims_friction.cpp - the friction claims (SPEC 2e, proofs/MODEL.md section
// "Friction"): Nguyen's two-finger criterion against the exact wrench test,
// monotonicity in mu and the critical coefficient, the abstract's three-finger
// grip with friction, and the frictionless limit. Each check recomputes from
// the query with core/include/dexrot/friction.hpp.
#include "dexrot/claims/claim_kit.hpp"

#include "dexrot/io/ops_friction.hpp"

#include "dexrot/friction.hpp"
#include "dexrot/io/oracle.hpp"

#include <optional>

namespace dexrot::claims {

using io::to_json;

namespace {

using Kind = CriticalFriction<Q>::Kind;

// ---------------------------------------------------------------- generation

/// A coefficient from a small menu (choice 0 -> 0): 0, 1/4, 1/3, 1/2, 1, 2, 3/2, 5.
Q gen_mu(Source& src) {
  static const std::vector<std::pair<int, int>> menu = {{0, 1}, {1, 4}, {1, 3}, {1, 2}, {1, 1}, {2, 1}, {3, 2}, {5, 1}};
  auto [p, q] = menu[src.pick(menu.size())];
  return Q(p) / Q(q);
}

/// `count` contacts on edges of a random polygon (distinct edges when the
/// choices are 0), as force_closure / critical_friction contact objects.
json edge_contacts(Source& src, const ConvexPolygon<Q>& poly, std::size_t count) {
  json contacts = json::array();
  std::size_t first = src.pick(poly.size());
  for (std::size_t c = 0; c < count; ++c) {
    std::size_t edge = (first + c + src.pick(poly.size())) % poly.size();
    contacts.push_back({{"edge", edge}, {"point", to_json(poly.edge_point(edge, gen_unit_parameter(src)))}});
  }
  return contacts;
}

/// The coefficient at which c2 - c1 lies on the boundary of contact 1's cone:
/// |d . n_perp| / (d . n), when d . n > 0.
std::optional<Q> boundary_mu(const PointContact<Q>& from, const Point2<Q>& to) {
  Vec2<Q> d = to - from.point;
  Q a = dot(d, from.push), b = dot(d, perp_ccw(from.push));
  if (sign_of(a) != Sign::positive) return std::nullopt;
  return sign_of(b) == Sign::negative ? Q(-b / a) : Q(b / a);
}

/// Two fingers with their own mu; one case in two puts a mu exactly at (or a
/// hair beside) its boundary coefficient, where Nguyen's strict inequality bites.
json two_finger_query(Source& src) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  json contacts = edge_contacts(src, poly, 2);
  Q mu1 = gen_mu(src), mu2 = gen_mu(src);
  if (src.coin()) {
    auto c = io::contacts_field<Q>({{"contacts", contacts}}, poly);
    std::size_t which = src.pick(2);
    if (auto b = boundary_mu(c[which], c[1 - which].point)) {
      Q m = *b + Q(static_cast<long>(src.range(-1, 1))) / Q(100);
      if (sign_of(m) != Sign::negative) (which == 0 ? mu1 : mu2) = m;
      if (src.coin()) (which == 0 ? mu2 : mu1) = Q(10);  // the other cone wide open
    }
  }
  contacts[0]["mu"] = to_json(mu1);
  contacts[1]["mu"] = to_json(mu2);
  return {{"op", "force_closure"}, {"polygon", to_json(verts)}, {"contacts", contacts}};
}

/// 2 to 4 contacts without mu (critical_friction).
json shared_mu_query(Source& src) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  std::size_t count = 2 + src.pick(3);
  return {{"op", "critical_friction"}, {"polygon", to_json(verts)}, {"contacts", edge_contacts(src, poly, count)}};
}

/// 1 to 5 contacts each with an explicit "mu": "0".
json zero_mu_query(Source& src) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  json contacts = edge_contacts(src, poly, 1 + src.pick(5));
  for (auto& c : contacts) c["mu"] = "0";
  return {{"op", "force_closure"}, {"polygon", to_json(verts)}, {"contacts", contacts}};
}

// ------------------------------------------------------------------ helpers

struct FrictionQuery {
  ConvexPolygon<Q> poly;
  std::vector<PointContact<Q>> contacts;
  std::vector<Q> mu;
};

FrictionQuery read_query(const json& q) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  auto contacts = io::contacts_field<Q>(q, poly);
  std::vector<Q> mu;
  const json& list = q.at("contacts");
  for (std::size_t a = 0; a < list.size(); ++a)
    mu.push_back(list[a].contains("mu") ? io::rational_from_json<Q>(list[a].at("mu"), "mu") : Q(0));
  return {std::move(poly), std::move(contacts), std::move(mu)};
}

json critical_json(const CriticalFriction<Q>& r) { return io::to_json(r); }

/// A reason why force closure at the rational mu contradicts the computed mu*
/// (closure iff mu > mu*, or mu == mu* and closure there); "" when it agrees.
std::string disagreement(const std::vector<PointContact<Q>>& c, const CriticalFriction<Q>& r, const Q& mu) {
  bool fc = is_force_closure_shared(c, mu);
  bool expected = false;
  if (r.kind != Kind::none) {
    RealRoot<Q> at = RealRoot<Q>::rational(mu), star = r.mu_star;
    Comparison cmp = compare(at, star);
    expected = cmp == Comparison::larger || (cmp == Comparison::equal && r.force_closure_at_mu_star);
  }
  if (fc == expected) return "";
  return "force closure at mu = " + to_json(mu).get<std::string>() + " is " + (fc ? "true" : "false");
}

/// Force closure at a rational shared mu from the determinant signs alone
/// (positively_spans_by_signs, what decides an algebraic mu*).
bool signs_only(const std::vector<PointContact<Q>>& c, const Q& mu) {
  std::vector<Wrench<Q>> w;
  for (const auto& x : linear_wrenches(c))
    w.push_back({x[0][0] + mu * x[1][0], x[0][1] + mu * x[1][1], x[0][2] + mu * x[1][2]});
  return positively_spans_by_signs(w.size(), [&](std::size_t a, std::size_t b, std::size_t d) {
    return sign_of(det3(w[a], w[b], w[d]));
  });
}

/// Rationals on both sides of mu* and beyond: 0, the refined interval ends, mu* +- 1/1000, upper, 2 upper.
std::vector<Q> probes(const CriticalFriction<Q>& r) {
  std::vector<Q> out{Q(0), r.upper, Q(2) * r.upper, Q(1) / Q(7), Q(1), Q(3)};
  if (r.kind == Kind::none) return out;
  RealRoot<Q> m = r.mu_star;
  m.refine_to(Q(1) / Q(1 << 16));
  for (const Q& x : {m.lo, m.hi, Q(m.lo - Q(1) / Q(1000)), Q(m.hi + Q(1) / Q(1000))})
    if (sign_of(x) != Sign::negative) out.push_back(x);
  return out;
}

std::string mu_bin(const CriticalFriction<Q>& r) {
  if (r.kind == Kind::none) return "mu* none";
  RealRoot<Q> m = r.mu_star;
  if (m.exact && sign_of(m.lo) == Sign::zero) return "mu* = 0";
  for (const auto& [p, q, name] : std::vector<std::tuple<int, int, const char*>>{
           {1, 10, "0 < mu* <= 1/10"}, {1, 2, "1/10 < mu* <= 1/2"}, {1, 1, "1/2 < mu* <= 1"}, {3, 1, "1 < mu* <= 3"}}) {
    RealRoot<Q> bound = RealRoot<Q>::rational(Q(p) / Q(q));
    if (compare(m, bound) != Comparison::larger) return name;
  }
  return "mu* > 3";
}

// ------------------------------------------------------------------ checks

/// F.two_finger: Nguyen's criterion equals the exact wrench test.
Outcome check_two_finger(const json& q) {
  FrictionQuery f = read_query(q);
  if (f.contacts.size() != 2) return not_met("not two contacts");
  bool fc = is_force_closure(f.contacts, f.mu);
  bool nguyen = nguyen_two_finger(f.contacts[0], f.mu[0], f.contacts[1], f.mu[1]);
  Outcome o = met(fc == nguyen, {{"force_closure", fc}, {"nguyen", nguyen}, {"oracle", {{"force_closure", fc}}}});
  o.tags.push_back(fc ? "force closure" : "not force closure");
  for (std::size_t a = 0; a < 2; ++a) {
    auto b = boundary_mu(f.contacts[a], f.contacts[1 - a].point);
    if (b && *b == f.mu[a] && sign_of(f.mu[a]) == Sign::positive) o.tags.push_back("mu at its boundary");
  }
  if (sign_of(f.mu[0]) == Sign::zero || sign_of(f.mu[1]) == Sign::zero) o.tags.push_back("a frictionless finger");
  return o;
}

/// F.monotone: closure at mu iff mu > mu* (or mu == mu* and closure there), at
/// rationals on both sides of mu* and beyond; monotone over the sorted probes;
/// closure at a positive mu* is false (an open condition); the sign-only test
/// agrees with the wrench test at every probe.
Outcome check_monotone(const json& q) {
  FrictionQuery f = read_query(q);
  CriticalFriction<Q> r = critical_friction(f.contacts);
  std::vector<Q> p = probes(r);
  std::sort(p.begin(), p.end());
  std::string why;
  bool previous = false;
  for (const Q& mu : p) {
    if (why.empty()) why = disagreement(f.contacts, r, mu);
    bool fc = is_force_closure_shared(f.contacts, mu);
    if (why.empty() && previous && !fc) why = "closure lost at larger mu = " + to_json(mu).get<std::string>();
    if (why.empty() && signs_only(f.contacts, mu) != fc)
      why = "the sign-only test disagrees at mu = " + to_json(mu).get<std::string>();
    previous = fc;
  }
  bool positive = r.kind != Kind::none && !(r.mu_star.exact && sign_of(r.mu_star.lo) == Sign::zero);
  if (why.empty() && positive && r.force_closure_at_mu_star) why = "force closure at a positive mu*";
  Outcome o = met(why.empty(), {{"critical", critical_json(r)}, {"oracle", critical_json(r)}});
  if (!why.empty()) o.witness["why"] = why;
  if (r.kind == Kind::none) o.tags.push_back("mu* none");
  else if (r.kind == Kind::algebraic) o.tags.push_back("mu* algebraic");
  else if (positive) o.tags.push_back("mu* rational > 0");
  else o.tags.push_back(r.force_closure_at_mu_star ? "mu* = 0, closure at 0" : "mu* = 0, no closure at 0");
  return o;
}

/// grip.force_closure [with_friction]: the three-finger grip (P, Q, the
/// tracking finger at M, force lines concurrent at G) has a finite mu* and is
/// force closure at every probed mu > mu* and at none below.
Outcome check_grip_with_friction(const json& q) {
  auto grip = three_finger_grip(q);
  if (!grip) return not_met("the tracking foot M is off e_k");
  const Grip<Q>& g = grip->at.grip;
  const TrackingState<Q>& st = grip->state;
  const std::vector<PointContact<Q>>& c = grip->contacts;
  const ConvexPolygon<Q>& poly = g.polygon();
  CriticalFriction<Q> r = critical_friction(c);
  std::string why = r.kind == Kind::none ? "never force closure, whatever mu" : "";
  for (const Q& mu : probes(r))
    if (why.empty()) why = disagreement(c, r, mu);
  Outcome o = met(why.empty(), {{"critical", critical_json(r)},
                                {"contacts", json::array({to_json(c[0].point), to_json(c[1].point), to_json(c[2].point)})},
                                {"oracle", {{"M", to_json(st.M)}, {"G", to_json(st.G)}}}});
  if (!why.empty()) o.witness["why"] = why;
  std::string bin = mu_bin(r);
  o.tags.push_back(bin);
  if (r.kind == Kind::algebraic) o.tags.push_back("mu* algebraic");
  // Do the three normal forces alone positively span the plane (the
  // forces-only reading of section 1.1)? Then a pure moment is all friction must add.
  const Sign s1 = sign_of(cross(c[0].push, c[1].push)), s2 = sign_of(cross(c[1].push, c[2].push)),
             s3 = sign_of(cross(c[2].push, c[0].push));
  const bool span = s1 != Sign::zero && s1 == s2 && s2 == s3;
  if (bin != "mu* none")
    o.tags.push_back(std::string(span ? "normals span the plane" : "normals do not span") +
                     (bin == "mu* = 0" ? ", mu* = 0" : ", mu* > 0"));
  if (bin != "mu* none")
    o.tags.push_back(std::string(poly.size() == 3 ? "triangle" : "polygon") + (bin == "mu* = 0" ? ", mu* = 0" : ", mu* > 0"));
  mark_degeneracies(o, contact_degeneracies(poly, {g.P(), g.Q()}));
  return o;
}

/// F.frictionless_limit: with every mu = 0 the oracle's answer is byte for
/// byte the frictionless one, and the core agrees (closure, and mu* = 0 with
/// closure at 0 iff frictionless closure).
Outcome check_frictionless_limit(const json& q) {
  FrictionQuery f = read_query(q);
  json bare = q;
  for (auto& c : bare["contacts"]) c.erase("mu");
  std::string with_mu = io::answer(q).dump(), without = io::answer(bare).dump();
  bool fc = is_force_closure(f.contacts);
  bool fc_mu = is_force_closure(f.contacts, f.mu);
  CriticalFriction<Q> r = critical_friction(f.contacts);
  bool star_zero_closed = r.kind == Kind::rational && sign_of(r.mu_star.lo) == Sign::zero && r.force_closure_at_mu_star;
  Outcome o = met(with_mu == without && fc == fc_mu && star_zero_closed == fc,
                  {{"answer_with_mu", with_mu}, {"answer_without", without}, {"force_closure", fc},
                   {"oracle", {{"force_closure", fc}}}});
  o.tags.push_back(fc ? "force closure" : "not force closure");
  return o;
}

}  // namespace

std::vector<Claim> friction_claims() {
  using E = Expectation;
  std::vector<Claim> c;
  c.push_back({"F.two_finger", "nguyen",
               "two frictional fingers (own mu each) are force closure iff the segment between them lies strictly "
               "inside both friction cones (Nguyen), as the exact wrench test decides",
               "force_closure", E::holds, two_finger_query, check_two_finger,
               {"force closure", "not force closure", "mu at its boundary"}});
  c.back().headline = "Nguyen's criterion as stated, each finger with its own mu";
  c.push_back({"F.monotone", "critical_switch",
               "force closure is monotone in a shared mu and switches exactly at the computed mu* (closure iff mu > "
               "mu*, or mu = mu* and closure there; never at a positive mu*)",
               "critical_friction", E::holds, shared_mu_query, check_monotone,
               {"mu* none", "mu* rational > 0", "mu* algebraic"}});
  c.back().headline = "the only reading: monotone in mu, switching at the exact mu*";
  c.push_back({"grip.force_closure", "with_friction",
               "the three-finger grip (P, Q, tracking finger at the foot M of G; concurrent force lines) with one "
               "shared mu is force closure for every mu > mu* (a finite mu* exists) and for no mu < mu*",
               "track", E::to_find_out, [](Source& s) { return grip_query(s, "track", true); },
               check_grip_with_friction, {"mu* = 0", "polygon, mu* > 0"}});
  c.back().assesses_degeneracy = true;
  c.push_back({"F.frictionless_limit", "mu_zero",
               "with mu = 0 on every contact the force_closure answer is byte-identical to the frictionless one, "
               "and the frictional core test and mu* agree with it",
               "force_closure", E::holds, zero_mu_query, check_frictionless_limit,
               {"force closure", "not force closure"}});
  c.back().headline = "the only reading (SPEC 2e: mu = 0 is today's contact)";
  return c;
}

}  // namespace dexrot::claims
