// ops_gait.cpp - the picture of the op gait (section 2.2; oracle op in tools/io/ops_gait.cpp).
//
// Two views of one run: the body frame (one panel per step, up to six: the
// blocked configuration that ends it), and the world frame of the paper's
// Figure 3 (the hand fixed, the body turning in it; an animated SVG layer
// plays the steps). Rational gaits are drawn from their rational values;
// robust and exact gaits on irrational edge lengths run in the field of the
// lengths (gait_field.hpp) and are drawn from the same exact values, rounded
// to rationals within 2^-64 for the picture only (the printed values stay
// exact).
#include "builders.hpp"

#include "decimal.hpp"
#include "scene.hpp"
#include "text.hpp"

#include "dexrot/gait.hpp"
#include "dexrot/gait_field.hpp"
#include "dexrot/io/errors.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_blocking.hpp"
#include "dexrot/io/oracle.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

namespace {

using MQ = Multiquadratic<Q>;

// Drawing coordinates of exact values: a rational is itself; a field element
// a_0 + sum a_M sqrt(b_M) takes the lower 2^-64 bracket of each root.
Q approx(const Q& x) { return x; }
Q approx(const MQ& x) {
  Q s(0);
  for (const auto& [m, c] : x.terms()) s += m == 0 ? c : Q(c * x.basis()->root_bracket(m, 64).first);
  return s;
}
template <class FT>
V approx(const Vec2<FT>& p) {
  return {approx(p.x), approx(p.y)};
}

template <class FT>
std::string value_text(const FT& x) {
  json j = io::to_json(x);
  return j.is_string() ? j.get<std::string>() : j.dump();
}
template <class FT>
std::string exact_point_text(const Vec2<FT>& p) {
  return "(" + value_text(p.x) + ", " + value_text(p.y) + ")";
}
template <class FT>
std::string exact_angle_text(const AngleValue<FT>& a) {
  return "z = " + exact_point_text(a.z) + ", turns = " + std::to_string(a.turns);
}

/// A rigid map x -> R x + u of the plane (exact), R = (c, s) a unit rotation.
template <class FT>
struct Rigid {
  FT c{1}, s{0};
  Vec2<FT> u{FT(0), FT(0)};
  Vec2<FT> apply(const Vec2<FT>& x) const { return {c * x.x - s * x.y + u.x, s * x.x + c * x.y + u.y}; }
  /// (this o r)(x) = this(r(x)).
  Rigid after(const Rigid& r) const {
    Rigid out;
    out.c = c * r.c - s * r.s;
    out.s = s * r.c + c * r.s;
    out.u = apply(r.u);
    return out;
  }
};

/// The step's motion from its end body frame to its plane frame (= the body
/// frame at its start): the fixed fingers stay put, so the map takes the end
/// contacts c0, c1 to P, Q. Exact: |c1 - c0| = |Q - P|, so R = (v.w, v x w) / |v|^2.
template <class FT>
std::optional<Rigid<FT>> step_motion(const GaitStep<FT>& st) {
  if (!st.end_contacts) return std::nullopt;
  const auto& e = *st.end_contacts;
  Vec2<FT> v = e[1] - e[0], w = st.fixed_second.point - st.fixed_first.point;
  FT n = dot(v, v);
  if (sign_of(n) == Sign::zero) return std::nullopt;
  Rigid<FT> r;
  r.c = dot(v, w) / n;
  r.s = FT(v.x * w.y - v.y * w.x) / n;
  Vec2<FT> Rc0{r.c * e[0].x - r.s * e[0].y, r.s * e[0].x + r.c * e[0].y};
  r.u = st.fixed_first.point - Rc0;
  return r;
}

std::string finger_name(int finger) { return "f" + std::to_string(finger); }
std::string edge_name(std::size_t edge) { return "e" + std::to_string(edge); }

template <class FT>
std::string step_end_text(const GaitStep<FT>& st) {
  if (st.partial) return "stops part way, at the request";
  if (reaches(st.event, EventKind::blocked_j)) return "blocked_j: G reaches " + finger_name(st.fixed_second.finger);
  if (st.event.kind == EventKind::leaves) return "leaves: contact " + std::string(contact_name(st.event.contact));
  return std::string(event_name(st.event.kind));
}

constexpr std::size_t body_panels = 6;     // body-frame panels (steps 0..5)
constexpr std::size_t world_steps = 24;    // steps in the world view and its animation
constexpr long samples_per_step = 8;       // animation frames per step (exact poses)

/// The picture of a run over FT (Q, or the field of the edge lengths).
template <class FT>
Picture gait_picture(const ConvexPolygon<FT>& poly, const std::vector<std::size_t>& edges, const Vec2<FT>& P0,
                     const Vec2<FT>& Q0, const AngleValue<Q>& request, GaitMode mode, const GaitResult<FT>& r,
                     const ConvexPolygon<Q>& drawn) {
  Picture pic;
  pic.shared_box = true;
  pic.panel_w = Q(420);
  pic.columns = 2;
  auto& val = pic.values;
  std::string seq;
  for (std::size_t a = 0; a < edges.size(); ++a) seq += (a ? ", " : "") + std::to_string(edges[a]);
  val.push_back("polygon = " + polygon_text(drawn) + "   edges = (" + seq + ")   P = " + exact_point_text(P0) +
                "   Q = " + exact_point_text(Q0));
  val.push_back("request: " + angle_text(request) + "   sense = " + std::string(sense_name(r.sense)) + "   mode = " +
                (mode == GaitMode::exact ? "exact" : mode == GaitMode::slip ? "slip" : "robust"));
  if (poly.size() && !std::is_same_v<FT, Q>)
    val.push_back("irrational edge lengths: the run's values are exact in the field of the edge lengths; the "
                  "picture rounds them to rationals within 2^-64");

  // World poses: world[s] maps the body frame at step s's start to the world
  // (world[0] the identity); world[s + 1] = world[s] o motion of step s.
  std::vector<Rigid<FT>> world{Rigid<FT>{}}, motion;
  for (std::size_t s = 0; s < r.steps.size() && s < world_steps; ++s) {
    auto m = step_motion(r.steps[s]);
    if (!m) break;
    motion.push_back(*m);
    world.push_back(world.back().after(*m));
  }

  // The world panel: the polygon at the start and after each step, the fingers
  // where the hand holds them, and the animation.
  Panel wp;
  wp.own_box = true;
  std::vector<V> start_pts;
  for (const auto& v : poly.vertices()) start_pts.push_back(approx(v));
  add_polygon(wp, start_pts, "world-start");
  for (std::size_t s = 1; s < world.size(); ++s) {
    std::vector<V> pts;
    for (const auto& v : poly.vertices()) pts.push_back(approx(world[s].apply(v)));
    add_polygon(wp, pts, s + 1 == world.size() ? "world-end" : "world-step");
  }
  Animation anim;
  for (std::size_t s = 0; s + 1 < world.size(); ++s) {
    const GaitStep<FT>& st = r.steps[s];
    const Rigid<FT>& W = world[s];
    const Rigid<FT>& m = motion[s];
    // The fixed fingers stay where the hand holds them for the whole step.
    const V first = approx(W.apply(st.fixed_first.point)), second = approx(W.apply(st.fixed_second.point));
    const std::string caption = "step " + std::to_string(s) + ": " + finger_name(st.pusher.finger) + " pushes " +
                                edge_name(st.pusher.edge) + ", " + finger_name(st.fixed_first.finger) + " and " +
                                finger_name(st.fixed_second.finger) + " fixed";
    // Exact poses along the step: rotation half-tangents t_end i / k (the
    // pusher tracks the foot of G, tracking.hpp); a half turn is shown at its ends only.
    Grip<FT> g(poly, static_cast<long long>(st.fixed_first.edge), static_cast<long long>(st.fixed_second.edge),
               st.fixed_first.point, st.fixed_second.point);
    const bool half_turn = sign_of(FT(m.c + FT(1))) == Sign::zero;
    const FT t_end = half_turn ? FT(0) : FT(m.s / FT(m.c + FT(1)));
    const long k = half_turn || sign_of(m.s) == Sign::zero ? 1 : samples_per_step;
    for (long i = s == 0 ? 0 : 1; i <= k; ++i) {
      Rigid<FT> pose;
      Vec2<FT> M;
      if (i == k) {
        pose = m;
        M = m.apply(st.end_contacts->at(2));  // the pusher's end contact, body frame at the end -> plane
      } else {
        Pose<FT> p = g.pose_for(rotation_from_half_tangent(FT(t_end * FT(i) / FT(k))));
        pose.c = p.R.c;
        pose.s = p.R.s;
        pose.u = p.u;
        M = tracking_state(g, st.pusher.edge, p).M;
      }
      Rigid<FT> full = W.after(pose);
      AnimationFrame fr;
      for (const auto& v : poly.vertices()) fr.body.push_back(approx(full.apply(v)));
      fr.fingers[static_cast<std::size_t>(st.fixed_first.finger)] = first;
      fr.fingers[static_cast<std::size_t>(st.fixed_second.finger)] = second;
      fr.fingers[static_cast<std::size_t>(st.pusher.finger)] = approx(W.apply(M));
      fr.caption = caption;
      anim.frames.push_back(std::move(fr));
    }
    // The fingers of this step where the hand holds them (world frame).
    add_dot(wp, first, "", "pt-world");
    add_dot(wp, second, "", "pt-world");
  }
  const std::size_t shown_world = world.size() - 1;
  if (shown_world > 0) {
    const GaitStep<FT>& last = r.steps[shown_world - 1];
    const Rigid<FT>& W = world[shown_world - 1];
    add_dot(wp, approx(W.apply(last.fixed_first.point)), finger_name(last.fixed_first.finger), "pt-contact");
    add_dot(wp, approx(W.apply(last.fixed_second.point)), finger_name(last.fixed_second.finger), "pt-contact");
    add_dot(wp, approx(world[shown_world].apply(last.end_contacts->at(2))), finger_name(last.pusher.finger), "pt-contact");
    for (const auto& fr : anim.frames) {  // the view shows every frame
      for (const auto& x : fr.body) fit(wp, x);
      for (const auto& x : fr.fingers)
        if (x) fit(wp, *x);
    }
    wp.animation = std::move(anim);
    wp.caption = {"world frame, steps 0.." + std::to_string(shown_world - 1) + ": the hand fixed, the body turning",
                  "(animated: " + std::to_string(samples_per_step) + " exact poses per step)"};
    val.push_back("world frame: body pose after step " + std::to_string(shown_world - 1) + " = rotation (" +
                  value_text(world[shown_world].c) + ", " + value_text(world[shown_world].s) + "), translation " +
                  exact_point_text(world[shown_world].u));
  } else {
    add_dot(wp, approx(P0), "f1", "pt-contact");
    add_dot(wp, approx(Q0), "f2", "pt-contact");
    wp.caption = {"world frame: no blocked step to show"};
  }
  pic.panels.push_back(std::move(wp));

  if (r.steps.empty()) {
    Panel panel;
    add_reference_polygon(panel, drawn);
    add_dot(panel, approx(P0), "f1", "pt-contact");
    add_dot(panel, approx(Q0), "f2", "pt-contact");
    panel.caption = {"no step: the request is already met"};
    pic.panels.push_back(std::move(panel));
  }
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const GaitStep<FT>& st = r.steps[s];
    const std::string ends = step_end_text(st);
    std::string line = "step " + std::to_string(s) + ": free " + finger_name(st.free_finger) + "; fixed " +
                       finger_name(st.fixed_first.finger) + " on " + edge_name(st.fixed_first.edge) + ", " +
                       finger_name(st.fixed_second.finger) + " on " + edge_name(st.fixed_second.edge) + "; " +
                       finger_name(st.pusher.finger) + " pushes " + edge_name(st.pusher.edge) + "; ends " + ends;
    if (st.partial || reaches(st.event, EventKind::blocked_j) || mode == GaitMode::slip)
      line += "; rotation " + exact_angle_text(st.rotation) + "; total " + exact_angle_text(st.total);
    if (st.end_contacts) {
      const auto& c = *st.end_contacts;
      line += "; end contacts " + finger_name(st.fixed_first.finger) + " = " + exact_point_text(c[0]) + ", " +
              finger_name(st.fixed_second.finger) + " = " + exact_point_text(c[1]) + ", " +
              finger_name(st.pusher.finger) + " = " + exact_point_text(c[2]);
    }
    line += "; equilibrium at start/end: " + yes_no(st.equilibrium_start) + "/" + yes_no(st.equilibrium_end);
    val.push_back(line);
    if (s >= body_panels) continue;
    Panel panel;
    add_reference_polygon(panel, drawn, "ref", true);
    add_hollow(panel, approx(st.fixed_first.point), finger_name(st.fixed_first.finger), "pt-start");
    add_hollow(panel, approx(st.fixed_second.point), finger_name(st.fixed_second.finger), "pt-start");
    add_hollow(panel, approx(st.pusher.point), finger_name(st.pusher.finger), "pt-start");
    if (st.end_contacts) {
      const auto& c = *st.end_contacts;
      const std::array<const GaitFinger<FT>*, 3> who{&st.fixed_first, &st.fixed_second, &st.pusher};
      std::array<Line2<Q>, 3> lines;
      for (std::size_t m = 0; m < 3; ++m) {
        V n = drawn.outward_normal(who[m]->edge);
        lines[m] = {approx(c[m]), n};
        add_line(panel, approx(c[m]), n, "force");
        add_arrow(panel, approx(c[m]), -n, "forcearrow", Q(24));
      }
      if (!drawn.edges_parallel(who[0]->edge, who[1]->edge)) add_dot(panel, intersect(lines[0], lines[1]), "G", "pt-G", false);
      for (std::size_t m = 0; m < 3; ++m) add_dot(panel, approx(c[m]), finger_name(who[m]->finger), "pt-contact");
    }
    panel.caption = {"step " + std::to_string(s) + ": free " + finger_name(st.free_finger) + ", fixed " +
                         finger_name(st.fixed_first.finger) + "@" + edge_name(st.fixed_first.edge) + " " +
                         finger_name(st.fixed_second.finger) + "@" + edge_name(st.fixed_second.edge) + ", " +
                         finger_name(st.pusher.finger) + " pushes " + edge_name(st.pusher.edge),
                     "ends " + ends};
    pic.panels.push_back(std::move(panel));
  }
  if (r.steps.size() > body_panels)
    val.push_back("(body-frame pictures of steps 0.." + std::to_string(body_panels - 1) + " of " +
                  std::to_string(r.steps.size()) + ")");
  val.push_back(std::string("reached: ") + yes_no(r.reached) + "   total: " + exact_angle_text(r.total) +
                (r.reached ? "" : "   reason: " + r.reason));
  pic.legend.push_back({"area:world-end", "world frame (first panel): the body after the last step shown; the hand "
                                          "holds the fingers in place"});
  pic.legend.push_back({"area:world-start", "... at the start (dashed) and after each step (thin)"});
  pic.legend.push_back({"dot:pt-world", "where the hand fixed a finger during a step (world)"});
  pic.legend.push_back({"area:ref", "polygon in the body frame (the other panels)"});
  pic.legend.push_back({"dot:pt-start", "fingers at the step's start (hollow)"});
  pic.legend.push_back({"dot:pt-contact", "fingers f0..f3 at the step's end (blocked configuration)"});
  pic.legend.push_back({"line:force", "their force lines (inward normals)"});
  pic.legend.push_back({"dot:pt-G", "G: where the fixed fingers' force lines meet at the end"});
  return pic;
}

}  // namespace

