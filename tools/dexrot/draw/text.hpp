// text.hpp - exact values as the text a picture prints (captions, legend
// values): points, surds, polygons, edge triples, angles. Exact, never rounded.
#pragma once

#include "decimal.hpp"

#include "dexrot/angle.hpp"
#include "dexrot/decide.hpp"
#include "dexrot/polygon.hpp"

#include <cstddef>
#include <string>

namespace dexrot::tool::drawing {

/// "(x, y)", exact (io::point_text).
std::string point_text(const V& p);
/// "a + b*sqrt(r)" without "0 + " and with "a - |b|*sqrt(r)" for negative b.
std::string surd_text(const Surd<Q>& v);
std::string surd_point_text(const Vec2<Surd<Q>>& p);
/// "[(x0, y0), (x1, y1), ...]".
std::string polygon_text(const ConvexPolygon<Q>& poly);
std::string yes_no(bool b);
/// "v<n>": the vertex at end `end` (0: start, 1: finish) of edge `edge` of an n-gon.
std::string edge_end_text(std::size_t edge, int end, std::size_t n);
/// "(i, j, k)".
std::string triple_text(const EdgeTriple& t);
/// "z = (x, y), turns = m".
std::string angle_text(const AngleValue<Q>& a);

}  // namespace dexrot::tool::drawing
