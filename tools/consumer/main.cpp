// The consumer test's program: Lemma 1's motion of a grip on the 3-4-5
// triangle at t = 1/2, exactly, through the installed headers only. Prints the
// pose; check.sh compares it with the oracle's answer for the same query.
#include "dexrot/field.hpp"
#include "dexrot/grip.hpp"

#include <iostream>

int main() {
  using Q = dexrot::Rational;
  dexrot::ConvexPolygon<Q> poly({{Q(0), Q(0)}, {Q(4), Q(0)}, {Q(0), Q(3)}});
  dexrot::Grip<Q> g(poly, 0, 2, {Q(2), Q(0)}, {Q(0), Q(1)});
  dexrot::Pose<Q> pose = g.pose_at(Q(1, 2));
  std::cout << pose.u.x << " " << pose.u.y << " " << pose.R.c << " " << pose.R.s << "\n";
  return 0;
}
