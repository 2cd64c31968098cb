// pose.hpp - a rigid motion body -> plane, x -> R x + u (SPEC 1, "Pose").
#pragma once

#include "dexrot/angle.hpp"

namespace dexrot {

template <class FT>
struct Pose {
  Rotation<FT> R;
  Vec2<FT> u;

  static Pose identity() { return {}; }
  Point2<FT> to_plane(const Point2<FT>& body) const { return R.apply(body) + u; }
  Point2<FT> to_body(const Point2<FT>& plane) const { return R.apply_inverse(plane - u); }
  Vec2<FT> direction_to_plane(const Vec2<FT>& body_dir) const { return R.apply(body_dir); }
  Line2<FT> line_to_plane(const Line2<FT>& body) const {
    return {to_plane(body.point), direction_to_plane(body.dir)};
  }
};

}  // namespace dexrot
