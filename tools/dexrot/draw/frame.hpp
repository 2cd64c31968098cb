// frame.hpp - framing and clipping: the view box of a panel, the exact world
// -> pixel map, the pixel decimals of the SVG, and exact Liang-Barsky /
// Sutherland-Hodgman clipping to a panel.
#pragma once

#include "scene.hpp"

#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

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
Box view_box(const Panel& p);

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

/// The frame that fits box b, with a margin, centred into the panel (x0, y0, w, h) (pixels).
Frame make_frame(const Box& b, const Q& x0, const Q& y0, const Q& w, const Q& h);

/// A pixel coordinate as the SVG writes it (2 decimals), and a point "x,y".
std::string num(const Q& x);
std::string xy(const V& p);

bool inside(const Rect& r, const V& p);
/// r grown by d on every side.
Rect grow(const Rect& r, const Q& d);
/// Liang-Barsky, exact: the part of p + s d (s in [lo, hi], nullopt = unbounded) inside r.
std::optional<std::pair<V, V>> clip_param(const Rect& r, const V& p, const V& d, std::optional<Q> lo, std::optional<Q> hi);
/// Sutherland-Hodgman, exact: the polygon clipped to r.
std::vector<V> clip_polygon(const Rect& r, std::vector<V> pts);

}  // namespace dexrot::tool::drawing
