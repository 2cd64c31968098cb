// claims_robust - the holding readings of the theorem decided exactly (SPEC 2c,
// 2d; tools/claims/src/claims_robust.cpp): the step map against the
// event simulation, the corrected condition against the survival sets, the
// converses, and the gait against the model,
// on fuzzer-decoded instances (harness.hpp: run_claim_group). Aborts on any
// violated invariant.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::holding_claims_of("claims_robust", {"robust"});
  dexrot::fuzz::run_claim_group("claims_robust", claims, data, size);
  return 0;
}
