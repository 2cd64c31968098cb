// ops_containing.hpp - the oracle op `containing_triangles` (SPEC 4, section 2.3).
//
// in:  polygon (at most max_containing_vertices vertices, else too_large);
//      optional backend ("mpq" | "cpp"). Other fields are ignored.
// out: triangles: [{"edges": [a, b, c], "vertices": [[x, y], [x, y], [x, y]],
//                   "area2": "...", "minimal": bool, "least_area": bool}, ...]
//        every triple a < b < c of edges whose lines bound a triangle that
//        contains the polygon, lexicographic; vertices [a∩b, b∩c, c∩a] ccw;
//        area2 twice the area; minimal = no other listed triangle lies inside
//        it (inclusion); least_area = its area is the least listed.
//      count          number of triangles
//      minimal_count  number with minimal = true
//      least_area2    the least area2 (only when count > 0)
//      parallelogram, rectangle  exact shape tests of the polygon
// Definitions: core/include/dexrot/containing.hpp.
#pragma once

#include "dexrot/io/oracle.hpp"

#include <cstddef>

namespace dexrot::io {

/// Polygons with more vertices get too_large (the op is cubic, its inclusion test quadratic in the output).
inline constexpr std::size_t max_containing_vertices = 32;

/// The handler of `containing_triangles` (both backends).
Handler containing_triangles_handler();

}  // namespace dexrot::io
