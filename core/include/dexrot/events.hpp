// events.hpp - the first event along the tracking motion (SPEC 3).
//
// Setting. A Grip holds plane points P (on e_i) and Q (on e_j); the reference
// pose is the identity. The body turns by theta in the chosen sense (ccw:
// theta increases from 0; cw: it decreases) and at each theta its pose is
// Grip::pose_for(R_theta). The tracking finger on e_k (k != i, j) always sits
// at M, the foot of the grip centre G on e_k.
//
// Contact parameters are trigonometric-affine. With X_b the body intersection
// of lines e_i and e_j and the body contacts p_b = X_b + lP d_i, q_b = X_b + lQ d_j,
// the constraint reads R^T (P - Q) = p_b - q_b = lP d_i - lQ d_j. So v = R^T (P - Q)
// = cos * w + sin * w' (w = P - Q, w' = (w.y, -w.x)) is linear in (cos, sin),
// lP = det(v, d_j)/det(d_i, d_j) and lQ = det(v, d_i)/det(d_i, d_j) are too, and
// so is G_b - X_b (G_b = the body grip centre, the intersection of the body
// normals at p_b and q_b). Hence each of s_P, s_Q, s_M (s_M = edge parameter
// of the foot of G_b on e_k) is alpha + beta cos + gamma sin with rational
// coefficients: contact_forms() evaluates the body construction at v = 0, w, w'.
//
// Events. With t = tan(theta/2), s = K (K = 0 or 1) is the quadratic
//   (alpha - beta - K) t^2 + 2 gamma t + (alpha + beta - K) = 0,
// whose roots are surds; theta = +-pi is t = +-infinity (leading coefficient 0).
// Along s(theta), at a point where s = K: s' = -beta sin + gamma cos has the
// sign of the quadratic's slope there (dt/dtheta > 0), and s'' = alpha - K. A
// contact LEAVES only where s actually exits [0, 1]: s' pushes it outwards in
// the motion's sense, or s' = 0 and s'' points outwards. A double root where s
// touches 0 or 1 and turns back is not a leave. (s' = s'' = 0 at s = K would
// make s constant, which needs P = Q, rejected.)
//
// blocked_j (G reaches Q) happens when the plane normal R n_i is parallel to
// Q - P; blocked_i (G reaches P) when R n_j is. With z = (Q - P) * conj(n) as
// complex numbers (n = n_i or n_j), e^{i theta} is a positive multiple of z or
// of -z: cos, sin lie in Q(sqrt(|z|^2)) and t = sin/(1 + cos) =
// (sqrt(|z|^2) - z.x)/z.y is a surd. Each blocked event recurs with period pi.
//
// Decisions (documented in the report to the project, see also the tests):
//  * Search range. Because each blocked event recurs with period pi, the first
//    event of a ccw motion lies in theta in [0, pi] (t in [0, +inf]), of a cw
//    motion in [-pi, 0]. Moreover theta = +-pi is never the first event: a
//    blocked event sits at +-pi only when the start itself is blocked (det(n, Q - P)
//    = 0), and then the other blocked event has det != 0, hence roots t and
//    -1/t of opposite signs, both finite: it comes strictly earlier. t = +-inf
//    is nevertheless handled throughout (it shows up in all_candidate_events).
//  * Events exactly at the start (theta = 0) are ignored -- a blocked start is
//    reported by the flags start_blocked_j / start_blocked_i and its next
//    occurrence (at +-pi) is the candidate -- EXCEPT a contact that starts
//    exactly at an end of its edge (s(0) = 0 or 1) and moves out of [0, 1] at
//    once in the chosen sense (decided by s'(0) = gamma, or s''(0) = alpha - K
//    when gamma = 0): it leaves immediately, reported as a `leaves` event at
//    theta = 0 (t = 0, at_start = true).
//  * Several different events at exactly the same theta form a `tie`; all of
//    them are listed (in the order blocked_j, blocked_i, leaves P, Q, R).
//  * Exact poses. A blocked rotation is the rational direction z (arg z =
//    theta, sign chosen so), but cos theta = z.x/|z| is irrational unless |z|^2
//    is a rational square. So event_pose() returns the exact pose of any event
//    with coordinates in Q(sqrt r) (Pose<Surd<FT>>), and blocked_pose() returns
//    the rational Pose<FT> only when the blocked rotation is rational
//    (std::nullopt otherwise).
#pragma once

