// The 'budget' selector: the fewest key frames keeping every joint within a position tolerance.
//
// A segment [a, b] is feasible when, rebuilt from a and b alone (the chosen interpolation), no
// frame between them has a joint further than the tolerance from its original position (after
// FK). Forward greedy: from key a, take the farthest b found feasible, by galloping (lengths g,
// 2g, 4g, … from the previous segment's g) and then bisecting between the last feasible and the
// first infeasible length. Every accepted segment has been checked frame by frame, so the
// tolerance always holds (worst case: every frame a key). When feasibility is closed under taking
// sub-segments the farthest-reach greedy is the exact minimum; real motion is close to that, and
// docs/evaluation.md gives the measured gap to the exact minimum.
#include <cmath>
#include <stdexcept>
#include <string>

#include "eval/interpolator.hpp"
#include "eval/position_error.hpp"
#include "keyframes/selector.hpp"

namespace mocapkf::keyframes {

namespace {

// Checks segments of one clip against the tolerance, through one set of workspaces.
class SegmentChecker {
 public:
  SegmentChecker(const SelectionInput& input, eval::Interpolation interpolation, double tolerance)
      : input_(input),
        interpolator_(input.clip, interpolation),
        fk_(input.clip.skeleton),
        positions_(3, static_cast<Eigen::Index>(input.clip.skeleton.joints.size())),
        row_(static_cast<std::size_t>(input.clip.channels())),
        tolerance_(tolerance),
        in_cm_(input.clip.skeleton.unit_to_cm > 0.0),
        height_(input.height > 0.0 ? input.height : motion::skeleton_height(input.clip.skeleton)) {
    if (!in_cm_ && !(height_ > 0.0))
      throw std::invalid_argument("budget: " + input.clip.source +
                                  " has neither a known length unit nor a skeleton height to scale the tolerance");
  }

  bool feasible(int a, int b) {
    if (b - a < 2) return true;
    interpolator_.set_segment(a, b);
    // The frame that broke the last check is the likeliest to break this one: try it first.
    if (last_failure_ > a && last_failure_ < b && !within(last_failure_)) return false;
    for (int t = a + 1; t < b; ++t) {
      if (t == last_failure_) continue;
      if (!within(t)) {
        last_failure_ = t;
        return false;
      }
    }
    return true;
  }

 private:
  bool within(int t) {
    interpolator_.frame(t, row_.data());
    fk_.frame(row_.data(), positions_);
    const double worst = eval::frame_position_error(positions_, input_.positions.row(t).data()).max;
    // Converted exactly as eval::measure converts pos_max, so a kept tolerance is a reported one.
    const double error = in_cm_ ? eval::length_to_cm(worst, input_.clip.skeleton) : eval::length_to_pct(worst, height_);
    return error <= tolerance_;
  }

  const SelectionInput& input_;
  eval::Interpolator interpolator_;
  motion::ForwardKinematics fk_;
  motion::FramePositions positions_;
  std::vector<double> row_;
  double tolerance_;
  bool in_cm_;
  double height_;
  int last_failure_ = -1;
};

class BudgetSelector final : public Selector {
 public:
  std::string_view name() const override { return "budget"; }
  bool requires_k() const override { return false; }

  std::vector<int> select(const SelectionInput& input, const SelectorParams& params) const override {
    const motion::Clip& clip = input.clip;
    if (!params.budget)
      throw std::invalid_argument("budget: needs a position tolerance (cm, or % of height when the unit is unknown) for " +
                                  clip.source);
    const double tolerance = *params.budget;
    if (!std::isfinite(tolerance) || tolerance < 0.0)
      throw std::invalid_argument("budget: the tolerance " + std::to_string(tolerance) + " must be a finite value ≥ 0");
    const int frames = clip.frames();
    if (frames < 1) throw std::invalid_argument("budget: the clip " + clip.source + " has no frames");
    const auto joints = static_cast<Eigen::Index>(clip.skeleton.joints.size());
    if (input.positions.rows() != frames || input.positions.cols() != 3 * joints)
      throw std::invalid_argument("budget: positions of " + clip.source + " are " + std::to_string(input.positions.rows()) +
                                  " × " + std::to_string(input.positions.cols()) + ", expected " + std::to_string(frames) +
                                  " × " + std::to_string(3 * joints));
    if (frames == 1) return {0};

    SegmentChecker checker(input, params.interpolation, tolerance);
    std::vector<int> keys{0};
    int a = 0;
    int guess = 2;
    while (a < frames - 1) {
      const int remaining = frames - 1 - a;
      int good = 1;  // a segment with nothing inside is always feasible
      int bad = 0;   // 0: no infeasible length seen
      int probe = std::clamp(guess, std::min(2, remaining), remaining);
      while (probe > good) {
        if (checker.feasible(a, a + probe)) {
          good = probe;
          probe = std::min(2 * probe, remaining);
        } else {
          bad = probe;
          break;
        }
      }
      if (bad > 0) {
        while (bad - good > 1) {
          const int mid = good + (bad - good) / 2;
          (checker.feasible(a, a + mid) ? good : bad) = mid;
        }
      }
      a += good;
      keys.push_back(a);
      guess = good;
    }
    return keys;
  }

  nlohmann::json parameters(const SelectorParams& params) const override {
    nlohmann::json j;
    if (params.budget) j["budget"] = *params.budget;
    j["budget_unit"] = "cm, or % of height when the file's unit is unknown";
    j["search"] = "greedy farthest reach";
    return j;
  }
};

}  // namespace

std::unique_ptr<Selector> make_budget_selector() { return std::make_unique<BudgetSelector>(); }

}  // namespace mocapkf::keyframes
