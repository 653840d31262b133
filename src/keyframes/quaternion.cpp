// Quaternion distance (the paper's third baseline): key frames evenly spaced along the
// cumulative joint-rotation distance, so fast stretches get more of them.
#include "keyframes/quaternion.hpp"

#include <algorithm>
#include <stdexcept>

#include "keyframes/frame_sets.hpp"
#include "motion/fk.hpp"
#include "motion/rotation.hpp"

namespace mocapkf::keyframes {

namespace quaternion {

Eigen::VectorXd pose_steps(const motion::Clip& clip) {
  const int frames = clip.frames();
  Eigen::VectorXd steps = Eigen::VectorXd::Zero(std::max(frames, 0));
  std::vector<const motion::Joint*> rotating;
  for (const motion::Joint& j : clip.skeleton.joints)
    if (!j.rotation_order.empty()) rotating.push_back(&j);
  if (frames < 2 || rotating.empty()) return steps;

  std::vector<Eigen::Quaterniond> previous(rotating.size());
  for (std::size_t j = 0; j < rotating.size(); ++j)
    previous[j] = motion::local_quaternion(*rotating[j], clip.values.row(0).data());
  for (int t = 1; t < frames; ++t) {
    const double* values = clip.values.row(t).data();
    double sum = 0.0;
    for (std::size_t j = 0; j < rotating.size(); ++j) {
      const Eigen::Quaterniond q = motion::local_quaternion(*rotating[j], values);
      sum += motion::quaternion_angle(q, previous[j]);
      previous[j] = q;
    }
    steps[t] = sum;
  }
  return steps;
}

std::vector<int> arc_length_frames(const Eigen::VectorXd& steps, int k) {
  const auto frames = static_cast<int>(steps.size());
  if (frames <= 2 || k >= frames) return all_frames(frames);
  Eigen::VectorXd cumulative(frames);
  double running = 0.0;
  for (int t = 0; t < frames; ++t) cumulative[t] = running += steps[t];
  const double total = cumulative[frames - 1];
  if (!(total > 0.0)) return uniform_frames(frames, k);

  std::vector<char> taken(static_cast<std::size_t>(frames), 0);
  taken.front() = taken.back() = 1;
  std::vector<int> keys{0, frames - 1};
  int t = 0;
  for (int m = 1; m <= k - 2; ++m) {
    const double target = total * m / (k - 1);
    while (t < frames - 1 && cumulative[t] < target) ++t;  // targets ascend: one pass overall
    int f = -1;
    for (int d = 0; f < 0; ++d) {  // nearest free frame; k − 2 ≤ frames − 2 leaves one
      if (t + d < frames && !taken[static_cast<std::size_t>(t + d)])
        f = t + d;
      else if (t - d >= 0 && !taken[static_cast<std::size_t>(t - d)])
        f = t - d;
    }
    taken[static_cast<std::size_t>(f)] = 1;
    keys.push_back(f);
  }
  std::sort(keys.begin(), keys.end());
  return keys;
}

}  // namespace quaternion

std::vector<int> Quaternion::select(const SelectionInput& input, const Request& request, const Settings&) {
  return quaternion::arc_length_frames(quaternion::pose_steps(input.clip), *request.k);
}

}  // namespace mocapkf::keyframes
