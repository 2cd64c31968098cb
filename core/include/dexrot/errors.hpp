// errors.hpp - the core's preconditions: what a caller can violate (SPEC 1).
//
// The core checks the model's hypotheses on its inputs and throws
// PreconditionError naming the one violated; it knows no protocol. The oracle
// (tools/io, dexrot/io/errors.hpp) maps each violation to its protocol error
// code and answers with the same message.
#pragma once

#include <stdexcept>
#include <string>
#include <string_view>

namespace dexrot {

/// A precondition of the core, named by what the input violates.
enum class Violation {
  /// parse_rational: the text is not a rational "p", "p/q" or an exact
  /// decimal (SPEC 1 "Numbers": rationals only, read exactly).
  malformed_rational,
  /// SPEC 1 "Polygon": n >= 3 distinct vertices, no three consecutive
  /// collinear (strict convexity); the tracking motion (SPEC 3): P != Q (both
  /// at the shared vertex of e_i and e_j, the grip determines no motion).
  degenerate,
  /// SPEC 1 "Polygon": strictly convex (every turn alike, winding once).
  not_convex,
  /// SPEC 1 "Polygon": the vertices are listed counterclockwise (the outward
  /// normals n_i = (d_i.y, -d_i.x) point out).
  not_ccw,
  /// Edge indices in 0..n-1, and distinct edges where the model takes
  /// distinct ones: the fixed fingers' e_i != e_j, the tracking edge
  /// e_k != e_i, e_j (SPEC 1), the regions' i, j, k (Definitions 1-2), every
  /// three consecutive edges of a gait.
  bad_index,
  /// SPEC 1 "Fixed fingers": e_i not parallel to e_j, else no grip centre G
  /// and no corner X (Lemma 1).
  parallel_edges,
  /// SPEC 1 "Fixed fingers", "Tracking finger": a contact lies on its closed
  /// edge at the reference pose (P on e_i, Q on e_j, M on e_k).
  not_on_edge,
};

constexpr std::string_view violation_name(Violation v) {
  switch (v) {
    case Violation::malformed_rational: return "malformed_rational";
    case Violation::degenerate: return "degenerate";
    case Violation::not_convex: return "not_convex";
    case Violation::not_ccw: return "not_ccw";
    case Violation::bad_index: return "bad_index";
    case Violation::parallel_edges: return "parallel_edges";
    case Violation::not_on_edge: return "not_on_edge";
  }
  return "unknown";
}

/// Thrown by the core for every input that violates one of its preconditions;
/// `violation` names it, what() says where.
class PreconditionError : public std::invalid_argument {
 public:
  PreconditionError(Violation violation, const std::string& message)
      : std::invalid_argument(message), violation_(violation) {}
  Violation violation() const { return violation_; }

 private:
  Violation violation_;
};

}  // namespace dexrot
