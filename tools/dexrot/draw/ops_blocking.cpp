// ops_blocking.cpp - pictures of the ops reach, regions and decide (the oracle ops of tools/io/ops_blocking.cpp).
#include "builders.hpp"

#include "decimal.hpp"
#include "scene.hpp"
#include "text.hpp"

#include "dexrot/decide.hpp"
#include "dexrot/events.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_blocking.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/regions.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

namespace {

/// What an event is, in words.
std::string event_words(const EventCandidate<Q>& c, const Grip<Q>& grip, std::size_t k) {
  const std::size_t n = grip.polygon().size();
  switch (c.kind) {
    case EventKind::blocked_j: return "blocked_j: G reaches Q";
    case EventKind::blocked_i: return "blocked_i: G reaches P";
    case EventKind::leaves: {
      std::size_t edge = c.contact == Contact::P ? grip.i() : c.contact == Contact::Q ? grip.j() : k;
      return "leaves: contact " + std::string(contact_name(c.contact)) + " leaves e" + std::to_string(edge) + " at " +
             edge_end_text(edge, c.end, n);
    }
    case EventKind::tie: break;
  }
  return "tie";
}

}  // namespace

/// reach: the first event of the tracking motion (SPEC 3).
Picture draw_reach(const json& q) {
  Picture pic;
  Panel panel;
  Grip<Q> grip = io::grip_from_query<Q>(q);
  const ConvexPolygon<Q>& poly = grip.polygon();
  long long k = io::index_field(q, "k");
  poly.check_index(k, "k");
  const auto ek = static_cast<std::size_t>(k);
  Sense sense = io::sense_field(q);
  TrackingEvent<Q> ev = first_event(grip, ek, sense);

  add_reference_polygon(panel, poly);
  pic.legend.push_back({"area:ref", legend_ref + " = the start"});
  const Pose<Q> start = Pose<Q>::identity();
  V G0 = grip.grip_centre(start);
  V M0 = tracking_foot(grip, ek, start);
  Line2<Q> fP = grip.force_line_P(start), fQ = grip.force_line_Q(start), fT = tracking_force_line(grip, ek, start);
  add_line(panel, fP.point, fP.dir, "force");
  add_line(panel, fQ.point, fQ.dir, "force");
  add_line(panel, fT.point, fT.dir, "trackline");
  pic.legend.push_back({"line:force", "force lines at P and Q at the start"});
  pic.legend.push_back({"line:trackline", "tracking force line at the start (through G, perpendicular to e_k)"});
  add_sense_arc(panel, vertex_average(poly.vertices()), sense == Sense::ccw, std::string(sense_name(sense)));
  pic.legend.push_back({"line:sense", "direction of motion (the body turns about G)"});

  // The pose at the event: rational when the blocked rotation is (blocked_pose),
  // else exact in Q(sqrt r) and drawn at a decimal approximation.
  std::vector<V> poly_at;
  V G1, M1;
  std::string G1_text, M1_text, sP_text, sQ_text, sM_text;
  bool exact_pose = false;
  if (std::optional<Pose<Q>> bp = blocked_pose(grip, ev)) {
    exact_pose = true;
    poly_at = moved(poly, *bp);
    ContactSnapshot<Q> sn = contact_snapshot(grip, ek, *bp);
    G1 = sn.G;
    M1 = sn.M;
    G1_text = point_text(sn.G);
    M1_text = point_text(sn.M);
    sP_text = to_text(sn.s_P);
    sQ_text = to_text(sn.s_Q);
    sM_text = to_text(sn.s_M);
  } else {
    Pose<Surd<Q>> sp = event_pose(grip, ev);
    exact_pose = sp.R.c.is_rational() && sp.R.s.is_rational() && sp.u.x.is_rational() && sp.u.y.is_rational();
    Q lo = poly.vertex(0).x, hi = lo;
    for (const auto& v : poly.vertices()) {
      for (const Q& c : {v.x, v.y}) {
        lo = c < lo ? c : lo;
        hi = hi < c ? c : hi;
      }
    }
    Q eps = (hi - lo) / Q(pow10(9));
    auto approx = [&](const Vec2<Surd<Q>>& p) { return V(approx_surd(p.x, eps), approx_surd(p.y, eps)); };
    for (const auto& v : poly.vertices()) poly_at.push_back(approx(sp.to_plane(lift<Surd<Q>>(v))));
    ContactSnapshot<Surd<Q>> sn = contact_snapshot(grip, ek, sp);
    G1 = approx(sn.G);
    M1 = approx(sn.M);
    G1_text = surd_point_text(sn.G);
    M1_text = surd_point_text(sn.M);
    sP_text = surd_text(sn.s_P);
    sQ_text = surd_text(sn.s_Q);
    sM_text = surd_text(sn.s_M);
  }
  add_polygon(panel, poly_at, "moved");
  pic.legend.push_back({"line:moved", std::string("the polygon at the first event") +
                                          (!exact_pose ? " (irrational pose, drawn at a decimal approximation)"
                                           : ev.rotation ? " (rational pose, blocked_pose)"
                                                         : " (rational pose)")});

  add_dot(panel, grip.P(), "P", "pt-contact");
  add_dot(panel, grip.Q(), "Q", "pt-contact");
  pic.legend.push_back({"dot:pt-contact", "fixed fingers P (on e_i) and Q (on e_j)"});
  add_dot(panel, G0, "G", "pt-G", false);
  add_dot(panel, G1, "G'", "pt-G", false);
  pic.legend.push_back({"dot:pt-G", "G: grip centre at the start; G': at the event"});
  add_dot(panel, M0, "R", "pt-M");
  add_dot(panel, M1, "R'", "pt-M");
  pic.legend.push_back({"dot:pt-M", "R: tracking contact (foot of G on e_k) at the start; R': at the event"});

  // The event label, at the point the event is about.
  std::string words;
  for (const auto& c : ev.events) words += (words.empty() ? "" : " + ") + event_words(c, grip, ek);
  if (ev.kind == EventKind::tie) words = "tie: " + words;
  V where = G1;
  const EventCandidate<Q>& first = ev.events.front();
  if (first.kind == EventKind::leaves)
    where = first.contact == Contact::P ? grip.P() : first.contact == Contact::Q ? grip.Q() : M1;
  else if (first.kind == EventKind::blocked_i)
    where = grip.P();
  else if (first.kind == EventKind::blocked_j)
    where = grip.Q();
  add_label(panel, where, words, "eventlabel", Q(8), Q(20));

  auto& val = pic.values;
  val.push_back("polygon = " + polygon_text(poly) + "   i = " + std::to_string(grip.i()) +
                ", j = " + std::to_string(grip.j()) + ", k = " + std::to_string(k));
  val.push_back("P = " + point_text(grip.P()) + "   Q = " + point_text(grip.Q()) + "   sense = " +
                std::string(sense_name(sense)));
  val.push_back("start: G = " + point_text(G0) + "   R = " + point_text(M0) +
                "   start_blocked_j = " + yes_no(ev.start_blocked_j) + "   start_blocked_i = " + yes_no(ev.start_blocked_i));
  auto sense_text = [](std::optional<Sense> s) { return s ? std::string(sense_name(*s)) : std::string("none"); };
  val.push_back("towards_Q = " + sense_text(sense_towards(grip, EventKind::blocked_j)) +
                "   towards_P = " + sense_text(sense_towards(grip, EventKind::blocked_i)));
  val.push_back("first event: " + words + (ev.at_start ? " (at the start)" : ""));
  val.push_back("t = tan(theta/2) = " + (ev.t.is_finite() ? surd_text(ev.t.value) : ev.t.text()) +
                (ev.rotation ? "   rotation z = " + point_text(*ev.rotation) + " (theta = arg z)" : "") +
                (ev.angle ? "   angle: z = " + point_text(ev.angle->z) + ", turns = " + std::to_string(ev.angle->turns) : ""));
  val.push_back(std::string("event pose: ") +
                (!exact_pose ? "in Q(sqrt r), drawn at a decimal approximation of its exact coordinates"
                 : ev.rotation ? "rational (blocked_pose), drawn exactly"
                               : "rational, drawn exactly"));
  val.push_back("at the event: G' = " + G1_text);
  val.push_back("              R' = " + M1_text);
  val.push_back("              sP = " + sP_text + "   sQ = " + sQ_text + "   sM = " + sM_text);
  pic.panels.push_back(std::move(panel));
  return pic;
}

