// budget.cpp - work estimates per op (budget.hpp; ORACLE.md "Cost").
#include "dexrot/io/budget.hpp"

#include "dexrot/io/errors.hpp"

#include <algorithm>
#include <string>

namespace dexrot::io {

using nlohmann::json;

namespace {

/// Characters of the longest string or number in `v` (nesting is bounded by
/// the oracle's depth limit before a query gets here).
std::uint64_t longest_value(const json& v) {
  switch (v.type()) {
    case json::value_t::string: return v.get_ref<const std::string&>().size();
    case json::value_t::number_integer:
    case json::value_t::number_unsigned:
    case json::value_t::number_float: return v.dump().size();
    case json::value_t::array: {
      std::uint64_t m = 0;
      for (const auto& e : v) m = std::max(m, longest_value(e));
      return m;
    }
    case json::value_t::object: {
      std::uint64_t m = 0;
      for (auto it = v.begin(); it != v.end(); ++it)
        if (it.key() != "id") m = std::max(m, longest_value(it.value()));
      return m;
    }
    default: return 0;
  }
}

/// The cost of arithmetic on values of c characters, (c + 20)^1.5 (integer):
/// fitted to the measured times of decide, containing_triangles, robust and
/// gait on the worst known polygons (ORACLE.md "Cost"), which grow like
/// c^1.3 to c^1.5 between 60 and 510 characters. c is capped at one more than
/// the longest rational the parser accepts (a longer one is refused with
/// too_large when it is parsed).
std::uint64_t digit_cost(std::uint64_t c) {
  const std::uint64_t m = std::min<std::uint64_t>(c, max_rational_chars + 1) + 20;
  std::uint64_t r = 1;
  while ((r + 1) * (r + 1) <= m) ++r;  // isqrt of at most 533
  return m * r;
}

/// An optional non-negative integer field (its own checks come later, in the op).
std::uint64_t count_field(const json& query, const char* name, std::uint64_t fallback, std::uint64_t cap) {
  if (!query.contains(name)) return fallback;
  const json& f = query.at(name);
  if (f.is_number_unsigned()) return std::min<std::uint64_t>(f.get<std::uint64_t>(), cap);
  if (f.is_number_integer() && f.get<std::int64_t>() > 0) return std::min<std::uint64_t>(f.get<std::int64_t>(), cap);
  return fallback;
}

std::uint64_t saturating_mul(std::uint64_t a, std::uint64_t b) {
  if (a != 0 && b > UINT64_MAX / a) return UINT64_MAX;
  return a * b;
}

}  // namespace

QuerySize query_size(const json& query) {
  QuerySize s;
  if (!query.is_object()) return s;
  if (auto p = query.find("polygon"); p != query.end() && p->is_array()) s.n = p->size();
  s.chars = std::max<std::uint64_t>(1, longest_value(query));
  return s;
}

std::uint64_t work_estimate(std::string_view op, const json& query) {
  const QuerySize s = query_size(query);
  const std::uint64_t n = s.n, w = digit_cost(s.chars);
  const std::uint64_t n3 = saturating_mul(saturating_mul(n, n), n), n4 = saturating_mul(n3, n);
  // n^3 triples (regions each), n^4 candidate links / triple tests of n vertices.
  if (op == "decide") return saturating_mul(n4, w) / 400;
  if (op == "containing_triangles") return saturating_mul(n4, w) / 500;
  if (op == "robust") {
    // n^3 nodes with their step maps, then up to max_rounds rounds computed
    // (default 256; plain rounds and the phases' probes, survival_phase.hpp),
    // each at least ~70 us (4096 rounds of a 4-gon take 0.28 s).
    const std::uint64_t rounds = count_field(query, "max_rounds", 256, 4096);
    return saturating_mul(saturating_mul(n3, w) / 10, 256 + rounds) / 512 + saturating_mul(rounds, 70);
  }
  if (op == "gait") {
    // Each step: one reach motion and its answer. Robust and exact modes: the
    // values keep the input's size (blocked configurations move by isometries),
    // in the field of the edge lengths too; a step there costs about 4 times a
    // rational one (1024 steps of the triangle (0,0),(7,0),(2,5): 4.8 s where
    // the 13-14-15 triangle's take 1.4 s, the same loaded machine), and the
    // estimate, read before the lengths are known, counts the field's cost.
    const std::uint64_t steps = count_field(query, "max_steps", 64, 1024);
    std::uint64_t units = saturating_mul(steps, 800 + w / 20) + saturating_mul(n, w) / 40;
    // Slip mode: a step stopped short of an irrational event moves the body by
    // a rotation of half-angle tangent the simplest rational within 2^-32 of
    // the event (about 10 characters), so every carried value grows by about
    // 14 characters per step and the work like steps^2.5 (measured on a
    // one-digit triangle: 64 steps 1.0 s, 256 steps 24 s; adversarial_test
    // compares estimate and time on the worst admitted query).
    if (auto m = query.find("mode"); m != query.end() && *m == "slip") {
      std::uint64_t r = 1;
      while ((r + 1) * (r + 1) <= steps) ++r;  // isqrt(steps), steps <= 1024
      units += saturating_mul(saturating_mul(30, steps * steps * r), w) / 84;
    }
    return units;
  }
  // motion, track, regions, reach, force_closure, ops: the polygon's
  // validation (n orientation tests) and a constant number of constructions.
  return saturating_mul(n, w) / 40 + w;
}

std::uint64_t budget_of(const json& query) {
  if (!query.is_object() || !query.contains("budget")) return default_budget;
  const json& b = query.at("budget");
  bool ok = (b.is_number_unsigned() && b.get<std::uint64_t>() >= 1 && b.get<std::uint64_t>() <= max_budget) ||
            (b.is_number_integer() && b.get<std::int64_t>() >= 1 &&
             static_cast<std::uint64_t>(b.get<std::int64_t>()) <= max_budget);
  if (!ok)
    throw InputError(ErrorCode::parse,
                     "field \"budget\": expected an integer in 1.." + std::to_string(max_budget) + " (work units)");
  return b.get<std::uint64_t>();
}

void check_budget(std::string_view op, const json& query) {
  const std::uint64_t budget = budget_of(query);
  const std::uint64_t need = work_estimate(op, query);
  if (need <= budget) return;
  const QuerySize s = query_size(query);
  throw InputError(ErrorCode::too_large,
                   "work budget: op \"" + std::string(op) + "\" on this query (" + std::to_string(s.n) +
                       " vertices, values of up to " + std::to_string(s.chars) + " characters) is estimated at " +
                       std::to_string(need) + " work units, over the budget of " + std::to_string(budget) +
                       (query.contains("budget") ? " (field \"budget\")"
                                                 : " (the default; a query may set \"budget\" up to " +
                                                       std::to_string(max_budget) + ")") +
                       "; see ORACLE.md, \"Cost\"");
}

}  // namespace dexrot::io
