// ops_motion.cpp - pictures of the ops motion and track (Lemmas 1, 2; built-in oracle ops of tools/io/oracle.cpp).
#include "builders.hpp"

#include "decimal.hpp"
#include "scene.hpp"
#include "text.hpp"

#include "dexrot/grip.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/tracking.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

/// motion / track: Lemma 1 (and Lemma 2) at pose t.
Picture draw_motion(const json& q, bool track) {
  Picture pic;
  Panel panel;
  Grip<Q> grip = io::grip_from_query<Q>(q);
  const ConvexPolygon<Q>& poly = grip.polygon();
  Q t = io::rational_field<Q>(q, "t");
  Pose<Q> pose = grip.pose_at(t);
  const bool moves = sign_of(t) != Sign::zero;
  add_reference(pic, panel, poly);
  if (moves) {
    add_polygon(panel, moved(poly, pose), "moved");
    pic.legend.push_back({"line:moved", "the polygon at pose t (Lemma 1's motion)"});
  }
  V G = grip.grip_centre(pose), X = grip.corner(pose);
  V centre = (X + G) / Q(2);
  Q r2 = squared_length(X - G) / Q(4);
  add_circle(panel, centre, r2, "circle");
  pic.legend.push_back({"line:circle", "circle with diameter XG (through P and Q, Lemma 1)"});
  Line2<Q> fP = grip.force_line_P(pose), fQ = grip.force_line_Q(pose);
  add_line(panel, fP.point, fP.dir, "force");
  add_line(panel, fQ.point, fQ.dir, "force");
  add_arrow(panel, grip.P(), -fP.dir, "forcearrow");
  add_arrow(panel, grip.Q(), -fQ.dir, "forcearrow");
  pic.legend.push_back({"line:force", "force lines at P and Q (inward normals of e_i, e_j at pose t)"});
  add_dot(panel, grip.P(), "P", "pt-contact");
  add_dot(panel, grip.Q(), "Q", "pt-contact");
  pic.legend.push_back({"dot:pt-contact", "fixed fingers P (on e_i) and Q (on e_j), plane points"});
  add_dot(panel, G, "G", "pt-G", false);
  pic.legend.push_back({"dot:pt-G", "G: grip centre (the force lines meet there)"});
  add_dot(panel, X, "X", "pt-X", false);
  pic.legend.push_back({"dot:pt-X", "X: the corner of lines e_i, e_j at pose t"});

  auto& val = pic.values;
  val.push_back("polygon = " + polygon_text(poly) + "   i = " + std::to_string(grip.i()) +
                ", j = " + std::to_string(grip.j()) + (track ? ", k = " + std::to_string(q["k"].get<long long>()) : ""));
  val.push_back("P = " + point_text(grip.P()) + "   Q = " + point_text(grip.Q()) + "   t = tan(theta/2) = " + to_text(t));
  val.push_back("R = [cos, sin] = [" + to_text(pose.R.c) + ", " + to_text(pose.R.s) + "]   u = " + point_text(pose.u));
  val.push_back("G = " + point_text(G) + "   X = " + point_text(X));
  Q sP = grip.s_P(pose), sQ = grip.s_Q(pose);
  auto on = [](const Q& s) {
    return sign_of(s) != Sign::negative && sign_of(Q(s - 1)) != Sign::positive ? "on its edge" : "OFF its edge";
  };
  val.push_back("sP = " + to_text(sP) + " (" + on(sP) + ")   sQ = " + to_text(sQ) + " (" + on(sQ) + ")");
  bool concyclic = squared_length(grip.P() - centre) == r2 && squared_length(grip.Q() - centre) == r2;
  val.push_back("|XG|^2/4 = " + to_text(r2) + "; P and Q on the circle with diameter XG (exact check): " +
                yes_no(concyclic));

  if (track) {
    long long k = io::index_field(q, "k");
    check_tracking_edge(grip, k);
    auto ek = static_cast<std::size_t>(k);
    TrackingState<Q> st = tracking_state(grip, ek, pose);
    Line2<Q> ft = tracking_force_line(grip, ek, pose);
    add_line(panel, ft.point, ft.dir, "trackline");
    add_arrow(panel, st.M, -ft.dir, "trackarrow");
    pic.legend.push_back({"line:trackline", "tracking force line: through G, perpendicular to e_k"});
    add_dot(panel, st.M, "M", "pt-M");
    pic.legend.push_back({"dot:pt-M", "M: tracking finger, the foot of G on e_k"});
    add_dot(panel, st.D, "D", "pt-D", false);
    pic.legend.push_back({"dot:pt-D", "D: second point of the circle on the tracking line (Lemma 2)"});
    val.push_back("M = " + point_text(st.M) + "   sM = " + to_text(st.s_M) + " (" + on(st.s_M) + ")");
    val.push_back("D = " + point_text(st.D) + "   h2 = dist(X, line e_k)^2 = " + to_text(st.h2) +
                  "   |DM|^2 = " + to_text(squared_length(st.M - st.D)) + "   D on the circle: " +
                  yes_no(squared_length(st.D - centre) == r2));
    if (q.contains("sC")) {  // a pusher fixed on the body edge (corpus C2.1.direction)
      Q sC = io::rational_field<Q>(q, "sC");
      V Cb = poly.edge_point(ek, sC), C = pose.to_plane(Cb);
      Q torque = pusher_torque(grip, ek, Cb, pose);
      V push = -pose.direction_to_plane(poly.outward_normal(ek));
      add_line(panel, C, push, "pusherline");
      add_arrow(panel, C, push, "pusherarrow");
      add_dot(panel, C, "C", "pt-C");
      Sign s = sign_of(torque);
      add_sense_arc(panel, G, s != Sign::negative, s == Sign::positive ? "ccw" : s == Sign::negative ? "cw" : "rest");
      pic.legend.push_back({"dot:pt-C", "C: pusher on e_k at edge parameter sC, with its force line"});
      pic.legend.push_back({"line:sense", "the sense the pusher turns the body about G (sign of its torque)"});
      val.push_back("pusher C = " + point_text(C) + " (sC = " + to_text(sC) +
                    ")   torque about G = " + to_text(torque) + " -> " +
                    (s == Sign::positive   ? "ccw"
                     : s == Sign::negative ? "cw"
                                           : "rest (force lines concurrent)"));
    }
  }
  if (!moves) val.push_back("t = 0: pose t is the reference pose");
  pic.panels.push_back(std::move(panel));
  return pic;
}

}  // namespace dexrot::tool::drawing
