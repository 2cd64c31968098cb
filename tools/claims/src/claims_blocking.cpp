// claims_blocking.cpp - Definitions 1-2, lemmas 3-5, the theorem's bound and
// the step angle (SPEC 2). The blocked starting configurations of L5 and
// T.step_angle are built directly from the regions (random grips would almost
// never be blocked); L4 starts are built by rotating a blocked configuration
// back along its own motion, so every start has |PQ| in Delta_{r1,r2}.
#include "dexrot/claims/claim_kit.hpp"

#include "dexrot/bracket.hpp"
#include "dexrot/containing.hpp"
#include "dexrot/decide.hpp"
#include "dexrot/events.hpp"
#include "dexrot/io/ops_blocking.hpp"

namespace dexrot::claims {

using io::to_json;

namespace {

// ---------------------------------------------------------------- helpers

json sense_json(Sense s) { return s == Sense::ccw ? "ccw" : "cw"; }

/// The event as the oracle's `reach` op reports it.
json event_json(const TrackingEvent<Q>& ev) {
  json j = {{"event", std::string(event_name(ev.kind))}};
  if (ev.kind == EventKind::leaves) j["contact"] = std::string(contact_name(ev.contact));
  if (ev.rotation) j["rotation"] = to_json(*ev.rotation);
  return j;
}

/// An edge triple with candidate blocking regions, scanning all triples from
/// a random offset; std::nullopt when the polygon has none.
std::optional<EdgeTriple> gen_region_triple(Source& src, const ConvexPolygon<Q>& poly, bool grip_ij = false) {
  const std::size_t n = poly.size(), total = n * n * n;
  const std::size_t offset = src.pick(total);
  for (std::size_t a = 0; a < total; ++a) {
    std::size_t code = (offset + a) % total;
    EdgeTriple t{code / (n * n), (code / n) % n, code % n};
    if (t.i == t.j || t.j == t.k || t.i == t.k) continue;
    if (grip_ij && poly.edges_parallel(t.i, t.j)) continue;  // the fingers on e_i, e_j need a grip centre
    if (blocking_regions(poly, (long long)t.i, (long long)t.j, (long long)t.k)) return t;
  }
  return std::nullopt;
}

/// A point of r2 at fraction lambda of [lo, hi].
Pt region_point(const ConvexPolygon<Q>& poly, const BlockingRegions<Q>& r, const Q& lambda) {
  return poly.edge_point(r.j, r.r2.lo + (r.r2.hi - r.r2.lo) * lambda);
}

/// Runs the motion; an error from an invalid start (a contact off its edge,
/// P == Q) means the instance does not meet the hypothesis.
std::optional<TrackingEvent<Q>> event_of(const json& q, std::string* why) {
  try {
    return io::with_input_errors([&] {
      Grip<Q> g = io::grip_from_query<Q>(q);
      return first_event(g, k_of(q, g), io::sense_field(q));
    });
  } catch (const io::InputError& e) {
    if (e.code() != io::ErrorCode::not_on_edge && e.code() != io::ErrorCode::degenerate &&
        e.code() != io::ErrorCode::parallel_edges)
      throw;
    *why = e.what();
    return std::nullopt;
  }
}

json reach_query(const std::vector<Pt>& verts, const EdgeTriple& t, const Pt& P, const Pt& Q, Sense sense) {
  return {{"op", "reach"}, {"polygon", to_json(verts)}, {"i", t.i}, {"j", t.j}, {"k", t.k},
          {"P", to_json(P)},  {"Q", to_json(Q)},         {"sense", sense_json(sense)}};
}

std::vector<Pt> vertices_of(const ConvexPolygon<Q>& poly) { return poly.vertices(); }

// ------------------------------------------------------------ D1, D2

json regions_query(Source& src) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  EdgeTriple t;
  if (auto found = gen_region_triple(src, poly)) {
    t = *found;
  } else {
    EdgeChoice e = gen_edges(src, poly);
    t = {e.i, e.j, e.k};
  }
  return {{"op", "regions"}, {"polygon", to_json(verts)}, {"i", t.i}, {"j", t.j}, {"k", t.k}};
}

struct RegionsAt {
  ConvexPolygon<Q> poly;
  EdgeTriple t;
  std::optional<BlockingRegions<Q>> r;
};

RegionsAt regions_at(const json& q) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  long long i = io::index_field(q, "i"), j = io::index_field(q, "j"), k = io::index_field(q, "k");
  auto r = blocking_regions(poly, i, j, k);
  return {poly, {std::size_t(i), std::size_t(j), std::size_t(k)}, r};
}

/// The foot parameters of body point V on e_i and e_k (computed with the
/// generic foot construction, not regions.hpp's affine formulas).
std::pair<Q, Q> foot_parameters(const ConvexPolygon<Q>& poly, const EdgeTriple& t, const Pt& V) {
  return {poly.edge_parameter(t.i, foot(V, poly.edge_line(t.i))), poly.edge_parameter(t.k, foot(V, poly.edge_line(t.k)))};
}

bool in_r2(const ConvexPolygon<Q>& poly, const EdgeTriple& t, const Q& s) {
  auto [a, b] = foot_parameters(poly, t, poly.edge_point(t.j, s));
  return in_unit_interval(s) && in_unit_interval(a) && in_unit_interval(b);
}

// D1.regions: U1V1, U2V2 perpendicular to e_i, V1W1, V2W2 perpendicular to
// e_k, every point on its edge, and maximal: at each end of r2 that is not an
// end of e_j some foot parameter is exactly 0 or 1 and leaves [0, 1] just
// beyond (affine, so then every point beyond fails).
Outcome check_regions(const json& q) {
  RegionsAt ra = regions_at(q);
  if (!ra.r) {
    // Not existing must mean: r2 has no two points (test the ends and middle of e_j).
    Outcome o = not_met("no candidate blocking regions for this triple");
    o.tags.push_back("none");
    return o;
  }
  const auto& r = *ra.r;
  const auto& poly = ra.poly;
  Vec2<Q> di = poly.direction(r.i), dk = poly.direction(r.k);
  bool perp = sign_of(dot(r.V1 - r.U1, di)) == Sign::zero && sign_of(dot(r.V2 - r.U2, di)) == Sign::zero &&
              sign_of(dot(r.W1 - r.V1, dk)) == Sign::zero && sign_of(dot(r.W2 - r.V2, dk)) == Sign::zero;
  bool on_edges = poly.on_edge(r.i, r.U1) && poly.on_edge(r.i, r.U2) && poly.on_edge(r.j, r.V1) &&
                  poly.on_edge(r.j, r.V2) && poly.on_edge(r.k, r.W1) && poly.on_edge(r.k, r.W2);
  bool v1_nearer = squared_length(r.V1 - poly.vertex(r.j)) < squared_length(r.V2 - poly.vertex(r.j));
  auto maximal_end = [&](const Q& s, int outward) {
    if ((outward < 0 && sign_of(s) == Sign::zero) || (outward > 0 && s == 1)) return true;  // the end of e_j itself
    Q eps = (r.r2.hi - r.r2.lo) / 1024;
    Q beyond = s + (outward > 0 ? eps : Q(-eps));
    if (outward < 0 && beyond < 0) beyond = Q(0);
    if (outward > 0 && beyond > 1) beyond = Q(1);
    auto [a, b] = foot_parameters(poly, ra.t, poly.edge_point(r.j, s));
    bool tight = sign_of(a) == Sign::zero || a == 1 || sign_of(b) == Sign::zero || b == 1;
    return tight && !in_r2(poly, ra.t, beyond);
  };
  bool maximal = maximal_end(r.r2.lo, -1) && maximal_end(r.r2.hi, +1);
  Outcome o = met(perp && on_edges && v1_nearer && maximal,
                  {{"r2", {to_json(r.r2.lo), to_json(r.r2.hi)}}, {"perpendicular", perp}, {"on_edges", on_edges},
                   {"V1_nearer_vj", v1_nearer}, {"maximal", maximal},
                   {"oracle", {{"exists", true}, {"r2", json::array({to_json(r.V1), to_json(r.V2)})}}}});
  o.tags.push_back(sign_of(r.r2.lo) == Sign::positive || r.r2.hi < 1 ? "clipped" : "whole edge");
  return o;
}

