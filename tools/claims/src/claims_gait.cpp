// claims_gait.cpp - the four-finger gait of section 2.2 (SPEC 2 row
// A.four_finger_gait). The check runs the oracle's `gait` op and verifies its
// answer independently: at every step the two fixed fingers lie on their
// closed edges, the pusher sits exactly at the foot of the grip centre on its
// edge (three concurrent force lines: equilibrium), the blocked end
// configuration has its three contacts on their edges, consecutive steps hand
// over as the schedule says, and the requested angle is reached.
#include "dexrot/claims/claim_kit.hpp"

#include "dexrot/decide.hpp"
#include "dexrot/events.hpp"
#include "dexrot/gait.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/containing.hpp"
#include "dexrot/survival.hpp"

namespace dexrot::claims {

using io::to_json;

namespace {

enum class GaitReading { robust_acute, robust_any, exact_acute, failure_explained, slip_acute, slip_any, slip_planned };

bool is_slip(GaitReading r) {
  return r == GaitReading::slip_acute || r == GaitReading::slip_any || r == GaitReading::slip_planned;
}

bool acute_triangle(const ConvexPolygon<Q>& p) {
  if (p.size() != 3) return false;
  for (std::size_t v = 0; v < 3; ++v)
    if (angle_kind(p.vertex(v + 2), p.vertex(v), p.vertex(v + 1)) != AngleKind::acute) return false;
  return true;
}


/// A slip start aimed at a tie (generators aim at the degenerate cases, as
/// the fuzzer does): with Q at the vertex X shared by e_b and e_c and P the
/// foot of X on e_a, the grip centre is X itself, so the block (G at Q) ties
/// with Q and the pusher's contact reaching the end X of their edges. The
/// start is that configuration moved back along its own two-finger motion by
/// the rotation of half-angle tangent t0; the sense that moves it forward
/// again. std::nullopt when the construction leaves the edges.
struct TieStart {
  Pt P, Q;
  Sense sense;
};
std::optional<TieStart> tie_start(const ConvexPolygon<Q>& poly, const std::array<std::size_t, 3>& edges, const Q& t0) {
  const auto [a, b, c] = edges;
  const Pt X = poly.vertex(b) == poly.vertex(c + 1) ? poly.vertex(b) : poly.vertex(c);  // the end shared by e_b, e_c
  const Pt P0 = foot(X, poly.edge_line(a));
  if (!poly.on_edge(a, P0) || P0 == X || poly.edges_parallel(a, b)) return std::nullopt;
  const Pose<Q> back = Grip<Q>(poly, (long long)a, (long long)b, P0, X).pose_at(t0);
  TieStart s{back.to_body(P0), back.to_body(X), sign_of(t0) == Sign::positive ? Sense::cw : Sense::ccw};
  if (!poly.on_edge(a, s.P) || !poly.on_edge(b, s.Q) || s.P == s.Q) return std::nullopt;
  return s;
}

/// A Pythagorean triangle (rational rotations, so every blocked configuration
/// is rational), a start blocked with G at P (Q = foot of P on e_b), and a
/// request of up to two turns in the sense that brings G to Q. The slip
/// readings start from any grip of the fixed fingers, one in four aimed at a
/// tie (tie_start).
json gait_query(Source& src, GaitReading reading) {
  std::vector<Pt> tri = gen_pythagorean_polygon(src, 3);
  ConvexPolygon<Q> poly(tri);
  static const std::array<std::array<std::size_t, 3>, 6> orders = {
      {{0, 1, 2}, {1, 2, 0}, {2, 0, 1}, {0, 2, 1}, {2, 1, 0}, {1, 0, 2}}};
  auto edges = orders[src.pick(6)];
  std::optional<TieStart> tie;
  if (is_slip(reading) && src.pick(4) == 3) tie = tie_start(poly, edges, gen_nonzero_half_tangent(src, 1, 8));
  Pt P = tie ? tie->P : poly.edge_point(edges[0], gen_open_unit_parameter(src));
  // The robust readings start blocked with G at P; the non-robust algorithm
  // (slip) starts from any grip of its fixed fingers.
  Pt Qp = tie               ? tie->Q
          : is_slip(reading) ? poly.edge_point(edges[1], gen_open_unit_parameter(src))
                             : foot(P, poly.edge_line(edges[1]));
  AngleValue<Q> request = AngleValue<Q>::from_half_tangent(Q(1 + src.range(0, 7), 1 + src.range(0, 3)));
  request.turns += src.range(0, 1);
  Sense sense = Sense::ccw;
  if (tie) {
    sense = tie->sense;
  } else if (is_slip(reading)) {
    if (src.pick(2)) sense = Sense::cw;
  } else if (poly.on_edge(edges[1], Qp) && P != Qp) {
    if (auto s = sense_towards(Grip<Q>(poly, (long long)edges[0], (long long)edges[1], P, Qp), EventKind::blocked_j))
      sense = *s;
  }
  if (sense == Sense::cw) request = -request;
  return {{"op", "gait"},           {"polygon", to_json(tri)},   {"edges", edges},
          {"P", to_json(P)},        {"Q", to_json(Qp)},          {"angle", to_json(request)},
          {"mode", reading == GaitReading::exact_acute ? "exact" : is_slip(reading) ? "slip" : "robust"},
          {"max_steps", is_slip(reading) ? 48 : 64}};
}


/// A point of the oracle's answer ([x, y] of exact rational strings). Answers
/// may hold longer values than the input limit (a long slip gait), so this
/// reader has none: the core's parse_rational, not io's reader.
Pt answer_point(const json& v) {
  auto r = [](const json& x) { return parse_rational<Q>(x.get<std::string>()); };
  return {r(v.at(0)), r(v.at(1))};
}

AngleValue<Q> angle_from(const json& a) { return {answer_point(a.at("z")), a.at("turns").get<std::int64_t>()}; }

/// A stall (MODEL.md section 13): a run at its step limit, below the
/// request, whose last `stall_steps` steps each turned by less than
/// 2 atan 2^-10 (the stated size, about 0.002 rad): its steps vanish and the
/// total converges short of the request (a contact left just short of its
/// edge end; the steps shrink geometrically, e.g. by about 0.43 every three
/// steps). A run at that pace could not reach a request within its limit
/// anyway. A failure of the algorithm, counted and witnessed.
constexpr std::size_t stall_steps = 6;
const char* const stall_size = "2 atan 2^-10";

bool stalls(const json& steps) {
  if (steps.size() < stall_steps) return false;
  const AngleValue<Q> zero = AngleValue<Q>::zero(), small = AngleValue<Q>::from_half_tangent(Q(1, 1 << 10));
  for (std::size_t n = steps.size() - stall_steps; n < steps.size(); ++n) {
    AngleValue<Q> r = angle_from(steps[n].at("rotation"));
    AngleValue<Q> mag = compare(r, zero) == Comparison::smaller ? -r : r;
    if (compare(mag, small) != Comparison::smaller) return false;
  }
  return true;
}

/// One slip run of the oracle: decided (reached, or stopped by a definite
/// failure), a stall (a failure), or undecided (still turning at its limit).
enum class SlipRun { decided, stalls, undecided };
struct SlipAnswer {
  json answer;
  SlipRun run = SlipRun::decided;
};

json gait_answer(const json& q) {
  json answer = io::answer(q);
  if (answer.contains("error"))
    throw io::InputError(io::ErrorCode::parse, "gait answered an error: " + answer.dump());
  return answer;
}

SlipAnswer run_slip(const json& q) {
  SlipAnswer r{gait_answer(q)};
  if (!r.answer.at("reached").get<bool>() && r.answer.at("stop") == stop_name(GaitStop::step_limit))
    r.run = stalls(r.answer.at("steps")) ? SlipRun::stalls : SlipRun::undecided;
  return r;
}

/// The planner's family of slip policies (gait.hpp's slip_fraction), tried in this order.
const std::array<Q, 4>& slip_policies() {
  static const std::array<Q, 4> l = {Q(1), Q(9, 10), Q(3, 4), Q(1, 2)};
  return l;
}

/// The independent checks of one step of the oracle's answer; "" when all hold.
std::string step_problem(const ConvexPolygon<Q>& poly, const json& step, std::size_t n) {
  auto finger = [&](const json& f) {
    return std::make_pair(static_cast<std::size_t>(f.at("edge").get<long long>()), answer_point(f.at("point")));
  };
  auto [a, P] = finger(step.at("fixed")[0]);
  auto [b, Qp] = finger(step.at("fixed")[1]);
  auto [c, M] = finger(step.at("pusher"));
  std::string at = "step " + std::to_string(n) + ": ";
  if (!poly.on_edge(a, P) || !poly.on_edge(b, Qp)) return at + "a fixed finger is off its edge";
  if (!poly.on_edge(c, M)) return at + "the pusher is off its edge";
  Grip<Q> g(poly, (long long)a, (long long)b, P, Qp);
  if (M != foot(g.grip_centre(Pose<Q>::identity()), poly.edge_line(c)))
    return at + "the pusher is not at the foot of G: not in equilibrium";
  if (!step.at("equilibrium_start").get<bool>()) return at + "the oracle reports no equilibrium at the start";
  if (step.contains("end_contacts")) {
    const json& e = step["end_contacts"];
    Pt Pe = answer_point(e[0]), Qe = answer_point(e[1]), Re = answer_point(e[2]);
    if (!poly.on_edge(a, Pe) || !poly.on_edge(b, Qe) || !poly.on_edge(c, Re)) return at + "an end contact is off its edge";
    if (!step.at("equilibrium_end").get<bool>()) return at + "no equilibrium at the end";
  }
  return "";
}

/// When the robust gait stops at a step s >= 1 because a contact leaves, that
/// step broke Lemma 5's hypothesis: the distance of its fixed fingers is not in
/// Delta_Omega of (previous triple) -> (this triple), or the regions are missing.
Outcome check_failure_explained(const json& q, const ConvexPolygon<Q>& poly) {
  json answer = io::answer(q);
  if (answer.contains("error"))
    throw io::InputError(io::ErrorCode::parse, "gait answered an error: " + answer.dump());
  const json& steps = answer.at("steps");
  if (answer.at("reached").get<bool>() || steps.size() < 2 || steps.back().at("event") != "leaves")
    return not_met("the gait did not stop with a contact leaving after its first step");
  const json& last = steps.back();
  auto edge = [](const json& f) { return static_cast<long long>(f.at("edge").get<std::size_t>()); };
  long long b = edge(last.at("fixed")[0]), c = edge(last.at("fixed")[1]), a = edge(last.at("pusher"));
  Pt V = answer_point(last.at("fixed")[0].at("point")), W = answer_point(last.at("fixed")[1].at("point"));
  auto from = blocking_regions(poly, a, b, c), to = blocking_regions(poly, b, c, a);
  std::optional<std::array<Q, 2>> omega;
  if (from && to) omega = lemma5_overlap(*from, *to);
  bool in_omega = omega && in_distance_range(*omega, squared_length(W - V));
  Outcome o = met(!in_omega, {{"failing_step", steps.size() - 1},
                              {"VW2", to_json(squared_length(W - V))},
                              {"omega", omega ? to_json(*omega) : json(nullptr)},
                              {"oracle", {{"reached", false}, {"reason", answer.at("reason")}}}});
  o.tags.push_back(omega ? "outside Delta_Omega" : "no Delta_Omega");
  return o;
}

/// Judges one answer of the gait to the query `q` (its independent step
/// checks, the hand-overs, the total against the request) with its sub-case
/// tags and degeneracies. `stall`: the run stalled (a failure).
Outcome judge_gait(const json& q, const ConvexPolygon<Q>& poly, const json& answer, GaitReading reading, bool stall) {
  Pt P = io::point_field<Q>(q, "P"), Qp = io::point_field<Q>(q, "Q");
  AngleValue<Q> request = angle_from(io::require_field(q, "angle"));
  Sense want = compare(request, AngleValue<Q>::zero()) == Comparison::smaller ? Sense::cw : Sense::ccw;
  std::string problem;
  const json& steps = answer.at("steps");
  for (std::size_t n = 0; n < steps.size() && problem.empty(); ++n) {
    problem = step_problem(poly, steps[n], n);
    if (problem.empty() && n > 0) {  // the hand-over: new fixed fingers = old second fixed and pusher at the end
      const json& prev = steps[n - 1].at("end_contacts");
      if (steps[n].at("fixed")[0].at("point") != prev[1] || steps[n].at("fixed")[1].at("point") != prev[2] ||
          steps[n].at("free") != (steps[n - 1].at("free").get<int>() + 1) % 4)
        problem = "step " + std::to_string(n) + ": the fingers are not handed over as the schedule says";
    }
  }
  bool reached = answer.at("reached").get<bool>();
  AngleValue<Q> total = angle_from(answer.at("total"));
  Comparison cmp = compare(total, request);
  bool enough = want == Sense::ccw ? cmp != Comparison::smaller : cmp != Comparison::larger;
  if (reading == GaitReading::exact_acute || is_slip(reading)) enough = cmp == Comparison::equal;
  bool holds = problem.empty() && reached && enough && !stall;
  json witness = {{"steps", steps.size()},
                  {"problem", problem},
                  {"oracle", {{"reached", reached}, {"total", answer.at("total")}}}};
  if (!reached) witness["oracle"]["reason"] = answer.at("reason");
  if (stall) witness["stall"] = {{"last_steps", stall_steps}, {"each_below", stall_size}};
  Outcome o = met(holds, witness);
  o.tags.push_back(steps.size() > 3 ? "more than 3 steps" : "at most 3 steps");
  if (is_slip(reading)) {
    // Where the non-robust algorithm reassigned: at a block, at a contact about to leave, short of an irrational event.
    std::size_t leaves = 0, blocked = 0, short_ = 0, zero = 0;
    for (const auto& st : steps) {
      const std::string ev = st.at("event");
      if (ev == "partial") continue;
      (ev == "leaves" || ev == "tie" ? leaves : blocked) += 1;
      if (st.contains("stopped_short")) ++short_;
      if (angle_from(st.at("rotation")) == AngleValue<Q>::zero()) ++zero;
    }
    if (leaves) o.tags.push_back("reassigned at a contact about to leave");
    if (blocked) o.tags.push_back("reassigned at a block");
    if (short_) o.tags.push_back("stopped short of an irrational event");
    if (zero) o.tags.push_back("a step without motion");
    o.witness["reassigned"] = {{"at_leave", leaves}, {"at_block", blocked}, {"stopped_short", short_}, {"without_motion", zero}};
    if (!reached) {
      const std::string why = answer.at("reason");
      o.tags.push_back(stall                                           ? "stops: stalls"
                       : why.find("stuck") != std::string::npos        ? "stops: stuck"
                       : why.find("off its edge") != std::string::npos ? "stops: pusher start off its edge"
                       : why.find("meet") != std::string::npos        ? "stops: fixed fingers meet"
                                                                      : "stops: other");
    }
  }
  if (!acute_triangle(poly)) o.tags.push_back("not acute");
  std::vector<std::string> deg = contact_degeneracies(poly, {P, Qp});
  for (const auto& st : steps)
    if (st.at("event") == "tie") deg.push_back("events tie");
  mark_degeneracies(o, deg);
  return o;
}

/// non_robust_planned: the planner chooses the slip. Some policy of the
/// family (slip_policies: lambda = 1, 9/10, 3/4, 1/2 of the possible slip per
/// step) reaches the request exactly. Fails when every policy fails (stuck,
/// stalled, fingers meeting, ...); undecided when none reaches and some run
/// still turns at its limit. The witness is the lambda = 1 run (the query
/// itself) with every policy's result; a tie in any run is a degeneracy.
Outcome check_planned(const json& q, const ConvexPolygon<Q>& poly) {
  json tried = json::array();
  std::optional<Outcome> first;
  std::vector<std::string> deg;
  bool undecided = false;
  for (const Q& lambda : slip_policies()) {
    json ql = q;
    if (lambda != 1) ql["slip_fraction"] = to_json(lambda);
    SlipAnswer run = run_slip(ql);
    if (run.run == SlipRun::undecided) {
      undecided = true;
      tried.push_back({{"lambda", to_json(lambda)}, {"result", "undecided"}});
      continue;
    }
    Outcome o = judge_gait(ql, poly, run.answer, GaitReading::slip_planned, run.run == SlipRun::stalls);
    if (o.holds) {
      o.witness["policy"] = to_json(lambda);
      o.witness["tried"] = tried;
      o.tags.push_back(lambda == 1 ? "reached by the first-event policy" : "reached only by a smaller slip");
      return o;
    }
    std::string result = o.witness.at("problem").get<std::string>();
    if (result.empty()) result = run.run == SlipRun::stalls ? "stalls" : run.answer.value("stop", "total not the request");
    tried.push_back({{"lambda", to_json(lambda)}, {"result", result}});
    deg.insert(deg.end(), o.degeneracies.begin(), o.degeneracies.end());
    if (!first) first = o;
  }
  if (undecided || !first)
    return not_met("undecided: no policy of the family reaches the request and some run still turns at its step limit");
  Outcome o = *first;
  o.witness["tried"] = tried;
  o.tags.push_back("every policy fails");
  std::erase_if(o.tags, [](const std::string& t) { return t == "degenerate" || t == "non-degenerate"; });
  mark_degeneracies(o, deg);  // every run's
  return o;
}

Outcome check_gait(const json& q, GaitReading reading) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  if ((reading == GaitReading::robust_acute || reading == GaitReading::exact_acute || reading == GaitReading::slip_acute ||
       reading == GaitReading::failure_explained) &&
      !acute_triangle(poly))
    return not_met("not an acute triangle");
  if (reading == GaitReading::failure_explained) return check_failure_explained(q, poly);
  if (poly.size() != 3) return not_met("the four-finger algorithm of section 2.2 is for triangles");
  Pt P = io::point_field<Q>(q, "P"), Qp = io::point_field<Q>(q, "Q");
  const json& e = io::require_field(q, "edges");
  std::size_t a = e.at(0), b = e.at(1), c = e.at(2);
  if (!poly.on_edge(a, P) || !poly.on_edge(b, Qp) || P == Qp || poly.edges_parallel(a, b))
    return not_met("the start is not a grip");
  Grip<Q> g(poly, (long long)a, (long long)b, P, Qp);
  AngleValue<Q> request = angle_from(io::require_field(q, "angle"));
  Sense want = compare(request, AngleValue<Q>::zero()) == Comparison::smaller ? Sense::cw : Sense::ccw;
  if (!is_slip(reading)) {
    if (Qp != foot(P, poly.edge_line(b))) return not_met("the start is not blocked with G at P");
    if (sense_towards(g, EventKind::blocked_j) != want) return not_met("the request's sense does not bring G to Q");
    return judge_gait(q, poly, gait_answer(q), reading, false);
  }
  // Step 2 of the algorithm: the pusher starts in equilibrium, at the foot of G on its edge.
  if (!poly.on_edge(c, foot(g.grip_centre(Pose<Q>::identity()), poly.edge_line(c))))
    return not_met("the foot of G is off the pusher's edge: no equilibrium start");
  if (reading == GaitReading::slip_planned) return check_planned(q, poly);
  // The stated hypothesis: the run ends within its step limit, or stalls (a
  // failure); a run still turning at its limit without stalling is undecided.
  SlipAnswer run = run_slip(q);
  if (run.run == SlipRun::undecided) return not_met("undecided: the slip gait still turns at its step limit");
  return judge_gait(q, poly, run.answer, reading, run.run == SlipRun::stalls);
}

// ----------------------------------------- S2.3.polygon_gait (section 2.3)

/// "The algorithm developed for a triangle generalizes to polygons" through a
/// containing triangle T (three edge lines of the polygon). A start that is
/// safe for T itself (in a cycle certificate's invariant interval of T's
/// survival sets, core/survival.hpp), on T's cycle of edges read as the
/// polygon's edges: the gait on the polygon runs 100 steps. Rational edge
/// directions (Pythagorean polygons) keep every pose rational.
struct PolygonGait {
  json query;  ///< the gait query, or null when the hypothesis fails
  std::string why;
};

PolygonGait polygon_gait(const std::vector<Pt>& verts, std::size_t which, const Q& lambda) {
  ConvexPolygon<Q> poly(verts);
  if (poly.size() < 4) return {nullptr, "a triangle is its own containing triangle"};
  auto tris = containing_triangles(poly);
  if (tris.empty()) return {nullptr, "no containing triangle (a parallelogram)"};
  const EdgeTriangle<Q>& T = tris[which % tris.size()];
  ConvexPolygon<Q> tri(std::vector<Pt>(T.vertices.begin(), T.vertices.end()));
  const std::array<std::size_t, 3> edge_of = {T.edges[1], T.edges[2], T.edges[0]};  // T's edge e -> the polygon's edge
  StepGraph<Q> g(tri);
  SurvivalResult<Q> res = survive(g);
  if (!res.cycle || !res.cycle->positive_length) return {nullptr, "the containing triangle itself is not robust"};
  const auto& c = *res.cycle;
  auto st = safe_start(g, c, lambda);
  if (auto* why = std::get_if<std::string>(&st)) return {nullptr, *why};
  const SafeStart& ss = std::get<SafeStart>(st);
  const EdgeTriple t = g.nodes()[c.start].t;
  Pt V = tri.edge_point(t.j, ss.s), W = foot(V, tri.edge_line(t.k));
  std::vector<std::size_t> seq;  // T's cycle of edges, read as the polygon's
  for (std::size_t e : ss.edges) seq.push_back(edge_of[e]);
  AngleValue<Q> request = AngleValue<Q>::zero();
  request.turns = 1000;
  if (ss.sense == Sign::negative) request = -request;
  json q = {{"op", "gait"}, {"polygon", to_json(verts)}, {"edges", seq}, {"P", to_json(V)}, {"Q", to_json(W)},
            {"angle", to_json(request)}, {"mode", "robust"}, {"max_steps", 100},
            {"triangle", which % tris.size()}, {"lambda", to_json(lambda)}};
  return {q, ""};
}

json polygon_gait_query(Source& src) {
  std::vector<Pt> verts = gen_pythagorean_polygon(src, 7);
  std::size_t which = src.pick(8);
  Q lambda = gen_unit_parameter(src, 24);
  PolygonGait pg = polygon_gait(verts, which, lambda);
  if (pg.query.is_null())
    return {{"op", "gait"}, {"polygon", to_json(verts)}, {"triangle", which}, {"lambda", to_json(lambda)}};
  return pg.query;
}

Outcome check_polygon_gait(const json& q) {
  PolygonGait pg = polygon_gait(io::polygon_field<Q>(q).vertices(), io::require_field(q, "triangle").get<std::size_t>(),
                                io::rational_field<Q>(q, "lambda"));
  if (pg.query.is_null()) return not_met(pg.why);
  if (pg.query != q) return not_met("the query is not the construction of its triangle and lambda");
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  const json& e = q.at("edges");
  Pt P = io::point_field<Q>(q, "P"), W = io::point_field<Q>(q, "Q");
  const bool on = poly.on_edge(e[0].get<std::size_t>(), P) && poly.on_edge(e[1].get<std::size_t>(), W);
  // A start off the polygon's (shorter) edges is no grip of the polygon: the
  // hypothesis is not met (section 2.3 runs the algorithm on the polygon).
  if (!on) return not_met("the containing triangle's safe start lies off the polygon's edges: not a start on the polygon");
  json answer = io::answer(q);
  if (answer.contains("error"))
    throw io::InputError(io::ErrorCode::parse, "gait answered an error: " + answer.dump());
  const std::string reason = answer.value("reason", "");
  const bool at_limit = answer.value("stop", "") == stop_name(GaitStop::step_limit);
  Outcome o = met(at_limit, {{"steps", answer.at("steps").size()}, {"oracle", {{"reason", reason}}}});
  o.tags.push_back(at_limit ? "100 steps" : "dies");
  mark_degeneracies(o, polygon_degeneracies(poly));
  return o;
}

}  // namespace

