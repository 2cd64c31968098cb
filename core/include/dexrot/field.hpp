// field.hpp - the exact ordered field the core is generic over (SPEC 1, "Numbers").
//
// Every algorithm in core/ is a template over FT. FT must be an exact field
// (+ - * / with no rounding). Predicates additionally need a total order
// (< and ==). The default is GMP's rational through Boost.Multiprecision;
// cpp_rational is the independent second backend for differential tests, and
// dual numbers (dual.hpp) run the same algebra to take exact derivatives.
// SmallRational (small_rational.hpp) is the fast exact field the oracle runs
// motion and track on: a reduced 64-bit fraction computed in __int128 that
// falls back to mpq when a value does not fit, so it is the same rational as
// mpq for every operation; its orientation is filtered (interval_filter.hpp).
#pragma once

#include "dexrot/sign.hpp"

#include <boost/multiprecision/gmp.hpp>
#include <boost/multiprecision/cpp_int.hpp>

#include "dexrot/errors.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <string_view>
#include <vector>

namespace dexrot {

using Rational = boost::multiprecision::mpq_rational;   // default backend
using CppRational = boost::multiprecision::cpp_rational; // independent backend

/// Sign of an element of an ordered field (CGAL's sign).
template <class FT>
Sign sign_of(const FT& x) {
  static const FT zero(0);
  return zero < x ? Sign::positive : (x < zero ? Sign::negative : Sign::zero);
}

/// Sign of an unevaluated Boost.Multiprecision expression (e.g. `s - 1`).
template <class Tag, class A1, class A2, class A3, class A4>
Sign sign_of(const boost::multiprecision::detail::expression<Tag, A1, A2, A3, A4>& e) {
  using Value = typename boost::multiprecision::detail::expression<Tag, A1, A2, A3, A4>::result_type;
  return sign_of(Value(e));
}

/// The rational backends (numerator and denominator exist); the
/// multiquadratic fields (multiquadratic.hpp) are exact ordered fields too, but not this.
template <class FT>
concept RationalField = requires(const FT& x) { boost::multiprecision::numerator(x); };

template <class FT>
FT square(const FT& x) {
  return x * x;
}

/// The trial divisors of square_split: every prime below this bound.
inline constexpr unsigned square_split_bound = 1024;

/// m = core * root^2 for an integer m > 0 (either backend's integer type),
/// computed without factoring m: every prime p < square_split_bound is
/// divided out (its exponent's parity goes to core, half of it to root); the
/// cofactor L left (all its primes are above 1021) goes to root when it is a
/// perfect square (exact integer square root), else to core.
///
/// Guarantee: core is square-free whenever L is 1, a perfect square, or below
/// 1031^3 (then L is a prime, a product of two distinct primes or a prime
/// square). Otherwise core may keep the square of a prime above 1021 (only a
/// factorisation would find it). split is a function of m alone.
template <class Int>
struct SquareSplit {
  Int core, root;
};

/// The primes below square_split_bound, ascending.
inline const std::vector<unsigned>& small_primes() {
  static const std::vector<unsigned> primes = [] {
    std::vector<unsigned> out;
    for (unsigned p = 2; p < square_split_bound; ++p) {
      bool prime = true;
      for (unsigned d : out) {
        if (d * d > p) break;
        if (p % d == 0) {
          prime = false;
          break;
        }
      }
      if (prime) out.push_back(p);
    }
    return out;
  }();
  return primes;
}

/// The small primes in groups whose product fits in 64 bits: m mod the
/// product (one pass over m's limbs) tells which primes of the group divide m.
struct PrimeGroup {
  std::uint64_t product = 1;
  std::vector<unsigned> primes;
};
inline const std::vector<PrimeGroup>& small_prime_groups() {
  static const std::vector<PrimeGroup> groups = [] {
    std::vector<PrimeGroup> out(1);
    for (unsigned p : small_primes()) {
      if (out.back().product > UINT64_MAX / p) out.emplace_back();
      out.back().product *= p;
      out.back().primes.push_back(p);
    }
    return out;
  }();
  return groups;
}

template <class Int>
SquareSplit<Int> square_split(Int m) {
  SquareSplit<Int> out{Int(1), Int(1)};
  for (const PrimeGroup& group : small_prime_groups()) {
    // m mod the group's product: a small prime divides m iff it divides this
    // remainder (a surd is made often: one pass over m per group, not per prime).
    const std::uint64_t rest = boost::multiprecision::integer_modulus(m, group.product);
    for (unsigned p : group.primes) {
      if (rest % p != 0) continue;
      bool odd = false;
      while (boost::multiprecision::integer_modulus(m, p) == 0) {
        m /= p;
        if (odd) out.root *= p;
        odd = !odd;
      }
      if (odd) out.core *= p;
    }
  }
  Int s = boost::multiprecision::sqrt(m);  // m is now 1 or made of primes above 1021
  if (s * s == m)
    out.root *= s;
  else
    out.core *= m;
  return out;
}

/// Lowest-terms text "p/q" (or "p" when q = 1) of a rational of either backend.
template <class FT>
std::string to_text(const FT& x) {
  using boost::multiprecision::denominator;
  using boost::multiprecision::numerator;
  auto num = numerator(x);
  auto den = denominator(x);
  if (den == 1) return num.str();
  return num.str() + "/" + den.str();
}

/// Parses "-3/4", "5", "+7", "0.125", "-.5", "12." exactly, of any length (a
/// limit on input text is the reader's, e.g. the oracle's 512 characters). Throws
/// PreconditionError(malformed_rational) on anything else.
template <class FT>
FT parse_rational(std::string_view text) {
  auto fail = [&](const char* why) -> FT {
    throw PreconditionError(Violation::malformed_rational,
                            std::string("bad rational \"") + std::string(text.substr(0, 64)) + "\": " + why);
  };
  if (text.empty()) return fail("empty");
  std::size_t pos = 0;
  bool negative = false;
  if (text[0] == '-' || text[0] == '+') {
    negative = text[0] == '-';
    pos = 1;
  }
  auto digits = [&](std::size_t from) {
    std::size_t e = from;
    while (e < text.size() && text[e] >= '0' && text[e] <= '9') ++e;
    return e;
  };
  using Int = decltype(boost::multiprecision::numerator(FT()));
  // Boost reads "010" as octal: strip leading zeros so every literal is decimal.
  auto decimal_int = [&](std::string_view s) {
    while (s.size() > 1 && s.front() == '0') s.remove_prefix(1);
    return s.empty() ? Int(0) : Int(std::string(s));
  };
  std::size_t e1 = digits(pos);
  std::string_view int_part = text.substr(pos, e1 - pos);
  FT value;
  if (e1 == text.size()) {
    if (int_part.empty()) return fail("no digits");
    value = FT(decimal_int(int_part));
  } else if (text[e1] == '/') {
    std::size_t e2 = digits(e1 + 1);
    std::string_view den = text.substr(e1 + 1, e2 - e1 - 1);
    if (int_part.empty() || den.empty() || e2 != text.size()) return fail("expected p/q");
    Int d = decimal_int(den);
    if (d == 0) return fail("zero denominator");
    value = FT(decimal_int(int_part), d);
  } else if (text[e1] == '.') {
    std::size_t e2 = digits(e1 + 1);
    std::string_view frac = text.substr(e1 + 1, e2 - e1 - 1);
    if ((int_part.empty() && frac.empty()) || e2 != text.size()) return fail("expected a decimal");
    Int scale(1);
    for (std::size_t k = 0; k < frac.size(); ++k) scale *= 10;
    value = FT(decimal_int(int_part) * scale + decimal_int(frac), scale);
  } else {
    return fail("unexpected character");
  }
  return negative ? FT(-value) : value;
}

}  // namespace dexrot
