// float_orientation_test - the degenerate orientation triples the exact
// filter is tested on (core/tests/orientation_cases.hpp, checked exactly in
// core/tests/small_rational_test.cpp) defeat plain double: the core's own
// orientation on Point2<double> (float_kernel.hpp), fed each coordinate
// correctly rounded, gets more than a tenth of every family's signs wrong.
// So the exact tests are not vacuous: a filter that only trusted double would
// fail them. Also the filter's own double side (interval_filter.hpp, stage 3):
// each rounded bound steps exactly one double outwards, an exact 0 to
// +-zero_step, so every interval encloses its argument (the filter's signs
// are tested exactly in core/tests/small_rational_test.cpp). Kept here, with
// the other tests on double, so that core/ has no floating point but the
// filter header itself.
#include "float_kernel.hpp"

#include "orientation_cases.hpp"

#include "dexrot/interval_filter.hpp"

#include <gtest/gtest.h>

#include <iostream>

namespace dexrot {
namespace {

Point2<double> rounded(const Point2<Rational>& p) { return {p.x.convert_to<double>(), p.y.convert_to<double>()}; }

TEST(FloatOrientation, DegenerateFamiliesDefeatDouble) {
  for (const auto& family : cases::degenerate_families()) {
    SCOPED_TRACE(family.name);
    int count = 0, wrong = 0;
    for (const auto& k : family.triples()) {
      ASSERT_EQ(orientation(k.a, k.b, k.c), k.sign) << "the family's sign is not mpq's";
      ++count;
      wrong += orientation(rounded(k.a), rounded(k.b), rounded(k.c)) != k.sign;
    }
    std::cout << "[ double   ] " << family.name << ": " << wrong << " of " << count << " signs wrong\n";
    EXPECT_GT(wrong, count / 10) << "the inputs should defeat plain double";
  }
}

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
