// The typed three-way answers (sign.hpp): Sign's algebra, the CGAL names as
// the same values, sign_of and compare on each number type, and the printed names.
#include "dexrot/sign.hpp"

#include "dexrot/field.hpp"
#include "dexrot/small_rational.hpp"
#include "test_support.hpp"

#include <gtest/gtest.h>

#include <sstream>

using namespace dexrot;

TEST(Sign, AliasesAreTheSameValues) {
  EXPECT_EQ(Orientation::left_turn, Sign::positive);
  EXPECT_EQ(Orientation::collinear, Sign::zero);
  EXPECT_EQ(Orientation::right_turn, Sign::negative);
  EXPECT_EQ(Comparison::larger, Sign::positive);
  EXPECT_EQ(Comparison::equal, Sign::zero);
  EXPECT_EQ(Comparison::smaller, Sign::negative);
}

TEST(Sign, NumbersOppositeAndProduct) {
  const Sign all[] = {Sign::negative, Sign::zero, Sign::positive};
  for (Sign a : all) {
    EXPECT_EQ(to_int(-a), -to_int(a));
    EXPECT_EQ(sign_from_int(to_int(a)), a);
    for (Sign b : all) EXPECT_EQ(to_int(a * b), to_int(a) * to_int(b));
  }
  EXPECT_EQ(to_int(Sign::negative), -1);
  EXPECT_EQ(to_int(Sign::positive), 1);
  EXPECT_EQ(sign_from_int(-7), Sign::negative);
  EXPECT_EQ(sign_from_int(0), Sign::zero);
  EXPECT_EQ(sign_from_int(1LL << 40), Sign::positive);
}

template <class FT>
class SignOf : public ::testing::Test {};
using Fields = ::testing::Types<Rational, CppRational, SmallRational>;
TYPED_TEST_SUITE(SignOf, Fields, test::FieldNames);

TYPED_TEST(SignOf, SignOfAndCompareFollowTheOrder) {
  using FT = TypeParam;
  EXPECT_EQ(sign_of(FT(-3)), Sign::negative);
  EXPECT_EQ(sign_of(FT(0)), Sign::zero);
  EXPECT_EQ(sign_of(FT(FT(1) / FT(7))), Sign::positive);
  EXPECT_EQ(compare(FT(1), FT(2)), Comparison::smaller);
  EXPECT_EQ(compare(FT(2), FT(2)), Comparison::equal);
  EXPECT_EQ(compare(FT(FT(5) / FT(2)), FT(2)), Comparison::larger);
}

TEST(Sign, PrintsItsName) {
  std::ostringstream os;
  os << Sign::negative << ' ' << Orientation::collinear << ' ' << Comparison::larger;
  EXPECT_EQ(os.str(), "negative zero positive");
}