/// regions: Definitions 1 and 2.
Picture draw_regions(const json& q) {
  Picture pic;
  Panel panel;
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  long long i = io::index_field(q, "i"), j = io::index_field(q, "j"), k = io::index_field(q, "k");
  auto r = blocking_regions(poly, i, j, k);
  add_reference(pic, panel, poly);
  auto& val = pic.values;
  val.push_back("polygon = " + polygon_text(poly) + "   i = " + std::to_string(i) + ", j = " +
                std::to_string(j) + ", k = " + std::to_string(k));
  if (!r) {
    for (auto [e, cls] : {std::pair{i, "r1"}, std::pair{j, "r2"}, std::pair{k, "r3"}}) {
      auto ee = static_cast<std::size_t>(e);
      add_segment(panel, poly.vertex(ee), poly.vertex(ee + 1), std::string(cls) + " faint");
    }
    pic.legend.push_back({"line:r1 faint", "e_i"});
    pic.legend.push_back({"line:r2 faint", "e_j"});
    pic.legend.push_back({"line:r3 faint", "e_k"});
    auto iv = r2_interval(poly, i, j, k);
    val.push_back("exists: false -- r2 " +
                  (iv ? "is the single point " + point_text(poly.edge_point(static_cast<std::size_t>(j), iv->lo))
                      : std::string("is empty")));
    pic.panels.push_back(std::move(panel));
    return pic;
  }
  add_segment(panel, r->U1, r->V1, "perp");
  add_segment(panel, r->U2, r->V2, "perp");
  add_segment(panel, r->V1, r->W1, "perp");
  add_segment(panel, r->V2, r->W2, "perp");
  add_segment(panel, r->U1, r->U2, "r1");
  add_segment(panel, r->V1, r->V2, "r2");
  add_segment(panel, r->W1, r->W2, "r3");
  pic.legend.push_back({"line:r1", "r1 = [U1, U2] on e_i (the feet of r2)"});
  pic.legend.push_back({"line:r2", "r2 = [V1, V2] on e_j (V1 nearer v_j)"});
  pic.legend.push_back({"line:r3", "r3 = [W1, W2] on e_k (the feet of r2)"});
  pic.legend.push_back({"line:perp", "perpendiculars U1V1, U2V2 (to e_i) and V1W1, V2W2 (to e_k)"});
  add_dot(panel, r->U1, "U1", "pt-r1");
  add_dot(panel, r->U2, "U2", "pt-r1");
  add_dot(panel, r->V1, "V1", "pt-r2");
  add_dot(panel, r->V2, "V2", "pt-r2");
  add_dot(panel, r->W1, "W1", "pt-r3");
  add_dot(panel, r->W2, "W2", "pt-r3");
  val.push_back("exists: true   r2_params = [" + to_text(r->r2.lo) + ", " + to_text(r->r2.hi) + "]");
  val.push_back("U1 = " + point_text(r->U1) + "   U2 = " + point_text(r->U2));
  val.push_back("V1 = " + point_text(r->V1) + "   V2 = " + point_text(r->V2));
  val.push_back("W1 = " + point_text(r->W1) + "   W2 = " + point_text(r->W2));
  val.push_back("delta12 = [|U1V1|^2, |U2V2|^2] = [" + to_text(r->delta12[0]) + ", " + to_text(r->delta12[1]) + "]");
  val.push_back("delta23 = [|V1W1|^2, |V2W2|^2] = [" + to_text(r->delta23[0]) + ", " + to_text(r->delta23[1]) + "]");
  pic.panels.push_back(std::move(panel));
  return pic;
}

