// ops_friction.cpp - frictional force_closure and critical_friction (see ops_friction.hpp).
#include "dexrot/io/ops_friction.hpp"

#include "dexrot/friction.hpp"
#include "dexrot/io/json_io.hpp"

#include <functional>
#include <string>

namespace dexrot::io {

using nlohmann::json;

namespace {

/// Each contact's "mu" (0 when absent): a rational >= 0. Contacts must have
/// been validated (contacts_field) first, so the list is an array of objects.
template <class FT>
std::vector<FT> mu_fields(const json& query) {
  const json& list = query.at("contacts");
  std::vector<FT> mu;
  for (std::size_t a = 0; a < list.size(); ++a) {
    if (!list[a].contains("mu")) {
      mu.push_back(FT(0));
      continue;
    }
    std::string path = member_path(element_path("contacts", a), "mu");
    FT m = rational_from_json<FT>(list[a].at("mu"), path);
    if (sign_of(m) == Sign::negative)
      throw_parse(path, "a friction coefficient must be >= 0; got " + to_json(m).template get<std::string>());
    mu.push_back(m);
  }
  return mu;
}

bool any_mu(const json& query) {
  const json* list = query.is_object() && query.contains("contacts") ? &query.at("contacts") : nullptr;
  if (!list || !list->is_array()) return false;
  for (const auto& c : *list)
    if (c.is_object() && c.contains("mu")) return true;
  return false;
}

template <class FT>
std::optional<ConvexPolygon<FT>> optional_polygon(const json& query) {
  std::optional<ConvexPolygon<FT>> poly;
  if (query.contains("polygon")) poly.emplace(polygon_field<FT>(query));
  return poly;
}

/// nullopt when every mu is zero (the frictionless answer applies).
template <class FT>
std::optional<json> frictional_force_closure(const json& query) {
  auto poly = optional_polygon<FT>(query);
  std::vector<PointContact<FT>> contacts = contacts_field<FT>(query, poly);
  std::vector<FT> mu = mu_fields<FT>(query);
  bool frictional = false;
  for (const auto& m : mu) frictional |= sign_of(m) == Sign::positive;
  if (!frictional) return std::nullopt;
  std::size_t count = 0;
  for (const auto& m : mu) count += sign_of(m) == Sign::positive ? 2 : 1;
  if (count > max_contacts)
    throw InputError(ErrorCode::too_large, "field \"contacts\": " + std::to_string(count) +
                                               " wrenches (a contact with mu > 0 has two); the limit is " +
                                               std::to_string(max_contacts));
  std::vector<Wrench<FT>> normal, edges;
  json cones = json::array();
  for (std::size_t a = 0; a < contacts.size(); ++a) {
    normal.push_back(contact_wrench(contacts[a]));
    auto w = friction_wrenches(contacts[a], mu[a]);
    cones.push_back(to_json(w));
    for (auto& x : w) edges.push_back(std::move(x));
  }
  std::optional<Wrench<FT>> unresisted = unresisted_direction(edges);
  json out = {{"force_closure", !unresisted.has_value()},
              {"rank", wrench_rank(edges)},
              {"wrenches", to_json(normal)},
              {"cone_wrenches", cones}};
  if (unresisted) out["unresisted"] = to_json(*unresisted);
  return out;
}

/// too_large when a rational string anywhere in query[field] is longer than
/// `limit` characters (the polynomial algebra of critical_friction grows with them).
void limit_rational_text(const json& query, const char* field, std::size_t limit) {
  if (!query.is_object() || !query.contains(field)) return;
  std::function<void(const json&)> walk = [&](const json& v) {
    if (v.is_string() && v.get_ref<const std::string&>().size() > limit)
      throw InputError(ErrorCode::too_large, "field \"" + std::string(field) + "\": critical_friction takes rationals of at most " +
                                                 std::to_string(limit) + " characters; got one of " +
                                                 std::to_string(v.get_ref<const std::string&>().size()));
    if (v.is_array() || v.is_object())
      for (const auto& x : v) walk(x);
  };
  walk(query.at(field));
}

template <class FT>
json critical_friction_op(const json& query) {
  const json& list = require_field(query, "contacts");
  if (list.is_array() && list.size() > max_friction_contacts)
    throw InputError(ErrorCode::too_large, "field \"contacts\": critical_friction takes at most " +
                                               std::to_string(max_friction_contacts) + " contacts; got " +
                                               std::to_string(list.size()));
  limit_rational_text(query, "contacts", max_friction_rational_chars);
  limit_rational_text(query, "polygon", max_friction_rational_chars);
  auto poly = optional_polygon<FT>(query);
  std::vector<PointContact<FT>> contacts = contacts_field<FT>(query, poly);
  for (std::size_t a = 0; a < list.size(); ++a)
    if (list[a].contains("mu"))
      throw_parse(member_path(element_path("contacts", a), "mu"),
                  "critical_friction searches one mu shared by every contact; remove the contacts' \"mu\"");
  std::optional<FT> width;
  if (query.contains("width")) {
    width = rational_field<FT>(query, "width");
    if (sign_of(*width) != Sign::positive) throw_parse("width", "the interval width must be a positive rational");
  }
  CriticalFriction<FT> r = critical_friction(contacts);
  if (width && r.kind == CriticalFriction<FT>::Kind::algebraic) r.mu_star.refine_to(*width);
  return to_json(r);
}

}  // namespace

Handler force_closure_with_friction(Handler frictionless) {
  return [frictionless](const json& query) -> json {
    if (!any_mu(query)) return frictionless(query);
    std::optional<json> out = backend_of(query) == Backend::cpp ? frictional_force_closure<CppRational>(query)
                                                                : frictional_force_closure<Rational>(query);
    return out ? *out : frictionless(query);
  };
}

Handler critical_friction_handler() {
  return [](const json& query) {
    return backend_of(query) == Backend::cpp ? critical_friction_op<CppRational>(query)
                                             : critical_friction_op<Rational>(query);
  };
}

template <class FT>
json to_json(const CriticalFriction<FT>& r) {
  using Kind = typename CriticalFriction<FT>::Kind;
  json out = {{"candidates", r.candidates}, {"upper", to_json(r.upper)}};
  if (r.kind == Kind::none) {
    out["kind"] = "none";
    return out;
  }
  out["force_closure_at_mu_star"] = r.force_closure_at_mu_star;
  if (r.kind == Kind::rational) {
    out["kind"] = "rational";
    out["mu_star"] = to_json(r.mu_star.lo);
    return out;
  }
  out["kind"] = "algebraic";
  out["polynomial"] = to_json(integer_polynomial(r.mu_star.poly));
  out["interval"] = to_json(std::array<FT, 2>{r.mu_star.lo, r.mu_star.hi});
  return out;
}

template json to_json<Rational>(const CriticalFriction<Rational>&);
template json to_json<CppRational>(const CriticalFriction<CppRational>&);

}  // namespace dexrot::io
