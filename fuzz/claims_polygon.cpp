// claims_polygon - the holding readings of the registry group "polygon":
// containing triangles (section 2.3), on fuzzer-decoded polygons (harness.hpp:
// run_claim_group). Aborts on any violated invariant.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::holding_claims_of("claims_polygon", {"polygon"});
  dexrot::fuzz::run_claim_group("claims_polygon", claims, data, size);
  return 0;
}