// D2.distances: the distance ranges are exactly {dist(V, e_i) : V in r2} and
// {dist(V, e_k) : V in r2}: the endpoint values are attained at V1, V2, and the
// squared distance of an interior point of r2 lies between them.
Outcome check_distances(const json& q) {
  RegionsAt ra = regions_at(q);
  if (!ra.r) return not_met("no candidate blocking regions for this triple");
  const auto& r = *ra.r;
  const auto& poly = ra.poly;
  auto d2 = [&](std::size_t e, const Pt& V) { return squared_distance(V, poly.edge_line(e)); };
  bool ends = r.delta12[0] == d2(r.i, r.V1) && r.delta12[1] == d2(r.i, r.V2) && r.delta23[0] == d2(r.k, r.V1) &&
              r.delta23[1] == d2(r.k, r.V2);
  bool inside = true;
  for (int m = 1; m < 8; ++m) {
    Pt V = region_point(poly, r, Q(m, 8));
    inside = inside && in_distance_range(r.delta12, d2(r.i, V)) && in_distance_range(r.delta23, d2(r.k, V));
  }
  return met(ends && inside, {{"delta12", to_json(r.delta12)}, {"delta23", to_json(r.delta23)},
                              {"oracle", {{"delta12", to_json(r.delta12)}, {"delta23", to_json(r.delta23)}}}});
}

// -------------------------------------------- D1.acute_exists (section 2.3)

/// "In particular, r1, r2 and r3 exist if e_i, e_j is acute": the wedge of
/// lines e_i, e_j that holds the polygon has an acute angle at their corner.
bool acute_pair(const ConvexPolygon<Q>& poly, std::size_t i, std::size_t j) {
  if (poly.edges_parallel(i, j)) return false;
  Pt X = intersect(poly.edge_line(i), poly.edge_line(j));
  auto ray = [&](std::size_t e) {
    return sign_of(poly.edge_parameter(e, X)) != Sign::positive ? poly.direction(e) : Vec2<Q>(-poly.direction(e));
  };
  return sign_of(dot(ray(i), ray(j))) == Sign::positive;
}

enum class AcuteReading { ordered_some_k, ordered_every_k, unordered_some_k, corner_some_k };

json acute_query(Source& src) {
  PolygonFamily f;
  std::vector<Pt> verts = gen_rational_polygon(src, &f);
  return {{"op", "decide"}, {"polygon", to_json(verts)}, {"family", family_name(f)}};
}

Outcome check_acute_exists(const json& q, AcuteReading reading) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  const std::size_t n = poly.size();
  auto exists = [&](std::size_t i, std::size_t j, std::size_t k) {
    return blocking_regions(poly, (long long)i, (long long)j, (long long)k).has_value();
  };
  std::size_t pairs = 0;
  json failing = nullptr;
  for (std::size_t i = 0; i < n && failing.is_null(); ++i)
    for (std::size_t j = 0; j < n && failing.is_null(); ++j) {
      if (i == j || !acute_pair(poly, i, j)) continue;
      const bool adjacent = j == (i + 1) % n || i == (j + 1) % n;
      if (reading == AcuteReading::corner_some_k && !adjacent) continue;  // an acute corner of the polygon
      ++pairs;
      bool some = false, every = true;
      for (std::size_t k = 0; k < n; ++k) {
        if (k == i || k == j) continue;
        bool either = reading == AcuteReading::unordered_some_k || reading == AcuteReading::corner_some_k;
        bool e = exists(i, j, k) || (either && exists(j, i, k));
        some = some || e;
        every = every && e;
      }
      bool ok = reading == AcuteReading::ordered_every_k ? every : some;
      if (!ok) failing = {i, j};
    }
  if (pairs == 0) return not_met(reading == AcuteReading::corner_some_k ? "no acute corner" : "no pair of edges with an acute wedge");
  Outcome o = met(failing.is_null(), {{"acute_pairs", pairs}, {"failing_pair", failing},
                                      {"oracle", {{"triples", RegionGraph<Q>(poly).nodes().size()}}}});
  o.tags.push_back(n == 3 ? "triangle" : "polygon");
  mark_degeneracies(o, polygon_degeneracies(poly));
  return o;
}

// ------------------------------ L3.blocked_mechanics (the meaning of "blocked")

/// A blocked configuration of a region triple: V at fraction lambda of r2.
json blocked_query(Source& src) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  json q = {{"op", "regions"}, {"polygon", to_json(verts)}, {"i", 0}, {"j", 1}, {"k", 2}};
  if (auto t = gen_region_triple(src, poly, true))
    q.update({{"i", t->i}, {"j", t->j}, {"k", t->k}});
  q["lambda"] = to_json(gen_unit_parameter(src));
  return q;
}

/// "Blocked, i.e. f_3 can no longer cause motion by pushing": at the Definition
/// 1 configuration (fingers P on e_i, V on e_j, W on e_k, force lines
/// concurrent at V) a push of the pusher at W along -n_k is resisted by the
/// two fixed frictionless fingers with compressive forces: alpha (-n_i) +
/// beta (-n_j) = n_k has alpha, beta >= 0 (torques balance at V by
/// concurrency). A negative reaction means the body leaves that finger.
Outcome check_blocked_mechanics(const json& q, bool iff_containing = false) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  long long i = io::index_field(q, "i"), j = io::index_field(q, "j"), k = io::index_field(q, "k");
  auto r = blocking_regions(poly, i, j, k);
  if (!r) return not_met("no candidate blocking regions for (i, j, k)");
  if (poly.edges_parallel(std::size_t(i), std::size_t(j))) return not_met("e_i parallel to e_j");
  Q lambda = io::rational_field<Q>(q, "lambda");
  Pt V = region_point(poly, *r, lambda);
  Pt P = foot(V, poly.edge_line(std::size_t(i))), W = foot(V, poly.edge_line(std::size_t(k)));
  Vec2<Q> a = -poly.outward_normal(std::size_t(i)), b = -poly.outward_normal(std::size_t(j)),
          c = -poly.outward_normal(std::size_t(k));
  bool concurrent = sign_of(cross(a, V - P)) == Sign::zero && sign_of(cross(c, V - W)) == Sign::zero;
  Q D = cross(a, b);
  Q alpha = cross(Vec2<Q>(-c), b) / D, beta = cross(a, Vec2<Q>(-c)) / D;
  const bool compressive = concurrent && sign_of(alpha) != Sign::negative && sign_of(beta) != Sign::negative;
  // The corrected statement: compressive iff e_i, e_j, e_k bound a triangle
  // containing the polygon (their normals positively span), decided by the
  // independent code of containing.hpp.
  std::array<std::size_t, 3> sorted = {std::size_t(i), std::size_t(j), std::size_t(k)};
  std::sort(sorted.begin(), sorted.end());
  const bool containing = normals_positively_span(poly, sorted[0], sorted[1], sorted[2]);
  Outcome o = met(iff_containing ? compressive == containing : compressive,
                  {{"V", to_json(V)}, {"alpha", to_json(alpha)}, {"beta", to_json(beta)},
                   {"containing_triangle", containing},
                   {"oracle", {{"exists", true}, {"r2_params", {to_json(r->r2.lo), to_json(r->r2.hi)}}}}});
  o.tags.push_back(containing ? "containing triple" : "not a containing triple");
  o.tags.push_back(sign_of(alpha) == Sign::negative  ? "P would pull"
                   : sign_of(beta) == Sign::negative ? "V would pull"
                                                     : "compressive");
  if (!compressive) o.tags.push_back(poly.size() == 3 ? "not compressive on a triangle" : "not compressive on a polygon");
  std::vector<std::string> deg = polygon_degeneracies(poly);
  if (P == V || V == W) deg.push_back("two fingers coincide");
  if (lambda == 0 || lambda == 1) deg.push_back("start at an end of r2");
  if (sign_of(alpha) == Sign::zero || sign_of(beta) == Sign::zero) deg.push_back("a zero reaction");
  mark_degeneracies(o, deg);
  return o;
}

