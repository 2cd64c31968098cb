// frame.cpp - fitting panels into pixels and exact clipping (see frame.hpp).
#include "frame.hpp"

#include "decimal.hpp"

namespace dexrot::tool::drawing {

/// The view of a panel: its fitted points, and its soft points that lie within
/// twice the fitted extent of them (a far-away G or X would shrink the polygon).
Box view_box(const Panel& p) {
  Box core;
  for (const auto& x : p.fit) core.add(x);
  if (core.empty) core.add(V());
  Q w = core.xmax - core.xmin, h = core.ymax - core.ymin;
  Q ext = w < h ? h : w;
  if (sign_of(ext) == Sign::zero) ext = Q(1);
  Box near{core.xmin - 2 * ext, core.xmax + 2 * ext, core.ymin - 2 * ext, core.ymax + 2 * ext, false};
  Box out = core;
  for (const auto& x : p.soft)
    if (near.contains(x)) out.add(x);
  return out;
}

Frame make_frame(const Box& b, const Q& x0, const Q& y0, const Q& w, const Q& h) {
  const Q margin(48);
  Q bw = b.xmax - b.xmin, bh = b.ymax - b.ymin;
  if (sign_of(bw) == Sign::zero) bw = sign_of(bh) == Sign::zero ? Q(1) : bh;
  if (sign_of(bh) == Sign::zero) bh = bw;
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
    if (sign_of(dc) == Sign::zero) return !(pc < a) && !(b < pc);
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

}  // namespace dexrot::tool::drawing
