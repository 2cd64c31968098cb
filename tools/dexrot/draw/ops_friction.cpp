// ops_friction.cpp - the picture of the op force_closure (the oracle ops of tools/io/ops_friction.cpp).
#include "builders.hpp"

#include "decimal.hpp"
#include "scene.hpp"
#include "text.hpp"

#include "dexrot/force_closure.hpp"
#include "dexrot/friction.hpp"
#include "dexrot/io/json_io.hpp"
#include "dexrot/io/oracle.hpp"

#include <algorithm>
#include <string>
#include <utility>
#include <vector>

namespace dexrot::tool::drawing {

/// force_closure: the contacts and their pushes, with the friction cones of
/// the contacts that have a positive "mu" (its two edges, SPEC 2e).
Picture draw_force_closure(const json& q) {
  Picture pic;
  Panel panel;
  std::optional<ConvexPolygon<Q>> poly;
  if (q.contains("polygon")) poly.emplace(io::polygon_field<Q>(q));
  auto contacts = io::contacts_field<Q>(q, poly);
  std::vector<Q> mu;
  for (const auto& c : q["contacts"]) mu.push_back(c.contains("mu") ? io::rational_from_json<Q>(c["mu"], "mu") : Q(0));
  if (poly) add_reference(pic, panel, *poly);
  std::vector<Wrench<Q>> wrenches;
  bool cones = false;
  for (std::size_t a = 0; a < contacts.size(); ++a) {
    add_arrow(panel, contacts[a].point, contacts[a].push, "forcearrow");
    if (sign_of(mu[a]) == Sign::positive) {
      cones = true;
      for (const auto& e : cone_edges(contacts[a].push, mu[a])) add_arrow(panel, contacts[a].point, e, "conearrow", Q(28));
    }
    add_dot(panel, contacts[a].point, "c" + std::to_string(a), "pt-contact");
    wrenches.push_back(contact_wrench(contacts[a]));
  }
  if (!poly && contacts.size() == 1) fit(panel, contacts[0].point + contacts[0].push);
  pic.legend.push_back({"dot:pt-contact", "contacts c0.. with their push directions"});
  if (cones) pic.legend.push_back({"line:conearrow", "friction cone edges push +- mu n_perp"});
  auto un = unresisted_direction(friction_wrenches(contacts, mu));
  auto& val = pic.values;
  val.push_back(std::string("force closure: ") + (un ? "no" : "yes") +
                "   rank = " + std::to_string(wrench_rank(friction_wrenches(contacts, mu))));
  for (std::size_t a = 0; a < contacts.size(); ++a)
    val.push_back(
        "c" + std::to_string(a) + " = " + point_text(contacts[a].point) + " push " + point_text(contacts[a].push) +
        "   wrench " + io::to_json(wrenches[a]).dump() +
        (sign_of(mu[a]) == Sign::positive ? "   mu = " + io::to_json(mu[a]).get<std::string>() : std::string()));
  if (un) val.push_back("unresisted direction (fx, fy, torque) = " + io::to_json(*un).dump());
  pic.panels.push_back(std::move(panel));
  return pic;
}

}  // namespace dexrot::tool::drawing
