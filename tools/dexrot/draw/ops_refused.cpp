// ops_refused.cpp - the picture of a corpus entry whose failure is that the
// oracle must refuse its input (witness.oracle.error_code, e.g. not_on_edge):
// the polygon, the contacts the query gives (each marked on the edges it lies
// on, or on none), the grip centre G and the tracking foot M on e_k when the
// grip stands, the lines of a gait's edges (its containing triangle), and the
// oracle's refusal as the caption (issue 20 item 3).
#include "builders.hpp"

#include "scene.hpp"
#include "text.hpp"

#include "dexrot/io/errors.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/tracking.hpp"

#include <optional>
#include <string>
#include <vector>

namespace dexrot::tool::drawing {

namespace {

/// "on e1", "on e1 and e2" or "on no edge of the polygon".
std::string edges_text(const ConvexPolygon<Q>& poly, const V& x) {
  std::string on;
  for (std::size_t e = 0; e < poly.size(); ++e)
    if (poly.on_edge(e, x)) on += (on.empty() ? "e" : " and e") + std::to_string(e);
  return on.empty() ? "on no edge of the polygon" : "on " + on;
}

/// The closed edge index field `name` when the query has a valid one.
std::optional<std::size_t> edge_of(const json& q, const char* name, std::size_t n) {
  if (!q.contains(name)) return std::nullopt;
  try {
    const long long e = io::index_field(q, name);
    if (e >= 0 && static_cast<std::size_t>(e) < n) return static_cast<std::size_t>(e);
  } catch (const std::exception&) {
  }
  return std::nullopt;
}

}  // namespace

Picture draw_refused(const json& q, const std::string& code, const std::string& message) {
  Picture pic;
  Panel panel;
  // A polygon the oracle refuses is no picture: the refusal is draw's error.
  const ConvexPolygon<Q> poly = [&] {
    try {
      return io::polygon_field<Q>(q);
    } catch (const std::exception&) {
      throw io::InputError(io::code_named(code).value_or(io::ErrorCode::parse), message);
    }
  }();
  add_reference(pic, panel, poly);
  const std::size_t n = poly.size();
  pic.values.push_back("oracle: " + code + ": " + message);
  panel.caption.push_back("the oracle refuses this input (" + code + "): " + message);
  bool off = false;
  for (const char* name : {"P", "Q", "R"}) {
    if (!q.contains(name)) continue;
    V x;
    try {
      x = io::point_field<Q>(q, name);
    } catch (const std::exception&) {
      continue;
    }
    const std::string where = edges_text(poly, x);
    const bool on_none = where == "on no edge of the polygon";
    off = off || on_none;
    add_dot(panel, x, name, on_none ? "pt-X" : "pt-contact");
    pic.values.push_back(std::string(name) + " = " + point_text(x) + ", " + where);
  }
  pic.legend.push_back({"dot:pt-contact", "a contact of the query on an edge"});
  if (off) pic.legend.push_back({"dot:pt-X", "a contact of the query on no edge (the refusal)"});
  // The grip's G, and the tracking foot M of G on e_k, when P and Q stand.
  try {
    Grip<Q> grip = io::grip_from_query<Q>(q);
    const Pose<Q> start = Pose<Q>::identity();
    const V G = grip.grip_centre(start);
    add_dot(panel, G, "G", "pt-G");
    pic.legend.push_back({"dot:pt-G", "G, the grip centre (where the normals at P and Q meet)"});
    pic.values.push_back("G = " + point_text(G));
    if (std::optional<std::size_t> k = edge_of(q, "k", n); k && *k != grip.i() && *k != grip.j()) {
      const V M = tracking_foot(grip, *k, start);
      add_segment(panel, G, M, "perp");
      add_dot(panel, M, "M", "pt-M");
      pic.legend.push_back({"dot:pt-M", "M, the foot of G on the line of e_k (k = " + std::to_string(*k) + ")"});
      pic.values.push_back("M = " + point_text(M) + ", " + edges_text(poly, M));
    }
  } catch (const std::exception&) {  // the grip itself is refused: the contacts above show why
  }
  // A gait's edges: their lines bound its containing triangle.
  if (q.contains("edges") && q["edges"].is_array() && q["edges"].size() <= n) {
    bool any = false;
    for (const auto& e : q["edges"]) {
      if (!e.is_number_unsigned() || e.get<std::size_t>() >= n) continue;
      const std::size_t i = e.get<std::size_t>();
      add_line(panel, poly.vertex(i), poly.vertex((i + 1) % n) - poly.vertex(i), "trackline");
      any = true;
    }
    if (any) pic.legend.push_back({"line:trackline", "the lines of the gait's edges"});
  }
  pic.panels.push_back(std::move(panel));
  return pic;
}

}  // namespace dexrot::tool::drawing
