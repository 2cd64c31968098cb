// claims_gait.cpp - the four-finger gait of section 2.2 (SPEC 2).
#include "dexrot/support/claim_kit.hpp"

namespace dexrot::support {

std::vector<Claim> gait_claims() { return {}; }

}  // namespace dexrot::support