// ------ L3.blocked_mechanics, the contacts maintained (Lemma 1's assumption)
//
// Lemma 1 moves the body with the fixed fingers' contacts maintained (two-
// sided). Read so, "blocked" is the kinematic fact that, with the three
// fingers held where they are at the blocked configuration, no motion keeps
// every contact. The motions keeping P (on e_i) and V (on e_j) are Lemma 1's,
// whose pose is affine in (cos theta, sin theta) (the translation solves a
// linear system in the rotated normals), so the pusher W's offset from the
// moved line e_k is f = alpha (cos theta - 1) + beta sin theta (f(0) = 0).
// beta = 0 at the block: the instantaneous centre is G = V and VW is normal
// to e_k, so W's body point moves along e_k. Hence the three contacts are kept
// only at the block itself iff alpha != 0 (f = -2 alpha at a half turn). The
// sign of alpha says more: pushing W further inward by delta needs
// f = delta > 0 for some theta, possible iff alpha < 0; with alpha > 0 the
// push cannot move the body (blocked for a one-sided pusher too), which the
// check compares with the static reading (compressive reactions).

/// The pusher's offset from e_k at the pose of rotation R of the grip (P, V).
Q pusher_offset(const Grip<Q>& g, std::size_t k, const Pt& W, const Rotation<Q>& R) {
  const Pose<Q> pose = g.pose_for(R);
  const ConvexPolygon<Q>& poly = g.polygon();
  return dot(pose.direction_to_plane(poly.outward_normal(k)), W - pose.to_plane(poly.vertex(k)));
}

Outcome check_no_motion(const json& q) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  long long i = io::index_field(q, "i"), j = io::index_field(q, "j"), k = io::index_field(q, "k");
  auto r = blocking_regions(poly, i, j, k);
  if (!r) return not_met("no candidate blocking regions for (i, j, k)");
  if (poly.edges_parallel(std::size_t(i), std::size_t(j))) return not_met("e_i parallel to e_j");
  Q lambda = io::rational_field<Q>(q, "lambda");
  Pt V = region_point(poly, *r, lambda);
  Pt P = foot(V, poly.edge_line(std::size_t(i))), W = foot(V, poly.edge_line(std::size_t(k)));
  if (P == V) return not_met("P and V coincide at the corner: no grip");
  Grip<Q> g(poly, i, j, P, V);
  const std::size_t kk = std::size_t(k);
  if (sign_of(pusher_offset(g, kk, W, Rotation<Q>{})) != Sign::zero)
    throw std::logic_error("no_motion: the pusher is off e_k at the block");
  const Q f_half = pusher_offset(g, kk, W, Rotation<Q>{Q(-1), Q(0)}), f_quarter = pusher_offset(g, kk, W, Rotation<Q>{Q(0), Q(1)});
  const Q alpha = -f_half / 2, beta = f_quarter + alpha;  // f(quarter turn) = -alpha + beta
  if (sign_of(beta) != Sign::zero) throw std::logic_error("no_motion: the pusher's offset has a first-order term at the block");
  for (const Q& t : {Q(1, 3), Q(-2, 7)}) {  // the derivation, on exact samples of the motion
    const Rotation<Q> R = rotation_from_half_tangent(t);
    if (pusher_offset(g, kk, W, R) != alpha * (R.c - 1)) throw std::logic_error("no_motion: f is not alpha (cos - 1)");
  }
  // The static reading's reactions, for the comparison (check_blocked_mechanics).
  Vec2<Q> a = -poly.outward_normal(std::size_t(i)), b = -poly.outward_normal(std::size_t(j)),
          c = -poly.outward_normal(kk);
  Q D = cross(a, b);
  const bool compressive = sign_of(cross(Vec2<Q>(-c), b) / D) != Sign::negative && sign_of(cross(a, Vec2<Q>(-c)) / D) != Sign::negative;
  const Sign sa = sign_of(alpha);
  Outcome o = met(sa != Sign::zero, {{"V", to_json(V)}, {"alpha", to_json(alpha)}, {"compressive", compressive},
                                     {"oracle", {{"exists", true}, {"r2_params", {to_json(r->r2.lo), to_json(r->r2.hi)}}}}});
  o.tags.push_back(sa == Sign::positive ? "pushing further cannot move the body" : "pushing further turns the body");
  o.tags.push_back((sa == Sign::positive) == compressive ? "agrees with the static reading" : "differs from the static reading");
  o.tags.push_back(poly.size() == 3 ? "triangle" : "polygon");
  std::vector<std::string> deg = polygon_degeneracies(poly);
  if (V == W) deg.push_back("two fingers coincide");
  if (lambda == 0 || lambda == 1) deg.push_back("start at an end of r2");
  mark_degeneracies(o, deg);
  return o;
}

// ---------------- L3.blocked_mechanics, kinematic: does the push still move the body?
//
// The tracking motion is Lemma 1's one-parameter motion with the pusher kept at
// the foot M of G on e_k (force lines concurrent). In the body frame the grip
// centre G_b turns about the corner X of e_i, e_j at constant distance, by the
// body's own rotation: G_b(theta) - X = Rot(theta) (G_b(0) - X) (MODEL.md
// section 16; proofs/blocked_kinematics_test.cpp). The pusher's place on its
// edge, s_M = projection of G_b on e_k, is therefore a sinusoid in theta whose
// turning points are where X G_b is parallel to e_k. Advancing the pusher one
// way drives the body exactly as long as s_M is monotone.
//  push_moves_before       from the start to the block s_M has no turning
//                          point: pushing one way drives the body to the block;
//  push_further_no_motion  at the block s_M turns, so advancing the pusher
//                          further cannot continue the motion ("f_3 can no
//                          longer cause motion by pushing", read kinematically).
// Every decision is cross-checked on exact rational samples of the motion
// (s_M at the start, before and after the block, contacts on their edges), so
// the derivation is tested on every case; a contradiction is a logic_error.

json l4_query(Source& src);

/// The angle from direction a to direction b, turning in `sense`, in [0, 2 pi).
AngleValue<Q> turn_between(const Vec2<Q>& a, const Vec2<Q>& b, Sense sense) {
  Q d = dot(a, b), c = cross(a, b);
  return AngleValue<Q>::from_direction(Vec2<Q>(d, sense == Sense::ccw ? c : Q(-c)));
}

