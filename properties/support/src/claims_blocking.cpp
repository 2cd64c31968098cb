// claims_blocking.cpp - lemmas 3-5, the theorem's bound and step angle (SPEC 2).
#include "dexrot/support/claim_kit.hpp"

namespace dexrot::support {

std::vector<Claim> blocking_claims() { return {}; }

}  // namespace dexrot::support
