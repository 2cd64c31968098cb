// claims_polygon - the holding readings about whole polygons: containing
// triangles (section 2.3, corrected and "not fewer") and the cycle bound of
// the theorem's iteration, on fuzzer-decoded polygons (harness.hpp:
// run_claim_group). Aborts on any violated invariant.
#include "harness.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const auto claims = dexrot::fuzz::claims_by_label(
      "claims_polygon", {"S2.3.containing_triangle [corrected]", "S2.3.containing_triangle [more_edges_not_fewer]",
                         "T.n_bound [cycle_length]"});
  dexrot::fuzz::run_claim_group("claims_polygon", claims, data, size);
  return 0;
}
