// claims_gait - the holding readings of the four-finger gait (section 2.2,
// SPEC 2 row A.four_finger_gait), on fuzzer-decoded triangles and starts
// (harness.hpp: run_claim_group). Aborts on any violated invariant.
//
// The other gait readings (robust_acute, robust_any, exact_acute) fail as
// stated (properties/claims_test.cpp) and must not be listed here. A new
// holding gait reading goes into this list.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::holding_claims_of("claims_gait", {"gait"});
  dexrot::fuzz::run_claim_group("claims_gait", claims, data, size);
  return 0;
}
