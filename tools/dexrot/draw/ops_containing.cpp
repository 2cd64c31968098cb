// ops_containing.cpp - the picture of the op containing_triangles (section 2.3; oracle op in tools/io/ops_containing.cpp).
#include "builders.hpp"

#include "decimal.hpp"
#include "scene.hpp"
#include "text.hpp"

#include "dexrot/containing.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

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

}  // namespace dexrot::tool::drawing