/// decide: the theorem's decision (Lemma 5 link graph).
Picture draw_decide(const json& q) {
  Picture pic;
  Panel panel;
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  const Decision<Q> d = decide(RegionGraph<Q>(poly));
  add_reference(pic, panel, poly);
  auto& val = pic.values;
  val.push_back("polygon = " + polygon_text(poly) + "   n = " + std::to_string(poly.size()));
  val.push_back(std::string("robust: ") + (d.robust ? "true (Lemma 5's link graph has a cycle)"
                                                    : "false (Lemma 5's link graph has no cycle)"));
  val.push_back("triples with blocking regions: " + std::to_string(d.triples));
  if (d.robust) {
    std::string c;
    for (const auto& t : d.cycle) c += triple_text(t) + " -> ";
    val.push_back("cycle: " + c + triple_text(d.cycle.front()));
  }
  if (const auto& w = d.first_repeating_walk) {
    std::string c;
    for (const auto& x : w->chain) c += (c.empty() ? "" : " -> ") + triple_text(x);
    val.push_back("choice-rule walk (first robust start): " + c + "   iterations = " + std::to_string(w->iterations));
  }
  val.push_back("max_iterations over all starts whose walk repeats = " + std::to_string(d.max_iterations));
  pic.panels.push_back(std::move(panel));
  return pic;
}

}  // namespace dexrot::tool::drawing
