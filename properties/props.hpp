// props.hpp - shared by the property suites: the case-count knob and the
// RapidCheck generator of choice vectors that every instance is decoded from.
#pragma once

#include "dexrot/support/source.hpp"

#include <rapidcheck.h>

#include <cstdlib>

namespace dexrot::props {

/// Cases per deterministic loop: $DEXROT_CASES, default 200 (keeps ctest fast).
inline std::size_t case_count() {
  const char* v = std::getenv("DEXROT_CASES");
  if (v && *v) {
    long long n = std::atoll(v);
    if (n > 0) return static_cast<std::size_t>(n);
  }
  return 200;
}

/// A shrinkable choice vector for a ReplaySource (RapidCheck shrinks it
/// towards fewer and smaller choices, i.e. towards simpler instances).
inline support::Choices any_choices() {
  return *rc::gen::container<support::Choices>(rc::gen::inRange<std::uint64_t>(0, 1u << 16));
}

}  // namespace dexrot::props
