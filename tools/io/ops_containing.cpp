// ops_containing.cpp - the oracle op `containing_triangles` (see ops_containing.hpp).
#include "dexrot/io/ops_containing.hpp"

#include "dexrot/containing.hpp"
#include "dexrot/io/json_io.hpp"

#include <string>

namespace dexrot::io {

using nlohmann::json;

namespace {

template <class FT>
json containing_triangles_op(const json& query) {
  const json& field = require_field(query, "polygon");
  if (field.is_array() && field.size() > max_containing_vertices)
    throw in_field("polygon", InputError(ErrorCode::too_large, "containing_triangles takes at most " +
                                                                   std::to_string(max_containing_vertices) +
                                                                   " vertices; got " + std::to_string(field.size())));
  ConvexPolygon<FT> poly = polygon_field<FT>(query);
  std::vector<EdgeTriangle<FT>> tris = containing_triangles(poly);
  json list = json::array();
  std::size_t minimal = 0;
  for (const auto& t : tris) {
    minimal += t.minimal;
    list.push_back({{"edges", json::array({t.edges[0], t.edges[1], t.edges[2]})},
                    {"vertices", json::array({to_json(t.vertices[0]), to_json(t.vertices[1]), to_json(t.vertices[2])})},
                    {"area2", to_json(t.area2)},
                    {"minimal", t.minimal},
                    {"least_area", t.least_area}});
  }
  json out = {{"triangles", list},
              {"count", tris.size()},
              {"minimal_count", minimal},
              {"parallelogram", is_parallelogram(poly)},
              {"rectangle", is_rectangle(poly)}};
  for (const auto& t : tris)
    if (t.least_area) {
      out["least_area2"] = to_json(t.area2);
      break;
    }
  return out;
}

}  // namespace

Handler containing_triangles_handler() {
  return [](const json& query) {
    return backend_of(query) == Backend::cpp ? containing_triangles_op<CppRational>(query)
                                             : containing_triangles_op<Rational>(query);
  };
}

}  // namespace dexrot::io