enum class PushReading { moves_before, further_no_motion };

Outcome check_push_motion(const json& q, PushReading reading) {
  std::string why;
  auto ev = event_of(q, &why);
  if (!ev) return not_met(why);
  Grip<Q> g = io::grip_from_query<Q>(q);
  const ConvexPolygon<Q>& poly = g.polygon();
  const std::size_t k = k_of(q, g);
  const Sense sense = io::sense_field(q);
  if (ev->kind != EventKind::blocked_j && ev->kind != EventKind::blocked_i)
    return not_met(ev->kind == EventKind::tie ? "the block ties with another event (a contact at an end of its edge)"
                                              : "the motion ends with a contact leaving its edge, not blocked");
  if (ev->start_blocked_i || ev->start_blocked_j) return not_met("the start is already blocked");
  if (!ev->t.is_finite() || !ev->angle) return not_met("the block is at a half turn (t infinite)");
  const Pose<Q> start = Pose<Q>::identity();
  const Vec2<Q> v0 = g.grip_centre(start) - g.corner_body();
  if (v0.x == 0 && v0.y == 0) return not_met("G at the corner X of e_i, e_j (no circle)");
  const Vec2<Q> d = poly.direction(k);
  const AngleValue<Q> block = sense == Sense::ccw ? *ev->angle : -*ev->angle;  // |theta_b|
  // The turning points: where X G_b points along +d_k or -d_k, the first one
  // reached turning in `sense`; half a turn later the other.
  const AngleValue<Q> d_plus = turn_between(v0, d, sense), d_minus = turn_between(v0, -d, sense);
  const bool plus_first = compare(d_plus, d_minus) != Comparison::larger;
  const AngleValue<Q>& turning = plus_first ? d_plus : d_minus;
  const bool at_start = compare(turning, AngleValue<Q>::zero()) == Comparison::equal;
  // The turning point after the start (when the start itself is one, the next is half a turn on).
  const AngleValue<Q>& next = at_start ? (plus_first ? d_minus : d_plus) : turning;
  const Comparison vs_block = compare(next, block);
  // Samples: s_M at the start, at a rational t before the block and (when the
  // motion goes on monotonically) at a rational t after it.
  const Surd<Q>& tb = ev->t.value;
  const Q s0 = tracking_state(g, k, start).s_M;
  const Q t_before = rational_short_of(tb, 40), s_before = tracking_state(g, k, g.pose_at(t_before)).s_M;
  const Sign dir = sign_of(Q(s_before - s0));  // the way s_M moves before the block
  json witness = {{"theta_block", to_json(block)}, {"theta_turning", to_json(next)},
                  {"turning_direction", to_json(plus_first ? d : Vec2<Q>(-d))},
                  {"samples", {{{"t", "0"}, {"sM", to_json(s0)}}, {{"t", to_json(t_before)}, {"sM", to_json(s_before)}}}},
                  {"oracle", event_json(*ev)}};
  std::string stability_tag;
  if (vs_block == Comparison::larger) {
    // No turning point up to the block: s_M must move strictly one way.
    if (dir == Sign::zero) throw std::logic_error("push_motion: s_M constant before the block");
    // Stability (Corollary 2.1): a pusher displaced along +d_k from M turns the
    // body counterclockwise (torque |d_k|^2 > 0), so the foot follows it iff
    // s_M increases with the signed counterclockwise angle.
    const bool stable = dir == sense_sign(sense);
    witness["stable"] = stable;
    stability_tag = stable ? "driven stably" : "unstable equilibrium";
    // After the block, until the turning point: a rational t past it with every contact on its edge.
    bool found = false;
    for (int bits = 8; bits <= 64 && !found; bits += 8) {
      const Q t_after = rational_beyond(tb, bits);
      const Pose<Q> pose = g.pose_at(t_after);
      const Q sM = tracking_state(g, k, pose).s_M;
      const Q sP = poly.edge_parameter(g.i(), pose.to_body(g.P())), sQ = poly.edge_parameter(g.j(), pose.to_body(g.Q()));
      auto inside = [](const Q& x) { return sign_of(x) == Sign::positive && sign_of(Q(x - 1)) == Sign::negative; };
      const AngleValue<Q> a_after = AngleValue<Q>::from_half_tangent(t_after);
      const AngleValue<Q> turned = sense == Sense::ccw ? a_after : -a_after;
      if (!(inside(sP) && inside(sQ) && inside(sM) && compare(turned, next) == Comparison::smaller)) continue;
      if (sign_of(Q(sM - s_before)) != dir) throw std::logic_error("push_motion: s_M turned between samples");
      found = true;
      witness["samples"].push_back({{"t", to_json(t_after)}, {"sM", to_json(sM)}, {"sP", to_json(sP)}, {"sQ", to_json(sQ)}});
    }
    witness["continues_past_block"] = found;
  }
  bool holds = reading == PushReading::moves_before ? vs_block != Comparison::smaller : vs_block == Comparison::equal;
  Outcome o = met(holds, witness);
  o.tags.push_back(vs_block == Comparison::smaller ? "turns before the block"
                   : vs_block == Comparison::equal ? "turns at the block"
                                                   : "monotone past the block");
  o.tags.push_back(std::string("first event ") + std::string(event_name(ev->kind)));
  if (!stability_tag.empty()) o.tags.push_back(stability_tag);
  std::vector<std::string> deg = contact_degeneracies(poly, {g.P(), g.Q()});
  if (at_start) deg.push_back("start at a turning point");
  mark_degeneracies(o, deg);
  return o;
}

// ------------------------------------------------------------------- L3

// Lemma 3 reads: the triangle "reaches a configuration in which it is blocked".
// What "the sense that brings G to P" means is the crux, so there are readings:
//  printed_literal  clockwise with |PQ| < h_B, or counterclockwise with
//                   |PQ| < h_C: some blocked configuration comes first;
//  towards_target   the sense that reaches the Definition 1 configuration with
//                   G at the target (P: |PQ| < h_B; Q: |PQ| < h_C): G reaches it
//                   before anything else happens;
//  first_blocked    as towards_target, but only where that configuration is
//                   also the first blocked configuration of the motion (G does
//                   not pass the other finger first): then no contact leaves
//                   before it;
//  towards_target_acute, first_blocked_acute  the same on triangles with three
//                   acute angles;
//  acute_any_blocked  acute triangle, moving towards the target with |PQ|
//                   below its height: the body reaches SOME blocked
//                   configuration (at the target or at the other finger)
//                   before a contact leaves - the lemma's printed conclusion.
//  towards_any_blocked  the printed hypothesis (only A acute) with the sense
//                   that brings G to the target and the printed conclusion
//                   (some blocked configuration before a contact leaves): the
//                   fairest reading of the text.
enum class L3Reading {
  printed_literal,
  towards_target,
  towards_target_acute,
  acute_any_blocked,
  towards_any_blocked,
  first_blocked,
  first_blocked_acute
};

