#include "eval/interpolator.hpp"

#include <algorithm>
#include <cmath>

#include "eval/angles.hpp"

namespace mocapkf::eval {

namespace {

Eigen::Quaterniond channel_quaternion(const std::array<int, 3>& columns, motion::EulerOrder order, const double* row) {
  Eigen::Vector3d radians;
  for (int i = 0; i < 3; ++i) radians[i] = motion::deg_to_rad(row[columns[static_cast<std::size_t>(i)]]);
  return motion::euler_to_quaternion(radians, order);
}

// `degrees` moved by whole turns to the value nearest `reference`.
double nearest_turn(double degrees, double reference) {
  return degrees + 360.0 * std::round((reference - degrees) / 360.0);
}

}  // namespace

KeyValues::KeyValues(const motion::Clip& clip, Interpolation interpolation_)
    : interpolation(interpolation_),
      values(interpolation_ == Interpolation::Raw ? clip.values : unwrap_rotation_channels(clip)) {}

namespace {

bool fits(const KeyValues* shared, const motion::Clip& clip, Interpolation interpolation) {
  return shared && shared->interpolation == interpolation && shared->values.rows() == clip.values.rows() &&
         shared->values.cols() == clip.values.cols();
}

}  // namespace

Interpolator::Interpolator(const motion::Clip& clip, Interpolation interpolation, const KeyValues* shared)
    : values_(fits(shared, clip, interpolation) ? &shared->values : &owned_),
      owned_(values_ == &owned_ ? KeyValues(clip, interpolation).values : motion::ChannelMatrix()) {
  if (interpolation != Interpolation::Slerp) return;
  for (const motion::Joint& joint : clip.skeleton.joints) {
    if (joint.rotation_order.size() != 3 || joint.rotation_channel_count() != 3) continue;
    SlerpJoint s;
    bool valid = true;
    for (std::size_t i = 0; i < 3; ++i) {
      const std::uint8_t index = joint.rotation_order[i];
      if (index >= joint.channels.size() || !motion::is_rotation(joint.channels[index])) valid = false;
      if (!valid) break;
      s.columns[i] = joint.first_channel + index;
      s.order.axes[i] = motion::axis_of(joint.channels[index]);
    }
    // Two equal neighbouring axes (X X Y) are no Euler order: such a joint stays linear.
    if (!valid || s.order.axes[0] == s.order.axes[1] || s.order.axes[1] == s.order.axes[2]) continue;
    slerp_joints_.push_back(s);
  }
  qa_.resize(slerp_joints_.size());
  qb_.resize(slerp_joints_.size());
  arc_.resize(slerp_joints_.size());
  arc_sin_.resize(slerp_joints_.size());
}

void Interpolator::set_segment(int a, int b) {
  a_ = a;
  b_ = b;
  for (std::size_t j = 0; j < slerp_joints_.size(); ++j) {
    qa_[j] = channel_quaternion(slerp_joints_[j].columns, slerp_joints_[j].order, values_->row(a).data());
    qb_[j] = channel_quaternion(slerp_joints_[j].columns, slerp_joints_[j].order, values_->row(b).data());
    double cosine = qa_[j].dot(qb_[j]);
    if (cosine < 0.0) {
      qb_[j].coeffs() = -qb_[j].coeffs();
      cosine = -cosine;
    }
    arc_[j] = std::acos(std::min(1.0, cosine));
    arc_sin_[j] = std::sin(arc_[j]);
  }
}

void Interpolator::frame(int t, double* out) const {
  const Eigen::Index channels = values_->cols();
  const double* ra = values_->row(a_).data();
  const double* rb = values_->row(b_).data();
  if (t == a_ || t == b_) {
    const double* r = t == a_ ? ra : rb;
    for (Eigen::Index c = 0; c < channels; ++c) out[c] = r[c];
    return;
  }
  const double w = static_cast<double>(t - a_) / static_cast<double>(b_ - a_);
  for (Eigen::Index c = 0; c < channels; ++c) out[c] = (1.0 - w) * ra[c] + w * rb[c];

  for (std::size_t j = 0; j < slerp_joints_.size(); ++j) {
    const SlerpJoint& s = slerp_joints_[j];
    Eigen::Quaterniond q;
    if (arc_sin_[j] > 1e-9) {
      const double wa = std::sin((1.0 - w) * arc_[j]) / arc_sin_[j];
      const double wb = std::sin(w * arc_[j]) / arc_sin_[j];
      q.coeffs() = wa * qa_[j].coeffs() + wb * qb_[j].coeffs();
    } else {  // (nearly) the same rotation at both keys: the chord is the arc
      q.coeffs() = (1.0 - w) * qa_[j].coeffs() + w * qb_[j].coeffs();
    }
    const Eigen::Vector3d e = motion::quaternion_to_euler(q, s.order);
    // Every rotation has a second Euler triple: (t0 + π, π − t1, t2 + π) for Tait-Bryan orders,
    // (t0 + π, −t1, t2 + π) for proper ones. Of the two, in whole turns nearest the linear estimate
    // (out[]), keep the closer, so the curve stays on the branch the file's curves use.
    const bool proper = s.order.axes[0] == s.order.axes[2];
    const std::array<Eigen::Vector3d, 2> candidates{
        Eigen::Vector3d(motion::rad_to_deg(e[0]), motion::rad_to_deg(e[1]), motion::rad_to_deg(e[2])),
        Eigen::Vector3d(motion::rad_to_deg(e[0]) + 180.0,
                        proper ? -motion::rad_to_deg(e[1]) : 180.0 - motion::rad_to_deg(e[1]),
                        motion::rad_to_deg(e[2]) + 180.0)};
    Eigen::Vector3d best;
    double best_distance = 0.0;
    for (std::size_t k = 0; k < candidates.size(); ++k) {
      Eigen::Vector3d v;
      double distance = 0.0;
      for (int i = 0; i < 3; ++i) {
        const double linear = out[s.columns[static_cast<std::size_t>(i)]];
        v[i] = nearest_turn(candidates[k][i], linear);
        distance += (v[i] - linear) * (v[i] - linear);
      }
      if (k == 0 || distance < best_distance) {
        best = v;
        best_distance = distance;
      }
    }
    for (int i = 0; i < 3; ++i) out[s.columns[static_cast<std::size_t>(i)]] = best[i];
  }
}

}  // namespace mocapkf::eval
