// shrink.hpp - deterministic shrinking of a failing case's choice vector.
//
// Generators draw choices from a Source, and choice 0 is always the simplest
// option, so a failing case is shrunk by editing its recorded choices: drop
// the tail, set entries to 0, halve them, decrement them, keeping each edit
// while the case still fails. Same input, same result: corpus regeneration is
// byte-for-byte reproducible.
#pragma once

#include "dexrot/claims/source.hpp"

#include <functional>

namespace dexrot::claims {

/// Returns a locally minimal vector for which `still_fails` is true. `budget`
/// bounds the number of calls to `still_fails`.
Choices shrink_choices(Choices failing, const std::function<bool(const Choices&)>& still_fails,
                       std::size_t budget = 4000);

}  // namespace dexrot::claims
