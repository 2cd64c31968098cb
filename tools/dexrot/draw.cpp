// draw.cpp - `dexrot draw`: SVG pictures of oracle queries and corpus entries.
//
// ROUNDING. Drawings are the only place dexrot rounds, and only to draw. All
// geometry below is computed exactly (dexrot::Rational, or Surd<Rational> for
// poses that leave Q) by the core templates the oracle runs; the values
// printed in the picture are those exact values. Only the SVG coordinates are
// approximations: an exact rational is mapped exactly to pixel space and then
// written as a fixed-point decimal by integer division (round(x * 10^2)); a
// length that leaves Q (a circle's radius sqrt(|XG|^2)/2, the length used to
// normalise an arrow or a label offset, the b*sqrt(r) of a surd coordinate,
// the arc length sum c_c sqrt(r_c) of a survival set's end and the edge length
// it is divided by) is approximated by the integer square root of a scaled
// rational. No float or double is used anywhere.
//
// Pipeline: the query is first answered by the oracle (dexrot::io::answer), so
// bad input is reported with exactly the oracle's code and message; then each
// op's builder computes its geometry with the core and fills a Picture (panels
// of primitives in world coordinates, a legend, exact values as text); the
// renderer fits each panel's points into a viewBox (y flipped: SVG y points
// down), clips everything exactly to the panel, and writes the SVG.
#include "draw.hpp"

#include "dexrot/containing.hpp"
#include "dexrot/decide.hpp"
#include "dexrot/events.hpp"
#include "dexrot/force_closure.hpp"
#include "dexrot/friction.hpp"
#include "dexrot/gait.hpp"
#include "dexrot/grip.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_blocking.hpp"
#include "dexrot/io/ops_robust.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/regions.hpp"
#include "dexrot/survival.hpp"
#include "dexrot/tracking.hpp"

#include <algorithm>
#include <map>
#include <optional>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool {

