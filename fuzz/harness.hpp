// harness.hpp - what the fuzz harnesses share: reporting a finding, running a
// group of holding claims on fuzzer bytes, and the oracle answer checks.
//
// One body, two shapes: every harness defines only LLVMFuzzerTestOneInput.
// Built with -fsanitize=fuzzer (or OSS-Fuzz's $LIB_FUZZING_ENGINE) it is a
// libFuzzer binary; built without, replay_main.cpp supplies main() and the
// binary replays its committed seed corpus corpus/fuzz/<harness>/ as a ctest
// test. A finding prints what reproduces it and aborts (libFuzzer saves the
// input as a crash artifact; the ctest test fails).
#pragma once

#include "dexrot/claims/claims.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <cstdint>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

namespace dexrot::fuzz {

using json = nlohmann::json;

/// Prints "dexrot fuzz finding (<harness>): <what>", the oracle query (when
/// not null) and the generator choices (when given: ReplaySource replays
/// them), then aborts.
[[noreturn]] void fail(std::string_view harness, std::string_view what, const json& query = json(),
                       const claims::Choices* choices = nullptr);

/// Every reading of the registry's `groups` (Claim::group) that the suite
/// found to hold: a harness fuzzes a whole group, so a new holding reading is
/// fuzzed without touching the harness. Aborts when the groups hold none.
std::vector<const claims::Claim*> holding_claims_of(std::string_view harness,
                                                     std::initializer_list<std::string_view> groups);

/// The structured harness body: the bytes pick one of `claims` and decode
/// into its generated query (FdpSource); the check runs on it. Aborts when
///  - the generator or the check throws (a generated query is never rejected),
///  - the hypothesis is met and the claim does not hold,
///  - the hypothesis is met and the oracle answers the query with an error,
///    or with values other than the check's witness.oracle fields.
void run_claim_group(std::string_view harness, const std::vector<const claims::Claim*>& claims,
                     const std::uint8_t* data, std::size_t size);

/// The error codes an answer may carry (SPEC 4 / ORACLE.md), internal excepted.
bool is_known_error_code(std::string_view code);

/// Empty when `answer` is a well-typed answer: a known error code with a
/// message, or the out fields of its "op" with their types (harness.cpp has
/// the schema, from ORACLE.md and tools/io/ops_*.cpp); else what is wrong.
std::string answer_problem(const json& answer);

}  // namespace dexrot::fuzz