std::vector<Claim> gait_claims() {
  using E = Expectation;
  std::vector<Claim> c;
  c.push_back({"A.four_finger_gait", "robust_acute",
               "acute triangle, start blocked: pushing each step until blocked keeps three fingers in contact and in "
               "equilibrium and reaches the requested angle",
               "gait", E::to_find_out, [](Source& s) { return gait_query(s, GaitReading::robust_acute); },
               [](const json& q) { return check_gait(q, GaitReading::robust_acute); }, {"more than 3 steps"}});
  c.back().found = Found::fails;
  c.push_back({"A.four_finger_gait", "robust_any", "robust_acute for any triangle", "gait", E::to_find_out,
               [](Source& s) { return gait_query(s, GaitReading::robust_any); },
               [](const json& q) { return check_gait(q, GaitReading::robust_any); }, {"not acute"}});
  c.back().found = Found::fails;
  c.push_back({"A.four_finger_gait", "exact_acute",
               "acute triangle: with precalculated slip the last step stops part way and the total is exactly the request",
               "gait", E::to_find_out, [](Source& s) { return gait_query(s, GaitReading::exact_acute); },
               [](const json& q) { return check_gait(q, GaitReading::exact_acute); }, {"more than 3 steps"}});
  c.back().found = Found::fails;
  c.push_back({"A.four_finger_gait", "non_robust_acute",
               "the paper's non-robust algorithm (precalculated slip, fingers reassigned at every event: a block or a "
               "contact about to slide off), acute triangle, any equilibrium start: reaches exactly the requested angle "
               "(up to two turns), with the fixed policy of pushing every step to its first event: it never stops stuck, "
               "stalled (its last 6 steps each below 2 atan 2^-10, the total below the request) or with a contact off "
               "its edge (runs still turning after 48 steps without stalling are counted apart, undecided)",
               "gait", E::to_find_out, [](Source& s) { return gait_query(s, GaitReading::slip_acute); },
               [](const json& q) { return check_gait(q, GaitReading::slip_acute); },
               {"more than 3 steps", "reassigned at a contact about to leave"}});
  c.back().found = Found::fails;  // only through ties (events tie): MODEL.md section 13
  c.back().case_divisor = 8;      // slip gaits of 48 steps: an eighth of the cases keeps verify within minutes
  c.push_back({"A.four_finger_gait", "non_robust_any", "non_robust_acute for any triangle", "gait", E::to_find_out,
               [](Source& s) { return gait_query(s, GaitReading::slip_any); },
               [](const json& q) { return check_gait(q, GaitReading::slip_any); }, {"not acute"}});
  c.back().found = Found::fails;
  c.back().case_divisor = 8;
  c.push_back({"A.four_finger_gait", "non_robust_planned",
               "the paper's non-robust algorithm with the planner's choice of slip ('precalculating the amount of "
               "slip'), any triangle, any equilibrium start: some policy of a stated family - every step stops at a "
               "fraction lambda in {1, 9/10, 3/4, 1/2} of its possible slip - reaches exactly the requested angle "
               "(a stall is a failure of that policy; runs still turning after 48 steps are undecided)",
               "gait", E::to_find_out, [](Source& s) { return gait_query(s, GaitReading::slip_planned); },
               [](const json& q) { return check_gait(q, GaitReading::slip_planned); },
               {"not acute", "reached only by a smaller slip"}});
  c.back().found = Found::fails;
  c.back().case_divisor = 8;  // up to four policies of 48 slip steps per case
  c.back().headline =
      "the algorithm of section 2.2 as printed (steps 1-4, fingers reassigned at every block or contact about to "
      "slide off) on the triangle it is given, with the planner's choice of 'the amount of slip' (a stated family "
      "of policies); the robust version needs lemma 3's condition, so its readings are variants";
  for (auto& x : c) x.assesses_degeneracy = true;
  c.push_back({"A.four_finger_gait", "failure_explained",
               "acute triangle: a robust gait that stops at a step s >= 1 with a contact leaving had that step's finger "
               "distance outside Lemma 5's Delta_Omega",
               "gait", E::to_find_out, [](Source& s) { return gait_query(s, GaitReading::robust_acute); },
               [](const json& q) { return check_gait(q, GaitReading::failure_explained); }});
  c.push_back({"S2.3.polygon_gait", "triangle_safe_start",
               "the triangle algorithm on a polygon through a containing triangle: from a start that is safe for the "
               "containing triangle (its survival sets), the gait along the triangle's cycle of edges runs 100 steps "
               "on the polygon",
               "gait", E::to_find_out, polygon_gait_query, check_polygon_gait});
  c.back().found = Found::fails;
  c.back().headline =
      "the triangle algorithm's own safe starts (its survival sets), carried to the polygon by its "
      "containing triangle";
  c.back().assesses_degeneracy = true;
  return c;
}

}  // namespace dexrot::claims
