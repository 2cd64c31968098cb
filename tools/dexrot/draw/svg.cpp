// svg.cpp - the SVG writer: a Picture to one SVG document (see svg.hpp).
#include "svg.hpp"

#include "decimal.hpp"
#include "frame.hpp"

#include <algorithm>
#include <optional>
#include <sstream>
#include <string_view>
#include <utility>

namespace dexrot::tool::drawing {

namespace {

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
  .world-start { fill: none; stroke: #555; stroke-width: 1.5; stroke-dasharray: 6 4; }
  .world-step { fill: none; stroke: #9aa7b8; stroke-width: 1; }
  .world-end { fill: #eef1f5; stroke: #222; stroke-width: 2; opacity: 0.85; }
  .pt-world { fill: #d62728; opacity: 0.35; }
  .anim-body { fill: #ffd27f; stroke: #7a4b00; stroke-width: 2; opacity: 0.75; }
  .pt-anim { fill: #1f4fb4; }
  .anim-caption { font: 12px sans-serif; fill: #1f4fb4; }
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

/// A panel's animation as SMIL: the body's outline (its points animated), each
/// finger a dot whose position and visibility follow the frames, and the
/// step's caption. Frames are equally spaced; the loop repeats.
void render_animation(std::ostringstream& o, const Animation& a, const Frame& f, const Rect& r) {
  const std::size_t n = a.frames.size();
  if (n == 0) return;
  const Q total = a.seconds_per_frame * Q(static_cast<long>(n));
  const std::string dur = num(total) + "s";
  auto key_times = [&]() {  // discrete animations: value i holds from i/n
    std::string k;
    for (std::size_t i = 0; i < n; ++i) k += (i ? ";" : "") + num(Q(static_cast<long>(i), static_cast<long>(n)));
    return k;
  };
  auto points = [&](const AnimationFrame& fr) {
    std::string p;
    for (std::size_t i = 0; i < fr.body.size(); ++i) p += (i ? " " : "") + xy(f.px(fr.body[i]));
    return p;
  };
  std::string values;
  for (std::size_t i = 0; i < n; ++i) values += (i ? ";" : "") + points(a.frames[i]);
  o << "    <polygon class=\"anim-body\" points=\"" << points(a.frames[0]) << "\">"
    << "<animate attributeName=\"points\" dur=\"" << dur << "\" repeatCount=\"indefinite\" values=\"" << values
    << "\"/></polygon>\n";
  for (std::size_t finger = 0; finger < 4; ++finger) {
    // A finger not touching keeps the position it will touch next (it moves while hidden).
    std::vector<std::optional<V>> at(n);
    std::optional<V> next;
    for (std::size_t i = n; i-- > 0;) {
      if (a.frames[i].fingers[finger]) next = f.px(*a.frames[i].fingers[finger]);
      at[i] = next;
    }
    std::optional<V> last;
    bool any = false;
    for (std::size_t i = 0; i < n; ++i) {
      if (a.frames[i].fingers[finger]) last = f.px(*a.frames[i].fingers[finger]), any = true;
      else if (!at[i]) at[i] = last;
    }
    if (!any) continue;
    std::string cx, cy, lx, ly, vis;
    for (std::size_t i = 0; i < n; ++i) {
      const V& p = *at[i];
      const std::string sep = i ? ";" : "";
      cx += sep + num(p.x);
      cy += sep + num(p.y);
      lx += sep + num(p.x + Q(9));
      ly += sep + num(p.y - Q(9));
      vis += sep + (a.frames[i].fingers[finger] ? "1" : "0");
    }
    const std::string anim_attr = "dur=\"" + dur + "\" repeatCount=\"indefinite\"";
    const std::string shown = "<animate attributeName=\"opacity\" " + anim_attr + " calcMode=\"discrete\" keyTimes=\"" +
                              key_times() + "\" values=\"" + vis + "\"/>";
    o << "    <g class=\"anim-finger\">" << shown << "<circle class=\"pt-anim\" r=\"5\" cx=\"" << num(at[0]->x)
      << "\" cy=\"" << num(at[0]->y) << "\"><animate attributeName=\"cx\" " << anim_attr << " values=\"" << cx
      << "\"/><animate attributeName=\"cy\" " << anim_attr << " values=\"" << cy << "\"/></circle>"
      << "<text class=\"ptlabel\" x=\"" << num(at[0]->x + Q(9)) << "\" y=\"" << num(at[0]->y - Q(9))
      << "\">f" << finger << "<animate attributeName=\"x\" " << anim_attr << " values=\"" << lx
      << "\"/><animate attributeName=\"y\" " << anim_attr << " values=\"" << ly << "\"/></text></g>\n";
  }
  // The caption of the frame's step, bottom left of the panel.
  std::vector<std::pair<std::string, std::string>> captions;  // caption, visibility values
  for (std::size_t i = 0; i < n; ++i) {
    const std::string& c = a.frames[i].caption;
    auto it = std::find_if(captions.begin(), captions.end(), [&](const auto& x) { return x.first == c; });
    if (it == captions.end()) {
      captions.push_back({c, std::string()});
      it = captions.end() - 1;
    }
  }
  for (auto& [c, vis] : captions)
    for (std::size_t i = 0; i < n; ++i) vis += std::string(i ? ";" : "") + (a.frames[i].caption == c ? "1" : "0");
  for (const auto& [c, vis] : captions)
    o << "    <text class=\"anim-caption\" x=\"" << num(r.x0 + Q(8)) << "\" y=\"" << num(r.y1 - Q(10))
      << "\" opacity=\"0\">" << xml_escape(c) << "<animate attributeName=\"opacity\" dur=\"" << dur
      << "\" repeatCount=\"indefinite\" calcMode=\"discrete\" keyTimes=\"" << key_times() << "\" values=\"" << vis
      << "\"/></text>\n";
}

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
        if (q.kind == Kind::segment && sign_of(d.x) == Sign::zero && sign_of(d.y) == Sign::zero) {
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
  if (p.animation) render_animation(o, *p.animation, f, r);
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

}  // namespace

std::string render(Picture& pic) {
  const Q gap(16), caption_line(16), legend_w(pic.legend_w), line_h(16), char_w(Q(73, 10));
  // Panel sizes: one panel follows its box's aspect; a grid uses squares.
  std::vector<Box> boxes;
  for (const auto& p : pic.panels) boxes.push_back(view_box(p));
  if (pic.shared_box) {
    Box all;
    for (const auto& p : pic.panels) {
      if (p.own_box) continue;
      Box b = view_box(p);
      all.add({b.xmin, b.ymin});
      all.add({b.xmax, b.ymax});
    }
    for (std::size_t a = 0; a < boxes.size(); ++a)
      if (!pic.panels[a].own_box && !all.empty) boxes[a] = all;
  }
  Q pw = pic.panel_w, ph = pw;
  if (pic.panels.size() == 1) {
    const Box& b = boxes[0];
    Q bw = b.xmax - b.xmin, bh = b.ymax - b.ymin;
    if (sign_of(bw) == Sign::positive) ph = pw * bh / bw;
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

}  // namespace dexrot::tool::drawing
