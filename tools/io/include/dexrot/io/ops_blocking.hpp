// ops_blocking.hpp - the oracle ops of blocking (SPEC 3, 4): regions, reach,
// decide. Field reference: tools/io/ORACLE.md.
//
// regions  in: polygon, i, j, k.  out: exists; when it exists r1: [U1, U2],
//          r2: [V1, V2] (V1 the end nearer v_j), r3: [W1, W2], r2_params,
//          delta12: [|U1V1|^2, |U2V2|^2], delta23: [|V1W1|^2, |V2W2|^2].
// reach    in: polygon, i, j, k, P, Q, sense ("ccw" | "cw").  out: event
//          (blocked_j | blocked_i | leaves | tie), contact (P | Q | R, leaves),
//          end (0 | 1, leaves), rotation [re, im] (when a blocked event ends
//          the motion; arg = the rotation angle), angle {z, turns} when the
//          angle has a rational direction, t {a, b, r} (tan(theta/2) = a + b sqrt r,
//          or "inf"/"-inf"), events (the tied events), at_start, start_blocked_j,
//          start_blocked_i, towards_Q / towards_P (the sense that brings G there).
// decide   in: polygon.  out: robust (Lemma 5's link graph has a cycle), cycle
//          (the certificate, a list of edge triples), triples (how many have
//          regions), walk (the choice-rule iteration from the first robust
//          start: chain, repeated, iterations), max_iterations over all starts
//          whose walk repeats, n.
// gait     in: polygon, edges [a, b, c, ...] (a cyclic sequence; step s fixes
//          fingers on its edges s, s+1 and pushes on s+2), P (on e_a), Q (on e_b), angle
//          ({"t": "p/q", "turns": k} or {"z": [x, y], "turns": k}; its sign is
//          the sense), mode ("robust" | "exact"), max_steps (default 64).
//          out: sense, reached, reason (when not reached), total {z, turns},
//          steps: [{free, fixed: [{finger, edge, point}] x2, pusher, event,
//          partial, rotation, total, equilibrium_start, equilibrium_end,
//          end_contacts}] (points in the body frame).
#pragma once

#include "dexrot/decide.hpp"
#include "dexrot/events.hpp"
#include "dexrot/gait.hpp"
#include "dexrot/regions.hpp"
#include "dexrot/io/oracle.hpp"

namespace dexrot::io {

/// The query's "sense": "ccw" or "cw" (anything else: parse).
Sense sense_field(const nlohmann::json& query);

Handler regions_handler();
Handler reach_handler();
Handler decide_handler();
Handler gait_handler();  // ops_gait.cpp

// One JSON form per core result (FT = Rational or CppRational): the answers
// of regions, reach (without towards_Q/P, which come from the grip), decide
// (without n) and gait are these.
template <class FT>
nlohmann::json to_json(const std::optional<BlockingRegions<FT>>& r);  ///< Definitions 1-2
template <class FT>
nlohmann::json to_json(const EventCandidate<FT>& e);  ///< one event (SPEC 3)
template <class FT>
nlohmann::json to_json(const TrackingEvent<FT>& e);  ///< the event that ends the motion, with the tied ones
template <class FT>
nlohmann::json to_json(const Decision<FT>& d);  ///< Lemma 5's graph: cycle, walk
template <class FT>
nlohmann::json to_json(const GaitResult<FT>& r, GaitMode mode);  ///< ops_gait.cpp

/// The fields of a gait query, validated (ops_gait.cpp; FT = Rational or CppRational).
template <class FT>
struct GaitRequest {
  ConvexPolygon<FT> poly;
  std::vector<std::size_t> edges;  ///< cyclic: step s uses edges s, s+1 (fixed), s+2 (pusher)
  Point2<FT> P, Q;
  AngleValue<FT> angle;
  GaitMode mode;
  std::size_t max_steps;
  FT slip_fraction = FT(1);  ///< slip mode: the fraction of the possible slip per step (gait.hpp)
};
template <class FT>
GaitRequest<FT> gait_request(const nlohmann::json& query);

}  // namespace dexrot::io
