// gait.hpp - the four-finger algorithm of section 2.2 and its robust version
// (SPEC 2 row A.four_finger_gait; oracle op `gait`).
//
// Four fingers f0..f3 and a cycle of three edges (a, b, c) (a triangle's
// edges, or the edges of a containing triangle of a polygon). In step s the
// finger f_{s mod 4} is free, f_{s+1} and f_{s+2} are fixed on the first two
// edges of the step's triple and f_{s+3} pushes on the third (it tracks the
// foot M of the grip centre, so the three force lines stay concurrent). After
// the step f_{s+1} is released and the free finger f_s pushes on its edge; the
// triple turns (a, b, c) -> (b, c, a).
//
// Each step is computed in the body frame at the step's start (the plane frame
// of that step coincides with the body there), so the fixed fingers are body
// points. A step ends at the first event of the motion (events.hpp):
//  * blocked_j (G reaches the second fixed finger): the body is blocked; the
//    next step starts from this configuration. Its body contact points are
//    rational exactly when the rotation is (|z|^2 a rational square, e.g. on
//    polygons whose edge normals have rational length); otherwise the gait
//    stops with reason "irrational" rather than round anything;
//  * blocked_i, or a contact leaving its edge: the gait stops and says why.
// Mode `robust` pushes every step until the body is blocked and stops after
// the step at which the total reaches the request (it may overshoot: that is
// what sensing-only control does). Mode `exact` stops the last step part way,
// exactly at the requested total, when no event comes first.
//
// Mode `slip` is the paper's non-robust algorithm (section 2.2, steps 1-4,
// "precalculating the amount of slip"): a step ends at its first event of any
// kind - the body is blocked (G reaches either fixed finger) or a contact is
// about to slide off its edge - and the fingers are reassigned there, as the
// text says ("the rotation can continue until one of the fingers is about to
// slide off its edge, or until the triangle can no longer move. At such a
// point ... assigning one of the previously fixed fingers to push"). The end
// pose is the event's when its half-angle tangent is rational; otherwise the
// precalculated slip stops the step at the rational half-angle tangent just
// short of the event (within 2^-32 of it, relative: bracket.hpp), so every
// pose stays rational and every contact stays on its closed edge. A step that
// cannot move at all (a contact at an edge end that would leave at once) turns
// by zero and the fingers are reassigned; three such steps in a row (every
// role tried from the same configuration) stop the gait as stuck. The last
// step stops exactly at the requested total, as in mode `exact`.
//
// The slip policy (slip mode only): the planner chooses how much of the
// possible slip each step uses. `slip_fraction` lambda in (0, 1]: lambda = 1
// is the policy above (every step to its first event); lambda < 1 stops every
// step at the half-angle tangent lambda t_e, where t_e is the event's
// half-angle tangent (or the rational just short of it when it is irrational;
// lambda / (1 - lambda) when the event is at a half turn). Such a step ends
// strictly before its event: the contacts are inside their edges and the
// fingers are reassigned there (MODEL.md section 13).
#pragma once

#include "dexrot/bracket.hpp"
#include "dexrot/events.hpp"

#include <optional>
#include <string>
#include <vector>