namespace {

using nlohmann::json;
using Q = Rational;
using V = Vec2<Q>;
using Int = decltype(boost::multiprecision::numerator(Q()));

// =====================================================================
// Presentation numbers (integer arithmetic only)
// =====================================================================

Int pow10(int k) {
  Int p(1);
  for (int a = 0; a < k; ++a) p *= 10;
  return p;
}

/// floor(a / b) for b > 0 (Boost's integer division truncates towards zero).
Int floor_div(const Int& a, const Int& b) {
  Int q = a / b;
  if (a % b != 0 && a < 0) q -= 1;
  return q;
}

Int floor_of(const Q& x) { return floor_div(boost::multiprecision::numerator(x), boost::multiprecision::denominator(x)); }

/// floor(sqrt(x)) for x >= 0: the exact integer square root of floor(x).
Int isqrt_floor(const Q& x) {
  if (sign_of(x) <= 0) return Int(0);
  return boost::multiprecision::sqrt(floor_of(x));
}

/// The fixed-point decimal text of round(x * 10^digits) / 10^digits, trailing zeros dropped.
std::string fixed_text(const Int& scaled, int digits) {
  bool negative = scaled < 0;
  std::string s = (negative ? Int(-scaled) : scaled).str();
  if (static_cast<int>(s.size()) <= digits) s = std::string(digits + 1 - s.size(), '0') + s;
  std::string whole = s.substr(0, s.size() - digits), frac = s.substr(s.size() - digits);
  while (!frac.empty() && frac.back() == '0') frac.pop_back();
  std::string out = whole + (frac.empty() ? "" : "." + frac);
  return (negative && out != "0") ? "-" + out : out;
}

/// x rounded half up to `digits` decimals.
std::string decimal(const Q& x, int digits = 2) {
  Q scaled = x * Q(pow10(digits));
  return fixed_text(floor_of(scaled + Q(1, 2)), digits);
}

/// A rational within 10^-digits of sqrt(x) (x >= 0), below it.
Q approx_sqrt(const Q& x, int digits = 6) {
  Int s = pow10(digits);
  return Q(isqrt_floor(x * Q(s * s)), s);
}

/// A rational within about eps of the surd a + b sqrt(r) (presentation only).
Q approx_surd(const Surd<Q>& v, const Q& eps) {
  if (v.is_rational()) return v.rational_part();
  const Q& b = v.coefficient();
  Q part = Q(isqrt_floor(b * b * v.radicand() / (eps * eps))) * eps;
  return v.rational_part() + (sign_of(b) < 0 ? Q(-part) : part);
}

/// An approximately unit vector along d != 0 (presentation only).
V unit_approx(const V& d) {
  Q ax = abs(d.x), ay = abs(d.y);
  Q m = ax < ay ? ay : ax;
  if (sign_of(m) == 0) return {Q(0), Q(0)};
  V e = d / m;  // largest component +-1: |e|^2 in [1, 2]
  return e / approx_sqrt(squared_length(e), 9);
}

std::string point_text(const V& p) { return io::point_text(p); }

/// "a + b*sqrt(r)" without "0 + " and with "a - |b|*sqrt(r)" for negative b.
std::string surd_text(const Surd<Q>& v) {
  if (v.is_rational()) return to_text(v.rational_part());
  const Q& b = v.coefficient();
  Q mag = sign_of(b) < 0 ? Q(-b) : b;
  std::string root = (mag == 1 ? "" : to_text(mag) + "*") + "sqrt(" + to_text(v.radicand()) + ")";
  if (sign_of(v.rational_part()) == 0) return (sign_of(b) < 0 ? "-" : "") + root;
  return to_text(v.rational_part()) + (sign_of(b) < 0 ? " - " : " + ") + root;
}
std::string surd_point_text(const Vec2<Surd<Q>>& p) { return "(" + surd_text(p.x) + ", " + surd_text(p.y) + ")"; }

std::string polygon_text(const ConvexPolygon<Q>& poly) {
  std::string s;
  for (const auto& v : poly.vertices()) s += (s.empty() ? "" : ", ") + point_text(v);
  return "[" + s + "]";
}

std::string xml_escape(std::string_view s) {
  std::string out;
  for (char c : s) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

/// Lines of at most `width` characters, broken at spaces where possible.
std::vector<std::string> wrap(const std::string& text, std::size_t width) {
  std::vector<std::string> out;
  std::string rest = text;
  while (rest.size() > width) {
    std::size_t cut = rest.rfind(' ', width);
    if (cut == std::string::npos || cut < width / 2) cut = width;
    out.push_back(rest.substr(0, cut));
    rest = rest.substr(cut);
    if (!rest.empty() && rest.front() == ' ') rest.erase(0, 1);
    if (!rest.empty()) rest = "    " + rest;  // continuation indent
  }
  out.push_back(rest);
  return out;
}

/// At most ~1000 characters of one exact value line (the rest is elided, with a count).
std::string cap(std::string s) {
  constexpr std::size_t limit = 1000;
  if (s.size() <= limit) return s;
  std::size_t more = s.size() - limit;
  return s.substr(0, limit) + " ... (" + std::to_string(more) + " more characters; ask dexrot oracle)";
}

// =====================================================================
// Scene
// =====================================================================

enum class Kind { polygon, segment, line, circle, dot, hollow, label, arrow, arc };

struct Prim {
  Kind kind = Kind::dot;
  std::string cls;       // CSS class
  std::vector<V> pts;    // polygon: vertices; segment: ends; line: point, dir; circle/dot/label/arc: point; arrow: point, dir
  Q r2{0};               // circle: squared radius (world units)
  std::string text;      // dot / label text
  Q dx{0}, dy{0};        // label, segment: pixel offset (SVG orientation)
  Q length{0};           // arrow: pixel length
  bool ccw = true;       // arc
  std::string anchor = "start";
};

struct Panel {
  std::vector<Prim> prims;
  std::vector<V> fit;   // points the view must show
  std::vector<V> soft;  // points shown when not too far from the fitted ones
  std::vector<std::string> caption;
  // layout (pixels), set by the renderer
  Q x0{0}, y0{0}, w{0}, h{0};
};

struct LegendItem {
  std::string swatch;  // "line:<class>", "dot:<class>", "area:<class>"
  std::string text;
};

struct Picture {
  std::string title;
  std::vector<std::string> subtitle;
  std::vector<Panel> panels;
  std::size_t columns = 1;
  bool shared_box = false;  // gait: all panels in one body frame at one scale
  Q panel_w{600};
  Q legend_w{330};                // pixels
  std::size_t legend_chars = 38;  // a legend line's width in characters
  std::vector<LegendItem> legend;
  std::vector<std::string> values;
};

void fit(Panel& p, const V& x) { p.fit.push_back(x); }

void add_polygon(Panel& p, const std::vector<V>& pts, const std::string& cls, bool fit_it = true) {
  Prim q;
  q.kind = Kind::polygon;
  q.cls = cls;
  q.pts = pts;
  p.prims.push_back(q);
  for (const auto& x : pts) (fit_it ? p.fit : p.soft).push_back(x);
}

void add_segment(Panel& p, const V& a, const V& b, const std::string& cls, bool fit_it = true) {
  Prim q;
  q.kind = Kind::segment;
  q.cls = cls;
  q.pts = {a, b};
  p.prims.push_back(q);
  (fit_it ? p.fit : p.soft).push_back(a);
  (fit_it ? p.fit : p.soft).push_back(b);
}

void add_line(Panel& p, const V& point, const V& dir, const std::string& cls) {
  if (sign_of(dir.x) == 0 && sign_of(dir.y) == 0) return;
  Prim q;
  q.kind = Kind::line;
  q.cls = cls;
  q.pts = {point, dir};
  p.prims.push_back(q);
}

void add_circle(Panel& p, const V& centre, const Q& r2, const std::string& cls) {
  if (sign_of(r2) <= 0) return;
  Prim q;
  q.kind = Kind::circle;
  q.cls = cls;
  q.pts = {centre};
  q.r2 = r2;
  p.prims.push_back(q);
  Q r = approx_sqrt(r2) + Q(1, 1000000);  // an upper bound, for the view only
  for (const V& d : {V(r, Q(0)), V(-r, Q(0)), V(Q(0), r), V(Q(0), -r)}) p.soft.push_back(centre + d);
}

void add_dot(Panel& p, const V& x, const std::string& label, const std::string& cls, bool fit_it = true) {
  Prim q;
  q.kind = Kind::dot;
  q.cls = cls;
  q.pts = {x};
  q.text = label;
  p.prims.push_back(q);
  (fit_it ? p.fit : p.soft).push_back(x);
}

void add_hollow(Panel& p, const V& x, const std::string& label, const std::string& cls) {
  add_dot(p, x, label, cls);
  p.prims.back().kind = Kind::hollow;
}

void add_label(Panel& p, const V& x, const std::string& text, const std::string& cls, const Q& dx, const Q& dy,
               const std::string& anchor = "start") {
  Prim q;
  q.kind = Kind::label;
  q.cls = cls;
  q.pts = {x};
  q.text = text;
  q.dx = dx;
  q.dy = dy;
  q.anchor = anchor;
  p.prims.push_back(q);
}

/// An arrow of `length` pixels from x along the world direction dir.
void add_arrow(Panel& p, const V& x, const V& dir, const std::string& cls, const Q& length = Q(34)) {
  if (sign_of(dir.x) == 0 && sign_of(dir.y) == 0) return;
  Prim q;
  q.kind = Kind::arrow;
  q.cls = cls;
  q.pts = {x, dir};
  q.length = length;
  p.prims.push_back(q);
}

/// A round arrow about x showing a sense of rotation.
void add_sense_arc(Panel& p, const V& x, bool ccw, const std::string& label) {
  Prim q;
  q.kind = Kind::arc;
  q.cls = "sense";
  q.pts = {x};
  q.ccw = ccw;
  q.text = label;
  p.prims.push_back(q);
}

V vertex_average(const std::vector<V>& pts) {
  V c;
  for (const auto& x : pts) c = c + x;
  return c / Q(static_cast<long>(pts.size()));
}

/// The polygon outline at the reference pose with vertex indices v0.. and edge labels e0...
void add_reference_polygon(Panel& p, const ConvexPolygon<Q>& poly, const std::string& cls = "ref",
                           bool labels = true) {
  add_polygon(p, poly.vertices(), cls);
  if (!labels) return;
  V c = vertex_average(poly.vertices());
  for (std::size_t a = 0; a < poly.size(); ++a) {
    V out = unit_approx(poly.vertex(a) - c) * Q(13);
    add_label(p, poly.vertex(a), "v" + std::to_string(a), "vlabel", out.x, Q(-out.y), "middle");
    V mid = (poly.vertex(a) + poly.vertex(a + 1)) / Q(2);
    V n = unit_approx(poly.outward_normal(a)) * Q(13);
    add_label(p, mid, "e" + std::to_string(a), "elabel", n.x, Q(-n.y), "middle");
  }
}

std::vector<V> moved(const ConvexPolygon<Q>& poly, const Pose<Q>& pose) {
  std::vector<V> out;
  for (const auto& v : poly.vertices()) out.push_back(pose.to_plane(v));
  return out;
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

std::string edge_end_text(std::size_t edge, int end, std::size_t n) {
  return "v" + std::to_string(end == 0 ? edge : (edge + 1) % n);
}

// =====================================================================
// Op builders
// =====================================================================

const std::string legend_ref = "polygon at the reference pose (body frame), vertices v0.., edges e0..";

/// motion / track: Lemma 1 (and Lemma 2) at pose t.
Picture draw_motion(const json& q, bool track) {
  Picture pic;
  Panel panel;
  Grip<Q> grip = io::grip_from_query<Q>(q);
  const ConvexPolygon<Q>& poly = grip.polygon();
  Q t = io::rational_field<Q>(q, "t");
  Pose<Q> pose = grip.pose_at(t);
  const bool moves = sign_of(t) != 0;
  add_reference_polygon(panel, poly);
  pic.legend.push_back({"area:ref", legend_ref});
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
  auto on = [](const Q& s) { return sign_of(s) >= 0 && sign_of(Q(s - 1)) <= 0 ? "on its edge" : "OFF its edge"; };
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
      int s = sign_of(torque);
      add_sense_arc(panel, G, s >= 0, s > 0 ? "ccw" : s < 0 ? "cw" : "rest");
      pic.legend.push_back({"dot:pt-C", "C: pusher on e_k at edge parameter sC, with its force line"});
      pic.legend.push_back({"line:sense", "the sense the pusher turns the body about G (sign of its torque)"});
      val.push_back("pusher C = " + point_text(C) + " (sC = " + to_text(sC) + ")   torque about G = " + to_text(torque) +
                    " -> " + (s > 0 ? "ccw" : s < 0 ? "cw" : "rest (force lines concurrent)"));
    }
  }
  if (!moves) val.push_back("t = 0: pose t is the reference pose");
  pic.panels.push_back(std::move(panel));
  return pic;
}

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
  add_reference_polygon(panel, poly);
  pic.legend.push_back({"area:ref", legend_ref});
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

/// containing_triangles: section 2.3.
Picture draw_containing(const json& q) {
  Picture pic;
  Panel panel;
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  auto tris = containing_triangles(poly);
  constexpr std::size_t shown = 12;
  std::vector<std::pair<V, std::string>> corner_names;  // triangle vertices with the triangles through them
  for (std::size_t a = 0; a < tris.size() && a < shown; ++a) {
    for (const auto& v : tris[a].vertices) {
      auto it = std::find_if(corner_names.begin(), corner_names.end(), [&](const auto& c) { return c.first == v; });
      if (it == corner_names.end()) corner_names.push_back({v, "T" + std::to_string(a)});
      else it->second += ", T" + std::to_string(a);
    }
    const auto& T = tris[a];
    std::vector<V> pts(T.vertices.begin(), T.vertices.end());
    std::string cls = "tri c" + std::to_string(a % 8);
    add_polygon(panel, pts, cls, false);
    pic.legend.push_back({"line:" + cls, "T" + std::to_string(a) + ": lines of e" + std::to_string(T.edges[0]) + ", e" +
                                             std::to_string(T.edges[1]) + ", e" + std::to_string(T.edges[2]) +
                                             (T.least_area ? " (least area)" : "")});
  }
  add_reference_polygon(panel, poly);
  V centre = vertex_average(poly.vertices());
  for (const auto& [v, names] : corner_names) {
    V out = unit_approx(v - centre) * Q(30);
    add_label(panel, v, names, "trilabel", out.x, Q(-out.y), "middle");
  }
  pic.legend.insert(pic.legend.begin(), {"area:ref", legend_ref});
  auto& val = pic.values;
  val.push_back("polygon = " + polygon_text(poly));
  val.push_back("containing edge-triangles: " + std::to_string(tris.size()) + "   parallelogram: " +
                yes_no(is_parallelogram(poly)) + "   rectangle: " + yes_no(is_rectangle(poly)));
  if (tris.empty()) val.push_back("no three edge lines bound a triangle that contains the polygon");
  for (std::size_t a = 0; a < tris.size(); ++a) {
    const auto& T = tris[a];
    val.push_back("T" + std::to_string(a) + " edges (" + std::to_string(T.edges[0]) + ", " + std::to_string(T.edges[1]) +
                  ", " + std::to_string(T.edges[2]) + "): " + point_text(T.vertices[0]) + ", " +
                  point_text(T.vertices[1]) + ", " + point_text(T.vertices[2]) + "   area2 = " + to_text(T.area2) +
                  "   minimal: " + yes_no(T.minimal) + "   least_area: " + yes_no(T.least_area) +
                  (a >= shown ? "   (not drawn)" : ""));
  }
  pic.panels.push_back(std::move(panel));
  return pic;
}

std::string triple_text(const EdgeTriple& t) {
  return "(" + std::to_string(t.i) + ", " + std::to_string(t.j) + ", " + std::to_string(t.k) + ")";
}

/// decide: the theorem's decision (Lemma 5 link graph).
Picture draw_decide(const json& q) {
  Picture pic;
  Panel panel;
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  RegionGraph<Q> graph(poly);
  auto cycle = graph.find_cycle();
  add_reference_polygon(panel, poly);
  pic.legend.push_back({"area:ref", legend_ref});
  auto& val = pic.values;
  val.push_back("polygon = " + polygon_text(poly) + "   n = " + std::to_string(poly.size()));
  val.push_back(std::string("robust: ") + (cycle.empty() ? "false (Lemma 5's link graph has no cycle)"
                                                         : "true (Lemma 5's link graph has a cycle)"));
  val.push_back("triples with blocking regions: " + std::to_string(graph.nodes().size()));
  if (!cycle.empty()) {
    std::string c;
    for (const auto& t : cycle) c += triple_text(t) + " -> ";
    val.push_back("cycle: " + c + triple_text(cycle.front()));
  }
  std::size_t max_iterations = 0;
  bool walk_shown = false;
  for (const auto& [t, r] : graph.nodes()) {
    auto w = graph.walk(t);
    if (!w.repeated) continue;
    max_iterations = std::max(max_iterations, w.iterations);
    if (!walk_shown) {
      std::string c;
      for (const auto& x : w.chain) c += (c.empty() ? "" : " -> ") + triple_text(x);
      val.push_back("choice-rule walk (first robust start): " + c + "   iterations = " + std::to_string(w.iterations));
      walk_shown = true;
    }
  }
  val.push_back("max_iterations over all starts whose walk repeats = " + std::to_string(max_iterations));
  pic.panels.push_back(std::move(panel));
  return pic;
}

/// force_closure: the contacts and their pushes, with the friction cones of
/// the contacts that have a positive "mu" (its two edges, SPEC 2e).
Picture draw_force_closure(const json& q) {
  Picture pic;
  Panel panel;
  std::optional<ConvexPolygon<Q>> poly;
  if (q.contains("polygon")) poly.emplace(io::polygon_field<Q>(q));
  auto contacts = io::contacts_field<Q>(q, poly);
  std::vector<Q> mu;
  for (const auto& c : q["contacts"]) mu.push_back(c.contains("mu") ? io::rational_from_json<Q>(c["mu"], "mu") : Q(0));
  if (poly) {
    add_reference_polygon(panel, *poly);
    pic.legend.push_back({"area:ref", legend_ref});
  }
  std::vector<Wrench<Q>> wrenches;
  bool cones = false;
  for (std::size_t a = 0; a < contacts.size(); ++a) {
    add_arrow(panel, contacts[a].point, contacts[a].push, "forcearrow");
    if (sign_of(mu[a]) > 0) {
      cones = true;
      for (const auto& e : cone_edges(contacts[a].push, mu[a])) add_arrow(panel, contacts[a].point, e, "conearrow", Q(28));
    }
    add_dot(panel, contacts[a].point, "c" + std::to_string(a), "pt-contact");
    wrenches.push_back(contact_wrench(contacts[a]));
  }
  if (!poly && contacts.size() == 1) fit(panel, contacts[0].point + contacts[0].push);
  pic.legend.push_back({"dot:pt-contact", "contacts c0.. with their push directions"});
  if (cones) pic.legend.push_back({"line:conearrow", "friction cone edges push +- mu n_perp"});
  auto un = unresisted_direction(friction_wrenches(contacts, mu));
  auto& val = pic.values;
  val.push_back(std::string("force closure: ") + (un ? "no" : "yes") +
                "   rank = " + std::to_string(wrench_rank(friction_wrenches(contacts, mu))));
  for (std::size_t a = 0; a < contacts.size(); ++a)
    val.push_back("c" + std::to_string(a) + " = " + point_text(contacts[a].point) + " push " + point_text(contacts[a].push) +
                  "   wrench " + io::to_json(wrenches[a]).dump() +
                  (sign_of(mu[a]) > 0 ? "   mu = " + io::to_json(mu[a]).get<std::string>() : std::string()));
  if (un) val.push_back("unresisted direction (fx, fy, torque) = " + io::to_json(*un).dump());
  pic.panels.push_back(std::move(panel));
  return pic;
}

std::string angle_text(const AngleValue<Q>& a) {
  return "z = " + point_text(a.z) + ", turns = " + std::to_string(a.turns);
}

/// gait: the blocked configuration of each step, in the body frame.
Picture draw_gait(const json& q, const json& answer) {
  io::GaitRequest<Q> req = io::gait_request<Q>(q);
  const ConvexPolygon<Q>& poly = req.poly;
  const auto& edges = req.edges;
  const GaitMode mode = req.mode;
  const AngleValue<Q>& request = req.angle;
  V P = req.P, Qp = req.Q;
  GaitResult<Q> r = run_gait(poly, edges, P, Qp, request, mode, req.max_steps);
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

/// A rational near x = sum_c c_c sqrt(r_c) (drawing only): each sqrt(r_c) with
/// r_c != 1 by an integer square root of a scaled integer (approx_sqrt, within
/// 10^-9 below it); r_0 = 1 is exact.
Q approx_span(const RootSpan<Q>& x, const RootBasis<Q>& basis) {
  Q sum(0);
  const std::vector<Q>& cs = x.coefficients();
  for (std::size_t c = 0; c < cs.size(); ++c) {
    if (sign_of(cs[c]) == 0) continue;
    const Q r(basis.radicand(c));
    sum += cs[c] * (r == Q(1) ? Q(1) : approx_sqrt(r, 9));
  }
  return sum;
}

/// The edge parameter x / |d_e| of the arc length x on edge e, clamped to
/// [0, 1]: exact when x is a rational multiple of |d_e|, else the quotient of
/// the approximations of x and |d_e| (drawing only).
Q arc_parameter(const StepGraph<Q>& g, std::size_t e, const RootSpan<Q>& x) {
  const RootSpan<Q>& L = g.lengths().length(e);
  std::optional<Q> exact = x.is_zero() ? std::optional<Q>(Q(0)) : ratio(x, L);
  Q s = exact ? *exact : approx_span(x, g.basis()) / approx_span(L, g.basis());
  if (sign_of(s) < 0) return Q(0);
  if (Q(1) < s) return Q(1);
  return s;
}

/// "(1, 3)", "[0, 1] U (2, 3)", "empty": the pieces' exact texts (io::interval_text).
std::string set_text(const IntervalSet<Q>& s, const RootBasis<Q>& basis) {
  if (s.empty()) return "empty";
  std::string out;
  for (const auto& p : s.parts) out += (out.empty() ? "" : " U ") + io::interval_text(p, basis);
  return out;
}

std::string chain_text(const StepGraph<Q>& g, std::size_t start, const std::vector<std::size_t>& links) {
  std::string s = triple_text(g.nodes()[start].t);
  for (std::size_t li : links) s += " -> " + triple_text(g.nodes()[g.target(li)].t);
  return s;
}

std::string robust_verdict_text(const SurvivalResult<Q>& res) {
  switch (res.verdict) {
    case RobustVerdict::robust:
      return res.fixpoint ? "robust (at the fixpoint some W_inf has positive length: a whole interval of starts "
                            "survives for ever)"
                          : "robust (no fixpoint within the round limit, but a cycle certificate of positive length)";
    case RobustVerdict::zero_length:
      return "zero_length (W_inf is non-empty at the fixpoint, but only isolated points survive)";
    case RobustVerdict::not_robust: return "not_robust (every W_m is empty from round empty_round on)";
    case RobustVerdict::undecided: return "undecided (the round limit came first, with no cycle certificate)";
  }
  return "unknown";
}

/// robust: the survival sets W on the middle edges, with the cycle certificate
/// (robust) or the longest chain of valid steps (not robust).
Picture draw_robust(const json& q, const json& answer) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  SurvivalLimits lim;
  if (q.contains("max_rounds")) lim.max_rounds = static_cast<std::size_t>(q["max_rounds"].get<long long>());  // checked by the oracle
  StepGraph<Q> g(poly);
  SurvivalResult<Q> res = survive(g, lim);
  std::optional<Chain<Q>> lc = longest_chain(g, res);
  // The same computation the oracle ran: make sure this run is the oracle's run.
  const bool same_chain = lc ? answer.contains("longest_chain") &&
                                   answer["longest_chain"].value("steps", lc->links.size() + 1) == lc->links.size()
                             : !answer.contains("longest_chain");
  if (answer.value("verdict", std::string()) != verdict_name(res.verdict) ||
      answer.value("rounds", res.rounds + 1) != res.rounds || !same_chain)
    throw std::logic_error("dexrot draw: the survival sets drawn differ from the oracle's answer " +
                           answer.dump().substr(0, 200));
  const RootBasis<Q>& basis = g.basis();
  const auto& nodes = g.nodes();
  auto edge_of = [&](std::size_t node) { return nodes[node].t.j; };

  Picture pic;
  pic.legend_w = Q(480);  // the exact texts of W are long
  pic.legend_chars = 62;
  Panel panel;
  add_reference_polygon(panel, poly);
  pic.legend.push_back({"area:ref", legend_ref});

  // Lanes: the nodes with a non-empty last W, side by side inward from their
  // middle edge (lane 0 on the edge itself), in node order on each edge.
  constexpr std::size_t max_drawn = 24, max_lanes = 8;  // 8 lanes: the colour classes c0..c7
  const Q lane_px(9);
  std::vector<std::size_t> drawn;
  std::map<std::size_t, std::size_t> lane;
  std::vector<std::size_t> lanes_used(poly.size(), 0);
  std::vector<std::string> not_drawn;
  std::size_t survivors = 0;
  for (std::size_t a = 0; a < nodes.size(); ++a) {
    if (res.last(a).empty()) continue;
    ++survivors;
    const std::size_t j = edge_of(a);
    if (drawn.size() < max_drawn && lanes_used[j] < max_lanes) {
      lane[a] = lanes_used[j]++;
      drawn.push_back(a);
    } else {
      not_drawn.push_back(triple_text(nodes[a].t) + ": W = " + set_text(res.last(a), basis));
    }
  }
  // One interval of arc length on edge e, in lane ln: a thick segment, or a round dot when it is one point.
  auto mark = [&](std::size_t e, const Interval<Q>& I, std::size_t ln, const std::string& cls,
                  const std::string& point_cls) {
    Q lo = I.lo.infinite ? Q(0) : arc_parameter(g, e, I.lo.x);
    Q hi = I.hi.infinite ? Q(1) : arc_parameter(g, e, I.hi.x);
    const bool point = !I.lo.infinite && !I.hi.infinite && I.lo.x == I.hi.x;
    add_segment(panel, poly.edge_point(e, lo), poly.edge_point(e, hi), point ? point_cls : cls);
    V off = unit_approx(-poly.outward_normal(e)) * (lane_px * Q(static_cast<long>(ln)));
    panel.prims.back().dx = off.x;
    panel.prims.back().dy = -off.y;
  };
  const CycleCertificate<Q>* cert = res.cycle ? &*res.cycle : nullptr;
  if (cert) {  // under the W marks
    auto it = lane.find(cert->start);
    const std::size_t j = edge_of(cert->start);
    mark(j, cert->invariant, it == lane.end() ? 0 : it->second, "invariant", "invariant-point");
    pic.legend.push_back({"line:invariant", "cycle certificate: invariant interval J = " +
                                                io::interval_text(cert->invariant, basis) + " of " +
                                                triple_text(nodes[cert->start].t) + " on e" + std::to_string(j)});
  }
  // Legend by edge, then node. Colours: one per node when at most 8 are drawn,
  // else one per lane (at most 8 lanes, so on each edge the colours differ).
  std::stable_sort(drawn.begin(), drawn.end(), [&](std::size_t a, std::size_t b) { return edge_of(a) < edge_of(b); });
  for (std::size_t d = 0; d < drawn.size(); ++d) {
    const std::size_t a = drawn[d];
    const std::string colour = " c" + std::to_string(drawn.size() <= 8 ? d : lane[a]);
    for (const auto& piece : res.last(a).parts) mark(edge_of(a), piece, lane[a], "wset" + colour, "wpoint" + colour);
    pic.legend.push_back({"line:wset" + colour, triple_text(nodes[a].t) + ": W = " + set_text(res.last(a), basis)});
  }
  if (lc) {
    constexpr std::size_t shown_dots = 32;
    std::vector<V> pts;
    std::size_t node = lc->start;
    for (std::size_t m = 0; m < lc->positions.size(); ++m) {
      if (m > 0) node = g.target(lc->links[m - 1]);
      const std::size_t j = edge_of(node);
      pts.push_back(poly.edge_point(j, arc_parameter(g, j, lc->positions[m])));
    }
    for (std::size_t m = 1; m < pts.size(); ++m) add_segment(panel, pts[m - 1], pts[m], "chain");
    for (std::size_t m = 0; m < pts.size() && m < shown_dots; ++m)
      add_dot(panel, pts[m], "p" + std::to_string(m), "pt-chain");
    pic.legend.push_back({"dot:pt-chain", "longest chain: p0, p1, .. the middle finger on each node's middle edge" +
                                              std::string(pts.size() > shown_dots ? " (first 32 labelled)" : "")});
    pic.legend.push_back({"line:chain", "its " + std::to_string(lc->links.size()) + " steps, in order"});
  }

  const std::string round_name = res.fixpoint ? "W_inf (the fixpoint)" : "the last W_m, m = " + std::to_string(res.rounds);
  panel.caption = {"verdict: " + std::string(verdict_name(res.verdict)) + ", rounds = " + std::to_string(res.rounds) +
                       (res.fixpoint ? ", fixpoint" : "") +
                       (res.empty_round ? ", empty at round " + std::to_string(*res.empty_round) : ""),
                   survivors ? "thick: " + round_name + " per node on its middle edge e_j; inward lanes: nodes sharing e_j"
                             : "no node keeps a non-empty W (the last W_m is empty everywhere)"};

  auto& val = pic.values;
  auto tf = [](bool b) { return std::string(b ? "true" : "false"); };
  val.push_back("polygon = " + polygon_text(poly) + "   n = " + std::to_string(poly.size()) + "   nodes = " +
                std::to_string(nodes.size()) + "   links = " + std::to_string(g.links().size()));
  val.push_back("verdict: " + robust_verdict_text(res));
  val.push_back("rounds = " + std::to_string(res.rounds) + "   fixpoint = " + tf(res.fixpoint) + "   empty_round = " +
                (res.empty_round ? std::to_string(*res.empty_round) : std::string("null")) +
                "   max_rounds = " + std::to_string(lim.max_rounds));
  bool chain_complete = false;
  auto lemma_chain = find_lemma5_chain(g, lim.cycle_budget, &chain_complete);
  val.push_back("printed_hypothesis = " + tf(!RegionGraph<Q>(poly).find_cycle().empty()) +
                " (decide: Lemma 5's link graph has a cycle)   chain_hypothesis = " +
                (lemma_chain ? "true" : chain_complete ? "false" : "null (the search ran out)") +
                " (a Lemma 5 chain at the actual distances)");
  if (lemma_chain)
    val.push_back("  Lemma 5 chain: " + chain_text(g, lemma_chain->start, lemma_chain->links) + "   starts = " +
                  io::interval_text(lemma_chain->starts, basis));
  std::string radicands, lengths;
  for (std::size_t c = 0; c < basis.size(); ++c) radicands += (c ? ", " : "") + basis.radicand(c).str();
  for (std::size_t e = 0; e < poly.size(); ++e)
    lengths += (e ? ", " : "") + std::string("|d_") + std::to_string(e) + "| = " + g.lengths().length(e).text(basis);
  val.push_back("basis (radicands r_c) = [" + radicands + "]   edge lengths: " + lengths);
  val.push_back("survivors (" + round_name + ", arc length from v_j on e_j): " + std::to_string(survivors) + " of " +
                std::to_string(nodes.size()) + " nodes non-empty" +
                (not_drawn.empty() ? std::string() : ", " + std::to_string(not_drawn.size()) + " not drawn:"));
  if (!not_drawn.empty()) {
    std::string s;
    for (const auto& x : not_drawn) s += (s.empty() ? "  " : "; ") + x;
    val.push_back(s);
  }
  if (cert) {
    val.push_back("cycle certificate: " + chain_text(g, cert->start, cert->links));
    val.push_back("  lap map: slope = " + std::to_string(cert->lap.slope) + ", offset = " + cert->lap.offset.text(basis) +
                  "   lap rotation: " + angle_text(cert->lap_rotation));
    val.push_back("  domain = " + io::interval_text(cert->domain, basis));
    val.push_back("  invariant = " + io::interval_text(cert->invariant, basis) + "   positive_length = " +
                  tf(cert->positive_length) + "   cycle_search_complete = " + tf(res.cycle_search_complete));
  } else {
    val.push_back("cycle certificate: none   cycle_search_complete = " + tf(res.cycle_search_complete));
  }
  if (lc) {
    val.push_back("longest chain: " + std::to_string(lc->links.size()) + " steps (empty_round - 1)   rotation: " +
                  angle_text(lc->rotation));
    val.push_back("  triples: " + chain_text(g, lc->start, lc->links));
    std::string s;
    for (std::size_t m = 0; m < lc->positions.size(); ++m)
      s += (m ? ", " : "") + std::string("p") + std::to_string(m) + " = " + lc->positions[m].text(basis);
    val.push_back("  positions (arc length from v_j on each middle edge): " + s);
  } else if (res.empty_round) {
    val.push_back("longest chain: none (W_0 is empty: no triple has a blocking region of positive length)");
  }
  pic.panels.push_back(std::move(panel));
  return pic;
}

// =====================================================================
// Rendering
// =====================================================================

struct Box {
  Q xmin, xmax, ymin, ymax;
  bool empty = true;
  void add(const V& p) {
    if (empty) {
      xmin = xmax = p.x;
      ymin = ymax = p.y;
      empty = false;
      return;
    }
    if (p.x < xmin) xmin = p.x;
    if (xmax < p.x) xmax = p.x;
    if (p.y < ymin) ymin = p.y;
    if (ymax < p.y) ymax = p.y;
  }
  bool contains(const V& p) const { return !(p.x < xmin) && !(xmax < p.x) && !(p.y < ymin) && !(ymax < p.y); }
};

/// The view of a panel: its fitted points, and its soft points that lie within
/// twice the fitted extent of them (a far-away G or X would shrink the polygon).
Box view_box(const Panel& p) {
  Box core;
  for (const auto& x : p.fit) core.add(x);
  if (core.empty) core.add(V());
  Q w = core.xmax - core.xmin, h = core.ymax - core.ymin;
  Q ext = w < h ? h : w;
  if (sign_of(ext) == 0) ext = Q(1);
  Box near{core.xmin - 2 * ext, core.xmax + 2 * ext, core.ymin - 2 * ext, core.ymax + 2 * ext, false};
  Box out = core;
  for (const auto& x : p.soft)
    if (near.contains(x)) out.add(x);
  return out;
}

struct Rect {
  Q x0, y0, x1, y1;
};

/// Exact world -> pixel map of one panel (y flipped).
struct Frame {
  Q s, ox, oy;  // px = ox + s x, py = oy - s y
  Rect clip;
  V px(const V& p) const { return {ox + s * p.x, oy - s * p.y}; }
  V pdir(const V& d) const { return {d.x, -d.y}; }
};

Frame make_frame(const Box& b, const Q& x0, const Q& y0, const Q& w, const Q& h) {
  const Q margin(48);
  Q bw = b.xmax - b.xmin, bh = b.ymax - b.ymin;
  if (sign_of(bw) == 0) bw = sign_of(bh) == 0 ? Q(1) : bh;
  if (sign_of(bh) == 0) bh = bw;
  Q sx = (w - 2 * margin) / bw, sy = (h - 2 * margin) / bh;
  Frame f;
  f.s = sx < sy ? sx : sy;
  // centre the box in the panel
  Q cx = (b.xmin + b.xmax) / Q(2), cy = (b.ymin + b.ymax) / Q(2);
  f.ox = x0 + w / Q(2) - f.s * cx;
  f.oy = y0 + h / Q(2) + f.s * cy;
  f.clip = {x0, y0, x0 + w, y0 + h};
  return f;
}

std::string num(const Q& x) { return decimal(x, 2); }
std::string xy(const V& p) { return num(p.x) + "," + num(p.y); }

bool inside(const Rect& r, const V& p) { return !(p.x < r.x0) && !(r.x1 < p.x) && !(p.y < r.y0) && !(r.y1 < p.y); }

Rect grow(const Rect& r, const Q& d) { return {r.x0 - d, r.y0 - d, r.x1 + d, r.y1 + d}; }

/// Liang-Barsky, exact: the part of p + s d (s in [lo, hi], nullopt = unbounded) inside r.
std::optional<std::pair<V, V>> clip_param(const Rect& r, const V& p, const V& d, std::optional<Q> lo, std::optional<Q> hi) {
  auto clip_axis = [&](const Q& pc, const Q& dc, const Q& a, const Q& b) -> bool {
    if (sign_of(dc) == 0) return !(pc < a) && !(b < pc);
    Q s1 = (a - pc) / dc, s2 = (b - pc) / dc;
    if (s2 < s1) std::swap(s1, s2);
    if (!lo || *lo < s1) lo = s1;
    if (!hi || s2 < *hi) hi = s2;
    return true;
  };
  if (!clip_axis(p.x, d.x, r.x0, r.x1) || !clip_axis(p.y, d.y, r.y0, r.y1)) return std::nullopt;
  if (!lo || !hi || *hi < *lo) return std::nullopt;
  return std::pair<V, V>{p + *lo * d, p + *hi * d};
}

/// Sutherland-Hodgman, exact: the polygon clipped to r.
std::vector<V> clip_polygon(const Rect& r, std::vector<V> pts) {
  auto pass = [&](auto in, auto cut) {
    std::vector<V> out;
    for (std::size_t a = 0; a < pts.size(); ++a) {
      const V& cur = pts[a];
      const V& prev = pts[(a + pts.size() - 1) % pts.size()];
      bool ci = in(cur), pi = in(prev);
      if (ci) {
        if (!pi) out.push_back(cut(prev, cur));
        out.push_back(cur);
      } else if (pi) {
        out.push_back(cut(prev, cur));
      }
    }
    pts = std::move(out);
  };
  auto at_x = [](const Q& x) {
    return [x](const V& a, const V& b) { return V(x, a.y + (b.y - a.y) * (x - a.x) / (b.x - a.x)); };
  };
  auto at_y = [](const Q& y) {
    return [y](const V& a, const V& b) { return V(a.x + (b.x - a.x) * (y - a.y) / (b.y - a.y), y); };
  };
  pass([&](const V& p) { return !(p.x < r.x0); }, at_x(r.x0));
  if (!pts.empty()) pass([&](const V& p) { return !(r.x1 < p.x); }, at_x(r.x1));
  if (!pts.empty()) pass([&](const V& p) { return !(p.y < r.y0); }, at_y(r.y0));
  if (!pts.empty()) pass([&](const V& p) { return !(r.y1 < p.y); }, at_y(r.y1));
  return pts;
}

const char* css = R"(
  text { font-family: 'DejaVu Sans', Verdana, sans-serif; fill: #222; }
  .title { font-size: 18px; font-weight: bold; }
  .subtitle { font-size: 12px; fill: #444; }
  .caption { font-size: 12px; fill: #333; }
  .legend { font-size: 12px; }
  .values { font-family: 'DejaVu Sans Mono', monospace; font-size: 12px; }
  .startlabel { font-size: 11px; fill: #777; paint-order: stroke; stroke: #fff; stroke-width: 3px; }
  .ptlabel { font-size: 13px; font-weight: bold; paint-order: stroke; stroke: #fff; stroke-width: 3px; }
  .trilabel { font-size: 11px; fill: #444; paint-order: stroke; stroke: #fff; stroke-width: 3px; }
  .vlabel { font-size: 11px; fill: #777; }
  .elabel { font-size: 11px; fill: #555; font-style: italic; }
  .eventlabel { font-size: 13px; fill: #b00060; font-weight: bold; paint-order: stroke; stroke: #fff; stroke-width: 3px; }
  .frame { fill: #fff; stroke: #ccc; stroke-width: 1; }
  .ref { fill: #eef1f5; stroke: #222; stroke-width: 2; }
  .moved { fill: none; stroke: #1f5fbf; stroke-width: 2; stroke-dasharray: 7 4; }
  .force { stroke: #d62728; stroke-width: 1; fill: none; opacity: 0.7; }
  .forcearrow { stroke: #d62728; stroke-width: 2; fill: none; marker-end: url(#arrow-red); }
  .conearrow { stroke: #d62728; stroke-width: 1; fill: none; stroke-dasharray: 3 2; opacity: 0.8; }
  .circle { fill: none; stroke: #ff7f0e; stroke-width: 1.5; }
  .trackline { stroke: #108a96; stroke-width: 1.2; stroke-dasharray: 5 3; fill: none; }
  .trackarrow { stroke: #108a96; stroke-width: 2; fill: none; marker-end: url(#arrow-teal); }
  .pusherline { stroke: #7a4b00; stroke-width: 1; stroke-dasharray: 2 3; fill: none; }
  .pusherarrow { stroke: #7a4b00; stroke-width: 2; fill: none; marker-end: url(#arrow-brown); }
  .sense { stroke: #2ca02c; stroke-width: 2; fill: none; marker-end: url(#arrow-green); }
  .senselabel { font-size: 12px; fill: #2ca02c; font-weight: bold; }
  .r1 { stroke: #e6550d; stroke-width: 6; stroke-linecap: round; fill: none; }
  .r2 { stroke: #3182bd; stroke-width: 6; stroke-linecap: round; fill: none; }
  .r3 { stroke: #31a354; stroke-width: 6; stroke-linecap: round; fill: none; }
  .faint { opacity: 0.45; }
  .perp { stroke: #555; stroke-width: 1.2; stroke-dasharray: 4 3; fill: none; }
  .tri { fill: none; stroke-width: 1.2; }
  .c0 { stroke: #1f77b4; } .c1 { stroke: #ff7f0e; } .c2 { stroke: #2ca02c; } .c3 { stroke: #d62728; }
  .c4 { stroke: #9467bd; } .c5 { stroke: #8c564b; } .c6 { stroke: #e377c2; } .c7 { stroke: #17becf; }
  .pt-contact { fill: #d62728; }
  .pt-G { fill: #2ca02c; }
  .pt-X { fill: #9467bd; }
  .pt-M { fill: #108a96; }
  .pt-D { fill: #8c564b; }
  .pt-C { fill: #7a4b00; }
  .pt-r1 { fill: #e6550d; } .pt-r2 { fill: #3182bd; } .pt-r3 { fill: #31a354; }
  .pt-start { fill: #fff; stroke: #888; stroke-width: 1.5; }
  .wset { fill: none; stroke-width: 6; stroke-linecap: butt; }
  .wpoint { fill: none; stroke-width: 9; stroke-linecap: round; }
  .invariant { fill: none; stroke: #ffc400; stroke-width: 16; stroke-linecap: butt; opacity: 0.6; }
  .invariant-point { fill: none; stroke: #ffc400; stroke-width: 18; stroke-linecap: round; opacity: 0.6; }
  .chain { stroke: #6a3d9a; stroke-width: 2; fill: none; marker-end: url(#arrow-purple); }
  .pt-chain { fill: #6a3d9a; }
)";

const char* markers = R"(  <defs>
    <marker id="arrow-red" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#d62728"/></marker>
    <marker id="arrow-teal" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#108a96"/></marker>
    <marker id="arrow-brown" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#7a4b00"/></marker>
    <marker id="arrow-green" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="6" markerHeight="6" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#2ca02c"/></marker>
    <marker id="arrow-purple" viewBox="0 0 10 10" refX="9" refY="5" markerWidth="7" markerHeight="7" orient="auto-start-reverse"><path d="M0,0 L10,5 L0,10 z" fill="#6a3d9a"/></marker>
  </defs>
)";

/// Renders one panel's primitives; appends the labels of points outside the view to `outside`.
void render_panel(std::ostringstream& o, const Panel& p, const Frame& f, int id, std::vector<std::string>& outside) {
  const Rect& r = f.clip;
  const Rect far = grow(r, Q(60));  // strokes end outside the clip path
  o << "  <rect class=\"frame\" x=\"" << num(r.x0) << "\" y=\"" << num(r.y0) << "\" width=\"" << num(r.x1 - r.x0)
    << "\" height=\"" << num(r.y1 - r.y0) << "\"/>\n";
  o << "  <clipPath id=\"clip" << id << "\"><rect x=\"" << num(r.x0) << "\" y=\"" << num(r.y0) << "\" width=\""
    << num(r.x1 - r.x0) << "\" height=\"" << num(r.y1 - r.y0) << "\"/></clipPath>\n";
  o << "  <g clip-path=\"url(#clip" << id << ")\">\n";
  // Dots at the same exact point share one marker and one label ("Q = G").
  std::vector<std::pair<V, std::vector<const Prim*>>> dots;
  std::vector<const Prim*> labels;
  for (const Prim& q : p.prims) {
    switch (q.kind) {
      case Kind::polygon: {
        std::vector<V> px;
        for (const auto& x : q.pts) px.push_back(f.px(x));
        px = clip_polygon(far, px);
        if (px.size() < 3) break;
        o << "    <polygon class=\"" << q.cls << "\" points=\"";
        for (std::size_t a = 0; a < px.size(); ++a) o << (a ? " " : "") << xy(px[a]);
        o << "\"/>\n";
        break;
      }
      case Kind::segment:
      case Kind::line: {
        V a = f.px(q.pts[0]) + V(q.dx, q.dy);
        V d = q.kind == Kind::segment ? V(f.px(q.pts[1]) - f.px(q.pts[0])) : f.pdir(q.pts[1]);
        std::optional<Q> lo, hi;
        if (q.kind == Kind::segment) {
          lo = Q(0);
          hi = Q(1);
        }
        if (q.kind == Kind::segment && sign_of(d.x) == 0 && sign_of(d.y) == 0) {
          if (inside(far, a))
            o << "    <line class=\"" << q.cls << "\" x1=\"" << num(a.x) << "\" y1=\"" << num(a.y) << "\" x2=\"" << num(a.x)
              << "\" y2=\"" << num(a.y) << "\"/>\n";
          break;
        }
        if (auto seg = clip_param(far, a, d, lo, hi))
          o << "    <line class=\"" << q.cls << "\" x1=\"" << num(seg->first.x) << "\" y1=\"" << num(seg->first.y)
            << "\" x2=\"" << num(seg->second.x) << "\" y2=\"" << num(seg->second.y) << "\"/>\n";
        break;
      }
      case Kind::circle: {
        V c = f.px(q.pts[0]);
        Q r2px = q.r2 * f.s * f.s;
        // Presentation only: the radius sqrt(r2px) is irrational in general; write
        // floor(sqrt(r2px * 10^4)) / 100 (exact integer square root).
        const Q limit(200000);
        Q dist = abs(c.x - (r.x0 + r.x1) / Q(2)) + abs(c.y - (r.y0 + r.y1) / Q(2));
        if (limit * limit < r2px || limit < dist) {
          outside.push_back("the circle (too large to draw)");
          break;
        }
        Int rr = isqrt_floor(r2px * Q(10000));
        o << "    <circle class=\"" << q.cls << "\" cx=\"" << num(c.x) << "\" cy=\"" << num(c.y) << "\" r=\""
          << fixed_text(rr, 2) << "\"/>\n";
        break;
      }
      case Kind::arrow: {
        V a = f.px(q.pts[0]);
        if (!inside(r, a)) break;
        V b = a + unit_approx(f.pdir(q.pts[1])) * q.length;
        o << "    <line class=\"" << q.cls << "\" x1=\"" << num(a.x) << "\" y1=\"" << num(a.y) << "\" x2=\"" << num(b.x)
          << "\" y2=\"" << num(b.y) << "\"/>\n";
        break;
      }
      case Kind::arc: {
        V c = f.px(q.pts[0]);
        if (!inside(r, c)) break;
        // Points on the circle from rational half-angle tangents t = +-12/5 (about +-135 degrees).
        const Q rad(22), t(12, 5);
        auto at = [&](const Q& tt) {
          Q d = Q(1) + tt * tt;
          return V(c.x + rad * (Q(1) - tt * tt) / d, c.y - rad * (Q(2) * tt) / d);
        };
        V from = at(q.ccw ? Q(-t) : t), to = at(q.ccw ? t : Q(-t));
        o << "    <path class=\"sense\" d=\"M" << xy(from) << " A" << num(rad) << "," << num(rad) << " 0 1 "
          << (q.ccw ? 0 : 1) << " " << xy(to) << "\"/>\n";
        o << "    <text class=\"senselabel\" x=\"" << num(c.x - Q(26)) << "\" y=\"" << num(c.y + Q(4)) << "\" text-anchor=\"end\">"
          << xml_escape(q.text) << "</text>\n";
        break;
      }
      case Kind::dot:
      case Kind::hollow: {
        auto it = std::find_if(dots.begin(), dots.end(), [&](const auto& d) { return d.first == q.pts[0]; });
        if (it == dots.end()) dots.push_back({q.pts[0], {&q}});
        else it->second.push_back(&q);
        break;
      }
      case Kind::label: labels.push_back(&q); break;
    }
  }
  // Label placement: fixed labels first, then each dot's label at the first of
  // a few positions around it that overlaps no dot and no label placed so far.
  std::vector<Rect> taken;
  auto overlaps = [&](const Rect& a) {
    int n = 0;
    for (const Rect& b : taken)
      if (a.x0 < b.x1 && b.x0 < a.x1 && a.y0 < b.y1 && b.y0 < a.y1) ++n;
    return n;
  };
  auto text_rect = [](const V& at, const std::string& anchor, std::size_t chars, const Q& char_w, const Q& up,
                      const Q& down) {
    Q w = char_w * Q(static_cast<long>(chars));
    Q x0 = anchor == "start" ? at.x : anchor == "end" ? V(at).x - w : at.x - w / Q(2);
    return Rect{x0, at.y - up, x0 + w, at.y + down};
  };
  for (const auto& [pt, group] : dots) {
    V c = f.px(pt);
    if (inside(r, c)) taken.push_back({c.x - Q(5), c.y - Q(5), c.x + Q(5), c.y + Q(5)});
  }
  for (const Prim* q : labels) {
    V c = f.px(q->pts[0]);
    if (!inside(r, c)) continue;
    V at{c.x + q->dx, c.y + q->dy};
    taken.push_back(text_rect(at, q->anchor, q->text.size(), Q(7), Q(7), Q(7)));
    o << "    <text class=\"" << q->cls << "\" x=\"" << num(at.x) << "\" y=\"" << num(at.y)
      << "\" text-anchor=\"" << q->anchor << "\" dominant-baseline=\"middle\">" << xml_escape(q->text) << "</text>\n";
  }
  for (const auto& [pt, group] : dots) {
    V c = f.px(pt);
    std::vector<std::string> names;
    bool all_hollow = true;
    for (const Prim* q : group) {
      if (std::find(names.begin(), names.end(), q->text) == names.end()) names.push_back(q->text);
      all_hollow = all_hollow && q->kind == Kind::hollow;
    }
    std::string text;
    for (const auto& n : names) text += (text.empty() ? "" : " = ") + n;
    if (!inside(r, c)) {
      outside.push_back(text);
      continue;
    }
    // Coincident dots: the first drawn largest, so each colour shows as a ring.
    for (std::size_t m = 0; m < group.size(); ++m) {
      const Prim* q = group[m];
      long radius2 = (q->kind == Kind::hollow ? 11 : 8) + 5 * static_cast<long>(group.size() - 1 - m);
      o << "    <circle class=\"" << q->cls << "\" cx=\"" << num(c.x) << "\" cy=\"" << num(c.y)
        << "\" r=\"" << num(Q(radius2, 2)) << "\"/>\n";
    }
    const std::string cls = all_hollow ? "startlabel" : "ptlabel";
    const Q char_w = all_hollow ? Q(7) : Q(17, 2);
    struct Spot {
      long dx, dy;
      const char* anchor;
    };
    const Spot spots[] = {{8, -8, "start"}, {-8, -8, "end"}, {8, 18, "start"}, {-8, 18, "end"},
                          {11, 5, "start"}, {-11, 5, "end"}, {0, -13, "middle"}, {0, 24, "middle"}};
    const Spot* best = &spots[0];
    int best_n = -1;
    Rect best_rect{};
    for (const Spot& sp : spots) {
      V at{c.x + Q(sp.dx), c.y + Q(sp.dy)};
      Rect tr = text_rect(at, sp.anchor, text.size(), char_w, Q(11), Q(3));
      int n = overlaps(tr);
      if (best_n < 0 || n < best_n) {
        best = &sp;
        best_n = n;
        best_rect = tr;
      }
      if (n == 0) break;
    }
    taken.push_back(best_rect);
    o << "    <text class=\"" << cls << "\" x=\"" << num(c.x + Q(best->dx)) << "\" y=\"" << num(c.y + Q(best->dy))
      << "\" text-anchor=\"" << best->anchor << "\">" << xml_escape(text) << "</text>\n";
  }
  o << "  </g>\n";
}

void render_swatch(std::ostringstream& o, const std::string& swatch, const Q& x, const Q& y) {
  std::string kind = swatch.substr(0, swatch.find(':')), cls = swatch.substr(swatch.find(':') + 1);
  if (kind == "line") {
    o << "  <line class=\"" << cls << "\" style=\"marker-end:none\" x1=\"" << num(x) << "\" y1=\"" << num(y) << "\" x2=\""
      << num(x + Q(28)) << "\" y2=\"" << num(y) << "\"/>\n";
  } else if (kind == "dot") {
    o << "  <circle class=\"" << cls << "\" cx=\"" << num(x + Q(14)) << "\" cy=\"" << num(y) << "\" r=\"4.5\"/>\n";
  } else {
    o << "  <rect class=\"" << cls << "\" x=\"" << num(x + Q(2)) << "\" y=\"" << num(y - Q(7)) << "\" width=\"24\" height=\"14\"/>\n";
  }
}

std::string render(Picture& pic) {
  const Q gap(16), caption_line(16), legend_w(pic.legend_w), line_h(16), char_w(Q(73, 10));
  // Panel sizes: one panel follows its box's aspect; a grid uses squares.
  std::vector<Box> boxes;
  for (const auto& p : pic.panels) boxes.push_back(view_box(p));
  if (pic.shared_box) {
    Box all;
    for (const auto& p : pic.panels) {
      Box b = view_box(p);
      all.add({b.xmin, b.ymin});
      all.add({b.xmax, b.ymax});
    }
    for (auto& b : boxes) b = all;
  }
  Q pw = pic.panel_w, ph = pw;
  if (pic.panels.size() == 1) {
    const Box& b = boxes[0];
    Q bw = b.xmax - b.xmin, bh = b.ymax - b.ymin;
    if (sign_of(bw) > 0) ph = pw * bh / bw;
    if (ph < Q(320)) ph = Q(320);
    if (Q(680) < ph) ph = Q(680);
  }
  std::size_t cols = std::min<std::size_t>(pic.columns, std::max<std::size_t>(1, pic.panels.size()));
  std::size_t rows = (pic.panels.size() + cols - 1) / cols;
  std::size_t caption_lines = 0;
  for (const auto& p : pic.panels) caption_lines = std::max(caption_lines, p.caption.size());
  Q cell_h = ph + caption_line * Q(static_cast<long>(caption_lines)) + (caption_lines ? Q(6) : Q(0));
  Q panels_w = pw * Q(static_cast<long>(cols)) + gap * Q(static_cast<long>(cols - 1));
  Q left(20);
  Q width = left + panels_w + gap + legend_w + Q(10);
  const std::size_t text_chars = static_cast<std::size_t>(floor_of((width - Q(40)) / char_w));

  std::vector<std::string> title_lines = wrap(pic.title, static_cast<std::size_t>(floor_of((width - Q(40)) / Q(11))));
  std::vector<std::string> sub;
  for (const auto& s : pic.subtitle)
    for (auto& l : wrap(s, static_cast<std::size_t>(floor_of((width - Q(40)) / Q(7))))) sub.push_back(l);
  Q y = Q(30);
  std::ostringstream head;
  for (const auto& l : title_lines) {
    head << "  <text class=\"title\" x=\"" << num(left) << "\" y=\"" << num(y) << "\">" << xml_escape(l) << "</text>\n";
    y += Q(22);
  }
  for (const auto& l : sub) {
    head << "  <text class=\"subtitle\" x=\"" << num(left) << "\" y=\"" << num(y) << "\">" << xml_escape(l) << "</text>\n";
    y += Q(16);
  }
  y += Q(8);
  const Q top = y;

  std::ostringstream body;
  std::vector<std::string> outside;
  for (std::size_t a = 0; a < pic.panels.size(); ++a) {
    Panel& p = pic.panels[a];
    std::size_t row = a / cols, col = a % cols;
    p.x0 = left + Q(static_cast<long>(col)) * (pw + gap);
    Q cy = top + Q(static_cast<long>(row)) * (cell_h + gap);
    Q cap_y = cy + Q(12);
    for (const auto& l : p.caption) {
      body << "  <text class=\"caption\" x=\"" << num(p.x0) << "\" y=\"" << num(cap_y) << "\">" << xml_escape(l)
           << "</text>\n";
      cap_y += caption_line;
    }
    p.y0 = cy + caption_line * Q(static_cast<long>(caption_lines)) + (caption_lines ? Q(6) : Q(0));
    p.w = pw;
    p.h = ph;
    Frame f = make_frame(boxes[a], p.x0, p.y0, pw, ph);
    std::vector<std::string> out_here;
    render_panel(body, p, f, static_cast<int>(a), out_here);
    for (auto& s : out_here) {
      std::string tag = pic.panels.size() > 1 ? " (panel " + std::to_string(a) + ")" : "";
      if (std::find(outside.begin(), outside.end(), s + tag) == outside.end()) outside.push_back(s + tag);
    }
  }
  Q panels_bottom = top + Q(static_cast<long>(rows)) * cell_h + Q(static_cast<long>(rows - 1)) * gap;

  // Legend, right of the panels.
  Q lx = left + panels_w + gap, ly = top + Q(10);
  body << "  <text class=\"legend\" x=\"" << num(lx) << "\" y=\"" << num(ly) << "\" font-weight=\"bold\">Legend</text>\n";
  ly += Q(20);
  for (const auto& item : pic.legend) {
    render_swatch(body, item.swatch, lx, ly - Q(4));
    for (const auto& l : wrap(item.text, pic.legend_chars)) {
      body << "  <text class=\"legend\" x=\"" << num(lx + Q(36)) << "\" y=\"" << num(ly) << "\">" << xml_escape(l)
           << "</text>\n";
      ly += line_h;
    }
    ly += Q(4);
  }
  body << "  <text class=\"legend\" x=\"" << num(lx) << "\" y=\"" << num(ly + Q(6)) << "\" fill=\"#777\">"
       << "Values below are exact; only SVG</text>\n";
  body << "  <text class=\"legend\" x=\"" << num(lx) << "\" y=\"" << num(ly + Q(22)) << "\" fill=\"#777\">"
       << "coordinates are rounded (to draw).</text>\n";
  ly += Q(30);

  // Exact values, below everything.
  if (!outside.empty()) {
    std::string s;
    for (const auto& x : outside) s += (s.empty() ? "" : ", ") + x;
    pic.values.push_back("outside the picture: " + s);
  }
  Q vy = (panels_bottom < ly ? ly : panels_bottom) + Q(28);
  body << "  <text class=\"legend\" x=\"" << num(left) << "\" y=\"" << num(vy) << "\" font-weight=\"bold\">Exact values</text>\n";
  vy += Q(20);
  for (const auto& v : pic.values)
    for (const auto& l : wrap(cap(v), text_chars)) {
      body << "  <text class=\"values\" x=\"" << num(left) << "\" y=\"" << num(vy) << "\" xml:space=\"preserve\">"
           << xml_escape(l) << "</text>\n";
      vy += line_h;
    }
  Q height = vy + Q(12);

  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << num(width) << "\" height=\"" << num(height)
    << "\" viewBox=\"0 0 " << num(width) << " " << num(height) << "\">\n";
  o << "  <!-- dexrot draw: exact values; SVG coordinates rounded to 0.01 px for drawing only -->\n";
  o << "  <style>" << css << "  </style>\n" << markers;
  o << "  <rect x=\"0\" y=\"0\" width=\"" << num(width) << "\" height=\"" << num(height) << "\" fill=\"#fafafa\"/>\n";
  o << head.str() << body.str();
  o << "</svg>\n";
  return o.str();
}

// =====================================================================
// Entry
// =====================================================================

/// The oracle's answer to the query; throws its error as InputError.
json validate_with_oracle(const json& query) {
  json ans = io::answer(query);
  std::string code = io::error_code_of(ans);
  if (code.empty()) return ans;
  std::string message = ans["error"].value("message", "");
  for (int c = 0; c <= static_cast<int>(ErrorCode::no_solution); ++c)
    if (code_name(static_cast<ErrorCode>(c)) == code) throw InputError(static_cast<ErrorCode>(c), message);
  throw std::runtime_error(code + ": " + message);  // "internal": a bug in dexrot
}

std::string compact(const json& v) {
  std::string s = v.is_string() ? v.get<std::string>() : v.dump(-1, ' ', false, json::error_handler_t::replace);
  return s.size() > 300 ? s.substr(0, 300) + "..." : s;
}

}  // namespace

std::vector<std::string> drawable_ops() {
  return {"containing_triangles", "decide", "force_closure", "gait", "motion", "reach", "regions", "robust", "track"};
}

std::string draw_svg(const json& input) {
  const bool entry = input.is_object() && input.contains("input") && input["input"].is_object();
  const json& query = entry ? input["input"] : input;
  const json answer = validate_with_oracle(query);  // not an object, no op, unknown op, bad fields: the oracle's error
  const std::string op = query["op"].get<std::string>();
  Picture pic;
  if (op == "motion" || op == "track") pic = draw_motion(query, op == "track");
  else if (op == "reach") pic = draw_reach(query);
  else if (op == "regions") pic = draw_regions(query);
  else if (op == "containing_triangles") pic = draw_containing(query);
  else if (op == "decide") pic = draw_decide(query);
  else if (op == "gait") pic = draw_gait(query, answer);
  else if (op == "force_closure") pic = draw_force_closure(query);
  else if (op == "robust") pic = draw_robust(query, answer);
  else {
    std::string ops;
    for (const auto& n : drawable_ops()) ops += (ops.empty() ? "" : ", ") + n;
    throw InputError(ErrorCode::unsupported, "op \"" + op + "\" has no picture; dexrot draw takes " + ops);
  }
  if (entry) {
    pic.title = input.value("claim", std::string("?")) + " [" + input.value("reading", std::string("?")) + "]";
    if (input.contains("statement") && input["statement"].is_string()) pic.subtitle.push_back(input["statement"].get<std::string>());
    pic.subtitle.push_back("op " + op + "; corpus counterexample" +
                           (input.contains("found_by") && input["found_by"].is_object() &&
                                    input["found_by"].contains("command") && input["found_by"]["command"].is_string()
                                ? "; found by: " + input["found_by"]["command"].get<std::string>()
                                : std::string()));
    if (input.contains("witness") && input["witness"].is_object())
      for (const auto& [key, value] : input["witness"].items()) pic.values.push_back("witness." + key + " = " + compact(value));
  } else {
    pic.title = "dexrot draw: op " + op + (query.contains("id") ? " (id " + compact(query["id"]) + ")" : "");
  }
  return render(pic);
}

std::string draw_svg_text(std::string_view text) {
  if (text.find_first_not_of(" \t\r\n\f\v") == std::string_view::npos)
    throw InputError(ErrorCode::parse, "empty input: expected one JSON object, such as {\"op\": \"track\", ...}");
  io::check_json_depth(text);  // the oracle's guard: copying and printing deeper JSON could overflow the stack
  json input;
  try {
    input = json::parse(text.begin(), text.end());
  } catch (const json::exception& e) {
    std::string_view what = e.what();
    std::size_t close = what.find("] ");
    throw InputError(ErrorCode::parse,
                     "malformed JSON: " + std::string(close == std::string_view::npos ? what : what.substr(close + 2)));
  }
  return draw_svg(input);
}

}  // namespace dexrot::tool