#include "dexrot/surd.hpp"
#include "dexrot/tracking.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace dexrot {

enum class Sense { ccw, cw };
enum class EventKind { blocked_j, blocked_i, leaves, tie };
enum class Contact { P, Q, R };

constexpr std::string_view sense_name(Sense s) { return s == Sense::ccw ? "ccw" : "cw"; }
constexpr std::string_view event_name(EventKind k) {
  switch (k) {
    case EventKind::blocked_j: return "blocked_j";
    case EventKind::blocked_i: return "blocked_i";
    case EventKind::leaves: return "leaves";
    case EventKind::tie: return "tie";
  }
  return "unknown";
}
constexpr std::string_view contact_name(Contact c) {
  switch (c) {
    case Contact::P: return "P";
    case Contact::Q: return "Q";
    case Contact::R: return "R";
  }
  return "unknown";
}
/// positive for ccw (theta increasing), negative for cw.
constexpr Sign sense_sign(Sense s) { return s == Sense::ccw ? Sign::positive : Sign::negative; }

// ---- contact parameters as functions of the rotation ----

/// alpha + beta cos(theta) + gamma sin(theta).
template <class FT>
struct TrigForm {
  FT alpha{0}, beta{0}, gamma{0};

  /// Value at cos = c, sin = s in any field containing FT (FT itself, Surd<FT>).
  template <class S>
  S at(const S& c, const S& s) const {
    return S(alpha) + S(beta) * c + S(gamma) * s;
  }
  FT at(const Rotation<FT>& R) const { return at<FT>(R.c, R.s); }
  FT at_start() const { return alpha + beta; }  ///< theta = 0
  FT at_pi() const { return alpha - beta; }     ///< theta = +-pi
};

/// The three contact parameters s_P (on e_i), s_Q (on e_j), s_M (on e_k).
template <class FT>
struct ContactForms {
  TrigForm<FT> s_P, s_Q, s_M;
};

/// Body-frame contact parameters when the body contacts differ by v = p_b - q_b
/// (affine in v): the construction of the header comment.
template <class FT>
std::array<FT, 3> contact_parameters_from_difference(const ConvexPolygon<FT>& poly, std::size_t i, std::size_t j,
                                                     std::size_t k, const Vec2<FT>& v) {
  Vec2<FT> di = poly.direction(i), dj = poly.direction(j);
  FT D = cross(di, dj);
  FT lP = cross(v, dj) / D, lQ = cross(v, di) / D;
  Point2<FT> X = intersect(poly.edge_line(i), poly.edge_line(j));
  Point2<FT> p = X + lP * di, q = X + lQ * dj;
  Point2<FT> G = intersect(Line2<FT>{p, poly.outward_normal(i)}, Line2<FT>{q, poly.outward_normal(j)});
  return {poly.edge_parameter(i, p), poly.edge_parameter(j, q), poly.edge_parameter(k, foot(G, poly.edge_line(k)))};
}

/// s_P, s_Q, s_M as functions alpha + beta cos + gamma sin of the rotation of
/// the grip's motion. Needs k < n (any k, also i or j, gives a well-defined form).
template <class FT>
ContactForms<FT> contact_forms(const Grip<FT>& grip, std::size_t k) {
  const auto& poly = grip.polygon();
  Vec2<FT> w = grip.P() - grip.Q();
  Vec2<FT> w_perp{w.y, FT(-w.x)};
  auto f0 = contact_parameters_from_difference(poly, grip.i(), grip.j(), k, Vec2<FT>{});
  auto fc = contact_parameters_from_difference(poly, grip.i(), grip.j(), k, w);
  auto fs = contact_parameters_from_difference(poly, grip.i(), grip.j(), k, w_perp);
  auto form = [&](int m) { return TrigForm<FT>{f0[m], FT(fc[m] - f0[m]), FT(fs[m] - f0[m])}; };
  return {form(0), form(1), form(2)};
}

