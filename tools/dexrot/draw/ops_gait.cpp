// ops_gait.cpp - the picture of the op gait (section 2.2; oracle op in tools/io/ops_gait.cpp).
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
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

/// gait: the blocked configuration of each step, in the body frame.
Picture draw_gait(const json& q, const json& answer) {
  io::GaitRequest<Q> req = io::gait_request<Q>(q);
  const ConvexPolygon<Q>& poly = req.poly;
  const auto& edges = req.edges;
  const GaitMode mode = req.mode;
  const AngleValue<Q>& request = req.angle;
  V P = req.P, Qp = req.Q;
  // Robust/exact gaits on irrational lengths run in the field of the edge
  // lengths (gait_field.hpp); the drawing's geometry is rational only.
  if (mode != GaitMode::slip && !gait_field_is_rational(poly, P, Qp))
    throw io::InputError(io::ErrorCode::unsupported,
                         "dexrot draw: a robust or exact gait on a polygon with irrational edge lengths runs in the "
                         "field of the lengths and is not drawn yet (ask the oracle for its exact steps)");
  GaitResult<Q> r = run_gait(poly, edges, P, Qp, request, mode, req.max_steps, req.slip_fraction);
  // The same request the oracle ran: make sure this run is the oracle's run.
  if (!answer.contains("steps") || answer["steps"].size() != r.steps.size() || answer.value("reached", !r.reached) != r.reached)
    throw std::logic_error("dexrot draw: the gait drawn differs from the oracle's answer " + answer.dump().substr(0, 200));

  Picture pic;
  pic.shared_box = true;
  pic.panel_w = Q(420);
  pic.columns = 2;
  constexpr std::size_t shown = 6;
  auto f = [](int finger) { return "f" + std::to_string(finger); };
  auto e = [](std::size_t edge) { return "e" + std::to_string(edge); };
  auto& val = pic.values;
  val.push_back("polygon = " + polygon_text(poly) + "   edges = (" + std::to_string(edges[0]) + ", " +
                std::to_string(edges[1]) + ", " + std::to_string(edges[2]) + ")   P = " + point_text(P) +
                "   Q = " + point_text(Qp));
  val.push_back("request: " + angle_text(request) + "   sense = " + std::string(sense_name(r.sense)) + "   mode = " +
                (mode == GaitMode::exact ? "exact" : "robust"));
  if (r.steps.empty()) {
    Panel panel;
    add_reference_polygon(panel, poly);
    add_dot(panel, P, "f1", "pt-contact");
    add_dot(panel, Qp, "f2", "pt-contact");
    panel.caption = {"no step: the request is already met"};
    pic.panels.push_back(std::move(panel));
  }
  for (std::size_t s = 0; s < r.steps.size(); ++s) {
    const GaitStep<Q>& st = r.steps[s];
    std::string ends;
    if (st.partial) ends = "stops part way, at the request";
    else if (reaches(st.event, EventKind::blocked_j)) ends = "blocked_j: G reaches " + f(st.fixed_second.finger);
    else if (st.event.kind == EventKind::leaves) ends = "leaves: contact " + std::string(contact_name(st.event.contact));
    else ends = std::string(event_name(st.event.kind));
    std::string line = "step " + std::to_string(s) + ": free " + f(st.free_finger) + "; fixed " +
                       f(st.fixed_first.finger) + " on " + e(st.fixed_first.edge) + ", " + f(st.fixed_second.finger) +
                       " on " + e(st.fixed_second.edge) + "; " + f(st.pusher.finger) + " pushes " + e(st.pusher.edge) +
                       "; ends " + ends;
    if (st.partial || reaches(st.event, EventKind::blocked_j))
      line += "; rotation " + angle_text(st.rotation) + "; total " + angle_text(st.total);
    if (st.end_contacts) {
      const auto& c = *st.end_contacts;
      line += "; end contacts " + f(st.fixed_first.finger) + " = " + point_text(c[0]) + ", " + f(st.fixed_second.finger) +
              " = " + point_text(c[1]) + ", " + f(st.pusher.finger) + " = " + point_text(c[2]);
    }
    line += "; equilibrium at start/end: " + yes_no(st.equilibrium_start) + "/" + yes_no(st.equilibrium_end);
    val.push_back(line);
    if (s >= shown) continue;
    Panel panel;
    add_reference_polygon(panel, poly, "ref", true);
    add_hollow(panel, st.fixed_first.point, f(st.fixed_first.finger), "pt-start");
    add_hollow(panel, st.fixed_second.point, f(st.fixed_second.finger), "pt-start");
    add_hollow(panel, st.pusher.point, f(st.pusher.finger), "pt-start");
    if (st.end_contacts) {
      const auto& c = *st.end_contacts;
      const std::array<const GaitFinger<Q>*, 3> who{&st.fixed_first, &st.fixed_second, &st.pusher};
      std::array<Line2<Q>, 3> lines;
      for (std::size_t m = 0; m < 3; ++m) {
        V n = poly.outward_normal(who[m]->edge);
        lines[m] = {c[m], n};
        add_line(panel, c[m], n, "force");
        add_arrow(panel, c[m], -n, "forcearrow", Q(24));
      }
      if (!poly.edges_parallel(who[0]->edge, who[1]->edge)) {
        V G = intersect(lines[0], lines[1]);
        add_dot(panel, G, "G", "pt-G", false);
      }
      for (std::size_t m = 0; m < 3; ++m) add_dot(panel, c[m], f(who[m]->finger), "pt-contact");
    }
    panel.caption = {"step " + std::to_string(s) + ": free " + f(st.free_finger) + ", fixed " + f(st.fixed_first.finger) +
                         "@" + e(st.fixed_first.edge) + " " + f(st.fixed_second.finger) + "@" + e(st.fixed_second.edge) +
                         ", " + f(st.pusher.finger) + " pushes " + e(st.pusher.edge),
                     "ends " + ends};
    pic.panels.push_back(std::move(panel));
  }
  if (r.steps.size() > shown)
    val.push_back("(pictures of steps 0.." + std::to_string(shown - 1) + " of " + std::to_string(r.steps.size()) + ")");
  val.push_back(std::string("reached: ") + yes_no(r.reached) + "   total: " + angle_text(r.total) +
                (r.reached ? "" : "   reason: " + r.reason));
  pic.legend.push_back({"area:ref", "polygon in the body frame (every panel)"});
  pic.legend.push_back({"dot:pt-start", "fingers at the step's start (hollow)"});
  pic.legend.push_back({"dot:pt-contact", "fingers f0..f3 at the step's end (blocked configuration)"});
  pic.legend.push_back({"line:force", "their force lines (inward normals)"});
  pic.legend.push_back({"dot:pt-G", "G: where the fixed fingers' force lines meet at the end"});
  return pic;
}

}  // namespace dexrot::tool::drawing
