#pragma once
// Euler angles of many rotations at once, for a cubic rebuild's every frame: the steps of
// quaternion_to_euler_fast and of the interpolator's choice between a rotation's two Euler
// triples, each in loops over the rotations that vectorise, with the same bits as one by one.
#include <cstddef>

#include "motion/rotation.hpp"

namespace mocapkf::eval {

// quaternion_to_euler_fast of n rotations at once, the same angles bit for bit, in loops over
// the rotations that vectorise (libm's asin or acos stays one call each): rotation t is
// (x[t], y[t], z[t], w[t]), its angles (radians) go to a0[t], a1[t], a2[t]. `scratch`: 2n
// doubles. Outputs and scratch must not overlap the inputs or each other.
void quaternions_to_euler_fast(motion::EulerOrder order, std::size_t n, const double* x, const double* y,
                               const double* z, const double* w, double* a0, double* a1, double* a2, double* scratch);

// Of each rotation's two Euler triples (radians, as quaternions_to_euler_fast gives them: a0,
// a1, a2; the other is (a0 + π, π − a1, a2 + π), or (a0 + π, −a1, a2 + π) for a `proper` order),
// in whole turns nearest the estimate (degrees, e0, e1, e2), the one closer to it, into e0, e1,
// e2: the interpolator's set_euler for n rotations.
void nearest_euler_triples(bool proper, std::size_t n, const double* a0, const double* a1, const double* a2, double* e0,
                           double* e1, double* e2);

}  // namespace mocapkf::eval
