// test_support.hpp - what the core's unit tests share: rational literals,
// points and polygons from small integers, and the two backends every typed
// test runs on (with readable test names: ".../mpq", ".../cpp").
#pragma once

#include "dexrot/polygon.hpp"

#include <gtest/gtest.h>

#include <string>
#include <type_traits>
#include <utility>
#include <vector>

namespace dexrot {
class SmallRational;
}

namespace dexrot::test {

template <class FT>
FT q(long long n, long long d = 1) {
  return FT(n) / FT(d);
}
template <class FT>
Point2<FT> pt(long long x, long long y) {
  return {FT(x), FT(y)};
}
template <class FT>
ConvexPolygon<FT> poly(std::initializer_list<std::pair<long long, long long>> vs) {
  std::vector<Point2<FT>> v;
  for (auto [x, y] : vs) v.push_back(pt<FT>(x, y));
  return ConvexPolygon<FT>(v);
}

using Fields = ::testing::Types<Rational, CppRational>;

/// gtest names the typed instantiations "mpq", "cpp" and "fast" (SmallRational);
/// cmake/ShortTypedTestNames.cmake turns them into ctest's short names,
/// e.g. RegionsTest.Worked<mpq>.
struct FieldNames {
  template <class T>
  static std::string GetName(int) {
    if constexpr (std::is_same_v<T, Rational>) return "mpq";
    else if constexpr (std::is_same_v<T, CppRational>) return "cpp";
    else if constexpr (std::is_same_v<T, SmallRational>) return "fast";
    else static_assert(!sizeof(T), "FieldNames: name this field type");
  }
};

}  // namespace dexrot::test
