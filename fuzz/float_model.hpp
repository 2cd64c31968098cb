// float_model.hpp - the floating-point foil: the oracle's decisions computed
// once exactly (the core) and once in plain double arithmetic, on the same
// oracle query.
//
// The double side is what a careful floating-point implementation of the same
// algorithms would do: read "p/q" as double(p)/double(q), run the same
// constructions and formulas in IEEE double (no tolerances, no fused
// multiply-add, no transcendental function in a decision), and decide by the
// same sign tests against 0. It is the core's own templates instantiated on
// double (float_kernel.hpp); only the events' surd roots are taken by sqrt
// here. Every disagreement is a finding about floating point, not about
// dexrot: the exact answer is the truth. It lives only here (fuzz/); core/
// has no floating point.
//
// Decision kinds (claim IDs of corpus/counterexamples/float.*):
//   float.rotation_sense  sign of the pusher's torque about G (C2.1):
//                         "ccw", "cw" or "rest"            (op track + sC)
//   float.region_exists   r2 of (i, j, k) has positive length (regions op
//                         exists): "exists" or "none"      (op regions)
//   float.event_order     the first event of the tracking motion (reach op
//                         event): "blocked_j", "blocked_i", "leaves_P|Q|R" or
//                         "tie:<a>+<b>..."                 (op reach)
//   float.concurrency     the three force lines (P, Q, pusher) are concurrent
//                         (C2.1 rest condition): "concurrent" or
//                         "not_concurrent"                 (op track + sC)
#pragma once

#include "dexrot/claims/source.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>

namespace dexrot::fuzz {

using json = nlohmann::json;

enum class FloatKind { rotation_sense, region_exists, event_order, concurrency };
inline constexpr std::array<FloatKind, 4> all_float_kinds = {FloatKind::rotation_sense, FloatKind::region_exists,
                                                              FloatKind::event_order, FloatKind::concurrency};

/// "float.rotation_sense", ...
std::string float_claim_id(FloatKind kind);
std::optional<FloatKind> float_kind_of(const std::string& claim_id);
/// What the entries of the kind show, in words.
std::string float_statement(FloatKind kind);
/// The oracle op of the kind's queries.
std::string float_op(FloatKind kind);

/// A case of the kind drawn from `src`: an oracle query (the exact core may
/// still reject it, e.g. a reach start whose tracking foot is off its edge).
json float_case(FloatKind kind, claims::Source& src);

struct FloatVerdict {
  bool valid = false;  ///< the exact core accepts the query
  std::string why;     ///< when not valid: the message of the core's (or io's) error
  json exact;          ///< {"decision": ..., exact values as text}
  json dbl;            ///< {"decision": ..., the double values}
  json off;            ///< how far off the double quantities were
  json oracle;         ///< fields of the oracle's answer that show the exact side
  /// The oracle answered the query with the fields the core computed (false
  /// is a bug in dexrot, not a floating-point finding).
  bool oracle_agrees = true;

  bool disagree() const { return valid && exact.at("decision") != dbl.at("decision"); }
  /// "exact_<decision>__double_<decision>": names a corpus entry.
  std::string flavor() const;
};

/// Both sides of the kind's decision on `query`. Bad input for the exact core
/// gives valid = false; any other exception propagates (a bug).
FloatVerdict float_compare(FloatKind kind, const json& query);

}  // namespace dexrot::fuzz
