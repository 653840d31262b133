// 'budget-exact' and the exact least-position-error key set: the references the fast selectors
// are measured against.
#include "keyframes/exact.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/angles.hpp"
#include "eval/interpolator.hpp"
#include "eval/position_error.hpp"
#include "keyframes/frame_sets.hpp"
#include "keyframes/least_eq2.hpp"
#include "keyframes/optimal.hpp"
#include "keyframes/segment_check.hpp"

namespace mocapkf::keyframes::exact {

std::vector<int> shortest_key_path(SegmentChecker& checker, const std::vector<int>& candidates,
                                   const std::vector<std::size_t>& last_end, int give_up) {
  const std::size_t n = candidates.size();
  if (n == 0 || last_end.size() != n)
    throw std::invalid_argument("shortest_key_path: " + std::to_string(n) + " candidates with " +
                                std::to_string(last_end.size()) + " segment ends");
  constexpr std::size_t kNone = static_cast<std::size_t>(-1);
  // Breadth first: every candidate gets the fewest keys that reach it the first time a segment
  // reaches it, so later starts skip it.
  std::vector<std::size_t> parent(n, kNone);
  std::vector<std::size_t> layer{0}, next;
  parent[0] = 0;
  while (parent[n - 1] == kNone) {
    if (layer.empty()) return {};
    next.clear();
    for (const std::size_t i : layer) {
      int misses = 0;
      for (std::size_t j = i + 1; j <= std::min(n - 1, last_end[i]); ++j) {
        if (parent[j] != kNone) continue;
        if (!checker.feasible(candidates[i], candidates[j])) {
          if (++misses == give_up) break;
          continue;
        }
        misses = 0;
        parent[j] = i;
        next.push_back(j);
      }
    }
    std::sort(next.begin(), next.end());
    layer.swap(next);
  }
  std::vector<int> keys;
  for (std::size_t j = n - 1; j != 0; j = parent[j]) keys.push_back(candidates[j]);
  keys.push_back(candidates[0]);
  std::reverse(keys.begin(), keys.end());
  return keys;
}

std::vector<int> fewest_keys(const SelectionInput& input, eval::Interpolation interpolation, double tolerance,
                             int max_segment, long long* frames_checked) {
  const int frames = input.clip.frames();
  if (frames == 1) return {0};
  const int longest = max_segment > 0 ? std::min(max_segment, frames - 1) : frames - 1;
  SegmentChecker checker(input, interpolation, tolerance);
  // Every frame a candidate; segments of length 1 always pass, so the end is reached.
  std::vector<int> candidates(static_cast<std::size_t>(frames));
  std::vector<std::size_t> last_end(candidates.size());
  for (int t = 0; t < frames; ++t) {
    candidates[static_cast<std::size_t>(t)] = t;
    last_end[static_cast<std::size_t>(t)] = static_cast<std::size_t>(std::min(frames - 1, t + longest));
  }
  std::vector<int> keys = shortest_key_path(checker, candidates, last_end);
  if (frames_checked) *frames_checked = checker.frames_checked();
  return keys;
}

namespace {

// What both exact DPs below share: their checks (K ≥ 2; K − 1 segments of at most max_segment
// frames cover the clip; errors named `who`), and the optimal DP over segments whose cost is
// Σ frame_cost(t, row) over their inner frames t, `row` the frame rebuilt by `interpolator`.
template <class FrameCost>
std::vector<int> least_rebuild_cost_keys(const char* who, const motion::Clip& clip, int k, int max_segment,
                                         eval::Interpolator& interpolator, FrameCost&& frame_cost) {
  const int frames = clip.frames();
  if (k >= frames) return all_frames(frames);
  if (k < 2) throw std::invalid_argument(std::string(who) + ": K must be at least 2");
  const int longest = std::min(max_segment > 0 ? max_segment : frames - 1, frames - 1);
  if (static_cast<long long>(k - 1) * longest < frames - 1)
    throw std::invalid_argument(std::string(who) + ": segments of " + std::to_string(longest) +
                                " frames cannot cover the clip with K = " + std::to_string(k));
  std::vector<double> row(static_cast<std::size_t>(clip.channels()));
  auto segment_cost = [&](int a, int b) {
    interpolator.set_segment(a, b);
    double sum = 0.0;
    for (int t = a + 1; t < b; ++t) {
      interpolator.frame(t, row.data());
      sum += frame_cost(t, row);
    }
    return sum;
  };
  return least_cost_keys(frames, k, longest, [&](int a, std::vector<double>& cost) {
    for (std::size_t len = 1; len < cost.size(); ++len) cost[len] = segment_cost(a, a + static_cast<int>(len));
  });
}

}  // namespace

std::vector<int> least_position_error_keys(const SelectionInput& input, eval::Interpolation interpolation, int k,
                                           int max_segment) {
  const motion::Clip& clip = input.clip;
  eval::Interpolator interpolator(clip, interpolation);
  motion::ForwardKinematics fk(clip.skeleton);
  motion::FramePositions positions(3, static_cast<Eigen::Index>(clip.skeleton.joints.size()));
  return least_rebuild_cost_keys("least_position_error_keys", clip, k, max_segment, interpolator,
                                 [&](int t, const std::vector<double>& row) {
                                   fk.frame(row.data(), positions);
                                   return eval::frame_position_error(positions, input.positions.row(t).data()).sum;
                                 });
}

std::vector<int> least_eq2_keys(const SelectionInput& input, eval::Interpolation interpolation, int k,
                                int max_segment) {
  const motion::Clip& clip = input.clip;
  eval::check_channel_columns(clip);
  const bool wrap = interpolation != eval::Interpolation::Raw;
  std::vector<char> rotation(static_cast<std::size_t>(clip.channels()), 0);
  for (const motion::Joint& joint : clip.skeleton.joints)
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      rotation[static_cast<std::size_t>(joint.first_channel) + c] = wrap && motion::is_rotation(joint.channels[c]);
  eval::Interpolator interpolator(clip, interpolation, input.key_values);
  return least_rebuild_cost_keys("least_eq2_keys", clip, k, max_segment, interpolator,
                                 [&](int t, const std::vector<double>& row) {
                                   const double* original = clip.values.row(t).data();
                                   double sum = 0.0;
                                   for (std::size_t c = 0; c < row.size(); ++c) {
                                     const double d = row[c] - original[c];
                                     const double e = rotation[c] ? eval::wrap_degrees(d) : d;
                                     sum += e * e;
                                   }
                                   return sum;
                                 });
}

}  // namespace mocapkf::keyframes::exact

namespace mocapkf::keyframes {

void BudgetExact::Settings::validate() const {
  if (budget && (!std::isfinite(*budget) || *budget < 0.0))
    throw std::invalid_argument("budget-exact: the tolerance " + std::to_string(*budget) +
                                " must be a finite value >= 0");
  if (max_segment < 0)
    throw std::invalid_argument("budget-exact: max_segment must be >= 0, got " + std::to_string(max_segment));
}

std::vector<int> BudgetExact::select(const SelectionInput& input, const Request& request, const Settings& settings) {
  return exact::fewest_keys(input, request.interpolation, *settings.budget, settings.max_segment);
}

}  // namespace mocapkf::keyframes
