// float_kernel.cpp - instantiates the core's templates on double for the
// floating-point foil (see float_kernel.hpp). Nothing else lives here.
#include "float_kernel.hpp"

namespace dexrot {

template struct Vec2<double>;
template struct Rotation<double>;
template struct Pose<double>;
template class ConvexPolygon<double>;
template class Grip<double>;
template struct TrigForm<double>;

template Orientation orientation(const Point2<double>&, const Point2<double>&, const Point2<double>&);
template Rotation<double> rotation_from_half_tangent(const double&);
template double concurrency_determinant(const Line2<double>&, const Line2<double>&, const Line2<double>&);
template Point2<double> tracking_foot(const Grip<double>&, std::size_t, const Pose<double>&);
template double pusher_torque(const Grip<double>&, std::size_t, const Point2<double>&, const Pose<double>&);
template bool force_lines_concurrent(const Grip<double>&, std::size_t, const Point2<double>&, const Pose<double>&);
template std::optional<ParameterInterval<double>> r2_interval(const ConvexPolygon<double>&, long long, long long,
                                                              long long);
template ContactForms<double> contact_forms(const Grip<double>&, std::size_t);

}  // namespace dexrot
