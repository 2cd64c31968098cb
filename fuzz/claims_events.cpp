// claims_events - the holding readings of the registry group "blocking": regions and
// distances (Definitions 1-2), Lemmas 3-5, the step angle and the cycle bound, on
// fuzzer-decoded instances (harness.hpp: run_claim_group). Aborts on any
// violated invariant.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::holding_claims_of("claims_events", {"blocking"});
  dexrot::fuzz::run_claim_group("claims_events", claims, data, size);
  return 0;
}
