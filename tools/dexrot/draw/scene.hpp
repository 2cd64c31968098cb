// scene.hpp - the scene model of a drawing: a Picture is panels of primitives
// in exact world coordinates (body or plane frame), a legend and the exact
// values printed beside it. Builders (builders.hpp) fill it; the SVG writer
// (svg.hpp) fits, clips and writes it.
#pragma once

#include "decimal.hpp"

#include "dexrot/polygon.hpp"
#include "dexrot/pose.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

namespace dexrot::tool::drawing {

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

/// One frame of an animated panel (world coordinates): the body's vertices and
/// the fingers f0..f3 (nullopt: not touching, e.g. the free finger).
struct AnimationFrame {
  std::vector<V> body;
  std::array<std::optional<V>, 4> fingers;
  std::string caption;
};

/// A panel's animation (SVG SMIL, played in a loop): equally spaced frames.
struct Animation {
  std::vector<AnimationFrame> frames;
  Q seconds_per_frame{1, 5};
};

struct Panel {
  std::vector<Prim> prims;
  std::optional<Animation> animation;  // drawn over the prims
  bool own_box = false;                // keeps its own view when the picture shares one box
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

/// The legend line of add_reference_polygon's outline.
inline const std::string legend_ref = "polygon at the reference pose (body frame), vertices v0.., edges e0..";

/// A point the view must show.
void fit(Panel& p, const V& x);
void add_polygon(Panel& p, const std::vector<V>& pts, const std::string& cls, bool fit_it = true);
void add_segment(Panel& p, const V& a, const V& b, const std::string& cls, bool fit_it = true);
/// The infinite line point + s dir (clipped to the panel when drawn).
void add_line(Panel& p, const V& point, const V& dir, const std::string& cls);
/// The circle of squared radius r2 (world units).
void add_circle(Panel& p, const V& centre, const Q& r2, const std::string& cls);
void add_dot(Panel& p, const V& x, const std::string& label, const std::string& cls, bool fit_it = true);
void add_hollow(Panel& p, const V& x, const std::string& label, const std::string& cls);
/// Text at x, offset by (dx, dy) pixels (SVG orientation).
void add_label(Panel& p, const V& x, const std::string& text, const std::string& cls, const Q& dx, const Q& dy,
               const std::string& anchor = "start");
/// An arrow of `length` pixels from x along the world direction dir.
void add_arrow(Panel& p, const V& x, const V& dir, const std::string& cls, const Q& length = Q(34));
/// A round arrow about x showing a sense of rotation.
void add_sense_arc(Panel& p, const V& x, bool ccw, const std::string& label);
V vertex_average(const std::vector<V>& pts);
/// The polygon outline at the reference pose with vertex indices v0.. and edge labels e0...
void add_reference_polygon(Panel& p, const ConvexPolygon<Q>& poly, const std::string& cls = "ref",
                           bool labels = true);
/// add_reference_polygon with its legend line (legend_ref).
void add_reference(Picture& pic, Panel& p, const ConvexPolygon<Q>& poly);
/// The polygon's vertices moved by a pose (plane frame).
std::vector<V> moved(const ConvexPolygon<Q>& poly, const Pose<Q>& pose);

}  // namespace dexrot::tool::drawing
