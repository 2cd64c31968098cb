// claims_lemmas - the holding readings of lemmas 1-2, corollaries 1.1 and 2.1
// and the force-closure claim (frictionless and with friction), on fuzzer-decoded instances (harness.hpp:
// run_claim_group). Aborts on any violated invariant.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::holding_claims_of("claims_lemmas", {"lemmas", "friction"});
  dexrot::fuzz::run_claim_group("claims_lemmas", claims, data, size);
  return 0;
}
