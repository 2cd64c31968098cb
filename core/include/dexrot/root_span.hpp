// root_span.hpp - exact lengths on a rational polygon: the Q-span of the
// square roots of its squared edge lengths (SPEC 1 "Numbers", SPEC 2d).
//
// An edge length L_e = sqrt(q_e) (q_e = |d_e|^2 rational) is irrational in
// general. The survival sets of the theorem (survival.hpp) are measured in
// arc length along the edges, and every quantity they need is a rational
// combination of edge lengths: a Lemma 5 step preserves the distance to a
// corner (step_map.hpp), so positions, bounds and maps only ever add lengths
// and scale them by rationals. No product of two lengths is ever formed.
// So the number type here is not a field but an ordered Q-vector space:
//
//   x = c_0 + c_1 sqrt(r_1) + ... + c_m sqrt(r_m),   c_i rational,
//
// over a *basis* of radicands r_0 = 1, r_1, ..., r_m (positive integers) no
// two of which lie in the same square class (r_a r_b is never a perfect
// square). RootBasis::add reduces sqrt(q) into this basis exactly: q = p/d
// gives sqrt(p d)/d, small square factors are pulled out, and a radicand in
// the square class of an existing r_c becomes a rational multiple of sqrt(r_c).
//
// Exact zero test. Square roots of positive rationals that are pairwise in
// different square classes are linearly independent over Q (Besicovitch 1940;
// a consequence of Kummer theory for Q(sqrt r_1, ..., sqrt r_m)). Hence the
// representation is canonical: x == 0 iff every c_i == 0, and x == y iff the
// coefficients agree. No numerical zero test is ever needed.
//
// Exact sign of a nonzero x. If every nonzero c_i has one sign, that is the
// sign. Otherwise bracket each sqrt(r_i) between integers a_i / 2^p and
// (a_i + 1) / 2^p with a_i = isqrt(r_i 4^p) (integer arithmetic, exact), sum
// the brackets with the rational c_i, and double p until the bracket excludes
// 0. Since x != 0 this terminates; every step is exact rational arithmetic.
#pragma once

#include "dexrot/field.hpp"

#include <cstddef>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

namespace dexrot {

template <class FT>
class RootBasis {
 public:
  using Int = std::decay_t<decltype(boost::multiprecision::numerator(FT()))>;

  RootBasis() : r_{Int(1)}, approx_{Int(1) << precision_} {}

  /// sqrt(q) for rational q >= 0 as (class c, lambda) with sqrt(q) = lambda sqrt(r_c).
  std::pair<std::size_t, FT> add(const FT& q) {
    if (sign_of(q) == Sign::negative) throw std::domain_error("RootBasis::add: negative radicand");
    if (sign_of(q) == Sign::zero) return {0, FT(0)};
    using boost::multiprecision::denominator;
    using boost::multiprecision::numerator;
    Int d = denominator(q);
    SquareSplit<Int> split = square_split(Int(numerator(q) * d));  // sqrt(q) = root sqrt(core) / d
    const Int& m = split.core;
    FT lambda(split.root, d);
    for (std::size_t c = 0; c < r_.size(); ++c) {
      Int t = m * r_[c];
      Int s = boost::multiprecision::sqrt(t);
      if (s * s == t) return {c, lambda * FT(s, r_[c])};  // sqrt(m) = s / r_c * sqrt(r_c)
    }
    r_.push_back(m);
    approx_.push_back(boost::multiprecision::sqrt(Int(m << (2 * precision_))));
    return {r_.size() - 1, lambda};
  }

  std::size_t size() const { return r_.size(); }
  const Int& radicand(std::size_t c) const { return r_.at(c); }

  /// Exact sign of sum_c coeffs[c] sqrt(r_c) (missing coefficients are 0).
  Sign sign(const std::vector<FT>& coeffs) const {
    int pos = 0, neg = 0;
    for (const FT& c : coeffs) {
      Sign s = sign_of(c);
      pos += s == Sign::positive;
      neg += s == Sign::negative;
    }
    if (pos == 0 && neg == 0) return Sign::zero;
    if (neg == 0) return Sign::positive;
    if (pos == 0) return Sign::negative;
    if (coeffs.size() > r_.size()) throw std::logic_error("RootSpan: coefficient outside its basis");
    // Mixed signs: bracket. Nonzero by linear independence, so this ends.
    for (unsigned round = 0; round < 15; ++round) {  // up to 2^20 bits, then a loud logic_error (never a guess)
      FT lo(0), hi(0);
      for (std::size_t c = 0; c < coeffs.size(); ++c) {
        const Sign s = sign_of(coeffs[c]);
        if (s == Sign::zero) continue;
        if (c == 0) {  // r_0 = 1: exact
          lo += coeffs[c];
          hi += coeffs[c];
          continue;
        }
        FT below(approx_[c], scale_), above(Int(approx_[c] + 1), scale_);
        lo += coeffs[c] * (s == Sign::positive ? below : above);
        hi += coeffs[c] * (s == Sign::positive ? above : below);
      }
      if (sign_of(lo) == Sign::positive) return Sign::positive;
      if (sign_of(hi) == Sign::negative) return Sign::negative;
      refine();
    }
    throw std::logic_error("RootSpan: sign refinement did not end (a nonzero value must separate)");
  }

