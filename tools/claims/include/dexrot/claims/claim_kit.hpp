// claim_kit.hpp - the pieces every group of claim checks shares: building
// grip queries, reading them back into core objects, and making outcomes.
// Claim groups live in one file each (claims_lemmas.cpp: lemmas 1-2,
// corollaries 1.1/2.1 and force closure; claims_blocking.cpp: lemmas 3-5 and
// the theorem; ...). claims.cpp concatenates them.
#pragma once

#include "dexrot/force_closure.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/claims/claims.hpp"
#include "dexrot/claims/generators.hpp"
#include "dexrot/survival.hpp"
#include "dexrot/tracking.hpp"

#include <variant>

namespace dexrot::claims {

/// A grip query (op `op`) on a random polygon of either family: random edges,
/// contacts P, Q on their closed edges, a rotation t, and k when `with_k`.
json grip_query(Source& src, const std::string& op, bool with_k);

/// A grip read back from a query, with its rotation and the pose there.
struct GripAt {
  Grip<Q> grip;
  Q t;
  Pose<Q> pose;
};
GripAt grip_at(const json& q, const char* t_field = "t");

/// The query's tracking edge k, validated against the grip.
std::size_t k_of(const json& q, const Grip<Q>& g);

/// The abstract's three-finger grip of a query (grip.force_closure): the fixed
/// fingers P, Q and the tracking finger at the foot M of G on e_k (force lines
/// concurrent at G), each pushing along its inward normal at the query's pose;
/// std::nullopt when M is off e_k.
struct ThreeFingerGrip {
  GripAt at;
  TrackingState<Q> state;               ///< G, M, s_M at the pose
  std::vector<PointContact<Q>> contacts;  ///< P, Q, M (plane), inward normals
};
std::optional<ThreeFingerGrip> three_finger_grip(const json& q);

/// An outcome that met its hypothesis.
Outcome met(bool holds, json witness);
/// An outcome that did not meet its hypothesis (with the reason, for readers).
Outcome not_met(std::string why);

/// The polygon's degeneracies: "right angle", "parallel edges", "perpendicular edges".
std::vector<std::string> polygon_degeneracies(const ConvexPolygon<Q>& poly);

/// The polygon's degeneracies plus "contact on a vertex" when one of `contacts` is a vertex.
std::vector<std::string> contact_degeneracies(const ConvexPolygon<Q>& poly, std::initializer_list<Pt> contacts);

/// Adds the degeneracies to the outcome and to its witness ("degeneracies").
void mark_degeneracies(Outcome& o, std::vector<std::string> degeneracies);

/// A rational start inside a cycle certificate's invariant interval (at
/// fraction lambda, or its midpoint when that end is open), with the cyclic
/// edge sequence of the certificate's cycle and its sense: where a gait that
/// the model calls safe begins. A reason instead when there is none.
struct SafeStart {
  RootSpan<Q> sigma;                ///< arc length on the start node's middle edge
  Q s;                              ///< its edge parameter
  std::vector<std::size_t> edges;   ///< the cycle's edges, cyclic (step t uses edges t, t+1, t+2)
  Sign sense = Sign::positive;      ///< of the cycle's first step (positive: ccw)
};
/// The edge sequence of a chain of steps from node `a`: j, k, then each step's pusher edge.
std::vector<std::size_t> edge_sequence(const StepGraph<Q>& g, std::size_t a, const std::vector<std::size_t>& links);

std::variant<SafeStart, std::string> safe_start(const StepGraph<Q>& g, const CycleCertificate<Q>& c, const Q& lambda);
/// The same, but when the point at fraction lambda has an irrational edge
/// parameter (irrational edge lengths), a rational one inside the interval
/// near it instead (exact bisection on the edge parameter).
std::variant<SafeStart, std::string> safe_rational_start(const StepGraph<Q>& g, const CycleCertificate<Q>& c,
                                                         const Q& lambda);

/// True iff 0 <= s <= 1.
bool in_unit_interval(const Q& s);

// The claim groups, each in its own file, in SPEC 2 order.
std::vector<Claim> lemma_claims();
std::vector<Claim> blocking_claims();
std::vector<Claim> robust_claims();  // claims_robust.cpp: the theorem decided exactly
std::vector<Claim> polygon_claims();
std::vector<Claim> gait_claims();
std::vector<Claim> friction_claims();  // claims_friction.cpp: Coulomb contacts (SPEC 2e)

}  // namespace dexrot::claims
