// frac.hpp - rational functions: a polynomial over a product of polynomial powers.
//
// Frac = num / (f_1^e_1 * ... * f_m^e_m). Keeping the denominator as a list of
// factors (no gcd computation) lets sums find a common denominator factor by
// factor, and lets every operation cancel exactly by trial division of the
// numerator by each factor (Poly::divide_exact). The factors are normalised
// (leading coefficient 1, no monomial content except single-variable factors x),
// so equal factors are recognised as equal. They need not be irreducible or
// coprime: cancellation is then possibly incomplete, which costs size, never
// correctness, because
//   a == b  iff  numerator(a - b) is the zero polynomial,
// and a - b is computed over a common multiple of the denominators. A Frac is
// zero iff its numerator is the zero polynomial (a nonzero denominator is an
// invariant: division by a zero Frac throws).
//
// Frac models a field on the operations the core's coordinate layer uses:
// construction from int and Rational (FT(0), FT(1), FT(2) * t), + - * /,
// unary minus, ==. It is not ordered; the core's predicates need an order and
// do not accept it.
#pragma once

#include "dexrot/proofs/poly.hpp"

#include <stdexcept>

namespace dexrot::proofs {

struct Factor {
  Poly base;  ///< non-constant, normalised
  unsigned exp = 0;
};

class Frac {
 public:
  Frac() = default;
  Frac(int c) : num_(c) {}                  // NOLINT: FT(0), FT(1), FT(2) in generic code
  Frac(const Rational& c) : num_(c) {}      // NOLINT
  Frac(Poly p) : num_(std::move(p)) {}      // NOLINT

  static Frac variable(std::string_view name) { return Frac(Poly::variable(name)); }

  const Poly& numerator() const { return num_; }
  const std::vector<Factor>& denominator_factors() const { return den_; }
  /// The denominator expanded.
  Poly denominator() const { return expand(den_); }

  bool is_zero() const { return num_.is_zero(); }

  friend Frac operator+(const Frac& a, const Frac& b) { return combine(a, b, false); }
  friend Frac operator-(const Frac& a, const Frac& b) { return combine(a, b, true); }
  friend Frac operator-(const Frac& a) {
    Frac r = a;
    r.num_ = -r.num_;
    return r;
  }
  friend Frac operator*(const Frac& a, const Frac& b) {
    if (a.is_zero() || b.is_zero()) return {};
    Frac r;
    r.num_ = a.num_ * b.num_;
    r.den_ = a.den_;
    for (const auto& f : b.den_) add_factor(r.den_, f.base, f.exp);
    r.reduce();
    return r;
  }
  friend Frac operator/(const Frac& a, const Frac& b) {
    if (b.is_zero()) throw std::domain_error("dexrot::proofs::Frac: division by zero");
    if (a.is_zero()) return {};
    Frac r;
    r.den_ = a.den_;
    Rational k = absorb_divisor(r.den_, b.num_);
    r.num_ = (a.num_ * expand(b.den_)).scaled(k);
    r.reduce();
    return r;
  }
  Frac& operator+=(const Frac& b) { return *this = *this + b; }
  Frac& operator-=(const Frac& b) { return *this = *this - b; }
  Frac& operator*=(const Frac& b) { return *this = *this * b; }
  Frac& operator/=(const Frac& b) { return *this = *this / b; }

  friend bool operator==(const Frac& a, const Frac& b) { return (a - b).is_zero(); }
  friend bool operator!=(const Frac& a, const Frac& b) { return !(a == b); }

  /// d/dx_var by the quotient rule: (N / prod f^e)' = N'/D - sum_k e_k N f_k' / (D f_k).
  Frac derivative(std::size_t var) const {
    Frac r;
    r.num_ = num_.derivative(var);
    r.den_ = den_;
    r.reduce();
    for (std::size_t k = 0; k < den_.size(); ++k) {
      Poly df = den_[k].base.derivative(var);
      if (df.is_zero()) continue;
      Frac term;
      term.num_ = (num_ * df).scaled(Rational(-static_cast<long>(den_[k].exp)));
      term.den_ = den_;
      term.den_[k].exp += 1;
      term.reduce();
      r = r + term;
    }
    return r;
  }
  Frac derivative(std::string_view var) const { return derivative(variable_index(var)); }

