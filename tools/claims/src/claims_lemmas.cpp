// claims_lemmas.cpp - the checks behind lemmas 1-2, corollaries 1.1 and 2.1
// and the force-closure claim (SPEC 2). Each check cites what it verifies.
#include "dexrot/claims/claim_kit.hpp"

#include <optional>

#include "dexrot/dual.hpp"
#include "dexrot/force_closure.hpp"

#include <CGAL/boost_mp.h>
#include <CGAL/Simple_cartesian.h>

namespace dexrot::claims {

using io::to_json;

namespace {

using K = CGAL::Simple_cartesian<Q>;
K::Point_2 cgal(const Pt& p) { return {p.x, p.y}; }

// ---------------------------------------------------------------- generation

json motion_query(Source& src) { return grip_query(src, "motion", false); }

json track_query(Source& src) {
  json q = grip_query(src, "track", true);
  q["t2"] = to_json(gen_half_tangent(src));  // a second pose (L2: D does not move)
  return q;
}

/// A track query plus a pusher: body edge parameter sC on e_k. One case in
/// three puts the pusher exactly at the tracking foot M (when M is on e_k),
/// so the concurrent (rest) case is reached.
json pusher_query(Source& src) {
  json q = grip_query(src, "track", true);
  Q sC = gen_unit_parameter(src);
  if (src.one_in(3)) {
    Grip<Q> g = io::grip_from_query<Q>(q);
    auto st = tracking_state(g, static_cast<std::size_t>(io::index_field(q, "k")), g.pose_at(io::rational_field<Q>(q, "t")));
    if (in_unit_interval(st.s_M)) sC = st.s_M;
  }
  q["sC"] = to_json(sC);
  return q;
}

/// k frictionless contacts on random edges of a random polygon (op force_closure).
json contacts_query(Source& src, std::size_t count) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  json contacts = json::array();
  std::size_t first = src.pick(poly.size());
  for (std::size_t c = 0; c < count; ++c) {
    // Spread over distinct edges when the choice is 0 (edge first + c).
    std::size_t edge = (first + c + src.pick(poly.size())) % poly.size();
    contacts.push_back({{"edge", edge}, {"point", to_json(poly.edge_point(edge, gen_unit_parameter(src)))}});
  }
  return {{"op", "force_closure"}, {"polygon", to_json(verts)}, {"contacts", contacts}};
}

// ------------------------------------------------------------------ helpers

/// P stays on the moved line of e_i and Q on that of e_j under pose (R, u).
bool keeps_contacts(const Grip<Q>& g, const Rotation<Q>& R, const Vec2<Q>& u, json* residuals = nullptr) {
  const auto& poly = g.polygon();
  auto residual = [&](std::size_t e, const Pt& C) {
    return cross(R.apply(poly.direction(e)), C - (R.apply(poly.vertex(e)) + u));
  };
  Q rP = residual(g.i(), g.P()), rQ = residual(g.j(), g.Q());
  if (residuals) *residuals = {{"P", to_json(rP)}, {"Q", to_json(rQ)}};
  return sign_of(rP) == Sign::zero && sign_of(rQ) == Sign::zero;
}

// ------------------------------------------------------------------- checks

// L1.unique_motion: the 2x2 system of grip.hpp has determinant det(n_i, n_j)
// != 0, and its solution keeps both contacts.
Outcome check_unique_motion(const json& q) {
  auto [g, t, pose] = grip_at(q);
  const auto& poly = g.polygon();
  Q det = cross(poly.outward_normal(g.i()), poly.outward_normal(g.j()));
  json res;
  bool keeps = keeps_contacts(g, pose.R, pose.u, &res);
  return met(keeps && sign_of(det) != Sign::zero,
             {{"u", to_json(pose.u)}, {"det", to_json(det)}, {"residuals", res}, {"oracle", {{"u", to_json(pose.u)}}}});
}

// L1.concyclic: X, P, G, Q on one circle with diameter XG: angles XPG and XQG
// are right (exact dot products), and CGAL's side_of_bounded_circle agrees.
Outcome check_concyclic(const json& q) {
  auto [g, t, pose] = grip_at(q);
  Pt X = g.corner(pose), G = g.grip_centre(pose);
  Q dP = dot(g.P() - X, g.P() - G), dQ = dot(g.Q() - X, g.Q() - G);
  bool holds = sign_of(dP) == Sign::zero && sign_of(dQ) == Sign::zero;
  Outcome o = met(holds, {{"X", to_json(X)}, {"G", to_json(G)}, {"dot_P", to_json(dP)}, {"dot_Q", to_json(dQ)},
                          {"oracle", {{"X", to_json(X)}, {"G", to_json(G)}}}});
  if (X == G) {
    o.tags.push_back("X == G");
  } else {
    bool on = CGAL::side_of_bounded_circle(cgal(X), cgal(G), cgal(g.P())) == CGAL::ON_BOUNDARY &&
              CGAL::side_of_bounded_circle(cgal(X), cgal(G), cgal(g.Q())) == CGAL::ON_BOUNDARY;
    o.holds = o.holds && on;
    o.witness["cgal_on_circle"] = on;
  }
  if (g.P() == X || g.Q() == X) o.tags.push_back("contact at X");
  return o;
}

// L1.printed_u: the translation printed in Lemma 1, with origin at A = X at the
// reference pose, q1 = Q, q2 = P. `which` picks the rotation matrix read into it.
enum class PrintedReading { printed_matrix, spec_rotation, corrected };

Outcome check_printed_u(const json& q, PrintedReading which) {
  auto [g, t, pose] = grip_at(q);
  Pt A = g.corner_body();  // = X at the reference pose
  if (g.P() == A || g.Q() == A) return not_met("P or Q at A: det(q1, q2) = 0 and the formula is undefined");
  Rotation<Q> R = pose.R;
  if (which == PrintedReading::printed_matrix) R = Rotation<Q>{R.c, -R.s};  // [[cos, sin], [-sin, cos]]
  Vec2<Q> u = which == PrintedReading::corrected ? corrected_translation(A, g.P(), g.Q(), R)
                                                 : printed_translation(A, g.P(), g.Q(), R);
  json res;
  bool keeps = keeps_contacts(g, R, u, &res);
  Outcome o = met(keeps, {{"R", {to_json(R.c), to_json(R.s)}},
                          {"u_formula", to_json(u)},
                          {"residuals", res},
                          {"oracle", {{"u", to_json(pose.u)}}}});
  if (which == PrintedReading::corrected) o.holds = keeps && u == pose.u;  // the same unique u as the core's
  if (sign_of(t) != Sign::zero) o.tags.push_back("t != 0");
  std::vector<std::string> deg = contact_degeneracies(g.polygon(), {g.P(), g.Q()});
  if (t == 1 || t == -1) deg.push_back("quarter turn");
  mark_degeneracies(o, deg);
  return o;
}

// C1.1.instant_centre: run Lemma 1 on dual numbers t + eps to get the exact
// velocity of every body point; the body point at G has velocity 0, and (so
// the check is not vacuous) the body point at X != G does not.
Outcome check_instant_centre(const json& q) {
  GripAt ga = grip_at(q);  // named members: clang 14 cannot capture structured bindings
  const Grip<Q>& g = ga.grip;
  const Q& t = ga.t;
  const Pose<Q>& pose = ga.pose;
  using D = Dual<Q>;
  const auto& poly = g.polygon();
  auto lift = [](const Vec2<Q>& v) { return Vec2<D>(D(v.x), D(v.y)); };
  Vec2<Q> ni = poly.outward_normal(g.i()), nj = poly.outward_normal(g.j());
  Rotation<D> R = rotation_from_half_tangent(D(t, Q(1)));
  Vec2<D> u = motion_translation(lift(ni), D(dot(ni, poly.vertex(g.i()))), lift(nj), D(dot(nj, poly.vertex(g.j()))),
                                 lift(g.P()), lift(g.Q()), R);
  auto velocity = [&](const Pt& plane_point) {
    Vec2<D> y = R.apply(lift(pose.to_body(plane_point))) + u;
    return Vec2<Q>(y.x.b, y.y.b);
  };
  Pt G = g.grip_centre(pose), X = g.corner(pose);
  Vec2<Q> vG = velocity(G), vX = velocity(X);
  bool holds = vG == Vec2<Q>() && (X == G || vX != Vec2<Q>());
  Outcome o = met(holds, {{"G", to_json(G)}, {"velocity_G", to_json(vG)}, {"velocity_X", to_json(vX)},
                          {"oracle", {{"G", to_json(G)}}}});
  if (X != G) o.tags.push_back("X != G");
  return o;
}

// L2.circle: D (foot of X on the tracking force line) is the same plane point
// at poses t and t2, lies on circle(X, P, G, Q), and |DM|^2 = dist(X_b, e_k)^2.
Outcome check_lemma2(const json& q) {
  auto [g, t, pose] = grip_at(q);
  std::size_t k = k_of(q, g);
  Q t2 = io::rational_field<Q>(q, "t2");
  auto s1 = tracking_state(g, k, pose), s2 = tracking_state(g, k, g.pose_at(t2));
  bool same_D = s1.D == s2.D;
  bool on_circle = sign_of(dot(s1.D - s1.X, s1.D - s1.G)) == Sign::zero;
  bool radius1 = squared_length(s1.D - s1.M) == s1.h2, radius2 = squared_length(s2.D - s2.M) == s2.h2;
  Outcome o = met(same_D && on_circle && radius1 && radius2,
                  {{"D_t", to_json(s1.D)}, {"D_t2", to_json(s2.D)}, {"DM2_t", to_json(squared_length(s1.D - s1.M))},
                   {"DM2_t2", to_json(squared_length(s2.D - s2.M))}, {"h2", to_json(s1.h2)},
                   {"oracle", {{"D", to_json(s1.D)}, {"M", to_json(s1.M)}, {"h2", to_json(s1.h2)}}}});
  if (t != t2) o.tags.push_back("t != t2");
  if (s1.D == s1.G) o.tags.push_back("D == G");
  return o;
}

/// Degeneracies of a grip instance: the polygon's, a fixed finger on a
/// vertex, the pusher (edge parameter sC, when given) at an end of its edge.
std::vector<std::string> grip_degeneracies(const Grip<Q>& g, std::optional<Q> sC = std::nullopt) {
  std::vector<std::string> deg = contact_degeneracies(g.polygon(), {g.P(), g.Q()});
  if (sC && (sign_of(*sC) == Sign::zero || *sC == 1)) deg.push_back("pusher on a vertex");
  return deg;
}

// C2.1.direction: the printed rule "clockwise iff the pusher lies left of the
// perpendicular from G to its edge" under two readings of "left", and the
// corrected rule; the motion sense is the sign of the pusher's torque about G.
// A third reading of "left": seen facing along the pusher's own force (from
// the edge into the body), which fixes the direction whatever side G is on.
enum class DirectionReading { from_G, from_edge, facing_push, corrected };

struct PusherAt {
  Pt G, M, C;
  Q torque, s_M, s_C;
  bool G_inside;  ///< G strictly on the polygon's side of the line of e_k
};

PusherAt pusher_at(const json& q, const GripAt& ga, std::size_t k) {
  const auto& poly = ga.grip.polygon();
  Q sC = io::rational_field<Q>(q, "sC");
  if (!in_unit_interval(sC))
    throw io::InputError(io::ErrorCode::not_on_edge, "the pusher's edge parameter sC must lie in [0, 1]");
  Pt C_body = poly.edge_point(k, sC);
  auto st = tracking_state(ga.grip, k, ga.pose);
  Vec2<Q> n = ga.pose.direction_to_plane(poly.outward_normal(k));
  return {st.G, st.M, ga.pose.to_plane(C_body), pusher_torque(ga.grip, k, C_body, ga.pose), st.s_M, sC,
          sign_of(dot(n, st.G - st.M)) == Sign::negative};
}

Outcome check_direction(const json& q, DirectionReading reading) {
  GripAt ga = grip_at(q);
  const std::size_t k = k_of(q, ga.grip);
  PusherAt p = pusher_at(q, ga, k);
  if (p.G == p.M && reading != DirectionReading::facing_push)
    return not_met("G lies on the edge line: the perpendicular from G has no direction");
  Sign sense = sign_of(p.torque);
  if (sense == Sign::zero) return not_met("the pusher is at M: no motion (C2.1.rest_iff_concurrent)");
  bool holds;
  if (reading == DirectionReading::corrected) {
    holds = (sense == Sign::positive) == (p.s_C > p.s_M);  // ccw iff the pusher is ahead of M along the edge
  } else if (reading == DirectionReading::facing_push) {
    // The pusher's force is the plane image of the inward normal -n_k; the
    // perpendicular from G onto the edge is the line through M along it.
    Vec2<Q> w = -ga.pose.direction_to_plane(ga.grip.polygon().outward_normal(k));
    bool left = sign_of(cross(w, p.C - p.M)) == Sign::positive;
    holds = left == (sense == Sign::negative);  // printed: clockwise iff left
  } else {
    Vec2<Q> w = reading == DirectionReading::from_G ? p.M - p.G : p.G - p.M;
    bool left = sign_of(cross(w, p.C - p.G)) == Sign::positive;
    holds = left == (sense == Sign::negative);  // printed: clockwise iff left
  }
  Outcome o = met(holds, {{"G", to_json(p.G)}, {"M", to_json(p.M)}, {"C", to_json(p.C)}, {"torque", to_json(p.torque)},
                          {"sense", sense == Sign::positive ? "ccw" : "cw"}, {"sM", to_json(p.s_M)}, {"sC", to_json(p.s_C)},
                          {"G_inside_edge_halfplane", p.G_inside},
                          {"oracle", {{"G", to_json(p.G)}, {"M", to_json(p.M)}, {"sM", to_json(p.s_M)}}}});
  o.tags.push_back(p.G == p.M ? "G on the edge line" : p.G_inside ? "G inside" : "G outside");
  mark_degeneracies(o, grip_degeneracies(ga.grip, p.s_C));
  return o;
}

// C2.1.rest_iff_concurrent: torque about G is zero iff the three force lines
// are concurrent (is_concurrent: a 3x3 determinant, independent of the torque).
Outcome check_rest(const json& q) {
  GripAt ga = grip_at(q);
  std::size_t k = k_of(q, ga.grip);
  PusherAt p = pusher_at(q, ga, k);
  Pt C_body = ga.grip.polygon().edge_point(k, p.s_C);
  bool concurrent = force_lines_concurrent(ga.grip, k, C_body, ga.pose);
  bool rest = sign_of(p.torque) == Sign::zero;
  Outcome o = met(rest == concurrent, {{"torque", to_json(p.torque)}, {"concurrent", concurrent},
                                       {"oracle", {{"G", to_json(p.G)}, {"M", to_json(p.M)}}}});
  o.tags.push_back(concurrent ? "concurrent" : "not concurrent");
  return o;
}

// grip.force_closure: exact positive-span tests of frictionless wrenches.
std::vector<Wrench<Q>> wrenches_of(const json& q) {
  std::vector<Wrench<Q>> w;
  for (const auto& c : io::contacts_field<Q>(q, io::polygon_field<Q>(q))) w.push_back(contact_wrench(c));
  return w;
}

json wrench_witness(const std::vector<Wrench<Q>>& w, const std::optional<Wrench<Q>>& y) {
  json out = {{"wrenches", json::array()}, {"force_closure", !y.has_value()}};
  for (const auto& v : w) out["wrenches"].push_back(to_json(v));
  if (y) out["unresisted"] = to_json(*y);
  out["oracle"] = {{"force_closure", !y.has_value()}};
  return out;
}

/// y is a valid certificate: nonzero and y . w >= 0 for every wrench.
bool certifies(const std::optional<Wrench<Q>>& y, const std::vector<Wrench<Q>>& w) {
  if (!y) return true;
  if (sign_of((*y)[0]) == Sign::zero && sign_of((*y)[1]) == Sign::zero && sign_of((*y)[2]) == Sign::zero) return false;
  for (const auto& v : w)
    if (sign_of(dot3(*y, v)) == Sign::negative) return false;
  return true;
}

Outcome check_three_never(const json& q) {
  auto w = wrenches_of(q);
  auto y = unresisted_direction(w);
  Outcome o = met(y.has_value() && certifies(y, w), wrench_witness(w, y));
  o.tags.push_back(wrench_rank(w) == 3 ? "rank 3" : "rank < 3");
  return o;
}

Outcome check_four_sometimes(const json& q) {
  auto w = wrenches_of(q);
  auto y = unresisted_direction(w);
  bool fc = !y.has_value();
  bool agree = fc == positively_spans_four(std::array<Wrench<Q>, 4>{w[0], w[1], w[2], w[3]});
  Outcome o = met(agree && certifies(y, w), wrench_witness(w, y));
  o.witness["cofactor_test"] = positively_spans_four(std::array<Wrench<Q>, 4>{w[0], w[1], w[2], w[3]});
  o.tags.push_back(fc ? "force closure" : "not force closure");
  return o;
}

/// The abstract's reading: the three-finger equilibrium grip (P, Q and the
/// tracking finger at M, force lines concurrent at G) is force closure.
Outcome check_three_finger_grip_printed(const json& q) {
  auto grip = three_finger_grip(q);
  if (!grip) return not_met("the tracking foot M is off e_k");
  const Grip<Q>& g = grip->at.grip;
  const TrackingState<Q>& st = grip->state;
  const std::vector<PointContact<Q>>& c = grip->contacts;
  std::vector<Wrench<Q>> w;
  for (const auto& x : c) w.push_back(contact_wrench(x));
  auto y = unresisted_direction(w);
  Outcome o = met(!y.has_value(), wrench_witness(w, y));
  o.witness["oracle"] = {{"M", to_json(st.M)}, {"G", to_json(st.G)}};
  mark_degeneracies(o, grip_degeneracies(g, st.s_M));
  return o;
}

// The abstract's own definition (section 1.1): "force closure if an arbitrary
// force can be exerted on the object through the set of contacts". Read with
// forces only (no torque): the three contact forces (inward normals at P, Q
// and M) positively span the plane, i.e. the three cross products of
// consecutive normals have one strict sign. The paper's grip is a triangle's
// (section 2.1: "for now, we restrict ourselves to triangles").
Outcome check_three_finger_grip_forces(const json& q, bool triangles_only) {
  auto [g, t, pose] = grip_at(q);
  std::size_t k = k_of(q, g);
  const auto& poly = g.polygon();
  if (triangles_only && poly.size() != 3) return not_met("not a triangle (the paper's grip is a triangle's)");
  auto st = tracking_state(g, k, pose);
  if (!in_unit_interval(st.s_M)) return not_met("the tracking foot M is off e_k");
  Vec2<Q> a = -pose.direction_to_plane(poly.outward_normal(g.i())), b = -pose.direction_to_plane(poly.outward_normal(g.j())),
          c = -pose.direction_to_plane(poly.outward_normal(k));
  const Sign s1 = sign_of(cross(a, b)), s2 = sign_of(cross(b, c)), s3 = sign_of(cross(c, a));
  const bool spans = s1 != Sign::zero && s1 == s2 && s2 == s3;
  Outcome o = met(spans, {{"forces", to_json(std::vector<Vec2<Q>>{a, b, c})},
                          {"cross_signs", {to_int(s1), to_int(s2), to_int(s3)}},
                          {"oracle", {{"M", to_json(st.M)}, {"G", to_json(st.G)}}}});
  o.tags.push_back(poly.size() == 3 ? "triangle" : "polygon");
  mark_degeneracies(o, grip_degeneracies(g, st.s_M));
  return o;
}

}  // namespace

