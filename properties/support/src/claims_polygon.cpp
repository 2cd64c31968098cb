// claims_polygon.cpp - section 2.3: containing triangles (SPEC 2).
#include "dexrot/support/claim_kit.hpp"

namespace dexrot::support {

std::vector<Claim> polygon_claims() { return {}; }

}  // namespace dexrot::support
