// interval_set.hpp - finite unions of intervals of exact lengths, and the
// isometries x -> +-x + c that move them (the survival sets of SPEC 2d).
//
// Endpoints are RootSpan values (root_span.hpp); each end is closed or open
// (a step needs a positive finger distance, an open condition) or infinite
// (a half-line, before it is cut by a region). Every operation is exact and
// keeps a set normalised: sorted, disjoint, not touching, no empty pieces,
// so two sets are equal iff their representations are.
#pragma once

#include "dexrot/root_span.hpp"

#include <algorithm>
#include <optional>
#include <vector>

namespace dexrot {

template <class FT>
struct Bound {
  RootSpan<FT> x;
  bool closed = true;
  bool infinite = false;  ///< -inf for a lower end, +inf for an upper end
  friend bool operator==(const Bound& a, const Bound& b) {
    return a.infinite == b.infinite && (a.infinite || (a.x == b.x && a.closed == b.closed));
  }
};

template <class FT>
struct Interval {
  Bound<FT> lo, hi;
  static Interval closed(RootSpan<FT> a, RootSpan<FT> b) { return {{std::move(a), true, false}, {std::move(b), true, false}}; }
  static Interval everything() { return {{{}, false, true}, {{}, false, true}}; }
  static Interval above(RootSpan<FT> a, bool closed) { return {{std::move(a), closed, false}, {{}, false, true}}; }
  static Interval below(RootSpan<FT> b, bool closed) { return {{{}, false, true}, {std::move(b), closed, false}}; }
  friend bool operator==(const Interval& a, const Interval& b) { return a.lo == b.lo && a.hi == b.hi; }
};

/// x -> slope x + offset, slope positive (+1) or negative (-1).
template <class FT>
struct Isometry {
  Sign slope = Sign::positive;
  RootSpan<FT> offset;
  RootSpan<FT> operator()(const RootSpan<FT>& x) const { return (slope == Sign::positive ? x : -x) + offset; }
  Isometry inverse() const { return {slope, slope == Sign::positive ? -offset : offset}; }
  /// (g after f)(x) = g(f(x)).
  friend Isometry then(const Isometry& f, const Isometry& g) { return {f.slope * g.slope, g(f.offset)}; }
  friend bool operator==(const Isometry& a, const Isometry& b) { return a.slope == b.slope && a.offset == b.offset; }
};

template <class FT>
class IntervalOps {
 public:
  explicit IntervalOps(const RootBasis<FT>& basis) : b_(basis) {}
  /// Records every comparison made through these ops, in order (survival_phase.hpp).
  IntervalOps(const RootBasis<FT>& basis, std::vector<Comparison>* trace) : b_(basis), trace_(trace) {}

  /// Every decision of the set operations goes through cmp (no other order or
  /// equality test on values), so a trace of cmp's answers determines the
  /// whole computation: the accelerated survival rounds rely on that.
  Comparison cmp(const RootSpan<FT>& a, const RootSpan<FT>& c) const {
    Comparison r = compare(b_, a, c);
    if (trace_) trace_->push_back(r);
    return r;
  }

  bool is_empty(const Interval<FT>& I) const {
    if (I.lo.infinite || I.hi.infinite) return false;
    Comparison c = cmp(I.lo.x, I.hi.x);
    return c == Comparison::larger || (c == Comparison::equal && !(I.lo.closed && I.hi.closed));
  }
  /// Positive length (more than one point).
  bool has_length(const Interval<FT>& I) const {
    if (I.lo.infinite || I.hi.infinite) return true;
    return cmp(I.lo.x, I.hi.x) == Comparison::smaller;
  }
  bool contains(const Interval<FT>& I, const RootSpan<FT>& x) const {
    if (!I.lo.infinite) {
      Comparison c = cmp(I.lo.x, x);
      if (c == Comparison::larger || (c == Comparison::equal && !I.lo.closed)) return false;
    }
    if (!I.hi.infinite) {
      Comparison c = cmp(x, I.hi.x);
      if (c == Comparison::larger || (c == Comparison::equal && !I.hi.closed)) return false;
    }
    return true;
  }

  /// The tighter of two ends: the one that compares `inward` to the other
  /// (larger for lower ends, smaller for upper ends); at equal values, closed
  /// only if both are.
  Bound<FT> tighter(const Bound<FT>& a, const Bound<FT>& c, Comparison inward) const {
    if (a.infinite) return c;
    if (c.infinite) return a;
    Comparison s = cmp(a.x, c.x);
    if (s != Comparison::equal) return s == inward ? a : c;
    return {a.x, a.closed && c.closed, false};
  }
  /// The tighter of two lower (upper) ends.
  Bound<FT> max_lower(const Bound<FT>& a, const Bound<FT>& c) const { return tighter(a, c, Comparison::larger); }
  Bound<FT> min_upper(const Bound<FT>& a, const Bound<FT>& c) const { return tighter(a, c, Comparison::smaller); }

  Interval<FT> intersect(const Interval<FT>& a, const Interval<FT>& c) const {
    return {max_lower(a.lo, c.lo), min_upper(a.hi, c.hi)};
  }