 private:
  void refine() const {
    precision_ *= 2;
    scale_ = Int(1) << precision_;
    for (std::size_t c = 0; c < r_.size(); ++c) approx_[c] = boost::multiprecision::sqrt(Int(r_[c] << (2 * precision_)));
  }

  std::vector<Int> r_;
  mutable unsigned precision_ = 64;           ///< bits of the brackets
  mutable Int scale_ = Int(1) << 64;          ///< 2^precision_
  mutable std::vector<Int> approx_;           ///< isqrt(r_c 4^precision_)
};

/// An element of the Q-span of the basis' square roots. Coefficients are
/// indexed by class; a shorter vector means trailing zeros, so elements stay
/// valid while the basis grows. Comparison needs the basis (sign()).
template <class FT>
class RootSpan {
 public:
  RootSpan() = default;
  /// A rational (class 0).
  explicit RootSpan(const FT& q) : c_{q} { trim(); }
  /// lambda sqrt(r_c).
  static RootSpan term(std::size_t c, const FT& lambda) {
    RootSpan x;
    x.c_.assign(c + 1, FT(0));
    x.c_[c] = lambda;
    x.trim();
    return x;
  }

  const std::vector<FT>& coefficients() const { return c_; }
  FT coefficient(std::size_t c) const { return c < c_.size() ? c_[c] : FT(0); }
  bool is_zero() const { return c_.empty(); }

  friend RootSpan operator+(const RootSpan& a, const RootSpan& b) {
    RootSpan x = a;
    if (x.c_.size() < b.c_.size()) x.c_.resize(b.c_.size(), FT(0));
    for (std::size_t i = 0; i < b.c_.size(); ++i) x.c_[i] += b.c_[i];
    x.trim();
    return x;
  }
  friend RootSpan operator-(const RootSpan& a) {
    RootSpan x = a;
    for (FT& v : x.c_) v = -v;
    return x;
  }
  friend RootSpan operator-(const RootSpan& a, const RootSpan& b) { return a + (-b); }
  friend RootSpan operator*(const FT& s, const RootSpan& a) {
    if (sign_of(s) == Sign::zero) return RootSpan();
    RootSpan x = a;
    for (FT& v : x.c_) v *= s;
    return x;
  }
  friend RootSpan operator*(const RootSpan& a, const FT& s) { return s * a; }
  friend bool operator==(const RootSpan& a, const RootSpan& b) { return a.c_ == b.c_; }
  friend bool operator!=(const RootSpan& a, const RootSpan& b) { return !(a == b); }

  /// If x = mu * unit for a rational mu, that mu (unit != 0).
  friend std::optional<FT> ratio(const RootSpan& x, const RootSpan& unit) {
    if (unit.is_zero()) return std::nullopt;
    std::optional<FT> mu;
    for (std::size_t c = 0; c < std::max(x.c_.size(), unit.c_.size()); ++c) {
      FT a = x.coefficient(c), b = unit.coefficient(c);
      if (sign_of(b) == Sign::zero) {
        if (sign_of(a) != Sign::zero) return std::nullopt;
        continue;
      }
      FT m = a / b;
      if (mu && *mu != m) return std::nullopt;
      mu = m;
    }
    return mu;
  }

  Sign sign(const RootBasis<FT>& basis) const { return basis.sign(c_); }

  /// Canonical text: "3", "2*sqrt(5)", "1/2 - 3/4*sqrt(7) + sqrt(2)".
  std::string text(const RootBasis<FT>& basis) const {
    if (c_.empty()) return "0";
    std::string out;
    for (std::size_t c = 0; c < c_.size(); ++c) {
      const Sign s = sign_of(c_[c]);
      if (s == Sign::zero) continue;
      FT mag = s == Sign::negative ? FT(-c_[c]) : c_[c];
      std::string term;
      if (c == 0) {
        term = to_text(mag);
      } else {
        std::string root = "sqrt(" + basis.radicand(c).str() + ")";
        term = mag == FT(1) ? root : to_text(mag) + "*" + root;
      }
      if (out.empty())
        out = (s == Sign::negative ? "-" : "") + term;
      else
        out += (s == Sign::negative ? " - " : " + ") + term;
    }
    return out;
  }

 private:
  void trim() {
    while (!c_.empty() && sign_of(c_.back()) == Sign::zero) c_.pop_back();
  }
  std::vector<FT> c_;
};

/// a < b, a == b etc. through the basis: the sign of a - b.
template <class FT>
Comparison compare(const RootBasis<FT>& basis, const RootSpan<FT>& a, const RootSpan<FT>& b) {
  return (a - b).sign(basis);
}

}  // namespace dexrot
