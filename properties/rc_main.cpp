// Test main for the property suites: DEXROT_CASES sets RapidCheck's
// max_success (unless RC_PARAMS is given) so one knob sizes every suite.
#include <gtest/gtest.h>

#include <cstdlib>
#include <string>

int main(int argc, char** argv) {
  const char* cases = std::getenv("DEXROT_CASES");
  if (!std::getenv("RC_PARAMS"))
    setenv("RC_PARAMS", ("max_success=" + std::string(cases && *cases ? cases : "200")).c_str(), 1);
  testing::InitGoogleTest(&argc, argv);
  return RUN_ALL_TESTS();
}
