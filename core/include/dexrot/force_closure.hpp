// force_closure.hpp - exact force-closure test for frictionless point contacts.
//
// A frictionless contact at c pushing along unit-free direction f exerts the
// planar wrench w = (f.x, f.y, det(c, f)). A grip is force closure iff its
// wrenches positively span R^3: no nonzero y with y . w >= 0 for every w.
// If the wrenches have rank 3 the cone {y : y . w >= 0} is pointed, so it is
// nonzero iff it has an extreme ray; an extreme ray is tight at two linearly
// independent wrenches, i.e. y = +-(w_a x w_b). Checking those O(k^2) candidates
// decides force closure exactly. With k = 3 and rank 3, y = w_1 x w_2 (up to
// sign) has y . w_3 = det != 0, so three contacts are never force closure.
#pragma once

#include "dexrot/vec2.hpp"

#include <algorithm>
#include <array>
#include <optional>
#include <vector>

namespace dexrot {

template <class FT>
using Wrench = std::array<FT, 3>;

template <class FT>
struct PointContact {
  Point2<FT> point;
  Vec2<FT> push;  ///< direction of the force the finger applies (the inward normal)
};

template <class FT>
Wrench<FT> contact_wrench(const PointContact<FT>& c) {
  return {c.push.x, c.push.y, cross(c.point, c.push)};
}

template <class FT>
Wrench<FT> cross3(const Wrench<FT>& a, const Wrench<FT>& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

template <class FT>
FT dot3(const Wrench<FT>& a, const Wrench<FT>& b) {
  return a[0] * b[0] + a[1] * b[1] + a[2] * b[2];
}

/// Rank of a set of 3-vectors (0..3), exactly.
template <class FT>
int wrench_rank(const std::vector<Wrench<FT>>& w) {
  auto nonzero = [](const Wrench<FT>& v) {
    return sign_of(v[0]) != Sign::zero || sign_of(v[1]) != Sign::zero || sign_of(v[2]) != Sign::zero;
  };
  int rank = 0;
  for (std::size_t a = 0; a < w.size() && rank < 1; ++a) rank = nonzero(w[a]) ? 1 : rank;
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b) {
      Wrench<FT> c = cross3(w[a], w[b]);
      if (!nonzero(c)) continue;
      rank = std::max(rank, 2);
      for (std::size_t d = 0; d < w.size(); ++d)
        if (sign_of(dot3(c, w[d])) != Sign::zero) return 3;
    }
  return rank;
}

/// A nonzero y with y . w >= 0 for every wrench w (a direction no combination of
/// the contacts can resist) if one exists; empty iff force closure.
template <class FT>
std::optional<Wrench<FT>> unresisted_direction(const std::vector<Wrench<FT>>& w) {
  auto nonzero = [](const Wrench<FT>& v) {
    return sign_of(v[0]) != Sign::zero || sign_of(v[1]) != Sign::zero || sign_of(v[2]) != Sign::zero;
  };
  int rank = wrench_rank(w);
  if (rank == 0) return Wrench<FT>{FT(1), FT(0), FT(0)};
  if (rank == 1) {  // any y orthogonal to the one direction
    for (const auto& v : w)
      if (nonzero(v)) {
        Wrench<FT> y = cross3(v, Wrench<FT>{FT(1), FT(0), FT(0)});
        return nonzero(y) ? y : cross3(v, Wrench<FT>{FT(0), FT(1), FT(0)});
      }
  }
  if (rank == 2) {  // the normal of the plane they span
    for (std::size_t a = 0; a < w.size(); ++a)
      for (std::size_t b = a + 1; b < w.size(); ++b) {
        Wrench<FT> y = cross3(w[a], w[b]);
        if (nonzero(y)) return y;
      }
  }
  for (std::size_t a = 0; a < w.size(); ++a)
    for (std::size_t b = a + 1; b < w.size(); ++b) {
      Wrench<FT> y = cross3(w[a], w[b]);
      if (!nonzero(y)) continue;
      bool some_neg = false, some_pos = false;
      for (const auto& v : w) {
        Sign s = sign_of(dot3(y, v));
        some_neg |= s == Sign::negative;
        some_pos |= s == Sign::positive;
      }
      if (!some_neg) return y;
      if (!some_pos) return Wrench<FT>{-y[0], -y[1], -y[2]};
    }
  return std::nullopt;
}

/// True iff the wrenches positively span R^3 (force closure).
template <class FT>
bool positively_spans(const std::vector<Wrench<FT>>& w) {
  return !unresisted_direction(w).has_value();
}

/// Independent check for exactly four wrenches of rank 3: they positively span
/// R^3 iff the one-dimensional null space of the 3x4 matrix has a generator
/// with all four entries nonzero and of one sign (Cramer cofactors).
template <class FT>
bool positively_spans_four(const std::array<Wrench<FT>, 4>& w) {
  auto det3 = [](const Wrench<FT>& a, const Wrench<FT>& b, const Wrench<FT>& c) { return dot3(a, cross3(b, c)); };
  Sign s0 = sign_of(det3(w[1], w[2], w[3])), s1 = -sign_of(det3(w[0], w[2], w[3])),
       s2 = sign_of(det3(w[0], w[1], w[3])), s3 = -sign_of(det3(w[0], w[1], w[2]));
  return s0 != Sign::zero && s0 == s1 && s1 == s2 && s2 == s3;
}

template <class FT>
bool is_force_closure(const std::vector<PointContact<FT>>& contacts) {
  std::vector<Wrench<FT>> w;
  w.reserve(contacts.size());
  for (const auto& c : contacts) w.push_back(contact_wrench(c));
  return positively_spans(w);
}

}  // namespace dexrot