// ---- the exact core lifted to any field S containing FT (FT or Surd<FT>) ----

template <class S, class FT>
Vec2<S> lift(const Vec2<FT>& v) {
  return {S(v.x), S(v.y)};
}

/// Lemma 1's pose for rotation R, computed over S.
template <class S, class FT>
Pose<S> grip_pose(const Grip<FT>& grip, const Rotation<S>& R) {
  const auto& poly = grip.polygon();
  Vec2<FT> ni = poly.outward_normal(grip.i()), nj = poly.outward_normal(grip.j());
  return {R, motion_translation(lift<S>(ni), S(dot(ni, poly.vertex(grip.i()))), lift<S>(nj),
                                S(dot(nj, poly.vertex(grip.j()))), lift<S>(grip.P()), lift<S>(grip.Q()), R)};
}

/// G, M (plane) and the three body edge parameters at a pose, over S.
template <class S>
struct ContactSnapshot {
  Point2<S> G, M;
  S s_P, s_Q, s_M;
};

template <class S, class FT>
ContactSnapshot<S> contact_snapshot(const Grip<FT>& grip, std::size_t k, const Pose<S>& pose) {
  const auto& poly = grip.polygon();
  auto param = [&](std::size_t e, const Point2<S>& body) {
    Vec2<S> d = lift<S>(poly.direction(e));
    return S(dot(body - lift<S>(poly.vertex(e)), d) / squared_length(d));
  };
  ContactSnapshot<S> out;
  Point2<S> P = lift<S>(grip.P()), Q = lift<S>(grip.Q());
  out.G = intersect(Line2<S>{P, pose.R.apply(lift<S>(poly.outward_normal(grip.i())))},
                    Line2<S>{Q, pose.R.apply(lift<S>(poly.outward_normal(grip.j())))});
  out.M = foot(out.G, Line2<S>{pose.to_plane(lift<S>(poly.vertex(k))), pose.R.apply(lift<S>(poly.direction(k)))});
  out.s_P = param(grip.i(), pose.to_body(P));
  out.s_Q = param(grip.j(), pose.to_body(Q));
  out.s_M = param(k, pose.to_body(out.M));
  return out;
}

/// The rotation with half-angle tangent t (t = +-inf: the rotation by pi), over Surd<FT>.
template <class FT>
Rotation<Surd<FT>> rotation_at(const ExtendedSurd<FT>& t) {
  if (t.is_infinite()) return {Surd<FT>(-1), Surd<FT>(0)};
  const Surd<FT>& x = t.value;
  Surd<FT> one(1), den = one + x * x;
  return {(one - x * x) / den, (Surd<FT>(2) * x) / den};
}

// ---- events ----

/// One event of the tracking motion.
template <class FT>
struct EventCandidate {
  EventKind kind = EventKind::leaves;  ///< blocked_j, blocked_i or leaves
  Contact contact = Contact::P;        ///< leaves: the contact that leaves
  int end = 0;                         ///< leaves: the end it leaves through (s = 0 or s = 1)
  ExtendedSurd<FT> t;                  ///< tan(theta/2); +-inf for theta = +-pi
  std::optional<Vec2<FT>> rotation;    ///< blocked: z with arg z = theta (unnormalised)
  /// theta exactly, whenever e^{i theta} has a rational direction (blocked
  /// events always; leaves when t is rational or infinite).
  std::optional<AngleValue<FT>> angle;
};

/// The event that ends the motion (or a tie of several).
template <class FT>
struct TrackingEvent {
  EventKind kind = EventKind::tie;
  Contact contact = Contact::P;  ///< kind == leaves
  int end = 0;                   ///< kind == leaves
  ExtendedSurd<FT> t;            ///< tan(theta/2) of the event (of all tied events)
  std::optional<Vec2<FT>> rotation;  ///< when a blocked event is among the events
  std::optional<AngleValue<FT>> angle;
  std::vector<EventCandidate<FT>> events;  ///< the simultaneous events (one unless kind == tie)
  Sense sense = Sense::ccw;
  bool at_start = false;          ///< theta = 0: a contact at an edge end that moves out at once
  bool start_blocked_j = false;   ///< G = Q at the reference pose
  bool start_blocked_i = false;   ///< G = P at the reference pose
};

