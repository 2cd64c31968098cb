// text.cpp - exact values as the text a picture prints (see text.hpp).
#include "text.hpp"

#include "dexrot/io/json_io.hpp"

namespace dexrot::tool::drawing {

std::string point_text(const V& p) { return io::point_text(p); }

/// "a + b*sqrt(r)" without "0 + " and with "a - |b|*sqrt(r)" for negative b.
std::string surd_text(const Surd<Q>& v) {
  if (v.is_rational()) return to_text(v.rational_part());
  const Q& b = v.coefficient();
  Q mag = sign_of(b) == Sign::negative ? Q(-b) : b;
  std::string root = (mag == 1 ? "" : to_text(mag) + "*") + "sqrt(" + to_text(v.radicand()) + ")";
  if (sign_of(v.rational_part()) == Sign::zero) return (sign_of(b) == Sign::negative ? "-" : "") + root;
  return to_text(v.rational_part()) + (sign_of(b) == Sign::negative ? " - " : " + ") + root;
}
std::string surd_point_text(const Vec2<Surd<Q>>& p) { return "(" + surd_text(p.x) + ", " + surd_text(p.y) + ")"; }

std::string polygon_text(const ConvexPolygon<Q>& poly) {
  std::string s;
  for (const auto& v : poly.vertices()) s += (s.empty() ? "" : ", ") + point_text(v);
  return "[" + s + "]";
}

std::string yes_no(bool b) { return b ? "yes" : "no"; }

std::string edge_end_text(std::size_t edge, int end, std::size_t n) {
  return "v" + std::to_string(end == 0 ? edge : (edge + 1) % n);
}

std::string triple_text(const EdgeTriple& t) {
  return "(" + std::to_string(t.i) + ", " + std::to_string(t.j) + ", " + std::to_string(t.k) + ")";
}

std::string angle_text(const AngleValue<Q>& a) {
  return "z = " + point_text(a.z) + ", turns = " + std::to_string(a.turns);
}

}  // namespace dexrot::tool::drawing