std::vector<Claim> lemma_claims() {
  using E = Expectation;
  std::vector<Claim> c;
  c.push_back({"L1.unique_motion", "lemma1", "for every rational rotation exactly one translation keeps P on line e_i and Q on line e_j",
               "motion", E::holds, motion_query, check_unique_motion});
  c.back().headline = "the only reading";
  c.push_back({"L1.concyclic", "lemma1", "X, P, G, Q lie on one circle and XG is a diameter", "motion", E::holds,
               motion_query, check_concyclic, {"contact at X"}});
  c.back().headline = "the only reading";
  c.push_back({"L1.printed_u", "printed_R",
               "the printed u with the printed matrix R = [[cos, sin], [-sin, cos]] keeps the contacts", "motion", E::fails,
               motion_query, [](const json& q) { return check_printed_u(q, PrintedReading::printed_matrix); }});
  c.back().found = Found::fails;
  c.push_back({"L1.printed_u", "ccw_R",
               "the printed u with the counterclockwise R of SPEC 1 keeps the contacts", "motion", E::fails, motion_query,
               [](const json& q) { return check_printed_u(q, PrintedReading::spec_rotation); }});
  c.back().found = Found::fails;
  c.back().headline =
      "the printed formula with SPEC's counterclockwise rotation; with the printed matrix it fails too";
  c.push_back({"L1.printed_u", "corrected",
               "corrected u = det(Rq1,q1)/det(q1,q2) Rq2 + det(Rq2,q2)/det(q2,q1) Rq1 keeps the contacts (and is the core's u)",
               "motion", E::holds, motion_query, [](const json& q) { return check_printed_u(q, PrintedReading::corrected); },
               {"t != 0"}});
  for (auto& x : c)
    if (x.id == "L1.printed_u") x.assesses_degeneracy = true;
  c.push_back({"C1.1.instant_centre", "dual_numbers", "the exact velocity (d/dt) of the body point at G is zero", "motion",
               E::holds, motion_query, check_instant_centre, {"X != G"}});
  c.back().headline = "the only reading";
  c.push_back({"L2.circle", "lemma2",
               "D is the same point at every pose, on circle(X,P,G,Q), and |DM|^2 = dist(X, line e_k)^2", "track", E::holds,
               track_query, check_lemma2, {"t != t2"}});
  c.back().headline = "the only reading";
  c.push_back({"C2.1.direction", "left_seen_from_G",
               "clockwise iff the pusher is left of the perpendicular from G, seen from G towards the edge", "track",
               E::to_find_out, pusher_query, [](const json& q) { return check_direction(q, DirectionReading::from_G); },
               {"G inside", "G outside"}});
  c.back().found = Found::fails;
  c.push_back({"C2.1.direction", "left_seen_from_edge",
               "clockwise iff the pusher is left of the perpendicular from G, seen from the edge towards G", "track",
               E::to_find_out, pusher_query, [](const json& q) { return check_direction(q, DirectionReading::from_edge); },
               {"G inside", "G outside"}});
  c.back().found = Found::fails;
  c.push_back({"C2.1.direction", "left_facing_push",
               "clockwise iff the pusher is left of the perpendicular from G, seen facing along the pusher's force "
               "(from the edge into the body)",
               "track", E::to_find_out, pusher_query,
               [](const json& q) { return check_direction(q, DirectionReading::facing_push); }, {"G inside", "G outside"}});
  c.back().headline =
      "'left' seen facing along the pusher's force: the one reading that does not depend on where G "
      "lies";
  c.push_back({"C2.1.direction", "corrected",
               "counterclockwise iff the pusher is ahead of M along the edge (s_C > s_M), wherever G is", "track", E::holds,
               pusher_query, [](const json& q) { return check_direction(q, DirectionReading::corrected); },
               {"G inside", "G outside"}});
  c.push_back({"C2.1.rest_iff_concurrent", "torque", "the pusher's torque about G is zero iff the three force lines are concurrent",
               "track", E::holds, pusher_query, check_rest, {"concurrent", "not concurrent"}});
  c.back().headline = "the only reading";
  c.push_back({"grip.force_closure", "printed_three_finger_grip",
               "the three-finger equilibrium grip (P, Q, tracking finger at M) is force closure", "track", E::fails,
               [](Source& s) { return grip_query(s, "track", true); }, check_three_finger_grip_printed});
  c.back().found = Found::fails;
  c.push_back({"grip.force_closure", "force_only_triangle",
               "the paper's definition read with forces only: the three-finger grip of a triangle can exert an "
               "arbitrary force (its three contact forces positively span the plane)",
               "track", E::to_find_out, [](Source& s) { return grip_query(s, "track", true); },
               [](const json& q) { return check_three_finger_grip_forces(q, true); }, {"triangle"}});
  c.back().headline =
      "section 1.1 defines force closure as exerting an arbitrary force, and section 2.1 grips a "
      "triangle";
  c.push_back({"grip.force_closure", "force_only_polygon",
               "forces only, on any polygon: the three contact forces of the grip positively span the plane", "track",
               E::to_find_out, [](Source& s) { return grip_query(s, "track", true); },
               [](const json& q) { return check_three_finger_grip_forces(q, false); }});
  c.back().found = Found::fails;
  c.push_back({"grip.force_closure", "k3_never", "no 3 frictionless contacts are force closure (certificate checked)",
               "force_closure", E::holds, [](Source& s) { return contacts_query(s, 3); }, check_three_never, {"rank 3"}});
  c.push_back({"grip.force_closure", "k4_sometimes",
               "4 frictionless contacts are sometimes force closure (two exact tests agree)", "force_closure", E::holds,
               [](Source& s) { return contacts_query(s, 4); }, check_four_sometimes,
               {"force closure", "not force closure"}});
  for (auto& x : c)
    if (x.id == "C2.1.direction" || x.id == "grip.force_closure") x.assesses_degeneracy = x.op == "track";
  return c;
}


}  // namespace dexrot::claims