namespace dexrot {

enum class GaitMode { robust, exact, slip };

template <class FT>
struct GaitFinger {
  int finger = 0;         ///< 0..3
  std::size_t edge = 0;
  Point2<FT> point;       ///< body frame
};

template <class FT>
struct GaitStep {
  int free_finger = 0;
  GaitFinger<FT> fixed_first, fixed_second;  ///< on the triple's first and second edge
  GaitFinger<FT> pusher;                     ///< at the tracking foot M at the step's start
  TrackingEvent<FT> event;                   ///< what ended the step (unless partial)
  bool partial = false;                      ///< exact mode: stopped at the requested total
  bool stopped_short = false;                ///< slip mode: stopped at a rational t just short of an irrational event
  AngleValue<FT> rotation;                   ///< signed rotation of this step
  AngleValue<FT> total;                      ///< signed total after this step
  bool equilibrium_start = false;            ///< three force lines concurrent at the start
  bool equilibrium_end = false;              ///< ... and at the end (blocked steps)
  /// Body contact points at the end (blocked: the three fingers of the blocked
  /// configuration; partial: when the pose there is rational).
  std::optional<std::array<Point2<FT>, 3>> end_contacts;
};

/// Why a gait run stopped before reaching the request (typed; `reason` adds
/// the detail in words). Oracle: the answer's "stop" field (stop_name).
enum class GaitStop {
  none,             ///< reached the request
  fingers_meet,     ///< after a hand-over the two fixed fingers meet at a vertex
  step_limit,       ///< max_steps steps without reaching the request
  parallel_fixed,   ///< the fixed edges are parallel (no grip centre)
  pusher_off_edge,  ///< the pusher's contact (the foot of G) is off its edge
  stuck,            ///< slip mode: three consecutive steps cannot move
  leaves,           ///< robust/exact: a contact leaves its edge before the block
  tie,              ///< robust/exact: several events at once, G not at the second fixed finger
  blocked_i,        ///< robust/exact: G reaches the first fixed finger instead
  irrational,       ///< robust/exact: the blocked configuration is irrational
};

constexpr const char* stop_name(GaitStop s) {
  switch (s) {
    case GaitStop::none: return "none";
    case GaitStop::fingers_meet: return "fingers_meet";
    case GaitStop::step_limit: return "step_limit";
    case GaitStop::parallel_fixed: return "parallel_fixed";
    case GaitStop::pusher_off_edge: return "pusher_off_edge";
    case GaitStop::stuck: return "stuck";
    case GaitStop::leaves: return "leaves";
    case GaitStop::tie: return "tie";
    case GaitStop::blocked_i: return "blocked_i";
    case GaitStop::irrational: return "irrational";
  }
  return "?";
}

template <class FT>
struct GaitResult {
  Sense sense = Sense::ccw;
  std::vector<GaitStep<FT>> steps;
  AngleValue<FT> total;
  bool reached = false;
  GaitStop stop = GaitStop::none;  ///< why the gait stopped before reaching the request
  std::string reason;  ///< the same in words, with the step ("" if reached)
};

namespace detail {

/// tan(theta/2) of an angle 0 < theta <= pi given by its direction (arg z = theta).
template <class FT>
ExtendedSurd<FT> half_tangent_of(const Vec2<FT>& z) {
  if (sign_of(z.y) == Sign::zero) return ExtendedSurd<FT>::plus_infinity();  // theta = pi
  return ExtendedSurd<FT>(Surd<FT>(FT(-z.x / z.y), FT(FT(1) / z.y), squared_length(z)));
}

template <class FT>
bool concurrent_at(const Grip<FT>& g, std::size_t k, const Pose<FT>& pose, const Point2<FT>& pusher_body) {
  return force_lines_concurrent(g, k, pusher_body, pose);
}

template <class FT>
std::string tied_names(const TrackingEvent<FT>& ev) {
  std::string s;
  for (const auto& c : ev.events)
    s += (s.empty() ? "" : ", ") + (c.kind == EventKind::leaves ? "leaves " + std::string(contact_name(c.contact))
                                                                 : std::string(event_name(c.kind)));
  return s;
}

/// The rational rotation of direction z, if |z| is rational.
template <class FT>
std::optional<Rotation<FT>> rational_rotation(const Vec2<FT>& z) {
  return unit_rotation(z);
}

/// The slip policy lambda < 1 (run_gait): the half-angle tangent lambda t_e
/// at which a step stops, t_e its event's (the rational just short of it when
/// irrational: `short_of` is set; lambda / (1 - lambda) for an event at a half
/// turn, signed by the sense).
template <class FT>
FT fraction_of_slip(const ExtendedSurd<FT>& t_event, const FT& lambda, bool ccw, bool& short_of) {
  if (t_event.is_infinite()) {
    FT t = lambda / (FT(1) - lambda);
    return ccw ? t : FT(-t);
  }
  if (auto tr = t_event.value.rational()) return FT(lambda * *tr);
  short_of = true;
  return FT(lambda * simplest_short_of(t_event.value, 32));
}

}  // namespace detail

/// Runs the gait. `edges` = (a, b, c), P on closed e_a and Q on closed e_b are
/// the first step's fixed fingers (body = plane at the start), the request is
/// a signed exact angle (its sign gives the sense). Throws PreconditionError for bad
/// input (indices, contacts off their edges, P == Q); a gait that cannot go on
/// returns with `reason` set.
///
/// General form (polygons, n >= 4): `edges` is a cyclic edge sequence
/// e_0, e_1, ..., e_{p-1} (p >= 3) and step s fixes fingers on e_{s mod p},
/// e_{s+1 mod p} and pushes on e_{s+2 mod p}: the steps follow the triples
/// (e_s, e_{s+1}, e_{s+2}), e.g. a cycle of Lemma 5 links (survival.hpp). For a
/// triangle's (a, b, c) this is the schedule above. Every window of three must
/// be distinct edges (only the windows the steps use: a sequence of p edges
/// with max_steps <= p - 2 never wraps, so it may be an open path).
template <class FT>
GaitResult<FT> run_gait(const ConvexPolygon<FT>& poly, const std::vector<std::size_t>& sequence, Point2<FT> P,
                        Point2<FT> Q, const AngleValue<FT>& request, GaitMode mode, std::size_t max_steps,
                        const FT& slip_fraction = FT(1)) {
  const std::size_t p = sequence.size();
  if (p < 3) throw PreconditionError(Violation::bad_index, "the gait needs at least three edges");
  if (sign_of(slip_fraction) != Sign::positive || sign_of(FT(slip_fraction - 1)) == Sign::positive)
    throw PreconditionError(Violation::degenerate, "the slip fraction must be in (0, 1]");
  const bool full_slip = sign_of(FT(slip_fraction - 1)) == Sign::zero;  // slip mode: every step to its event
  for (std::size_t e : sequence) poly.check_index(static_cast<long long>(e), "edges[]");
  // The windows the steps use: all cyclic ones once the gait can wrap, else the first max_steps.
  const std::size_t windows = max_steps + 2 > p ? p : max_steps;
  for (std::size_t a = 0; a < windows; ++a)
    if (sequence[a] == sequence[(a + 1) % p] || sequence[a] == sequence[(a + 2) % p] ||
        sequence[(a + 1) % p] == sequence[(a + 2) % p])
      throw PreconditionError(Violation::bad_index, "every three consecutive edges of the gait must be distinct");
  std::array<std::size_t, 3> edges{sequence[0], sequence[1], sequence[2]};
  GaitResult<FT> out;
  const AngleValue<FT> zero = AngleValue<FT>::zero();
  out.sense = compare(request, zero) == Comparison::smaller ? Sense::cw : Sense::ccw;
  const bool ccw = out.sense == Sense::ccw;
  const AngleValue<FT> goal = ccw ? request : -request;  // magnitude
  AngleValue<FT> turned = zero;                           // magnitude so far
  out.total = zero;
  int free_finger = 0;
  int stalled = 0;  // slip mode: consecutive steps without motion
  std::optional<std::pair<Contact, int>> near_end;  // slip mode: a contact stopped just short of this edge end
  // Why the run stops: typed reason and its words always together.
  auto stop = [&](GaitStop why, std::string words) {
    out.stop = why;
    out.reason = std::move(words);
  };
  // Reassign after step s: f_{s+1} released, the free finger pushes; the triple
  // turns and the new fixed fingers are the old second fixed one and the pusher.
  auto hand_over = [&](std::size_t s, const Point2<FT>& Qb, const Point2<FT>& Rb) {
    edges = {edges[1], edges[2], sequence[(s + 3) % p]};
    P = Qb;
    Q = Rb;
    free_finger = (free_finger + 1) % 4;
    if (P != Q) return true;
    stop(GaitStop::fingers_meet, "step " + std::to_string(s + 1) + ": the two fixed fingers meet at a vertex");
    return false;
  };
  for (std::size_t s = 0; compare(turned, goal) == Comparison::smaller; ++s) {
    if (s == max_steps) {
      stop(GaitStop::step_limit, "step limit of " + std::to_string(max_steps) + " reached");
      return out;
    }
    const std::size_t a = edges[0], b = edges[1], c = edges[2];
    if (s > 0 && poly.edges_parallel(a, b)) {
      stop(GaitStop::parallel_fixed, "step " + std::to_string(s) + ": the fixed edges e_" + std::to_string(a) + " and e_" +
                   std::to_string(b) + " are parallel (no grip centre)");
      return out;
    }
    Grip<FT> g(poly, static_cast<long long>(a), static_cast<long long>(b), P, Q);
    GaitStep<FT> step;
    step.free_finger = free_finger;
    step.fixed_first = {(free_finger + 1) % 4, a, P};
    step.fixed_second = {(free_finger + 2) % 4, b, Q};
    Pose<FT> start = Pose<FT>::identity();
    TrackingState<FT> st0 = tracking_state(g, c, start);
    step.pusher = {(free_finger + 3) % 4, c, st0.M};
    if (sign_of(st0.s_M) == Sign::negative || sign_of(FT(st0.s_M - 1)) == Sign::positive) {
      stop(GaitStop::pusher_off_edge, "step " + std::to_string(s) + ": the pusher's contact (the foot of G on e_" + std::to_string(c) +
                   ") is off its edge");
      return out;
    }
    step.equilibrium_start = detail::concurrent_at(g, c, start, st0.M);
    step.event = first_event(g, c, out.sense);
    const TrackingEvent<FT>& ev = step.event;
    AngleValue<FT> left = goal - turned;
    // Exact and slip modes: does the request end inside this step, before its event?
    if (mode != GaitMode::robust) {
      bool before_pi = compare(left, AngleValue<FT>::from_direction(Vec2<FT>(FT(-1), FT(0)))) != Comparison::larger &&
                       left.turns == 0;
      if (before_pi) {
        ExtendedSurd<FT> t_left = detail::half_tangent_of(left.z);
        if (!ccw) t_left = -t_left;
        if (compare_along(t_left, ev.t, out.sense) != Comparison::larger) {
          step.partial = true;
          step.rotation = ccw ? left : -left;
          turned = goal;
          out.total = request;
          step.total = out.total;
          if (auto R = detail::rational_rotation(Vec2<FT>(left.z.x, ccw ? left.z.y : FT(-left.z.y)))) {
            Pose<FT> end = g.pose_for(*R);
            TrackingState<FT> st = tracking_state(g, c, end);
            step.end_contacts = std::array<Point2<FT>, 3>{end.to_body(P), end.to_body(Q), end.to_body(st.M)};
            step.equilibrium_end = detail::concurrent_at(g, c, end, end.to_body(st.M));
          }
          out.steps.push_back(step);
          break;
        }
      }
    }
    if (mode == GaitMode::slip) {
      // The step ends at its event (any kind), or just short of it when the
      // event's pose is irrational; a contact at an end that leaves at once: no motion.
      Rotation<FT> R_end;
      // A contact that the previous step stopped just short of an edge end sits
      // at that end in the exact configuration; when it is this step's first
      // event, leaving over the same end, it would leave at once there: no motion.
      const bool leaves_at_once =
          ev.at_start || (near_end && ev.kind == EventKind::leaves && ev.contact == near_end->first && ev.end == near_end->second);
      if (leaves_at_once) {
        R_end = Rotation<FT>{};
      } else if (!full_slip) {
        R_end = rotation_from_half_tangent(detail::fraction_of_slip(ev.t, slip_fraction, ccw, step.stopped_short));
      } else if (ev.t.is_infinite()) {
        R_end = Rotation<FT>{FT(-1), FT(0)};
      } else if (auto tr = ev.t.value.rational()) {
        R_end = rotation_from_half_tangent(*tr);
      } else {
        R_end = rotation_from_half_tangent(simplest_short_of(ev.t.value, 32));
        step.stopped_short = true;
      }
      const bool moved = !leaves_at_once;
      AngleValue<FT> rot = AngleValue<FT>::from_direction(Vec2<FT>(R_end.c, R_end.s));
      if (!ccw && moved) rot.turns = -1;  // theta in [-pi, 0)
      step.rotation = rot;
      turned = turned + (ccw ? rot : -rot);
      out.total = out.total + step.rotation;
      step.total = out.total;
      Pose<FT> end = g.pose_for(R_end);
      TrackingState<FT> st = tracking_state(g, c, end);
      Point2<FT> Pb = end.to_body(P), Qb = end.to_body(Q), Rb = end.to_body(st.M);
      step.end_contacts = std::array<Point2<FT>, 3>{Pb, Qb, Rb};
      step.equilibrium_end = detail::concurrent_at(g, c, end, Rb);
      out.steps.push_back(step);
      stalled = moved ? 0 : stalled + 1;
      if (stalled == 3) {
        stop(GaitStop::stuck, "step " + std::to_string(s) + ": stuck, three consecutive steps cannot move (a contact at an "
                     "end of its edge would leave at once)");
        return out;
      }
      if (compare(turned, goal) != Comparison::smaller) break;
      // The contact left near an end moves with its finger: P is released, Q becomes P, R becomes Q.
      if (full_slip && step.stopped_short && ev.kind == EventKind::leaves) near_end = std::make_pair(ev.contact, ev.end);
      if (near_end) {
        if (near_end->first == Contact::P) near_end.reset();
        else near_end->first = near_end->first == Contact::Q ? Contact::P : Contact::Q;
      }
      if (!hand_over(s, Qb, Rb)) return out;
      continue;
    }
    if (!reaches(ev, EventKind::blocked_j)) {
      out.steps.push_back(step);
      const GaitStop why =
          ev.kind == EventKind::leaves ? GaitStop::leaves : ev.kind == EventKind::tie ? GaitStop::tie : GaitStop::blocked_i;
      stop(why, "step " + std::to_string(s) + ": " +
                    (ev.kind == EventKind::leaves
                        ? "contact " + std::string(contact_name(ev.contact)) + " leaves its edge before the body is blocked"
                        : ev.kind == EventKind::tie
                              ? "several events at once (" + detail::tied_names(ev) + ") without G reaching the second fixed finger"
                              : std::string("G reaches the first fixed finger (blocked_i) instead of the second")));
      return out;
    }
    step.rotation = *ev.angle;
    AngleValue<FT> magnitude = ccw ? *ev.angle : -*ev.angle;
    turned = turned + magnitude;
    out.total = out.total + step.rotation;
    step.total = out.total;
    std::optional<Pose<FT>> end = blocked_pose(g, ev);
    if (!end && compare(turned, goal) != Comparison::smaller) {  // reached; the end pose is irrational but not needed
      out.steps.push_back(step);
      break;
    }
    if (!end) {
      out.steps.push_back(step);
      stop(GaitStop::irrational, "step " + std::to_string(s) +
                   ": the blocked configuration has irrational body coordinates (|z|^2 is not a rational square)");
      return out;
    }
    TrackingState<FT> st = tracking_state(g, c, *end);
    Point2<FT> Pb = end->to_body(P), Qb = end->to_body(Q), Rb = end->to_body(st.M);
    step.end_contacts = std::array<Point2<FT>, 3>{Pb, Qb, Rb};
    step.equilibrium_end = detail::concurrent_at(g, c, *end, Rb);
    out.steps.push_back(step);
    if (compare(turned, goal) != Comparison::smaller) break;  // reached: no hand-over needed
    if (!hand_over(s, Qb, Rb)) return out;
  }
  out.reached = true;
  return out;
}

/// The triangle schedule: the cyclic sequence (a, b, c).
template <class FT>
GaitResult<FT> run_gait(const ConvexPolygon<FT>& poly, std::array<std::size_t, 3> edges, Point2<FT> P, Point2<FT> Q,
                        const AngleValue<FT>& request, GaitMode mode, std::size_t max_steps,
                        const FT& slip_fraction = FT(1)) {
  return run_gait(poly, std::vector<std::size_t>(edges.begin(), edges.end()), std::move(P), std::move(Q), request, mode,
                  max_steps, slip_fraction);
}

}  // namespace dexrot