/// smaller, equal, larger as event parameter a comes before, with, after b in the motion's sense.
template <class FT>
Comparison compare_along(const ExtendedSurd<FT>& a, const ExtendedSurd<FT>& b, Sense sense) {
  return sense == Sense::ccw ? compare(a, b) : compare(b, a);
}

namespace detail {

template <class FT>
std::optional<AngleValue<FT>> angle_of(const ExtendedSurd<FT>& t, Sense sense) {
  if (t.is_infinite()) return AngleValue<FT>{Vec2<FT>(FT(-1), FT(0)), sense == Sense::ccw ? 0 : -1};
  if (auto q = t.value.rational()) return AngleValue<FT>::from_half_tangent(*q);
  return std::nullopt;
}

/// The first occurrence in the motion's sense (theta in (0, pi] or [-pi, 0)) of
/// "R n is parallel to Q - P".
template <class FT>
EventCandidate<FT> blocked_candidate(EventKind kind, const Vec2<FT>& n, const Vec2<FT>& PQ, Sense sense) {
  // z = (Q - P) * conj(n): R n = e^{i theta} n is parallel to Q - P iff e^{i theta} = +-z/|z|.
  Vec2<FT> z{dot(PQ, n), cross(n, PQ)};
  const Sign sigma = sense_sign(sense);
  EventCandidate<FT> ev;
  ev.kind = kind;
  FT N = squared_length(z);
  Sign sy = sign_of(z.y);
  if (sy == Sign::zero) {  // blocked at the start; next at theta = +-pi
    FT m = sign_of(z.x) == Sign::negative ? FT(-z.x) : z.x;
    ev.rotation = Vec2<FT>(FT(-m), FT(0));
    ev.t = ExtendedSurd<FT>::infinity(sigma);
    ev.angle = AngleValue<FT>{*ev.rotation, sense == Sense::ccw ? 0 : -1};
    return ev;
  }
  if (sy != sigma) z = -z;  // sin theta must have the motion's sign
  ev.rotation = z;
  // t = sin/(1 + cos) = z.y/(|z| + z.x) = (|z| - z.x)/z.y
  ev.t = ExtendedSurd<FT>(Surd<FT>(FT(-z.x / z.y), FT(FT(1) / z.y), N));
  ev.angle = AngleValue<FT>{z, sense == Sense::ccw ? 0 : -1};
  return ev;
}

/// positive if s moves above K, negative below, just after the point where s = K,
/// in the motion's sense; d1 = sign of ds/dtheta there, d2 = sign of d2s/dtheta2.
inline Sign side_after(Sign d1, Sign d2, Sign sigma) { return d1 != Sign::zero ? d1 * sigma : d2; }

/// The first exit of s (form f) from [0, 1] in the motion's sense within
/// theta in [0, pi] (resp. [-pi, 0]); nullopt if none. Assumes 0 <= s(0) <= 1.
template <class FT>
std::optional<EventCandidate<FT>> leave_candidate(const TrigForm<FT>& f, Contact contact, Sense sense) {
  const Sign sigma = sense_sign(sense);
  std::optional<EventCandidate<FT>> best;
  auto offer = [&](int end, const ExtendedSurd<FT>& t) {
    if (best && compare_along(best->t, t, sense) != Comparison::larger) return;
    EventCandidate<FT> ev;
    ev.kind = EventKind::leaves;
    ev.contact = contact;
    ev.end = end;
    ev.t = t;
    ev.angle = angle_of(t, sense);
    best = ev;
  };
  for (int K = 0; K <= 1; ++K) {
    const Sign outward = K == 0 ? Sign::negative : Sign::positive;
    const FT a = f.alpha - f.beta - K, b = 2 * f.gamma, c = f.alpha + f.beta - K;
    const Sign d2 = sign_of(FT(f.alpha - K));  // s'' where s = K
    // The start: s(0) = K and s moves out at once (s'(0) = gamma).
    if (sign_of(c) == Sign::zero && side_after(sign_of(f.gamma), d2, sigma) == outward) {
      offer(K, ExtendedSurd<FT>(Surd<FT>(0)));
      continue;
    }
    QuadraticRoots<FT> qr = quadratic_roots(a, b, c);
    if (qr.identically_zero) continue;  // s == K constantly: never exits (impossible for P != Q)
    for (const auto& root : qr.roots) {
      if (root.value.sign() != sigma) continue;  // not strictly ahead of the start
      if (side_after(root.slope, d2, sigma) == outward) offer(K, ExtendedSurd<FT>(root.value));
    }
    if (sign_of(a) == Sign::zero) {  // s(+-pi) = K: root at t = +-inf; s'(pi) = -gamma
      if (side_after(-sign_of(f.gamma), d2, sigma) == outward) offer(K, ExtendedSurd<FT>::infinity(sigma));
    }
  }
  return best;
}

template <class FT>
void validate_tracking_edge(const Grip<FT>& grip, std::size_t k) {
  check_tracking_edge(grip, static_cast<long long>(k));  // tracking.hpp: range, k != i, j
  if (grip.P() == grip.Q())
    throw PreconditionError(Violation::degenerate,
                            "P == Q (both at the shared vertex of e_i and e_j): the grip does not determine a motion");
}

template <class FT>
void validate_tracking_start(const ContactForms<FT>& forms) {
  FT s0 = forms.s_M.at_start();
  if (sign_of(s0) == Sign::negative || sign_of(FT(s0 - 1)) == Sign::positive)
    throw PreconditionError(Violation::not_on_edge,
                            "tracking contact M (the foot of G on e_k) is not on the closed edge e_k "
                            "at the reference pose (s_M = " + to_text(s0) + ")");
}

}  // namespace detail