/// Triangle ABC (e0 = AB, e1 = BC, e2 = CA) with angle A acute; P strictly
/// inside AB, Q strictly inside CA, tracking on BC. The sense is random for
/// the literal reading, else the one that brings G to the target (P or Q).
json l3_query(Source& src, L3Reading reading) {
  bool acute = reading == L3Reading::first_blocked_acute || reading == L3Reading::towards_target_acute ||
               reading == L3Reading::acute_any_blocked;
  std::vector<Pt> tri = gen_triangle(src, AngleKind::acute, acute ? AngleKind::acute : AngleKind::any,
                                     acute ? AngleKind::acute : AngleKind::any);
  ConvexPolygon<Q> poly(tri);
  Pt P = poly.edge_point(0, gen_open_unit_parameter(src)), Qp = poly.edge_point(2, gen_open_unit_parameter(src));
  bool to_P = src.coin();
  Sense sense = src.coin() ? Sense::ccw : Sense::cw;
  if (reading != L3Reading::printed_literal) {
    Grip<Q> g(poly, 0, 2, P, Qp);
    if (auto s = sense_towards(g, to_P ? EventKind::blocked_i : EventKind::blocked_j)) sense = *s;
  }
  json q = reach_query(tri, {0, 2, 1}, P, Qp, sense);
  if (reading != L3Reading::printed_literal) q["target"] = to_P ? "P" : "Q";
  return q;
}

/// The first blocked candidate of the motion, leaves ignored.
EventKind first_blocked_kind(const Grip<Q>& g, std::size_t k, Sense sense) {
  for (const auto& c : all_candidate_events(g, k, sense))
    if (c.kind != EventKind::leaves) return c.kind;
  return EventKind::leaves;  // unreachable: both blocked events are always candidates
}

Outcome check_l3(const json& q, L3Reading reading) {
  Grip<Q> g = io::grip_from_query<Q>(q);
  const auto& poly = g.polygon();
  if (poly.size() != 3 || g.i() != 0 || g.j() != 2 || io::index_field(q, "k") != 1)
    return not_met("Lemma 3 is about a triangle with P on AB (e0), Q on CA (e2), tracking on BC (e1)");
  const Pt &A = poly.vertex(0), &B = poly.vertex(1), &C = poly.vertex(2);
  AngleKind kA = angle_kind(C, A, B), kB = angle_kind(A, B, C), kC = angle_kind(B, C, A);
  if (kA != AngleKind::acute) return not_met("angle A is not acute");
  bool acute = reading == L3Reading::first_blocked_acute || reading == L3Reading::towards_target_acute ||
               reading == L3Reading::acute_any_blocked;
  if (acute && (kB != AngleKind::acute || kC != AngleKind::acute))
    return not_met("the triangle is not acute");
  Q sP = poly.edge_parameter(0, g.P()), sQ = poly.edge_parameter(2, g.Q());
  if (!(sign_of(sP) == Sign::positive && sP < 1 && sign_of(sQ) == Sign::positive && sQ < 1))
    return not_met("P or Q not strictly inside its edge");
  Q sM = tracking_state(g, 1, g.pose_at(Q(0))).s_M;
  if (!(sign_of(sM) == Sign::positive && sM < 1)) return not_met("the tracking finger is not strictly inside BC");
  Q PQ2 = squared_length(g.Q() - g.P());
  Q hB2 = squared_distance(B, poly.edge_line(2)), hC2 = squared_distance(C, poly.edge_line(0));
  Sense sense = io::sense_field(q);
  json base = {{"PQ2", to_json(PQ2)}, {"hB2", to_json(hB2)}, {"hC2", to_json(hC2)}, {"sM0", to_json(sM)},
               {"angles", {angle_kind_name(kA), angle_kind_name(kB), angle_kind_name(kC)}}};
  std::vector<std::string> tags = {std::string("B ") + angle_kind_name(kB), std::string("C ") + angle_kind_name(kC)};
  EventKind want = EventKind::blocked_i;
  bool any_blocked = reading == L3Reading::printed_literal || reading == L3Reading::acute_any_blocked ||
                     reading == L3Reading::towards_any_blocked;
  if (reading == L3Reading::printed_literal) {
    if (!(sense == Sense::cw ? PQ2 < hB2 : PQ2 < hC2)) return not_met("height condition of the sense not met");
  } else {
    bool to_P = io::require_field(q, "target") == "P";
    want = to_P ? EventKind::blocked_i : EventKind::blocked_j;
    if (sense_towards(g, want) != sense) return not_met("the sense does not bring G to the target");
    if (!(to_P ? PQ2 < hB2 : PQ2 < hC2)) return not_met("|PQ| is not below the target's height");
    bool first = reading == L3Reading::first_blocked || reading == L3Reading::first_blocked_acute;
    if (first && first_blocked_kind(g, 1, sense) != want)
      return not_met("G passes the other finger before the target");
    tags.push_back(to_P ? "target P" : "target Q");
  }
  TrackingEvent<Q> ev = first_event(g, 1, sense);
  bool holds = any_blocked ? (reaches(ev, EventKind::blocked_i) || reaches(ev, EventKind::blocked_j)) : reaches(ev, want);
  base["oracle"] = event_json(ev);
  Outcome o = met(holds, base);
  o.tags = tags;
  // Degeneracies: a right angle, a start already blocked, an end in a tie.
  std::vector<std::string> deg;
  if (kB == AngleKind::right || kC == AngleKind::right) deg.push_back("right angle");
  if (ev.start_blocked_i || ev.start_blocked_j) deg.push_back("start already blocked");
  if (ev.kind == EventKind::tie) deg.push_back("events tie");
  mark_degeneracies(o, deg);
  return o;
}

// ------------------------------------------------------------------- L4

/// A start with |PQ| in Delta_{r1,r2}: the Definition 1 configuration of a
/// region triple (Q = V in r2, P = its foot U on e_i), moved by a rational
/// rotation t0 along its own two-finger motion and taken as the new reference
/// pose (the polygon is given in the plane frame of that pose).
json l4_query(Source& src) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  auto t = gen_region_triple(src, poly, true);
  if (!t) return reach_query(verts, {0, 1, 2}, poly.vertex(0), poly.vertex(2), Sense::ccw);  // hypothesis not met
  BlockingRegions<Q> r = *blocking_regions(poly, (long long)t->i, (long long)t->j, (long long)t->k);
  Pt V = region_point(poly, r, gen_unit_parameter(src));
  Pt U = foot(V, poly.edge_line(t->i));
  Q t0 = gen_nonzero_half_tangent(src, 4, 8);
  Grip<Q> blocked(poly, (long long)t->i, (long long)t->j, U, V);
  Pose<Q> pose = blocked.pose_at(t0);
  std::vector<Pt> moved;
  for (const auto& v : verts) moved.push_back(pose.to_plane(v));
  json q = reach_query(moved, *t, U, V, Sense::ccw);
  ConvexPolygon<Q> mpoly(moved);
  if (mpoly.on_edge(t->i, U) && mpoly.on_edge(t->j, V)) {
    Grip<Q> g(mpoly, (long long)t->i, (long long)t->j, U, V);
    if (auto s = sense_towards(g, EventKind::blocked_j)) q["sense"] = sense_json(*s);
  }
  q["construction"] = {{"t0", to_json(t0)}, {"V_body", to_json(V)}};
  return q;
}

