// claims_events - the holding readings about blocking: regions and distances
// (Definitions 1-2), the corrected Lemma 3 readings, Lemma 5 and the step angle, on
// fuzzer-decoded instances (harness.hpp: run_claim_group). Aborts on any
// violated invariant.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::claims_by_label(
      "claims_events", {"D1.regions [definition1]", "D2.distances [definition2]", "L3.blocking [first_blocked_acute]",
                        "L3.blocking [acute_any_blocked]", "L5.chain [towards_next]", "T.step_angle [sector_angle]"});
  dexrot::fuzz::run_claim_group("claims_events", claims, data, size);
  return 0;
}
