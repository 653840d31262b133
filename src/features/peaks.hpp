#pragma once
// Local extrema with MATLAB findpeaks semantics (docs/method.md, step 4).
#include <vector>

#include <Eigen/Core>

namespace mocapkf::features {

// Indices of local maxima: a strict rise, then a strict fall. A flat top counts once, at its
// first sample; the first and last samples are never peaks (so neither is a plateau that runs
// into either end). NaN never compares, so it never rises or falls. O(n).
std::vector<int> find_peaks(const Eigen::VectorXd& y);
// The same for −y (the local minima), without negating a copy.
std::vector<int> find_valleys(const Eigen::VectorXd& y);

// Key-frame candidates: 0, every peak and valley of y, n − 1; sorted and unique.
std::vector<int> extrema_candidates(const Eigen::VectorXd& y);

}  // namespace mocapkf::features