Outcome check_l4(const json& q, bool any_blocked) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  long long i = io::index_field(q, "i"), j = io::index_field(q, "j"), k = io::index_field(q, "k");
  auto r = blocking_regions(poly, i, j, k);
  if (!r) return not_met("no candidate blocking regions for (i, j, k)");
  Pt P = io::point_field<Q>(q, "P"), Qp = io::point_field<Q>(q, "Q");
  Q d2 = squared_length(Qp - P);
  if (!in_distance_range(r->delta12, d2)) return not_met("|PQ| is not a candidate blocking distance");
  std::string why;
  auto ev = event_of(q, &why);
  if (!ev) return not_met(why);
  Grip<Q> g = io::grip_from_query<Q>(q);
  if (sense_towards(g, EventKind::blocked_j) != io::sense_field(q)) return not_met("the sense does not bring G to Q");
  bool blocked = reaches(*ev, EventKind::blocked_j) || (any_blocked && reaches(*ev, EventKind::blocked_i));
  Outcome o = met(blocked, {{"PQ2", to_json(d2)}, {"delta12", to_json(r->delta12)},
                                                       {"oracle", event_json(*ev)}});
  o.tags.push_back(std::string("first event ") + std::string(event_name(ev->kind)));
  o.tags.push_back(poly.size() == 3 ? "triangle" : "polygon");
  // Degeneracies: a finger on a vertex, |PQ| at an end of Delta, a start
  // already blocked, an end in a tie, perpendicular or parallel edges.
  std::vector<std::string> deg = contact_degeneracies(poly, {P, Qp});
  if (d2 == r->delta12[0] || d2 == r->delta12[1]) deg.push_back("distance at an end of Delta");
  if (ev->start_blocked_i || ev->start_blocked_j) deg.push_back("start already blocked");
  if (ev->kind == EventKind::tie) deg.push_back("events tie");
  mark_degeneracies(o, deg);
  return o;
}

// ------------------------------------------------------------- L5, T.step_angle

/// The blocked configuration of a linked pair (i, j, k) -> (j, k, l): V in
/// r2(i, j, k), W its foot on e_k. The query grips V (on e_j) and W (on e_k)
/// and tracks on e_l, in the sense that brings G to W.
json l5_query(Source& src) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  RegionGraph<Q> graph(poly);
  std::vector<std::pair<EdgeTriple, EdgeTriple>> links;
  for (const auto& [t, r] : graph.nodes())
    for (const auto& s : graph.successors(t))
      if (!poly.edges_parallel(s.i, s.j)) links.emplace_back(t, s);  // the next grip needs a grip centre
  if (links.empty()) return reach_query(verts, {0, 1, 2}, poly.vertex(0), poly.vertex(2), Sense::ccw);
  auto [from, to] = links[src.pick(links.size())];
  const BlockingRegions<Q>& r = *graph.regions(from);
  Pt V = region_point(poly, r, gen_unit_parameter(src));
  Pt W = foot(V, poly.edge_line(from.k));
  json q = reach_query(verts, to, V, W, Sense::ccw);
  if (V != W && !poly.edges_parallel(to.i, to.j)) {
    Grip<Q> g(poly, (long long)to.i, (long long)to.j, V, W);
    if (auto s = sense_towards(g, EventKind::blocked_j)) q["sense"] = sense_json(*s);
  }
  q["from"] = {from.i, from.j, from.k};
  return q;
}

struct ChainStart {
  std::optional<TrackingEvent<Q>> ev;
  Grip<Q> grip;
  std::size_t l;
};

/// Validates L5's hypothesis on a query: `from` = (i, j, k) has regions, the
/// grip is (j, k) with V on e_j, W = foot of V on e_k, V's foot on e_i on e_i
/// (the blocked configuration), |VW| in Delta_Omega, the sense towards W.
std::optional<ChainStart> chain_start(const json& q, std::string* why) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  if (!io::has_field(q, "from")) return (*why = "the polygon has no pair of linked triples", std::nullopt);
  const json& f = io::require_field(q, "from");
  if (!f.is_array() || f.size() != 3) io::throw_parse("from", "expected the triple [i, j, k]");
  long long fi = io::index_from_json(f[0], "from[0]"), fj = io::index_from_json(f[1], "from[1]"),
            fk = io::index_from_json(f[2], "from[2]");
  long long j = io::index_field(q, "i"), k = io::index_field(q, "j"), l = io::index_field(q, "k");
  if (fj != j || fk != k) throw io::InputError(io::ErrorCode::bad_index, "the grip's edges must be from[1], from[2]");
  auto r = blocking_regions(poly, fi, fj, fk);
  auto r_next = blocking_regions(poly, j, k, l);
  if (!r || !r_next) return (*why = "regions missing for one of the triples", std::nullopt);
  Pt V = io::point_field<Q>(q, "P"), W = io::point_field<Q>(q, "Q");
  Pt U = foot(V, poly.edge_line(std::size_t(fi)));
  if (!poly.on_edge(std::size_t(fj), V) || !poly.on_edge(std::size_t(fi), U) || W != foot(V, poly.edge_line(std::size_t(fk))) ||
      !poly.on_edge(std::size_t(fk), W))
    return (*why = "not the blocked configuration of from", std::nullopt);
  auto omega = lemma5_overlap(*r, *r_next);
  if (!omega || !in_distance_range(*omega, squared_length(W - V)))
    return (*why = "|VW| is not in Delta_Omega", std::nullopt);
  auto ev = event_of(q, why);
  if (!ev) return std::nullopt;
  Grip<Q> g = io::grip_from_query<Q>(q);
  if (sense_towards(g, EventKind::blocked_j) != io::sense_field(q))
    return (*why = "the sense does not bring G to the finger on e_k", std::nullopt);
  return ChainStart{ev, g, std::size_t(l)};
}

/// Degeneracies of an L5 start: the polygon's, a finger on a vertex, V at an
/// end of r2 (a region boundary), |VW| at an end of Delta_Omega.
std::vector<std::string> l5_degeneracies(const json& q) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  Pt V = io::point_field<Q>(q, "P"), W = io::point_field<Q>(q, "Q");
  std::vector<std::string> out = contact_degeneracies(poly, {V, W});
  const json& f = q.at("from");
  long long fi = f[0].get<long long>(), fj = f[1].get<long long>(), fk = f[2].get<long long>();
  long long l = io::index_field(q, "k");
  auto r = blocking_regions(poly, fi, fj, fk), rn = blocking_regions(poly, fj, fk, l);
  if (r) {
    Q s = poly.edge_parameter(std::size_t(fj), V);
    if (s == r->r2.lo || s == r->r2.hi) out.push_back("start at an end of r2");
    if (rn)
      if (auto omega = lemma5_overlap(*r, *rn)) {
        Q d2 = squared_length(W - V);
        if (d2 == (*omega)[0] || d2 == (*omega)[1]) out.push_back("distance at an end of Delta_Omega");
      }
  }
  return out;
}

