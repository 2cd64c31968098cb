// float_model.cpp - exact decisions (core) against plain double ones; see float_model.hpp.
#include "float_model.hpp"

#include "float_kernel.hpp"

#include "dexrot/events.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"
#include "dexrot/regions.hpp"
#include "dexrot/claims/claim_kit.hpp"
#include "dexrot/tracking.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <vector>

namespace dexrot::fuzz {

using claims::Pt;
using claims::Q;
using claims::Source;
using io::to_json;

namespace {

// ============================================ the double implementation
//
// The core's templates on double (float_kernel.hpp), fed the query as a
// double program reads it. Only the events' root finding is written here (the
// core's roots are surds, see float_kernel.hpp).

using DV = Vec2<double>;

/// A rational of the query as a double implementation reads it: "p/q" as
/// strtod(p) / strtod(q), "0.125" by strtod, integers as they are.
double num(const json& v) {
  if (v.is_number_unsigned()) return static_cast<double>(v.get<std::uint64_t>());
  if (v.is_number_integer()) return static_cast<double>(v.get<std::int64_t>());
  if (!v.is_string()) throw std::invalid_argument("float foil: not a rational: " + v.dump());
  const std::string& s = v.get_ref<const std::string&>();
  std::size_t slash = s.find('/');
  if (slash == std::string::npos) return std::strtod(s.c_str(), nullptr);
  return std::strtod(s.substr(0, slash).c_str(), nullptr) / std::strtod(s.substr(slash + 1).c_str(), nullptr);
}
DV point(const json& v) { return {num(v.at(0)), num(v.at(1))}; }

/// The query's polygon read in double. The exact core validated it; the
/// rounded copy is taken as it is (a double program checks nothing more).
ConvexPolygon<double> dpolygon(const json& q) {
  std::vector<DV> v;
  for (const auto& x : q.at("polygon")) v.push_back(point(x));
  return ConvexPolygon<double>(std::move(v), unvalidated);
}
std::size_t edge_index(const json& q, const char* name) { return q.at(name).get<std::size_t>(); }
Grip<double> dgrip(const json& q) {
  return Grip<double>(dpolygon(q), edge_index(q, "i"), edge_index(q, "j"), point(q.at("P")), point(q.at("Q")), unvalidated);
}

/// Lemma 1 and the pusher in double: pose, G, M, torque, force-line determinant.
struct DPusher {
  DV G, M;
  double torque = 0, det = 0;
  bool concurrent = false;
};

DPusher dpusher(const json& q) {
  Grip<double> g = dgrip(q);
  const std::size_t k = edge_index(q, "k");
  Pose<double> pose = g.pose_at(num(q.at("t")));
  DV C_body = g.polygon().edge_point(k, num(q.at("sC")));
  DPusher out;
  out.G = g.grip_centre(pose);
  out.M = tracking_foot(g, k, pose);
  out.torque = pusher_torque(g, k, C_body, pose);
  Line2<double> f3{pose.to_plane(C_body), pose.direction_to_plane(g.polygon().outward_normal(k))};
  out.det = concurrency_determinant(g.force_line_P(pose), g.force_line_Q(pose), f3);
  out.concurrent = force_lines_concurrent(g, k, C_body, pose);
  return out;
}

/// r2_interval (regions.hpp) in double; nullopt: empty.
std::optional<ParameterInterval<double>> dregion(const json& q) {
  return r2_interval(dpolygon(q), edge_index(q, "i"), edge_index(q, "j"), edge_index(q, "k"));
}

/// One event candidate of the double implementation.
struct DEvent {
  std::string name;  ///< blocked_j, blocked_i, leaves_P, leaves_Q, leaves_R
  double t = 0;
};

constexpr double kInf = std::numeric_limits<double>::infinity();

/// all_candidate_events (events.hpp) in double: the core's contact forms, and
/// the same roots and sign tests (detail::side_after) with sqrt for the surds;
/// NaN candidates (a 0/0) are dropped, as no comparison picks them.
std::vector<DEvent> devents(const json& q) {
  Grip<double> g = dgrip(q);
  const ConvexPolygon<double>& poly = g.polygon();
  const Sign sigma = q.at("sense") == "ccw" ? Sign::positive : Sign::negative;
  ContactForms<double> forms = contact_forms(g, edge_index(q, "k"));
  std::vector<DEvent> out;
  // blocked_candidate: z = (Q - P) * conj(n), t = (|z| - z.x) / z.y.
  auto blocked = [&](const char* name, DV n) {
    DV PQ = g.Q() - g.P();
    DV z{dot(PQ, n), cross(n, PQ)};
    if (z.y == 0) return out.push_back({name, to_int(sigma) * kInf});
    if (sign_of(z.y) != sigma) z = -z;
    out.push_back({name, (std::sqrt(z.x * z.x + z.y * z.y) - z.x) / z.y});
  };
  blocked("blocked_j", poly.outward_normal(g.i()));
  blocked("blocked_i", poly.outward_normal(g.j()));
  const std::pair<const TrigForm<double>*, const char*> contacts[] = {
      {&forms.s_P, "leaves_P"}, {&forms.s_Q, "leaves_Q"}, {&forms.s_M, "leaves_R"}};
  auto side_after = [&](Sign d1, Sign d2) { return detail::side_after(d1, d2, sigma); };
  auto along = [&](double a, double b) { return sigma == Sign::positive ? a < b : b < a; };
  // leave_candidate, with quadratic_roots in double.
  for (const auto& [f, name] : contacts) {
    std::optional<double> best;
    auto offer = [&](double t) {
      if (!best || along(t, *best)) best = t;
    };
    for (int K = 0; K <= 1; ++K) {
      const Sign outward = K == 0 ? Sign::negative : Sign::positive;
      double a = f->alpha - f->beta - K, b = 2 * f->gamma, c = f->alpha + f->beta - K;
      Sign d2 = sign_of(f->alpha - K);
      if (sign_of(c) == Sign::zero && side_after(sign_of(f->gamma), d2) == outward) {
        offer(0);
        continue;
      }
      std::vector<std::pair<double, Sign>> roots;  // value, slope sign
      if (sign_of(a) == Sign::zero) {
        if (sign_of(b) != Sign::zero) roots.push_back({-c / b, sign_of(b)});
      } else {
        double disc = b * b - 4 * a * c;
        if (disc == 0) {
          roots.push_back({-b / (2 * a), Sign::zero});
        } else if (disc > 0) {
          double h = 1 / (2 * a), centre = -b / (2 * a), sq = std::sqrt(disc);
          roots.push_back({centre - h * sq, Sign::negative});
          roots.push_back({centre + h * sq, Sign::positive});
        }
      }
      for (const auto& [t, slope] : roots) {
        if (sign_of(t) != sigma) continue;
        if (side_after(slope, d2) == outward) offer(t);
      }
      if (sign_of(a) == Sign::zero && side_after(-sign_of(f->gamma), d2) == outward) offer(to_int(sigma) * kInf);
    }
    if (best) out.push_back({name, *best});
  }
  out.erase(std::remove_if(out.begin(), out.end(), [](const DEvent& e) { return std::isnan(e.t); }), out.end());
  std::stable_sort(out.begin(), out.end(), [&](const DEvent& a, const DEvent& b) { return along(a.t, b.t); });
  return out;
}

// ============================================================ helpers

/// A double for the witness: a JSON number, or "inf" / "-inf" / "nan".
json dnum(double v) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  return v;
}
json dpoint(DV p) { return json::array({dnum(p.x), dnum(p.y)}); }

/// |d - e| for a double d and an exact e, computed exactly, then rounded.
double error_of(double d, const Q& e) {
  if (!std::isfinite(d)) return std::fabs(d);
  Q diff = Q(d) - e;
  return std::fabs(diff.convert_to<double>());
}
double error_of(DV d, const Pt& e) { return std::max(error_of(d.x, e.x), error_of(d.y, e.y)); }

double approx(const ExtendedSurd<Q>& t) {
  if (t.is_infinite()) return to_int(t.sign()) * kInf;
  const Surd<Q>& s = t.value;
  return s.rational_part().convert_to<double>() +
         s.coefficient().convert_to<double>() * std::sqrt(s.radicand().convert_to<double>());
}

std::string surd_text(const ExtendedSurd<Q>& t) { return t.text(); }

std::string candidate_name(const EventCandidate<Q>& c) {
  if (c.kind == EventKind::leaves) return "leaves_" + std::string(contact_name(c.contact));
  return std::string(event_name(c.kind));
}

std::string sense_word(Sign sign) {
  return sign == Sign::positive ? "ccw" : sign == Sign::negative ? "cw" : "rest";
}

/// The oracle's answer to q (never throws).
json oracle_answer(const json& q) { return io::answer(q); }

// ============================================================ the kinds

void compare_pusher(FloatKind kind, const json& q, FloatVerdict& v) {
  Grip<Q> g = io::grip_from_query<Q>(q);
  long long k = io::index_field(q, "k");
  check_tracking_edge(g, k);
  Pose<Q> pose = g.pose_at(io::rational_field<Q>(q, "t"));
  Q sC = io::rational_field<Q>(q, "sC");
  if (!claims::in_unit_interval(sC)) throw io::InputError(io::ErrorCode::not_on_edge, "sC must lie in [0, 1]");
  const auto ek = static_cast<std::size_t>(k);
  Pt C_body = g.polygon().edge_point(ek, sC);
  TrackingState<Q> st = tracking_state(g, ek, pose);
  Q torque = pusher_torque(g, ek, C_body, pose);
  bool concurrent = force_lines_concurrent(g, ek, C_body, pose);
  // The determinant is_concurrent decides by, exactly, for the witness.
  Line2<Q> f3{pose.to_plane(C_body), pose.direction_to_plane(g.polygon().outward_normal(ek))};
  Q det = concurrency_determinant(g.force_line_P(pose), g.force_line_Q(pose), f3);
  v.valid = true;
  DPusher d = dpusher(q);
  if (kind == FloatKind::rotation_sense) {
    v.exact = {{"decision", sense_word(sign_of(torque))}, {"torque", to_text(torque)}};
    v.dbl = {{"decision", sense_word(sign_of(d.torque))}, {"torque", dnum(d.torque)}};
    v.off = {{"torque", dnum(error_of(d.torque, torque))}};
  } else {
    v.exact = {{"decision", concurrent ? "concurrent" : "not_concurrent"}, {"det", to_text(det)}};
    v.dbl = {{"decision", d.concurrent ? "concurrent" : "not_concurrent"}, {"det", dnum(d.det)}};
    v.off = {{"det", dnum(error_of(d.det, det))}};
  }
  v.dbl["G"] = dpoint(d.G);
  v.dbl["M"] = dpoint(d.M);
  v.off["G"] = dnum(error_of(d.G, st.G));
  v.off["M"] = dnum(error_of(d.M, st.M));
  json ans = oracle_answer(q);
  v.oracle = {{"G", ans.value("G", json())}, {"M", ans.value("M", json())}, {"sM", ans.value("sM", json())}};
  v.oracle_agrees = !ans.contains("error") && v.oracle["G"] == to_json(st.G) && v.oracle["M"] == to_json(st.M) &&
                    v.oracle["sM"] == to_json(st.s_M);
}

void compare_region(const json& q, FloatVerdict& v) {
  ConvexPolygon<Q> poly = io::polygon_field<Q>(q);
  auto iv = r2_interval(poly, io::index_field(q, "i"), io::index_field(q, "j"), io::index_field(q, "k"));
  bool exists = iv && iv->lo < iv->hi;
  v.valid = true;
  auto d = dregion(q);
  bool dexists = d && d->lo < d->hi;
  v.exact = {{"decision", exists ? "exists" : "none"},
             {"r2_params", iv ? json::array({to_text(iv->lo), to_text(iv->hi)}) : json()}};
  v.dbl = {{"decision", dexists ? "exists" : "none"},
           {"r2_params", d ? json::array({dnum(d->lo), dnum(d->hi)}) : json()}};
  // How far off the double interval's length was (an empty interval has no length).
  if (iv && d) {
    v.off = {{"lo", dnum(error_of(d->lo, iv->lo))},
             {"hi", dnum(error_of(d->hi, iv->hi))},
             {"length_double", dnum(d->hi - d->lo)},
             {"length_exact", to_text(Q(iv->hi - iv->lo))}};
  } else {
    v.off = {{"note", iv ? "the double interval is empty" : "the exact interval is empty"}};
  }
  json ans = oracle_answer(q);
  v.oracle = {{"exists", ans.value("exists", json())}};
  v.oracle_agrees = !ans.contains("error") && v.oracle["exists"] == exists;
}

void compare_events(const json& q, FloatVerdict& v) {
  Grip<Q> g = io::grip_from_query<Q>(q);
  long long k = io::index_field(q, "k");
  g.polygon().check_index(k, "k");
  const json& s = io::require_field(q, "sense");
  if (s != "ccw" && s != "cw") throw io::InputError(io::ErrorCode::parse, "sense");
  Sense sense = s == "ccw" ? Sense::ccw : Sense::cw;
  TrackingEvent<Q> ev = first_event(g, static_cast<std::size_t>(k), sense);
  std::string decision;
  if (ev.kind == EventKind::tie) {
    decision = "tie:";
    for (std::size_t n = 0; n < ev.events.size(); ++n) decision += (n ? "+" : "") + candidate_name(ev.events[n]);
  } else {
    decision = candidate_name(ev.events.front());
  }
  v.valid = true;
  std::vector<DEvent> d = devents(q);
  std::string ddecision = "none";
  double dt = std::numeric_limits<double>::quiet_NaN();
  if (!d.empty()) {
    std::size_t tied = 1;
    while (tied < d.size() && d[tied].t == d[0].t) ++tied;
    ddecision = tied > 1 ? "tie:" : "";
    for (std::size_t n = 0; n < tied; ++n) ddecision += (n ? "+" : "") + d[n].name;
    dt = d[0].t;
  }
  double et = approx(ev.t);
  v.exact = {{"decision", decision}, {"t", surd_text(ev.t)}};
  v.dbl = {{"decision", ddecision}, {"t", dnum(dt)}};
  // Where the double implementation put the event that really comes first.
  std::string first = candidate_name(ev.events.front());
  json placed;
  for (const auto& e : d)
    if (e.name == first) placed = dnum(e.t);
  v.off = {{"exact_t", dnum(et)},
           {"t_gap", dnum(std::fabs(dt - et))},
           {"angle_gap_rad", dnum(std::fabs(2 * std::atan(dt) - 2 * std::atan(et)))},
           {"double_t_of_" + first, placed}};
  json ans = oracle_answer(q);
  v.oracle = {{"event", ans.value("event", json())}};
  if (ans.contains("contact")) v.oracle["contact"] = ans["contact"];
  json want_contact = ev.kind == EventKind::leaves ? json(std::string(contact_name(ev.contact))) : json();
  v.oracle_agrees = !ans.contains("error") && v.oracle["event"] == std::string(event_name(ev.kind)) &&
                    ans.value("contact", json()) == want_contact;
}

// ============================================================ generators

/// A track query with a pusher parameter sC on e_k; choice 0 puts the pusher
/// exactly at the tracking foot M (when M is on e_k): the rest configuration.
json pusher_case(Source& src) {
  json q = claims::grip_query(src, "track", true);
  Q sC = claims::gen_unit_parameter(src);
  if (src.pick(3) == 0) {
    Grip<Q> g = io::grip_from_query<Q>(q);
    auto k = static_cast<std::size_t>(io::index_field(q, "k"));
    Q sM = tracking_state(g, k, g.pose_at(io::rational_field<Q>(q, "t"))).s_M;
    if (claims::in_unit_interval(sM)) sC = sM;
  }
  q["sC"] = to_json(sC);
  return q;
}

json region_case(Source& src) {
  std::vector<Pt> verts = claims::gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  claims::EdgeChoice e = claims::gen_edges(src, poly);
  return {{"op", "regions"}, {"polygon", to_json(verts)}, {"i", e.i}, {"j", e.j}, {"k", e.k}};
}

/// A reach query: a random grip and sense (choice 0), or the reach queries of
/// the claims whose starts sit on the boundaries (L3, L4, L5 generators).
json reach_case(Source& src) {
  static const std::array<std::pair<const char*, const char*>, 3> claims = {
      {{"L3.blocking", "printed_literal"}, {"L4.reach", "towards_Q"}, {"L5.chain", "towards_next"}}};
  std::size_t which = src.pick(claims.size() + 1);
  if (which > 0) {
    const auto& [id, reading] = claims[which - 1];
    if (const claims::Claim* c = claims::find_claim(id, reading)) {
      json q = c->generate(src);
      for (const char* extra : {"target", "from", "construction"}) q.erase(extra);
      return q;
    }
  }
  json q = claims::grip_query(src, "reach", true);
  q.erase("t");
  q["sense"] = src.coin() ? "cw" : "ccw";
  return q;
}

}  // namespace

