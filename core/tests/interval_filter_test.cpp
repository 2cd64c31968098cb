// interval_filter_test.cpp - the outward steps of the interval filter
// (interval_filter.hpp, stage 3): each rounded bound moves exactly one double
// outwards, and an exact 0 to +-zero_step, so every interval encloses its
// argument. The one test file of core/ with floating point, exempted by name
// in tools/check_layers.sh beside the header it tests; the filter's signs are
// tested exactly in small_rational_test.cpp (FilteredOrientation).
#include "dexrot/interval_filter.hpp"

#include <gtest/gtest.h>

namespace dexrot {
namespace {

TEST(FilteredOrientation, OutwardStepsEncloseTheirArgument) {
  using filter_detail::widen_down;
  using filter_detail::widen_up;
  for (double r : {1.0, -1.0, 0x1p-54, -0x1p110, 3.5, -0.75}) {
    EXPECT_GT(widen_up(r), r);
    EXPECT_LT(widen_down(r), r);
    EXPECT_EQ(widen_up(widen_down(r)), r);  // exactly one double away
  }
  EXPECT_EQ(widen_up(0.0), filter_detail::zero_step);
  EXPECT_EQ(widen_up(-0.0), filter_detail::zero_step);
  EXPECT_EQ(widen_down(0.0), -filter_detail::zero_step);
  EXPECT_EQ(widen_down(-0.0), -filter_detail::zero_step);
}

}  // namespace
}  // namespace dexrot
