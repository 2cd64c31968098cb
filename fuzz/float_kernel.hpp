// float_kernel.hpp - the core's own templates on FT = double, for the
// floating-point foil (float_model.cpp): the same constructions, in the same
// operation order, that the exact core runs on rationals, so the foil cannot
// drift from the core. float_kernel.cpp only instantiates them (target
// dexrot_float_foil); core/ itself has no floating point.
//
// Not here: what needs exact-only number operations. The events' roots are
// surds in the core (Surd<FT>: square-free splits of numerators, no double
// form), so the foil's root finding (sqrt, then the same sign tests) stays
// hand-written in float_model.cpp over the contact forms instantiated here.
#pragma once

#include "dexrot/events.hpp"
#include "dexrot/regions.hpp"
#include "dexrot/tracking.hpp"

#include <cstddef>
#include <optional>

namespace dexrot {

extern template struct Vec2<double>;
extern template struct Rotation<double>;
extern template struct Pose<double>;
extern template class ConvexPolygon<double>;
extern template class Grip<double>;
extern template struct TrigForm<double>;

extern template Orientation orientation(const Point2<double>&, const Point2<double>&, const Point2<double>&);
extern template Rotation<double> rotation_from_half_tangent(const double&);
extern template double concurrency_determinant(const Line2<double>&, const Line2<double>&, const Line2<double>&);
extern template Point2<double> tracking_foot(const Grip<double>&, std::size_t, const Pose<double>&);
extern template double pusher_torque(const Grip<double>&, std::size_t, const Point2<double>&, const Pose<double>&);
extern template bool force_lines_concurrent(const Grip<double>&, std::size_t, const Point2<double>&,
                                            const Pose<double>&);
extern template std::optional<ParameterInterval<double>> r2_interval(const ConvexPolygon<double>&, long long,
                                                                     long long, long long);
extern template ContactForms<double> contact_forms(const Grip<double>&, std::size_t);

}  // namespace dexrot