std::string float_claim_id(FloatKind kind) {
  switch (kind) {
    case FloatKind::rotation_sense: return "float.rotation_sense";
    case FloatKind::region_exists: return "float.region_exists";
    case FloatKind::event_order: return "float.event_order";
    case FloatKind::concurrency: return "float.concurrency";
  }
  return "float.unknown";
}

std::optional<FloatKind> float_kind_of(const std::string& claim_id) {
  for (FloatKind k : all_float_kinds)
    if (float_claim_id(k) == claim_id) return k;
  return std::nullopt;
}

std::string float_statement(FloatKind kind) {
  switch (kind) {
    case FloatKind::rotation_sense:
      return "the sense of motion (sign of the pusher's torque about G, C2.1) computed in double differs from the exact one";
    case FloatKind::region_exists:
      return "whether r2 of (i, j, k) has positive length (regions: exists) computed in double differs from the exact answer";
    case FloatKind::event_order:
      return "the first event of the tracking motion (reach: event) computed in double differs from the exact one";
    case FloatKind::concurrency:
      return "whether the three force lines are concurrent (the rest condition of C2.1) computed in double differs from the exact answer";
  }
  return "";
}

std::string float_op(FloatKind kind) {
  switch (kind) {
    case FloatKind::region_exists: return "regions";
    case FloatKind::event_order: return "reach";
    default: return "track";
  }
}

json float_case(FloatKind kind, Source& src) {
  switch (kind) {
    case FloatKind::region_exists: return region_case(src);
    case FloatKind::event_order: return reach_case(src);
    default: return pusher_case(src);
  }
}

std::string FloatVerdict::flavor() const {
  auto clean = [](std::string s) {
    for (char& c : s)
      if (c == ':' || c == '+') c = '-';
    return s;
  };
  return "exact_" + clean(exact.at("decision").get<std::string>()) + "__double_" +
         clean(dbl.at("decision").get<std::string>());
}

FloatVerdict float_compare(FloatKind kind, const json& query) {
  FloatVerdict v;
  try {
    io::with_input_errors([&] {  // the core's preconditions, as the oracle reports them
      switch (kind) {
        case FloatKind::rotation_sense:
        case FloatKind::concurrency: compare_pusher(kind, query, v); break;
        case FloatKind::region_exists: compare_region(query, v); break;
        case FloatKind::event_order: compare_events(query, v); break;
      }
    });
  } catch (const io::InputError& e) {
    if (v.valid) throw;  // the exact side accepted the query; something later failed: a bug
    v.why = e.what();
  }
  return v;
}

}  // namespace dexrot::fuzz