  /// Value at `at`. Throws if the denominator vanishes there.
  Rational eval(const Assignment& at) const {
    Rational d = denominator().eval(at);
    if (d == 0) throw std::domain_error("Frac::eval: denominator vanishes");
    return Rational(num_.eval(at) / d);
  }

  std::string str() const {
    if (den_.empty()) return num_.str();
    std::string s = "(" + num_.str() + ") / (";
    for (std::size_t k = 0; k < den_.size(); ++k) {
      if (k) s += " * ";
      s += "(" + den_[k].base.str() + ")";
      if (den_[k].exp > 1) s += "^" + std::to_string(den_[k].exp);
    }
    return s + ")";
  }
  friend std::ostream& operator<<(std::ostream& os, const Frac& f) { return os << f.str(); }

  /// The product of a factor list, expanded.
  static Poly expand(const std::vector<Factor>& den) {
    Poly r(1);
    for (const auto& f : den)
      for (unsigned k = 0; k < f.exp; ++k) r = r * f.base;
    return r;
  }

 private:
  // a +- b over the factor-wise least common multiple of the two factor lists.
  static Frac combine(const Frac& a, const Frac& b, bool subtract) {
    if (b.is_zero()) return a;
    if (a.is_zero()) return subtract ? -b : b;
    Frac r;
    r.den_ = a.den_;
    for (const auto& f : b.den_) {
      Factor* g = find(r.den_, f.base);
      if (!g) r.den_.push_back(f);
      else if (g->exp < f.exp) g->exp = f.exp;
    }
    Poly na = a.num_ * cofactor(r.den_, a.den_);
    Poly nb = b.num_ * cofactor(r.den_, b.den_);
    r.num_ = subtract ? na - nb : na + nb;
    r.reduce();
    return r;
  }

  // prod over lcm of f^(e_lcm - e_part).
  static Poly cofactor(const std::vector<Factor>& lcm, const std::vector<Factor>& part) {
    Poly r(1);
    for (const auto& f : lcm) {
      unsigned have = 0;
      for (const auto& g : part)
        if (g.base == f.base) have = g.exp;
      for (unsigned k = have; k < f.exp; ++k) r = r * f.base;
    }
    return r;
  }

  static Factor* find(std::vector<Factor>& den, const Poly& base) {
    for (auto& f : den)
      if (f.base == base) return &f;
    return nullptr;
  }
  static void add_factor(std::vector<Factor>& den, const Poly& base, unsigned exp) {
    if (exp == 0) return;
    if (Factor* f = find(den, base)) f->exp += exp;
    else den.push_back({base, exp});
  }

  // Records the nonzero polynomial g as a divisor: its monomial content becomes
  // single-variable factors, existing factors are split off by trial division,
  // the rest is made monic. Returns the constant 1/c the numerator must be
  // multiplied by.
  static Rational absorb_divisor(std::vector<Factor>& den, Poly g) {
    Exponents m = g.monomial_content();
    if (m != Exponents{}) {
      g = g.divide_monomial(m);
      for (std::size_t v = 0; v < max_vars; ++v)
        if (m[v] > 0) add_factor(den, Poly::variable(v), m[v]);
    }
    const std::size_t existing = den.size();
    for (std::size_t k = 0; k < existing && !g.is_constant(); ++k)
      while (!g.is_constant()) {
        auto q = g.divide_exact(den[k].base);
        if (!q) break;
        g = std::move(*q);
        den[k].exp += 1;
      }
    if (g.is_constant()) return Rational(1 / g.constant_term());
    Rational lc = g.leading_coefficient();
    add_factor(den, g.scaled(Rational(1 / lc)), 1);
    return Rational(1 / lc);
  }

  // Cancels every factor that divides the numerator, as often as it does.
  void reduce() {
    if (num_.is_zero()) {
      den_.clear();
      return;
    }
    for (auto& f : den_)
      while (f.exp > 0) {
        auto q = num_.divide_exact(f.base);
        if (!q) break;
        num_ = std::move(*q);
        f.exp -= 1;
      }
    std::erase_if(den_, [](const Factor& f) { return f.exp == 0; });
  }

  Poly num_;
  std::vector<Factor> den_;
};

}  // namespace dexrot::proofs