  Interval<FT> image(const Interval<FT>& I, const Isometry<FT>& f) const {
    auto map = [&](const Bound<FT>& e) { return Bound<FT>{e.infinite ? RootSpan<FT>() : f(e.x), e.closed, e.infinite}; };
    if (f.slope == Sign::positive) return {map(I.lo), map(I.hi)};
    return {map(I.hi), map(I.lo)};
  }

 private:
  const RootBasis<FT>& b_;
  std::vector<Comparison>* trace_ = nullptr;
};

/// A normalised finite union of intervals.
template <class FT>
struct IntervalSet {
  std::vector<Interval<FT>> parts;
  bool empty() const { return parts.empty(); }
  friend bool operator==(const IntervalSet& a, const IntervalSet& b) { return a.parts == b.parts; }
  friend bool operator!=(const IntervalSet& a, const IntervalSet& b) { return !(a == b); }
};

template <class FT>
class SetOps : public IntervalOps<FT> {
 public:
  using IntervalOps<FT>::IntervalOps;
  using IntervalOps<FT>::cmp;
  using IntervalOps<FT>::is_empty;
  using IntervalOps<FT>::has_length;
  using IntervalOps<FT>::contains;

  IntervalSet<FT> single(const Interval<FT>& I) const {
    IntervalSet<FT> s;
    if (!is_empty(I)) s.parts.push_back(I);
    return s;
  }

  /// Sorts by lower end and merges overlapping or touching pieces.
  IntervalSet<FT> normalise(std::vector<Interval<FT>> v) const {
    std::vector<Interval<FT>> in;
    for (auto& I : v)
      if (!is_empty(I)) in.push_back(std::move(I));
    std::sort(in.begin(), in.end(), [&](const Interval<FT>& a, const Interval<FT>& c) { return lower_before(a.lo, c.lo); });
    IntervalSet<FT> out;
    for (auto& I : in) {
      if (!out.parts.empty() && joins(out.parts.back().hi, I.lo)) {
        Interval<FT>& last = out.parts.back();
        if (upper_before(last.hi, I.hi)) last.hi = I.hi;
      } else {
        out.parts.push_back(std::move(I));
      }
    }
    return out;
  }

  IntervalSet<FT> intersect(const IntervalSet<FT>& s, const Interval<FT>& I) const {
    std::vector<Interval<FT>> v;
    for (const auto& p : s.parts) v.push_back(IntervalOps<FT>::intersect(p, I));
    return normalise(std::move(v));
  }
  IntervalSet<FT> intersect(const IntervalSet<FT>& s, const IntervalSet<FT>& t) const {
    std::vector<Interval<FT>> v;
    for (const auto& p : s.parts)
      for (const auto& q : t.parts) v.push_back(IntervalOps<FT>::intersect(p, q));
    return normalise(std::move(v));
  }
  IntervalSet<FT> unite(const IntervalSet<FT>& s, const IntervalSet<FT>& t) const {
    std::vector<Interval<FT>> v = s.parts;
    v.insert(v.end(), t.parts.begin(), t.parts.end());
    return normalise(std::move(v));
  }
  IntervalSet<FT> image(const IntervalSet<FT>& s, const Isometry<FT>& f) const {
    std::vector<Interval<FT>> v;
    for (const auto& p : s.parts) v.push_back(IntervalOps<FT>::image(p, f));
    return normalise(std::move(v));
  }
  bool has_length(const IntervalSet<FT>& s) const {
    for (const auto& p : s.parts)
      if (has_length(p)) return true;
    return false;
  }
  bool contains(const IntervalSet<FT>& s, const RootSpan<FT>& x) const {
    for (const auto& p : s.parts)
      if (contains(p, x)) return true;
    return false;
  }
  /// s is a subset of t.
  bool subset(const IntervalSet<FT>& s, const IntervalSet<FT>& t) const { return intersect(s, t) == s; }

 private:
  /// a starts strictly before c (as lower ends).
  bool lower_before(const Bound<FT>& a, const Bound<FT>& c) const {
    if (a.infinite || c.infinite) return a.infinite && !c.infinite;
    Comparison s = cmp(a.x, c.x);
    return s == Comparison::smaller || (s == Comparison::equal && a.closed && !c.closed);
  }
  /// a ends strictly before c (as upper ends).
  bool upper_before(const Bound<FT>& a, const Bound<FT>& c) const {
    if (a.infinite || c.infinite) return c.infinite && !a.infinite;
    Comparison s = cmp(a.x, c.x);
    return s == Comparison::smaller || (s == Comparison::equal && !a.closed && c.closed);
  }
  /// An interval ending at `hi` and one starting at `lo` (not before it) overlap or touch.
  bool joins(const Bound<FT>& hi, const Bound<FT>& lo) const {
    if (hi.infinite || lo.infinite) return true;
    Comparison s = cmp(lo.x, hi.x);
    return s == Comparison::smaller || (s == Comparison::equal && (hi.closed || lo.closed));
  }
};

}  // namespace dexrot