/// Every event that can end the motion, sorted in the motion's order: the first
/// occurrence of blocked_j and of blocked_i in theta in (0, pi] (cw: [-pi, 0)),
/// and for each contact its first exit from its edge (theta = 0 for an
/// immediate exit, see the header). Ties keep the order blocked_j, blocked_i,
/// leaves P, Q, R. Throws PreconditionError: bad_index (k out of range or k = i, j),
/// degenerate (P == Q), not_on_edge (M(0) not on the closed e_k).
template <class FT>
std::vector<EventCandidate<FT>> all_candidate_events(const Grip<FT>& grip, std::size_t k, Sense sense) {
  detail::validate_tracking_edge(grip, k);
  ContactForms<FT> forms = contact_forms(grip, k);
  detail::validate_tracking_start(forms);
  const auto& poly = grip.polygon();
  Vec2<FT> PQ = grip.Q() - grip.P();
  std::vector<EventCandidate<FT>> out;
  out.push_back(detail::blocked_candidate(EventKind::blocked_j, poly.outward_normal(grip.i()), PQ, sense));
  out.push_back(detail::blocked_candidate(EventKind::blocked_i, poly.outward_normal(grip.j()), PQ, sense));
  const std::pair<const TrigForm<FT>*, Contact> contacts[] = {
      {&forms.s_P, Contact::P}, {&forms.s_Q, Contact::Q}, {&forms.s_M, Contact::R}};
  for (const auto& [form, who] : contacts)
    if (auto ev = detail::leave_candidate(*form, who, sense)) out.push_back(*ev);
  std::stable_sort(out.begin(), out.end(), [&](const EventCandidate<FT>& a, const EventCandidate<FT>& b) {
    return compare_along(a.t, b.t, sense) == Comparison::smaller;
  });
  return out;
}

