// claims_lemmas - the holding readings of lemmas 1-2, corollaries 1.1 and 2.1
// and the force-closure claim (frictionless and with friction), on fuzzer-decoded instances (harness.hpp:
// run_claim_group). Aborts on any violated invariant.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::claims_by_label(
      "claims_lemmas", {"L1.unique_motion [lemma1]", "L1.concyclic [lemma1]", "L1.printed_u [corrected]",
                        "C1.1.instant_centre [dual_numbers]", "L2.circle [lemma2]", "C2.1.direction [corrected]",
                        "C2.1.rest_iff_concurrent [torque]", "grip.force_closure [k3_never]",
                        "grip.force_closure [k4_sometimes]", "grip.force_closure [with_friction]",
                        "F.two_finger [nguyen]", "F.monotone [critical_switch]", "F.frictionless_limit [mu_zero]"});
  dexrot::fuzz::run_claim_group("claims_lemmas", claims, data, size);
  return 0;
}