/// gait: the world frame (animated) and the blocked configuration of each step in the body frame.
Picture draw_gait(const json& q, const json& answer) {
  io::GaitRequest<Q> req = io::gait_request<Q>(q);
  const ConvexPolygon<Q>& poly = req.poly;
  // The same request the oracle ran: make sure this run is the oracle's run.
  auto same_as_oracle = [&](std::size_t steps, bool reached) {
    if (!answer.contains("steps") || answer["steps"].size() != steps || answer.value("reached", !reached) != reached)
      throw std::logic_error("dexrot draw: the gait drawn differs from the oracle's answer " + answer.dump().substr(0, 200));
  };
  if (req.mode != GaitMode::slip && !gait_field_is_rational(poly, req.P, req.Q)) {
    // Robust/exact gaits on irrational lengths: the field of the edge lengths (gait_field.hpp).
    auto basis = gait_field(poly, req.P, req.Q);
    std::vector<Point2<MQ>> vertices;
    for (const auto& v : poly.vertices()) vertices.push_back(lift_point(basis, v));
    ConvexPolygon<MQ> lifted(std::move(vertices), unvalidated);
    GaitResult<MQ> r = run_gait_in_field(poly, req.edges, req.P, req.Q, req.angle, req.mode, req.max_steps);
    same_as_oracle(r.steps.size(), r.reached);
    return gait_picture(lifted, req.edges, lift_point(basis, req.P), lift_point(basis, req.Q), req.angle, req.mode, r, poly);
  }
  GaitResult<Q> r = run_gait(poly, req.edges, req.P, req.Q, req.angle, req.mode, req.max_steps, req.slip_fraction);
  same_as_oracle(r.steps.size(), r.reached);
  return gait_picture(poly, req.edges, req.P, req.Q, req.angle, req.mode, r, poly);
}

}  // namespace dexrot::tool::drawing
