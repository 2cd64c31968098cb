// grip_query.hpp - motion and track without a JSON tree (issue 21): the hot
// ops of a planner's loop read their fields straight into exact values (from
// a JSON line here, from Python objects in tools/python), find the validated
// grip in a cache keyed by those values, and write their out fields to any
// sink (JSON text, a Python dict, a JSON object).
//
// The readers accept only the plain shape of a good query (ORACLE.md, "The
// fast path"); on anything else they give up and the caller answers through
// the JSON path (io::answer). A query whose grip or k the core rejects gives
// up too (answer_grip_query returns false), so every error answer, and every
// query of another shape, is the JSON path's, byte for byte.
#pragma once

#include "dexrot/grip.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/small_rational.hpp"
#include "dexrot/grip_closed_form.hpp"

#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace dexrot::io {

enum class GripOp { motion, track };

/// The fields of a motion or track query as exact values.
template <class FT>
struct GripQuery {
  GripOp op = GripOp::motion;
  std::vector<Point2<FT>> polygon;
  long long i = 0, j = 0, k = 0;  ///< k: track only
  Point2<FT> P, Q;
  FT t;
};

/// The validated grip of q's polygon, i, j, P, Q from the grip cache
/// (json_io.hpp: one entry per thread and field type, keyed by values,
/// shared with the JSON path). A miss moves q.polygon, q.P and q.Q into the new
/// entry.
/// Throws PreconditionError as ConvexPolygon and Grip do (the entry is then
/// empty, and the miss is left for the JSON path to count). The reference is
/// valid until the thread's next call.
template <class FT>
const CachedGrip<FT>& cached_grip(GripQuery<FT>& q) {
  std::optional<CachedGrip<FT>>& last = grip_cache_entry<FT>();
  if (grip_cache_holds<FT>(q.polygon, q.i, q.j, q.P, q.Q)) {
    ++grip_cache_counts<FT>().hits;
    return *last;
  }
  last.reset();
  last.emplace(Grip<FT>(ConvexPolygon<FT>(std::move(q.polygon)), q.i, q.j, std::move(q.P), std::move(q.Q)));
  ++grip_cache_counts<FT>().misses;
  return *last;
}

/// Whether k is a tracking edge of q's polygon other than e_i and e_j: what
/// check_tracking_edge asks, on the query's own fields, so that a bad k gives
/// up before the cache is asked (and the JSON path's answer is the only count).
template <class FT>
bool is_tracking_edge(const GripQuery<FT>& q) {
  return q.k >= 0 && static_cast<std::size_t>(q.k) < q.polygon.size() && q.k != q.i && q.k != q.j;
}

/// Out fields of `motion` at one pose: u, R, G, X, sP, sQ.
template <class FT, class Sink>
void motion_fields(Sink& out, const ClosedFormMotion<FT>& m) {
  out.put("u", m.pose.u);
  out.put("R", std::array<FT, 2>{m.pose.R.c, m.pose.R.s});
  out.put("G", m.G);
  out.put("X", m.X);
  out.put("sP", m.s_P);
  out.put("sQ", m.s_Q);
}

/// motion: the pose at t and its fields (closed forms, grip_closed_form.hpp).
template <class FT, class Sink>
void motion_answer(Sink& out, const CachedGrip<FT>& g, const FT& t) {
  motion_fields(out, closed_form_motion(g.constants, rotation_from_half_tangent(t)));
}

/// track: motion's fields plus M, sM, D, h2 (Lemma 2). Throws bad_index for a bad k.
template <class FT, class Sink>
void track_answer(Sink& out, const CachedGrip<FT>& g, long long k, const FT& t) {
  check_tracking_edge(g.grip, k);
  const ClosedFormMotion<FT> m = closed_form_motion(g.constants, rotation_from_half_tangent(t));
  const TrackingState<FT> st = closed_form_tracking(g.tracking(static_cast<std::size_t>(k)), m);
  motion_fields(out, m);
  out.put("M", st.M);
  out.put("sM", st.s_M);
  out.put("D", st.D);
  out.put("h2", st.h2);
}

/// The out fields of q (its op) to `out`; false, with nothing written, when
/// the core rejects the grip or k (the caller then answers through the JSON
/// path, which says why). The sink's put must not throw PreconditionError.
template <class FT, class Sink>
bool answer_grip_query(GripQuery<FT>& q, Sink& out) {
  if (q.op == GripOp::track && !is_tracking_edge(q)) return false;
  const CachedGrip<FT>* g = nullptr;
  try {
    g = &cached_grip(q);
  } catch (const PreconditionError&) {
    return false;
  }
  if (q.op == GripOp::motion) motion_answer(out, *g, q.t);
  else track_answer(out, *g, q.k, q.t);
  return true;
}

/// A JSON object's members as compact text in one reused buffer, written in
/// nlohmann's (sorted) key order: the bytes nlohmann's dump gives.
class TextFields {
 public:
  void clear() {
    buffer_.clear();
    members_.clear();
  }
  template <class T>
  void put(std::string_view key, const T& value) {
    const std::size_t begin = buffer_.size();
    append_json(buffer_, value);
    members_.push_back({key, begin, buffer_.size()});
  }
  /// A member whose value is JSON text already.
  void put_text(std::string_view key, std::string_view text) {
    const std::size_t begin = buffer_.size();
    buffer_ += text;
    members_.push_back({key, begin, buffer_.size()});
  }
  /// Appends {"k":v,...} (sorted by key) to `out`.
  void append_object(std::string& out);

 private:
  struct Member {
    std::string_view key;
    std::size_t begin, end;
  };
  std::string buffer_;
  std::vector<Member> members_;
};

// ---- the JSON line reader (grip_query.cpp) ----

/// A query line of the plain shape: one JSON object whose members are "op"
/// ("motion" or "track"), the op's fields (polygon, i, j, P, Q, t, and k for
/// track), each once, and optionally "id" (a JSON integer of at most 19
/// digits or a string of printable ASCII without escapes); rationals as
/// strings "[-]digits[/digits]" or JSON integers, at most 18 digits each;
/// indices as JSON integers of at most 18 digits; at most
/// max_polygon_vertices vertices; JSON whitespace between tokens. Anything
/// else: nullopt. `id_text` gets the id's text ("" without one).
struct GripLine {
  GripQuery<SmallRational> query;
  std::string_view id_text;
};
std::optional<GripLine> read_grip_line(std::string_view line);

/// The answer line of a plain-shape query (read_grip_line), or nullopt when
/// the line is of another shape or the core rejects its grip or k (the JSON
/// path answers it). What answer_line tries first.
std::optional<std::string> grip_answer_line(std::string_view line);

/// Whether `text` is a rational of the plain shape: "[-]digits[/digits]",
/// 1 to 18 digits each, a nonzero denominator (the Python module's test too).
bool is_plain_rational(std::string_view text);

}  // namespace dexrot::io
