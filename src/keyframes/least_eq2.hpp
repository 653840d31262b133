#pragma once
// The exact least-eq. 2 key set for any interpolation: the reference 'optimal' is measured
// against where its cost is not eq. 2 itself (slerp, cubic). Defined in exact.cpp.
#include <vector>

#include "eval/reconstruct.hpp"
#include "keyframes/method.hpp"

namespace mocapkf::keyframes::exact {

// Exactly k key frames of least eq. 2 error as `measure` reports it for `interpolation` (every
// segment rebuilt by the Interpolator, rotation differences wrapped unless Raw), among sets whose
// gaps are ≤ max_segment (0: any): the optimal DP with each segment's eq. 2 numerator measured,
// O(T · max_segment² · C). Under linear it is 'optimal''s cost; under slerp and cubic, where
// rotations are rebuilt on the sphere and converted back, no closed form gives that numerator,
// so this is the reference for short clips only.
std::vector<int> least_eq2_keys(const SelectionInput& input, eval::Interpolation interpolation, int k, int max_segment);

}  // namespace mocapkf::keyframes::exact
