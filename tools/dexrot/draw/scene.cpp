// scene.cpp - the primitives a builder adds to a panel (see scene.hpp).
#include "scene.hpp"

#include "decimal.hpp"

#include <utility>

namespace dexrot::tool::drawing {

void fit(Panel& p, const V& x) { p.fit.push_back(x); }

namespace {

/// Adds a primitive of `kind` and class `cls` through `pts` (scene.hpp's
/// Prim); the caller sets the kind's other fields on the returned one.
Prim& add_prim(Panel& p, Kind kind, const std::string& cls, std::vector<V> pts) {
  Prim q;
  q.kind = kind;
  q.cls = cls;
  q.pts = std::move(pts);
  p.prims.push_back(std::move(q));
  return p.prims.back();
}

/// The points the view must show (fit_it) or shows when near (soft).
std::vector<V>& view_points(Panel& p, bool fit_it) { return fit_it ? p.fit : p.soft; }

}  // namespace

void add_polygon(Panel& p, const std::vector<V>& pts, const std::string& cls, bool fit_it) {
  add_prim(p, Kind::polygon, cls, pts);
  for (const auto& x : pts) view_points(p, fit_it).push_back(x);
}

void add_segment(Panel& p, const V& a, const V& b, const std::string& cls, bool fit_it) {
  add_prim(p, Kind::segment, cls, {a, b});
  view_points(p, fit_it).push_back(a);
  view_points(p, fit_it).push_back(b);
}

void add_line(Panel& p, const V& point, const V& dir, const std::string& cls) {
  if (sign_of(dir.x) == Sign::zero && sign_of(dir.y) == Sign::zero) return;
  add_prim(p, Kind::line, cls, {point, dir});
}

void add_circle(Panel& p, const V& centre, const Q& r2, const std::string& cls) {
  if (sign_of(r2) != Sign::positive) return;
  add_prim(p, Kind::circle, cls, {centre}).r2 = r2;
  Q r = approx_sqrt(r2) + Q(1, 1000000);  // an upper bound, for the view only
  for (const V& d : {V(r, Q(0)), V(-r, Q(0)), V(Q(0), r), V(Q(0), -r)}) p.soft.push_back(centre + d);
}

void add_dot(Panel& p, const V& x, const std::string& label, const std::string& cls, bool fit_it) {
  add_prim(p, Kind::dot, cls, {x}).text = label;
  view_points(p, fit_it).push_back(x);
}

void add_hollow(Panel& p, const V& x, const std::string& label, const std::string& cls) {
  add_dot(p, x, label, cls);
  p.prims.back().kind = Kind::hollow;
}

void add_label(Panel& p, const V& x, const std::string& text, const std::string& cls, const Q& dx, const Q& dy,
               const std::string& anchor) {
  Prim& q = add_prim(p, Kind::label, cls, {x});
  q.text = text;
  q.dx = dx;
  q.dy = dy;
  q.anchor = anchor;
}

/// An arrow of `length` pixels from x along the world direction dir.
void add_arrow(Panel& p, const V& x, const V& dir, const std::string& cls, const Q& length) {
  if (sign_of(dir.x) == Sign::zero && sign_of(dir.y) == Sign::zero) return;
  add_prim(p, Kind::arrow, cls, {x, dir}).length = length;
}

/// A round arrow about x showing a sense of rotation.
void add_sense_arc(Panel& p, const V& x, bool ccw, const std::string& label) {
  Prim& q = add_prim(p, Kind::arc, "sense", {x});
  q.ccw = ccw;
  q.text = label;
}

V vertex_average(const std::vector<V>& pts) {
  V c;
  for (const auto& x : pts) c = c + x;
  return c / Q(static_cast<long>(pts.size()));
}

/// The polygon outline at the reference pose with vertex indices v0.. and edge labels e0...
void add_reference_polygon(Panel& p, const ConvexPolygon<Q>& poly, const std::string& cls,
                           bool labels) {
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

void add_reference(Picture& pic, Panel& p, const ConvexPolygon<Q>& poly) {
  add_reference_polygon(p, poly);
  pic.legend.push_back({"area:ref", legend_ref});
}

std::vector<V> moved(const ConvexPolygon<Q>& poly, const Pose<Q>& pose) {
  std::vector<V> out;
  for (const auto& v : poly.vertices()) out.push_back(pose.to_plane(v));
  return out;
}

}  // namespace dexrot::tool::drawing
