// symbolic.hpp - conveniences for writing identities over Frac with the core's types.
#pragma once

#include "dexrot/dual.hpp"
#include "dexrot/proofs/frac.hpp"
#include "dexrot/vec2.hpp"

#include <string>
#include <vector>

namespace dexrot::proofs {

inline Frac var(std::string_view name) { return Frac::variable(name); }
inline Vec2<Frac> vec(std::string_view x, std::string_view y) { return {var(x), var(y)}; }

inline bool is_zero(const Vec2<Frac>& v) { return v.x.is_zero() && v.y.is_zero(); }

inline Vec2<Frac> derivative(const Vec2<Frac>& v, std::string_view name) {
  return {v.x.derivative(name), v.y.derivative(name)};
}

/// Real part / derivative part of a dual vector.
inline Vec2<Frac> value_part(const Vec2<Dual<Frac>>& v) { return {v.x.a, v.y.a}; }
inline Vec2<Frac> derivative_part(const Vec2<Dual<Frac>>& v) { return {v.x.b, v.y.b}; }
/// A constant (derivative 0) lifted to dual numbers.
inline Vec2<Dual<Frac>> lift(const Vec2<Frac>& v) { return {Dual<Frac>(v.x), Dual<Frac>(v.y)}; }

/// Evaluates both coordinates.
inline Vec2<Rational> eval(const Vec2<Frac>& v, const Assignment& at) { return {v.x.eval(at), v.y.eval(at)}; }

/// Assignment from (name, value) pairs.
inline Assignment assign(std::initializer_list<std::pair<std::string_view, Rational>> values) {
  Assignment a;
  for (const auto& [name, value] : values) a[variable_index(name)] = value;
  return a;
}

/// Text of p as constant * monomial * candidate powers * rest, where each candidate
/// (given non-constant) is divided out as often as it divides. For printing only:
/// it shows a reader the shape of a nonzero residual.
inline std::string factored(Poly p, const std::vector<Poly>& candidates) {
  if (p.is_zero()) return "0";
  std::vector<std::string> parts;
  Exponents m = p.monomial_content();
  p = p.divide_monomial(m);
  for (const Poly& f : candidates) {
    unsigned e = 0;
    while (!p.is_constant()) {
      auto q = p.divide_exact(f);
      if (!q) break;
      p = std::move(*q);
      ++e;
    }
    if (e) parts.push_back("(" + f.str() + ")" + (e > 1 ? "^" + std::to_string(e) : ""));
  }
  Rational c = p.leading_coefficient();
  p = p.scaled(Rational(1 / c));
  std::string mono = Poly::monomial(m, Rational(1)).str();
  if (mono != "1") parts.insert(parts.begin(), mono);
  if (!p.is_constant()) parts.push_back("(" + p.str() + ")");
  std::string s = c == 1 && !parts.empty() ? "" : c == -1 && !parts.empty() ? "-" : to_text(c);
  for (std::size_t k = 0; k < parts.size(); ++k) s += (k == 0 && (s.empty() || s == "-") ? "" : " * ") + parts[k];
  return s;
}

}  // namespace dexrot::proofs
