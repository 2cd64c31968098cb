// poly.hpp - sparse multivariate polynomials over dexrot::Rational.
//
// A small exact symbolic ring for machine-checked identities (proofs/README.md).
// Variables are named and interned in one process-wide table; a monomial is a
// fixed array of exponents indexed by variable number. Terms are kept in a
// std::map ordered lexicographically on the exponent arrays, which is the
// lexicographic monomial order x_0 > x_1 > ... (see `Exponents` below), so the
// last term is the leading term and exact division works by leading terms.
// No zero coefficient is ever stored: the zero polynomial has no terms, and two
// polynomials are equal iff their term maps are equal (a normal form).
#pragma once

#include "dexrot/field.hpp"

#include <array>
#include <cstdint>
#include <map>
#include <optional>
#include <ostream>
#include <sstream>
#include <stdexcept>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dexrot::proofs {

/// Most variables one process may name (the proofs use at most 15).
inline constexpr std::size_t max_vars = 32;

/// Exponent of each variable. std::array's operator< is lexicographic on
/// unsigned bytes: for exponent vectors this is the lex monomial order with
/// variable 0 largest (a well-order compatible with multiplication).
using Exponents = std::array<std::uint8_t, max_vars>;

/// The process-wide variable names; index = position.
inline std::vector<std::string>& variable_names() {
  static std::vector<std::string> names;
  return names;
}

/// Index of the variable called `name`, interning it on first use.
inline std::size_t variable_index(std::string_view name) {
  auto& names = variable_names();
  for (std::size_t k = 0; k < names.size(); ++k)
    if (names[k] == name) return k;
  if (names.size() == max_vars) throw std::length_error("dexrot::proofs: more than max_vars variables");
  names.emplace_back(name);
  return names.size() - 1;
}

/// Values of some variables, by index, for evaluation.
using Assignment = std::map<std::size_t, Rational>;

class Poly {
 public:
  using Terms = std::map<Exponents, Rational>;

  Poly() = default;
  Poly(int c) { add_term(Exponents{}, Rational(c)); }            // NOLINT: constants in generic code
  Poly(const Rational& c) { add_term(Exponents{}, c); }          // NOLINT

  /// The polynomial consisting of the single variable `name`.
  static Poly variable(std::string_view name) { return variable(variable_index(name)); }
  static Poly variable(std::size_t index) {
    Exponents e{};
    e[index] = 1;
    return monomial(e, Rational(1));
  }
  static Poly monomial(const Exponents& e, const Rational& c) {
    Poly p;
    p.add_term(e, c);
    return p;
  }

  const Terms& terms() const { return terms_; }
  std::size_t size() const { return terms_.size(); }
  bool is_zero() const { return terms_.empty(); }
  bool is_constant() const { return terms_.empty() || (terms_.size() == 1 && terms_.begin()->first == Exponents{}); }
  /// The constant term (0 if none).
  Rational constant_term() const {
    auto it = terms_.find(Exponents{});
    return it == terms_.end() ? Rational(0) : it->second;
  }

  /// Leading term in the lex order. Precondition: nonzero.
  const Exponents& leading_monomial() const { return terms_.rbegin()->first; }
  const Rational& leading_coefficient() const { return terms_.rbegin()->second; }

  unsigned degree_in(std::size_t var) const {
    unsigned d = 0;
    for (const auto& [e, c] : terms_) d = e[var] > d ? e[var] : d;
    return d;
  }
  unsigned total_degree() const {
    unsigned d = 0;
    for (const auto& [e, c] : terms_) {
      unsigned s = 0;
      for (auto x : e) s += x;
      d = s > d ? s : d;
    }
    return d;
  }

  /// Adds c * x^e in place (c may be zero; a cancelled term is removed).
  void add_term(const Exponents& e, const Rational& c) {
    if (c == 0) return;
    auto [it, inserted] = terms_.try_emplace(e, c);
    if (!inserted) {
      it->second += c;
      if (it->second == 0) terms_.erase(it);
    }
  }

  Poly& operator+=(const Poly& b) {
    for (const auto& [e, c] : b.terms_) add_term(e, c);
    return *this;
  }
  Poly& operator-=(const Poly& b) {
    for (const auto& [e, c] : b.terms_) add_term(e, Rational(-c));
    return *this;
  }
  friend Poly operator+(Poly a, const Poly& b) { return a += b; }
  friend Poly operator-(Poly a, const Poly& b) { return a -= b; }
  friend Poly operator-(Poly a) {
    for (auto& [e, c] : a.terms_) c = -c;
    return a;
  }
  friend Poly operator*(const Poly& a, const Poly& b) {
    Poly r;
    if (a.is_zero() || b.is_zero()) return r;
    Rational prod;
    for (const auto& [ea, ca] : a.terms_)
      for (const auto& [eb, cb] : b.terms_) {
        prod = ca * cb;
        r.add_term(mul(ea, eb), prod);
      }
    return r;
  }
  Poly& operator*=(const Poly& b) { return *this = *this * b; }
  /// Multiplies by a nonzero constant.
  Poly scaled(const Rational& k) const {
    if (k == 0) return {};
    Poly r = *this;
    for (auto& [e, c] : r.terms_) c *= k;
    return r;
  }