/// L5.chain. Reading towards_next states the hypothesis the event simulation
/// needs and Lemma 5 does not: the pusher's start (the foot of G = V on e_l)
/// lies on the closed e_l. Reading any_pusher_start drops it: a start whose
/// pusher would be off its edge is a failure of the lemma as printed.
Outcome check_l5(const json& q, bool any_pusher_start) {
  std::string why;
  auto cs = chain_start(q, &why);
  if (!cs && any_pusher_start && why.find("not on the closed edge e_k") != std::string::npos) {
    // The foot of G is off e_l, so the pusher cannot start in equilibrium. The
    // torque about G of a push on e_l is affine along e_l and vanishes only at
    // the foot: it has one sign on the whole edge (its ends decide). A failure
    // only when no push on e_l turns the body the needed way (towards W);
    // otherwise the push does turn it, out of equilibrium, which Lemma 2's
    // tracking does not model: reported apart.
    Grip<Q> g = io::grip_from_query<Q>(q);
    const std::size_t l = k_of(q, g);
    const auto need = sense_towards(g, EventKind::blocked_j);
    if (!need) return not_met("no sense of motion brings G to the finger on e_k");
    const ConvexPolygon<Q>& poly = g.polygon();
    const Sign want = sense_sign(*need);
    const Sign s0 = sign_of(pusher_torque(g, l, poly.vertex(l), Pose<Q>::identity())),
               s1 = sign_of(pusher_torque(g, l, poly.vertex(l + 1), Pose<Q>::identity()));
    if (s0 == want || s1 == want) {
      Outcome o = not_met("the foot of G is off e_l, but a push on e_l turns the body the needed way (out of "
                          "equilibrium: reported apart)");
      o.tags.push_back("skipped: pusher off e_l, a push on e_l turns the body the needed way");
      return o;
    }
    Outcome o = met(false, {{"pusher_start", "the foot of G on e_l is off e_l, and no push on e_l turns the body towards W"},
                            {"torque_signs_at_ends", {to_int(s0), to_int(s1)}},
                            {"oracle", {{"error_code", "not_on_edge"}}}});
    o.tags.push_back("pusher starts off its edge");
    mark_degeneracies(o, l5_degeneracies(q));
    return o;
  }
  if (!cs) {
    Outcome o = not_met(why);
    if (why.find("not on the closed edge e_k") != std::string::npos) o.tags.push_back("skipped: pusher starts off its edge");
    return o;
  }
  Outcome o = met(reaches(*cs->ev, EventKind::blocked_j), {{"oracle", event_json(*cs->ev)}});
  o.tags.push_back(std::string("first event ") + std::string(event_name(cs->ev->kind)));
  o.tags.push_back(cs->grip.polygon().size() == 3 ? "triangle" : "polygon");
  if (any_pusher_start) mark_degeneracies(o, l5_degeneracies(q));
  return o;
}

/// The angle at X = line e_a x line e_b of the sector that holds the polygon,
/// as a direction z with arg z in (0, pi).
Vec2<Q> sector_angle(const ConvexPolygon<Q>& poly, std::size_t a, std::size_t b) {
  Pt X = intersect(poly.edge_line(a), poly.edge_line(b));
  auto mid = [&](std::size_t e) { return (poly.vertex(e) + poly.vertex(e + 1)) / Q(2); };
  Vec2<Q> ra = mid(a) - X, rb = mid(b) - X;
  if (sign_of(cross(ra, rb)) == Sign::negative) std::swap(ra, rb);
  return {dot(ra, rb), cross(ra, rb)};  // rb * conj(ra)
}

Outcome check_step_angle(const json& q) {
  std::string why;
  auto cs = chain_start(q, &why);
  if (!cs) return not_met(why);
  if (cs->ev->kind != EventKind::blocked_j) return not_met("the step does not end blocked");
  AngleValue<Q> turned = *cs->ev->angle;
  if (cs->ev->sense == Sense::cw) turned = -turned;
  AngleValue<Q> sector = AngleValue<Q>::from_direction(sector_angle(cs->grip.polygon(), cs->grip.i(), cs->grip.j()));
  Outcome o = met(turned == sector, {{"rotation", to_json(*cs->ev->rotation)},
                                     {"sector", to_json(sector.z)},
                                     {"oracle", event_json(*cs->ev)}});
  o.tags.push_back(cs->grip.polygon().size() == 3 ? "triangle" : "polygon");
  return o;
}

// ------------------------------------------------------------------ T.n_bound

json decide_query(Source& src) { return {{"op", "decide"}, {"polygon", to_json(gen_polygon(src))}}; }

/// T.n_bound over every start triple whose choice-rule walk repeats: the walk
/// repeats within n iterations (`iterations`), or, weaker, the cycle it enters
/// has at most n triples (`cycle_length`).
enum class BoundReading { iterations, cycle_length };

Outcome check_n_bound(const json& q, BoundReading reading) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  RegionGraph<Q> graph(poly);
  std::size_t worst = 0, repeated = 0;
  json worst_chain = json::array();
  for (const auto& [t, r] : graph.nodes()) {
    auto w = graph.walk(t);
    if (!w.repeated) continue;
    ++repeated;
    std::size_t first = std::find(w.chain.begin(), w.chain.end(), w.chain.back()) - w.chain.begin();
    std::size_t measure = reading == BoundReading::iterations ? w.iterations : w.chain.size() - 1 - first;
    if (measure > worst) {
      worst = measure;
      worst_chain = json::array();
      for (const auto& x : w.chain) worst_chain.push_back({x.i, x.j, x.k});
    }
  }
  if (repeated == 0) return not_met("no start triple's iteration reaches a repetition");
  Outcome o = met(worst <= poly.size(), {{"n", poly.size()}, {"worst", worst}, {"worst_chain", worst_chain},
                                         {"oracle", {{"robust", true}}}});
  o.tags.push_back(poly.size() == 3 ? "triangle" : "polygon");
  mark_degeneracies(o, polygon_degeneracies(poly));
  return o;
}

}  // namespace

