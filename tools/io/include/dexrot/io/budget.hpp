// budget.hpp - the oracle's work budget (issue 11 item 9; tools/io/ORACLE.md,
// "Cost").
//
// Before an op does its work, dispatch() computes the op's work estimate from
// the sizes of the query alone (the vertex count n, the longest value c in
// characters, the gait's max_steps, robust's max_rounds) and answers
// `too_large` when it exceeds the query's budget: the `budget` field (a
// positive integer, at most max_budget) or default_budget. One unit is about
// a microsecond of the mpq backend on the reference machine (2 vCPU KVM), so
// the default budget is a few seconds; the estimate and the verdict do not
// depend on the backend (cpp takes up to ~20x longer for the same units).
#pragma once

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <string_view>

namespace dexrot::io {

/// The budget of a query without a `budget` field, in work units.
inline constexpr std::uint64_t default_budget = 2'000'000;
/// The largest `budget` a query may set (about 17 minutes of mpq work).
inline constexpr std::uint64_t max_budget = 1'000'000'000;

/// The sizes a work estimate reads from a query, before anything is parsed.
struct QuerySize {
  std::uint64_t n = 0;      ///< vertices of "polygon" (0 when it is not an array)
  std::uint64_t chars = 1;  ///< characters of the longest value (rational) in the query, "id" aside
};
QuerySize query_size(const nlohmann::json& query);

/// The work units op `op` may take on `query` (see ORACLE.md "Cost" for each formula).
std::uint64_t work_estimate(std::string_view op, const nlohmann::json& query);

/// The query's `budget` field or default_budget; InputError(parse) when the
/// field is not an integer in 1..max_budget.
std::uint64_t budget_of(const nlohmann::json& query);

/// InputError(too_large), naming the estimate and the budget, when the work
/// estimate of op `op` on `query` exceeds budget_of(query).
void check_budget(std::string_view op, const nlohmann::json& query);

}  // namespace dexrot::io
