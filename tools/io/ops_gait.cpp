// ops_gait.cpp - the oracle op `gait` (section 2.2; see ops_blocking.hpp).
#include "dexrot/gait.hpp"
#include "dexrot/gait_field.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_blocking.hpp"

namespace dexrot::io {

using nlohmann::json;

namespace {

/// The step limit; the answer grows linearly with the steps (each step prints
/// its own rotation and points; only the final total is printed), and the
/// work budget (budget.hpp) bounds steps times the size of the values.
constexpr std::size_t max_gait_steps = 1024;
/// The longest cyclic edge sequence a gait takes (a simple cycle of triples of a 24-gon is far shorter).
constexpr std::size_t max_gait_edges = 4096;


/// {"t": "p/q", "turns": k} (2 atan t + k 2pi) or {"z": [x, y], "turns": k}
/// (arg z in [0, 2pi) + k 2pi).
template <class FT>
AngleValue<FT> angle_in(const json& query) {
  const json& a = require_field(query, "angle");
  if (!a.is_object()) throw_parse("angle", "expected {\"t\": \"1/2\", \"turns\": 0} or {\"z\": [x, y], \"turns\": 0}");
  long long turns = 0;
  if (a.contains("turns")) {
    const json& k = a["turns"];
    bool ok = k.is_number_unsigned() ? k.get<std::uint64_t>() <= 1000
                                     : k.is_number_integer() && k.get<std::int64_t>() >= -1000 && k.get<std::int64_t>() <= 1000;
    if (!ok) throw InputError(ErrorCode::parse, "field \"angle.turns\": expected an integer in -1000..1000");
    turns = k.get<long long>();
  }
  AngleValue<FT> v;
  if (a.contains("t") && a.contains("z")) throw_parse("angle", "give \"t\" or \"z\", not both");
  if (a.contains("t")) {
    v = AngleValue<FT>::from_half_tangent(rational_from_json<FT>(a["t"], "angle.t"));
  } else if (a.contains("z")) {
    Vec2<FT> z = point_from_json<FT>(a["z"], "angle.z");
    if (sign_of(z.x) == Sign::zero && sign_of(z.y) == Sign::zero)
      throw InputError(ErrorCode::degenerate, "field \"angle.z\": zero direction");
    v = AngleValue<FT>::from_direction(z);
  } else {
    throw_parse("angle", "needs \"t\" or \"z\"");
  }
  v.turns += turns;
  return v;
}

template <class FT>
json finger_json(const GaitFinger<FT>& f) {
  return {{"finger", f.finger}, {"edge", f.edge}, {"point", to_json(f.point)}};
}

}  // namespace

template <class FT>
GaitRequest<FT> gait_request(const json& query) {

  ConvexPolygon<FT> poly = polygon_field<FT>(query);
  const json& e = require_field(query, "edges");
  if (!e.is_array() || e.size() < 3 || e.size() > max_gait_edges)
    throw_parse("edges", "expected a cyclic sequence of 3 to " + std::to_string(max_gait_edges) +
                             " edge indices [a, b, c, ...]");
  std::vector<std::size_t> edges(e.size());
  for (std::size_t n = 0; n < e.size(); ++n) {
    long long v = index_from_json(e[n], element_path("edges", n));
    poly.check_index(v, "edges[]");
    edges[n] = static_cast<std::size_t>(v);
  }
  GaitMode mode = GaitMode::robust;
  if (query.contains("mode")) {
    if (query["mode"] == "exact") mode = GaitMode::exact;
    else if (query["mode"] == "slip") mode = GaitMode::slip;
    else if (query["mode"] != "robust") throw_parse("mode", "expected \"robust\", \"exact\" or \"slip\"");
  }
  // The slip policy (gait.hpp): a fraction of the possible slip per step, slip mode only.
  FT slip_fraction(1);
  if (query.contains("slip_fraction")) {
    if (mode != GaitMode::slip) throw_parse("slip_fraction", "only with \"mode\": \"slip\"");
    slip_fraction = rational_field<FT>(query, "slip_fraction");
    if (sign_of(slip_fraction) != Sign::positive || sign_of(FT(slip_fraction - 1)) == Sign::positive)
      throw_parse("slip_fraction", "expected a rational in (0, 1]");
  }
  std::size_t max_steps = 64;
  if (query.contains("max_steps")) {
    const json& m = query["max_steps"];
    if (m.is_number_unsigned() && m.get<std::uint64_t>() > max_gait_steps)
      throw InputError(ErrorCode::too_large, "field \"max_steps\": at most " + std::to_string(max_gait_steps));
    if (!m.is_number_integer() || m.get<long long>() < 1) throw_parse("max_steps", "expected a positive integer");
    if (m.get<long long>() > static_cast<long long>(max_gait_steps))
      throw InputError(ErrorCode::too_large, "field \"max_steps\": at most " + std::to_string(max_gait_steps));
    max_steps = static_cast<std::size_t>(m.get<long long>());
  }
  return {std::move(poly), edges, point_field<FT>(query, "P"), point_field<FT>(query, "Q"), angle_in<FT>(query), mode,
          max_steps, slip_fraction};
}

template GaitRequest<Rational> gait_request<Rational>(const json&);
template GaitRequest<CppRational> gait_request<CppRational>(const json&);

namespace {

template <class FT>
json step_json(const GaitStep<FT>& s, GaitMode mode) {
  json j = {{"free", s.free_finger},
            {"fixed", {finger_json(s.fixed_first), finger_json(s.fixed_second)}},
            {"pusher", finger_json(s.pusher)},
            {"event", s.partial ? "partial" : std::string(event_name(s.event.kind))},
            {"partial", s.partial},
            {"equilibrium_start", s.equilibrium_start},
            {"equilibrium_end", s.equilibrium_end}};
  if (s.stopped_short) j["stopped_short"] = true;
  // Only the step's own rotation: the running total (s.total) is the sum of
  // the rotations so far, and repeating it made the answer quadratic in the steps.
  if (s.partial || reaches(s.event, EventKind::blocked_j) || mode == GaitMode::slip) j["rotation"] = to_json(s.rotation);
  if (s.event.kind == EventKind::leaves) j["contact"] = std::string(contact_name(s.event.contact));
  if (!s.partial && s.event.kind == EventKind::tie) j["tied"] = detail::tied_names(s.event);
  if (s.end_contacts) j["end_contacts"] = to_json(std::vector<Point2<FT>>(s.end_contacts->begin(), s.end_contacts->end()));
  return j;
}

template <class FT>
json gait_op(const json& query) {
  // The fixed fingers are validated by the core (Grip): on their edges, edges not parallel.
  GaitRequest<FT> q = gait_request<FT>(query);
  // Robust and exact modes on irrational lengths: the body frame in the
  // multiquadratic field of the edge lengths (gait_field.hpp), so a blocked
  // step never stops "irrational". Rational lengths keep the rational run.
  if (q.mode != GaitMode::slip && !gait_field_is_rational(q.poly, q.P, q.Q))
    return to_json(run_gait_in_field(q.poly, q.edges, q.P, q.Q, q.angle, q.mode, q.max_steps), q.mode);
  return to_json(run_gait(q.poly, q.edges, q.P, q.Q, q.angle, q.mode, q.max_steps, q.slip_fraction), q.mode);
}

}  // namespace

template <class FT>
json to_json(const GaitResult<FT>& r, GaitMode mode) {
  json steps = json::array();
  for (const auto& s : r.steps) steps.push_back(step_json(s, mode));
  json out = {{"sense", r.sense == Sense::ccw ? "ccw" : "cw"}, {"reached", r.reached}, {"total", to_json(r.total)},
              {"steps", steps}};
  if (!r.reached) {
    out["stop"] = stop_name(r.stop);
    out["reason"] = r.reason;
  }
  return out;
}
template json to_json(const GaitResult<Rational>&, GaitMode);
template json to_json(const GaitResult<CppRational>&, GaitMode);
template json to_json(const GaitResult<Multiquadratic<Rational>>&, GaitMode);
template json to_json(const GaitResult<Multiquadratic<CppRational>>&, GaitMode);

namespace {

}  // namespace

Handler gait_handler() { return on_backends(gait_op<Rational>, gait_op<CppRational>); }

}  // namespace dexrot::io
