// ops_blocking.cpp - oracle ops regions, reach, decide (see ops_blocking.hpp).
#include "dexrot/io/ops_blocking.hpp"

#include "dexrot/decide.hpp"
#include "dexrot/events.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/ops_robust.hpp"

namespace dexrot::io {

using nlohmann::json;

namespace {

template <class FT>
json surd_json(const ExtendedSurd<FT>& t) {
  if (t.is_infinite()) return t.sign() == Sign::positive ? "inf" : "-inf";
  const Surd<FT> v = t.value.canonical();
  return {{"a", to_json(v.rational_part())}, {"b", to_json(v.coefficient())}, {"r", to_json(v.radicand())}};
}

/// What an event and the event that ends the motion both say: event, t, and
/// contact, end (leaves), rotation, angle (when known).
template <class Event>
json event_fields(const Event& e) {
  json j = {{"event", std::string(event_name(e.kind))}, {"t", surd_json(e.t)}};
  if (e.kind == EventKind::leaves) {
    j["contact"] = std::string(contact_name(e.contact));
    j["end"] = e.end;
  }
  if (e.rotation) j["rotation"] = to_json(*e.rotation);
  if (e.angle) j["angle"] = to_json(*e.angle);
  return j;
}

}  // namespace

template <class FT>
json to_json(const std::optional<BlockingRegions<FT>>& r) {
  if (!r) return {{"exists", false}};
  return {{"exists", true},
          {"r1", json::array({to_json(r->U1), to_json(r->U2)})},
          {"r2", json::array({to_json(r->V1), to_json(r->V2)})},
          {"r3", json::array({to_json(r->W1), to_json(r->W2)})},
          {"r2_params", json::array({to_json(r->r2.lo), to_json(r->r2.hi)})},
          {"delta12", to_json(r->delta12)},
          {"delta23", to_json(r->delta23)}};
}

template <class FT>
json to_json(const EventCandidate<FT>& c) {
  return event_fields(c);
}

template <class FT>
json to_json(const TrackingEvent<FT>& ev) {
  json out = event_fields(ev);
  out["at_start"] = ev.at_start;
  out["start_blocked_j"] = ev.start_blocked_j;
  out["start_blocked_i"] = ev.start_blocked_i;
  out["events"] = json::array();
  for (const auto& c : ev.events) out["events"].push_back(to_json(c));
  return out;
}

template <class FT>
json to_json(const Decision<FT>& d) {
  json out = {{"robust", d.robust}, {"cycle", json::array()}, {"triples", d.triples},
              {"max_iterations", d.max_iterations}};
  for (const auto& t : d.cycle) out["cycle"].push_back(triple_json(t));
  if (const auto& w = d.first_repeating_walk) {
    json chain = json::array();
    for (const auto& x : w->chain) chain.push_back(triple_json(x));
    out["walk"] = {{"chain", chain}, {"repeated", w->repeated}, {"iterations", w->iterations}};
  }
  return out;
}

#define DEXROT_IO_RESULT_JSON(FT)                                       \
  template json to_json(const std::optional<BlockingRegions<FT>>&);     \
  template json to_json(const EventCandidate<FT>&);                     \
  template json to_json(const TrackingEvent<FT>&);                      \
  template json to_json(const Decision<FT>&);
DEXROT_IO_RESULT_JSON(Rational)
DEXROT_IO_RESULT_JSON(CppRational)
#undef DEXROT_IO_RESULT_JSON

namespace {

template <class FT>
json regions_op(const json& query) {
  ConvexPolygon<FT> poly = polygon_field<FT>(query);
  return to_json(blocking_regions(poly, index_field(query, "i"), index_field(query, "j"), index_field(query, "k")));
}

template <class FT>
json reach_op(const json& query) {
  Grip<FT> grip = grip_from_query<FT>(query);
  long long k = index_field(query, "k");
  grip.polygon().check_index(k, "k");
  json out = to_json(first_event(grip, static_cast<std::size_t>(k), sense_field(query)));
  auto sense_name = [](std::optional<Sense> s) -> json {
    if (!s) return nullptr;
    return *s == Sense::ccw ? "ccw" : "cw";
  };
  out["towards_Q"] = sense_name(sense_towards(grip, EventKind::blocked_j));
  out["towards_P"] = sense_name(sense_towards(grip, EventKind::blocked_i));
  return out;
}

/// Polygons with more vertices get too_large: the link graph has n^3 nodes.
constexpr std::size_t max_decide_vertices = 24;


template <class FT>
json decide_op(const json& query) {
  limit_vertices(query, "decide", max_decide_vertices);
  ConvexPolygon<FT> poly = polygon_field<FT>(query);
  json out = to_json(decide(RegionGraph<FT>(poly)));
  out["n"] = poly.size();
  return out;
}

}  // namespace

Sense sense_field(const json& query) {
  const json& s = require_field(query, "sense");
  if (s == "ccw") return Sense::ccw;
  if (s == "cw") return Sense::cw;
  throw_parse("sense", "expected \"ccw\" or \"cw\"; got " + s.dump().substr(0, 40));
}

Handler regions_handler() { return on_backends(regions_op<Rational>, regions_op<CppRational>); }
Handler reach_handler() { return on_backends(reach_op<Rational>, reach_op<CppRational>); }
Handler decide_handler() { return on_backends(decide_op<Rational>, decide_op<CppRational>); }

}  // namespace dexrot::io
