// Test main for the property suites: DEXROT_CASES sets RapidCheck's
// max_success (unless RC_PARAMS is given) so one knob sizes every suite.
#include "props.hpp"

#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  if (!std::getenv("RC_PARAMS"))
    setenv("RC_PARAMS", ("max_success=" + std::to_string(dexrot::props::case_count())).c_str(), 1);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
