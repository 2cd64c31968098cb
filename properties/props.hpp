// props.hpp - shared by the property suites: the case-count knob and the
// RapidCheck generator of choice vectors that every instance is decoded from.
#pragma once

#include "dexrot/claims/source.hpp"

#include <rapidcheck.h>

#include <cstdlib>

namespace dexrot::props {

/// Cases per property: $DEXROT_CASES, default 200 (keeps ctest fast). The one
/// place it is read: RapidCheck's max_success (rc_main.cpp) and every
/// deterministic loop use it.
inline std::size_t case_count() {
  const char* v = std::getenv("DEXROT_CASES");
  if (v && *v) {
    long long n = std::atoll(v);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  return 200;
}

/// The source of case `index` of the stream `name` (a claim label or a test
/// name), seeded as `dexrot verify` seeds its cases (claims::case_seed).
inline claims::PrngSource case_source(std::string_view name, std::size_t index, std::uint64_t seed = 0x5eed) {
  return claims::PrngSource(claims::case_seed(seed, name, index));
}

/// A shrinkable choice vector for a ReplaySource (RapidCheck shrinks it
/// towards fewer and smaller choices, i.e. towards simpler instances).
inline claims::Choices any_choices() {
  return *rc::gen::container<claims::Choices>(rc::gen::inRange<std::uint64_t>(0, 1u << 16));
}

}  // namespace dexrot::props
