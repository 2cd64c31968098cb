#include "dexrot/claims/claim_kit.hpp"

#include <algorithm>

namespace dexrot::claims {

using io::to_json;

json grip_query(Source& src, const std::string& op, bool with_k) {
  std::vector<Pt> verts = gen_polygon(src);
  ConvexPolygon<Q> poly(verts);
  EdgeChoice e = gen_edges(src, poly);
  Q sP = gen_unit_parameter(src), sQ = gen_unit_parameter(src);
  json q = {{"op", op},
            {"polygon", to_json(verts)},
            {"i", e.i},
            {"j", e.j},
            {"P", to_json(poly.edge_point(e.i, sP))},
            {"Q", to_json(poly.edge_point(e.j, sQ))},
            {"t", to_json(gen_half_tangent(src))}};
  if (with_k) q["k"] = e.k;
  return q;
}

GripAt grip_at(const json& q, const char* t_field) {
  Grip<Q> g = io::grip_from_query<Q>(q);
  Q t = io::rational_field<Q>(q, t_field);
  Pose<Q> pose = g.pose_at(t);
  return {std::move(g), std::move(t), std::move(pose)};
}

std::optional<ThreeFingerGrip> three_finger_grip(const json& q) {
  GripAt at = grip_at(q);
  const Grip<Q>& g = at.grip;
  const Pose<Q>& pose = at.pose;
  std::size_t k = k_of(q, g);
  TrackingState<Q> st = tracking_state(g, k, pose);
  if (!in_unit_interval(st.s_M)) return std::nullopt;
  const auto& poly = g.polygon();
  std::vector<PointContact<Q>> c{{g.P(), -pose.direction_to_plane(poly.outward_normal(g.i()))},
                                 {g.Q(), -pose.direction_to_plane(poly.outward_normal(g.j()))},
                                 {st.M, -pose.direction_to_plane(poly.outward_normal(k))}};
  return ThreeFingerGrip{std::move(at), std::move(st), std::move(c)};
}

std::size_t k_of(const json& q, const Grip<Q>& g) {
  long long k = io::index_field(q, "k");
  check_tracking_edge(g, k);
  return static_cast<std::size_t>(k);
}

Outcome met(bool holds, json witness) {
  Outcome o;
  o.hypothesis = true;
  o.holds = holds;
  o.witness = std::move(witness);
  return o;
}

Outcome not_met(std::string why) {
  Outcome o;
  o.witness = {{"hypothesis_not_met", std::move(why)}};
  return o;
}

std::vector<std::string> polygon_degeneracies(const ConvexPolygon<Q>& poly) {
  std::vector<std::string> out;
  const std::size_t n = poly.size();
  bool right = false, parallel = false, perpendicular = false;
  for (std::size_t a = 0; a < n; ++a) {
    right = right || sign_of(dot(poly.direction(a), poly.direction(a + 1))) == Sign::zero;
    for (std::size_t b = a + 1; b < n; ++b) {
      parallel = parallel || poly.edges_parallel(a, b);
      perpendicular = perpendicular || sign_of(dot(poly.direction(a), poly.direction(b))) == Sign::zero;
    }
  }
  if (right) out.push_back("right angle");
  if (parallel) out.push_back("parallel edges");
  if (perpendicular) out.push_back("perpendicular edges");
  return out;
}

std::vector<std::string> contact_degeneracies(const ConvexPolygon<Q>& poly, std::initializer_list<Pt> contacts) {
  std::vector<std::string> out = polygon_degeneracies(poly);
  for (const Pt& x : contacts)
    for (std::size_t v = 0; v < poly.size(); ++v)
      if (x == poly.vertex(v)) {
        out.push_back("contact on a vertex");
        return out;
      }
  return out;
}

void mark_degeneracies(Outcome& o, std::vector<std::string> degeneracies) {
  std::sort(degeneracies.begin(), degeneracies.end());
  degeneracies.erase(std::unique(degeneracies.begin(), degeneracies.end()), degeneracies.end());
  o.degeneracies = degeneracies;
  if (o.hypothesis) o.witness["degeneracies"] = degeneracies;
  o.tags.push_back(degeneracies.empty() ? "non-degenerate" : "degenerate");
}

std::vector<std::size_t> edge_sequence(const StepGraph<Q>& g, std::size_t a, const std::vector<std::size_t>& links) {
  std::vector<std::size_t> seq = {g.nodes()[a].t.j, g.nodes()[a].t.k};
  for (std::size_t li : links) seq.push_back(g.links()[li].to.k);
  return seq;
}

std::variant<SafeStart, std::string> safe_start(const StepGraph<Q>& g, const CycleCertificate<Q>& c, const Q& lambda) {
  const Interval<Q>& J = c.invariant;
  if (J.lo.infinite || J.hi.infinite) return std::string("unbounded invariant interval");
  SafeStart out;
  out.sigma = J.lo.x + lambda * (J.hi.x - J.lo.x);
  if (!IntervalOps<Q>(g.basis()).contains(J, out.sigma)) out.sigma = Q(1, 2) * (J.lo.x + J.hi.x);
  auto s = g.parameter(c.start, out.sigma);
  if (!s) return std::string("irrational start");
  out.s = *s;
  out.edges = edge_sequence(g, c.start, c.links);
  out.edges.resize(c.links.size());  // the cycle returns to its start triple: the sequence is cyclic
  out.sense = g.links()[c.links.front()].rotation.sense;
  return out;
}

std::variant<SafeStart, std::string> safe_rational_start(const StepGraph<Q>& g, const CycleCertificate<Q>& c,
                                                         const Q& lambda) {
  auto st = safe_start(g, c, lambda);
  auto* why = std::get_if<std::string>(&st);
  if (!why || *why != "irrational start") return st;
  const Interval<Q>& J = c.invariant;
  IntervalOps<Q> ops(g.basis());
  const RootSpan<Q>& L = g.lengths().length(g.nodes()[c.start].t.j);
  const RootSpan<Q> target = J.lo.x + lambda * (J.hi.x - J.lo.x);
  Q a(0), b(1);  // J lies on the edge: 0 <= sigma <= L
  for (int n = 0; n < 256; ++n) {
    const Q mid = (a + b) / 2;
    const RootSpan<Q> x = mid * L;
    if (ops.contains(J, x)) {
      SafeStart out;
      out.sigma = x;
      out.s = mid;
      out.edges = edge_sequence(g, c.start, c.links);
      out.edges.resize(c.links.size());
      out.sense = g.links()[c.links.front()].rotation.sense;
      return out;
    }
    (compare(g.basis(), x, target) == Comparison::smaller ? a : b) = mid;
  }
  return std::string("no rational start found in the invariant interval");
}

bool in_unit_interval(const Q& s) { return sign_of(s) != Sign::negative && sign_of(s - 1) != Sign::positive; }

}  // namespace dexrot::claims
