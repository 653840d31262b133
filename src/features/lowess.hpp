#pragma once
// Lowess: locally weighted linear regression with tricube weights (docs/method.md, step 3), as
// MATLAB's smooth(y, span, 'lowess') computes it on equally spaced samples.
#include <Eigen/Core>

namespace mocapkf::features {

// The span used for a clip of `frames` frames: max(min_span, round(fraction · frames)), made odd
// (an even value is lowered by one) and at most `frames` (at most frames − 1 when that is even).
int lowess_span(int frames, double fraction, int min_span);

// Smooths `y` into `out` (resized to y.size()). Each sample i is the value at i of the weighted
// least-squares line through the `span` samples nearest to it: the window is centred on i and,
// as in MATLAB, shifted (never shrunk) at the ends, so it always holds `span` samples. Weights
// are (1 − (|i − j| / d)³)³ with d the distance from i to the farthest sample of the window.
// span < 3 (or fewer than 3 samples) copies y. O(size · span), no allocation per sample.
void lowess(const Eigen::VectorXd& y, int span, Eigen::VectorXd& out);

}  // namespace mocapkf::features