/// The first event of the tracking motion (SPEC 3). Same errors as all_candidate_events.
template <class FT>
TrackingEvent<FT> first_event(const Grip<FT>& grip, std::size_t k, Sense sense) {
  std::vector<EventCandidate<FT>> all = all_candidate_events(grip, k, sense);
  TrackingEvent<FT> ev;
  ev.sense = sense;
  const auto& poly = grip.polygon();
  Vec2<FT> PQ = grip.Q() - grip.P();
  ev.start_blocked_j = sign_of(cross(poly.outward_normal(grip.i()), PQ)) == Sign::zero;
  ev.start_blocked_i = sign_of(cross(poly.outward_normal(grip.j()), PQ)) == Sign::zero;
  // all is non-empty: the two blocked events are always there.
  for (const auto& c : all) {
    if (compare_along(c.t, all.front().t, sense) != Comparison::equal) break;
    ev.events.push_back(c);
  }
  const EventCandidate<FT>& first = ev.events.front();
  ev.kind = ev.events.size() > 1 ? EventKind::tie : first.kind;
  ev.t = first.t;
  ev.angle = first.angle;
  ev.at_start = first.t.is_finite() && first.t.value.sign() == Sign::zero;
  for (const auto& c : ev.events) {
    if (c.rotation && !ev.rotation) {
      ev.rotation = c.rotation;
      ev.angle = c.angle;
    }
    if (c.kind == EventKind::leaves && ev.kind == EventKind::leaves) {
      ev.contact = c.contact;
      ev.end = c.end;
    }
  }
  return ev;
}

/// The sense of motion that brings the grip to the Definition 1 blocked
/// configuration with G at Q (target blocked_j: the inward normal at P points
/// from P to Q, so Q's body point lies on the polygon's side of e_i) or with G
/// at P (target blocked_i: the inward normal at Q points from Q to P). That
/// configuration is reached at the rotation e^{i theta} = -z_i/|z_i| resp.
/// z_j/|z_j| (z = (Q - P) conj(n), see blocked_candidate); its sense is the sign
/// of sin theta. std::nullopt when theta is 0 (the start is that
/// configuration) or pi (both senses reach it together).
template <class FT>
std::optional<Sense> sense_towards(const Grip<FT>& grip, EventKind target) {
  const auto& poly = grip.polygon();
  Vec2<FT> PQ = grip.Q() - grip.P();
  Sign s = target == EventKind::blocked_j ? -sign_of(cross(poly.outward_normal(grip.i()), PQ))
                                          : sign_of(cross(poly.outward_normal(grip.j()), PQ));
  if (s == Sign::zero) return std::nullopt;
  return s == Sign::positive ? Sense::ccw : Sense::cw;
}

/// True iff the event is `kind`, or a tie that includes it.
template <class FT>
bool reaches(const TrackingEvent<FT>& ev, EventKind kind) {
  for (const auto& c : ev.events)
    if (c.kind == kind) return true;
  return false;
}

/// The exact pose at parameter t (Lemma 1 with the rotation of half-angle
/// tangent t), coordinates in Q(sqrt r) for t in Q(sqrt r).
template <class FT>
Pose<Surd<FT>> event_pose(const Grip<FT>& grip, const ExtendedSurd<FT>& t) {
  return grip_pose(grip, rotation_at(t));
}
template <class FT>
Pose<Surd<FT>> event_pose(const Grip<FT>& grip, const TrackingEvent<FT>& ev) {
  return event_pose(grip, ev.t);
}

/// The rotation e^{i arg z} (z != 0) when its cosine and sine lie in FT, i.e.
/// |z|^2 is a square in FT (multiquadratic.hpp overloads it for its fields).
template <class FT>
std::optional<Rotation<FT>> unit_rotation(const Vec2<FT>& z) {
  std::optional<FT> m = exact_sqrt(squared_length(z));
  if (!m) return std::nullopt;
  return Rotation<FT>{FT(z.x / *m), FT(z.y / *m)};
}

/// The rational pose at a blocked event (or a tie that contains one) when the
/// blocked rotation is rational, i.e. |z|^2 is a rational square; std::nullopt
/// when cos, sin are irrational (use event_pose for the exact surd pose) or
/// when no blocked event is among ev.events.
template <class FT>
std::optional<Pose<FT>> blocked_pose(const Grip<FT>& grip, const TrackingEvent<FT>& ev) {
  if (!ev.rotation) return std::nullopt;
  std::optional<Rotation<FT>> R = unit_rotation(*ev.rotation);
  if (!R) return std::nullopt;
  return grip.pose_for(*R);
}

}  // namespace dexrot