  friend bool operator==(const Poly& a, const Poly& b) { return a.terms_ == b.terms_; }
  friend bool operator!=(const Poly& a, const Poly& b) { return !(a == b); }

  /// d/dx_var.
  Poly derivative(std::size_t var) const {
    Poly r;
    for (const auto& [e, c] : terms_)
      if (e[var] > 0) {
        Exponents f = e;
        f[var] -= 1;
        r.add_term(f, Rational(c * e[var]));
      }
    return r;
  }

  /// Value at `at`; every variable that occurs must be assigned.
  Rational eval(const Assignment& at) const {
    Rational sum(0);
    for (const auto& [e, c] : terms_) {
      Rational term = c;
      for (std::size_t v = 0; v < max_vars; ++v)
        if (e[v] > 0) {
          auto it = at.find(v);
          if (it == at.end()) throw std::invalid_argument("eval: unassigned variable " + variable_names()[v]);
          for (unsigned k = 0; k < e[v]; ++k) term *= it->second;
        }
      sum += term;
    }
    return sum;
  }

  /// Greatest monomial dividing every term (all-zero exponents for zero).
  Exponents monomial_content() const {
    if (terms_.empty()) return Exponents{};
    Exponents g = terms_.begin()->first;
    for (const auto& [e, c] : terms_)
      for (std::size_t v = 0; v < max_vars; ++v) g[v] = e[v] < g[v] ? e[v] : g[v];
    return g;
  }
  /// This divided by the monomial x^m, which must divide every term.
  Poly divide_monomial(const Exponents& m) const {
    Poly r;
    for (const auto& [e, c] : terms_) {
      Exponents f = e;
      for (std::size_t v = 0; v < max_vars; ++v) f[v] -= m[v];
      r.terms_.emplace_hint(r.terms_.end(), f, c);  // order is preserved by the shift
    }
    return r;
  }

  /// The quotient q with this == q * f, if f divides this in Q[x]; otherwise none.
  /// Division by leading terms: if f | p then LT(f) | LT(p) and f | p - (LT(p)/LT(f)) f,
  /// so the loop either empties the remainder or meets a leading term LT(f) does not
  /// divide, which proves f does not divide p. Terminates because the leading
  /// monomial of the remainder strictly decreases in a well-order.
  std::optional<Poly> divide_exact(const Poly& f) const {
    if (f.is_zero()) throw std::domain_error("divide_exact by the zero polynomial");
    if (is_zero()) return Poly{};
    // Cheap necessary conditions first: degrees, and the lowest terms (which
    // multiply like the leading ones).
    for (std::size_t v = 0; v < variable_names().size(); ++v)
      if (f.degree_in(v) > degree_in(v)) return std::nullopt;
    if (!divides(f.terms_.begin()->first, terms_.begin()->first)) return std::nullopt;
    Poly r = *this, q;
    const Exponents& lf = f.leading_monomial();
    const Rational& cf = f.leading_coefficient();
    Rational k, prod;
    while (!r.is_zero()) {
      const Exponents lr = r.leading_monomial();
      if (!divides(lf, lr)) return std::nullopt;
      Exponents m = lr;
      for (std::size_t v = 0; v < max_vars; ++v) m[v] -= lf[v];
      k = r.leading_coefficient() / cf;
      q.add_term(m, k);
      for (const auto& [e, c] : f.terms_) {
        prod = -(k * c);
        r.add_term(mul(m, e), prod);
      }
    }
    return q;
  }

  std::string str() const {
    if (terms_.empty()) return "0";
    std::ostringstream os;
    bool first = true;
    for (auto it = terms_.rbegin(); it != terms_.rend(); ++it) {
      const auto& [e, c] = *it;
      bool neg = c < 0;
      Rational a = neg ? Rational(-c) : c;
      os << (first ? (neg ? "-" : "") : (neg ? " - " : " + "));
      first = false;
      bool unit = e == Exponents{};
      if (a != 1 || unit) {
        os << to_text(a);
        if (!unit) os << '*';
      }
      bool first_factor = true;
      for (std::size_t v = 0; v < max_vars; ++v)
        if (e[v] > 0) {
          if (!first_factor) os << '*';
          first_factor = false;
          os << variable_names()[v];
          if (e[v] > 1) os << '^' << unsigned(e[v]);
        }
    }
    return os.str();
  }
  friend std::ostream& operator<<(std::ostream& os, const Poly& p) { return os << p.str(); }

  static bool divides(const Exponents& a, const Exponents& b) {
    for (std::size_t v = 0; v < max_vars; ++v)
      if (a[v] > b[v]) return false;
    return true;
  }
  static Exponents mul(const Exponents& a, const Exponents& b) {
    Exponents r;
    for (std::size_t v = 0; v < max_vars; ++v) {
      unsigned s = unsigned(a[v]) + b[v];
      if (s > 255) throw std::overflow_error("dexrot::proofs: exponent above 255");
      r[v] = static_cast<std::uint8_t>(s);
    }
    return r;
  }

 private:
  Terms terms_;
};

}  // namespace dexrot::proofs