std::vector<Claim> blocking_claims() {
  using E = Expectation;
  std::vector<Claim> c;
  c.push_back({"D1.regions", "definition1",
               "r1, r2, r3 satisfy Definition 1's perpendicularity, lie on their edges, and r2 is maximal", "regions",
               E::holds, regions_query, check_regions, {"clipped"}});
  c.back().headline = "the definition";
  c.push_back({"D2.distances", "definition2",
               "Delta_{r1,r2}, Delta_{r2,r3} are the closed ranges of dist(V, e_i), dist(V, e_k) over r2", "regions",
               E::holds, regions_query, check_distances});
  c.back().headline = "the definition";
  c.push_back({"D1.acute_exists", "ordered_some_k",
               "'r1, r2, r3 exist if e_i, e_j is acute': for every ordered pair (i, j) whose wedge is acute, some k "
               "gives regions for (i, j, k)",
               "decide", E::to_find_out, acute_query, [](const json& q) { return check_acute_exists(q, AcuteReading::ordered_some_k); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"D1.acute_exists", "ordered_every_k", "as ordered_some_k, for every k", "decide", E::to_find_out,
               acute_query, [](const json& q) { return check_acute_exists(q, AcuteReading::ordered_every_k); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"D1.acute_exists", "unordered_some_k",
               "for every acute pair {i, j}, some k gives regions for (i, j, k) or (j, i, k)", "decide", E::to_find_out,
               acute_query, [](const json& q) { return check_acute_exists(q, AcuteReading::unordered_some_k); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"D1.acute_exists", "corner_some_k",
               "for every acute corner of the polygon (adjacent edges e_i, e_j), some k gives regions for (i, j, k) or "
               "(j, i, k)",
               "decide", E::to_find_out, acute_query, [](const json& q) { return check_acute_exists(q, AcuteReading::corner_some_k); }});
  c.back().found = Found::fails;
  c.back().headline =
      "the most charitable: 'e_i, e_j is acute' as an acute corner of the polygon, either order, some "
      "third edge";
  c.back().assesses_degeneracy = true;
  c.push_back({"L3.blocked_mechanics", "compressive_reactions",
               "'blocked, i.e. f_3 can no longer cause motion by pushing': at every blocked configuration the push is "
               "resisted by the two fixed frictionless fingers with compressive forces",
               "regions", E::to_find_out, blocked_query, [](const json& q) { return check_blocked_mechanics(q); },
               {"compressive"}});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"L3.blocked_mechanics", "no_motion_keeps_contacts",
               "'blocked, i.e. f_3 can no longer cause motion by pushing', with the contacts maintained as Lemma 1 "
               "assumes (two-sided): at every blocked configuration, with the three fingers held, no motion of the "
               "body keeps every contact",
               "regions", E::to_find_out, blocked_query, check_no_motion, {"triangle", "polygon"}});
  c.back().headline =
      "Lemma 1's own assumption, contacts maintained: blocked = no motion keeps the three contacts (the static "
      "push-only reading fails only on triples bounding no containing triangle, never on a triangle)";
  c.back().assesses_degeneracy = true;
  c.push_back({"L3.blocked_mechanics", "iff_containing_triangle",
               "corrected: a blocked configuration of (i, j, k) resists the push with compressive forces iff the lines "
               "e_i, e_j, e_k bound a triangle containing the polygon",
               "regions", E::to_find_out, blocked_query, [](const json& q) { return check_blocked_mechanics(q, true); },
               {"containing triple", "not a containing triple"}});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"L3.blocked_mechanics", "push_moves_before",
               "'before them, the push moves the body': along the tracking motion from a start with |PQ| in Delta to "
               "its block, the pusher's place on its edge is strictly monotone, so pushing one way drives the body "
               "all the way to the block",
               "reach", E::to_find_out, l4_query,
               [](const json& q) { return check_push_motion(q, PushReading::moves_before); },
               {"monotone past the block"}});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"L3.blocked_mechanics", "push_further_no_motion",
               "'f_3 can no longer cause motion by pushing', kinematically: at the block the pusher's place on its "
               "edge turns, so advancing the pusher further cannot continue the motion",
               "reach", E::to_find_out, l4_query,
               [](const json& q) { return check_push_motion(q, PushReading::further_no_motion); }});
  c.back().found = Found::fails;
  c.back().assesses_degeneracy = true;
  c.push_back({"L3.blocking", "printed_literal",
               "A acute, P, Q, tracking strictly inside: clockwise with |PQ| < h_B, or counterclockwise with |PQ| < h_C, "
               "reaches a blocked configuration before a contact leaves",
               "reach", E::fails, [](Source& s) { return l3_query(s, L3Reading::printed_literal); },
               [](const json& q) { return check_l3(q, L3Reading::printed_literal); }});
  c.back().found = Found::fails;
  c.push_back({"L3.blocking", "towards_target",
               "A acute, P, Q, tracking strictly inside, moving in the sense that brings G to P (Q): |PQ| < h_B (h_C) "
               "implies G reaches P (Q) before a contact leaves",
               "reach", E::fails, [](Source& s) { return l3_query(s, L3Reading::towards_target); },
               [](const json& q) { return check_l3(q, L3Reading::towards_target); }, {"target P", "target Q"}});
  c.back().found = Found::fails;
  c.push_back({"L3.blocking", "towards_target_acute", "towards_target, for triangles with three acute angles",
               "reach", E::to_find_out, [](Source& s) { return l3_query(s, L3Reading::towards_target_acute); },
               [](const json& q) { return check_l3(q, L3Reading::towards_target_acute); }, {"target P", "target Q"}});
  c.back().found = Found::fails;
  c.push_back({"L3.blocking", "acute_any_blocked",
               "acute triangle, moving in the sense that brings G to P (Q) with |PQ| < h_B (h_C): the body reaches a "
               "blocked configuration (at either finger) before a contact leaves",
               "reach", E::to_find_out, [](Source& s) { return l3_query(s, L3Reading::acute_any_blocked); },
               [](const json& q) { return check_l3(q, L3Reading::acute_any_blocked); }, {"target P", "target Q"}});
  c.push_back({"L3.blocking", "towards_any_blocked",
               "A acute (the printed hypothesis), P, Q, tracking strictly inside, moving in the sense that brings G to "
               "P (Q) with |PQ| < h_B (h_C): the body reaches a blocked configuration before a contact leaves",
               "reach", E::to_find_out, [](Source& s) { return l3_query(s, L3Reading::towards_any_blocked); },
               [](const json& q) { return check_l3(q, L3Reading::towards_any_blocked); }, {"target P", "target Q"}});
  c.back().found = Found::fails;
  c.back().headline =
      "the printed hypothesis (only A acute), the sense that brings G to the target, the printed "
      "conclusion (some blocked configuration)";
  c.push_back({"L3.blocking", "first_blocked",
               "as towards_target, where the target configuration is the first blocked configuration of the motion: "
               "no contact leaves before it",
               "reach", E::to_find_out, [](Source& s) { return l3_query(s, L3Reading::first_blocked); },
               [](const json& q) { return check_l3(q, L3Reading::first_blocked); }, {"target P", "target Q"}});
  c.back().found = Found::fails;
  c.push_back({"L3.blocking", "first_blocked_acute", "first_blocked, for triangles with three acute angles", "reach",
               E::to_find_out, [](Source& s) { return l3_query(s, L3Reading::first_blocked_acute); },
               [](const json& q) { return check_l3(q, L3Reading::first_blocked_acute); }, {"target P", "target Q"}});
  c.push_back({"L4.reach", "towards_Q",
               "|PQ| in Delta_{r1,r2}, contacts on their edges, moving in the sense that brings G to Q: G reaches Q "
               "before a contact leaves",
               "reach", E::to_find_out, l4_query, [](const json& q) { return check_l4(q, false); }});
  c.back().found = Found::fails;
  c.push_back({"L4.reach", "any_blocked",
               "as towards_Q, but reaching either blocked configuration (G at Q or at P) before a contact leaves counts",
               "reach", E::to_find_out, l4_query, [](const json& q) { return check_l4(q, true); }});
  c.back().found = Found::fails;
  c.back().headline = "the printed conclusion: 'reaches a blocking configuration', any of the two";
  for (auto& x : c)
    if (x.id == "L3.blocking" || x.id == "L4.reach") x.assesses_degeneracy = true;
  c.push_back({"L5.chain", "towards_next",
               "from the blocked configuration of (i,j,k) with |VW| in Delta_Omega and (a stated hypothesis Lemma 5 "
               "does not make) the pusher's start, the foot of G on e_l, on the closed e_l: fixing V, W and tracking "
               "on e_l reaches the blocked configuration of (j,k,l)",
               "reach", E::to_find_out, l5_query, [](const json& q) { return check_l5(q, false); }});
  c.push_back({"L5.chain", "any_pusher_start",
               "as printed: from the blocked configuration of (i,j,k) with |VW| in Delta_Omega, fixing V, W and "
               "pushing on e_l reaches the blocked configuration of (j,k,l) (a pusher start off e_l fails)",
               "reach", E::to_find_out, l5_query, [](const json& q) { return check_l5(q, true); }});
  c.back().found = Found::fails;
  c.back().headline = "the printed hypotheses only (the pusher's start on e_l is not among them)";
  c.back().assesses_degeneracy = true;
  c.push_back({"T.step_angle", "sector_angle",
               "a step from blocked to blocked turns the body by the angle at X of the sector holding the polygon",
               "reach", E::holds, l5_query, check_step_angle});
  c.back().headline = "the derived statement (SPEC)";
  c.push_back({"T.n_bound", "ccw_first_rule",
               "iterating Lemma 5 (choice: first qualifying l counterclockwise after k) repeats a triple within n "
               "iterations",
               "decide", E::to_find_out, decide_query, [](const json& q) { return check_n_bound(q, BoundReading::iterations); }});
  c.back().found = Found::fails;
  c.push_back({"T.n_bound", "cycle_length",
               "the cycle that the choice-rule iteration enters has at most n triples", "decide", E::to_find_out,
               decide_query, [](const json& q) { return check_n_bound(q, BoundReading::cycle_length); }});
  c.back().headline =
      "the iteration may start anywhere, so on the cycle it enters; the pre-period is the start's "
      "choice";
  for (auto& x : c)
    if (x.id == "T.n_bound") x.assesses_degeneracy = true;
  return c;
}

}  // namespace dexrot::claims
