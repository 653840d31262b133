#include "synth/synth.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <random>
#include <stdexcept>
#include <string>

#include "motion/fk.hpp"

namespace mocapkf::synth {

using Quaternion = Eigen::Quaterniond;

std::vector<ClipRecipe> plan_library(int clips, std::int64_t frames_total, std::uint64_t seed, int min_frames,
                                     int max_frames) {
  std::mt19937_64 rng(seed);
  std::lognormal_distribution<double> length(std::log(1270.0), 0.75);
  std::vector<double> raw(static_cast<std::size_t>(std::max(0, clips)));
  for (double& r : raw) r = std::clamp(length(rng), double(min_frames), double(max_frames));
  const double sum = std::accumulate(raw.begin(), raw.end(), 0.0);
  const double scale = (frames_total > 0 && sum > 0) ? double(frames_total) / sum : 1.0;
  std::vector<ClipRecipe> out;
  out.reserve(raw.size());
  for (double r : raw) {
    ClipRecipe c;
    c.frames = std::max(2, static_cast<int>(std::lround(r * scale)));
    c.seed = rng();
    out.push_back(c);
  }
  return out;
}

namespace {

constexpr double kNoiseDeg = 0.05;
constexpr double kMaxBlend = 0.3;
constexpr double kFadeSeconds = 0.5;

// Angle difference brought into [-180, 180]: blends and interpolations go the short way round.
double wrap180(double degrees) { return degrees - 360.0 * std::round(degrees / 360.0); }

// The share of a blend kept for two poses `degrees` apart: all up to 45°, none from 90°
// (smoothly in between), so that a difference crossing ±180° cannot flip the result.
double blend_taper(double degrees) {
  const double a = std::abs(degrees);
  if (a <= 45.0) return 1.0;
  if (a >= 90.0) return 0.0;
  const double x = (90.0 - a) / 45.0;
  return x * x * (3.0 - 2.0 * x);
}

double smoothstep(double x) { return x * x * (3.0 - 2.0 * x); }

// blend_taper for two rotations, from the dot product of their quaternions (|dot| = cos(θ/2)):
// 1 up to θ = 45°, 0 from θ = 90°, smooth in between; no inverse cosine per joint and frame.
double rotation_blend_taper(double dot) {
  constexpr double kAt45 = 0.92387953251128674;  // cos(22.5°)
  constexpr double kAt90 = 0.70710678118654752;  // cos(45°)
  return smoothstep(std::clamp((std::abs(dot) - kAt90) / (kAt45 - kAt90), 0.0, 1.0));
}

// Normalised linear interpolation the short way (adjacent frames: as good as slerp, cheaper).
Quaternion nlerp(const Quaternion& a, const Quaternion& b, double w) {
  const double sign = a.dot(b) < 0.0 ? -1.0 : 1.0;
  Quaternion q;
  q.coeffs() = (1.0 - w) * a.coeffs() + (sign * w) * b.coeffs();
  q.normalize();
  return q;
}

// Spherical interpolation along the arc from a to b as given, the long way if a·b < 0: a fade
// keeps the hemisphere it chose at its start, so it cannot flip when two rotations drifting
// apart pass 180°.
Quaternion slerp_as_given(const Quaternion& a, const Quaternion& b, double w) {
  const double d = std::clamp(a.dot(b), -1.0, 1.0);
  const double theta = std::acos(d);
  const double s = std::sin(theta);
  Quaternion q;
  if (s < 1e-6) {
    q.coeffs() = (1.0 - w) * a.coeffs() + w * b.coeffs();  // (nearly) equal: linear is exact enough
    if (q.coeffs().squaredNorm() < 1e-12) return a;        // exactly opposite: no defined arc
  } else {
    q.coeffs() = (std::sin((1.0 - w) * theta) / s) * a.coeffs() + (std::sin(w * theta) / s) * b.coeffs();
  }
  q.normalize();
  return q;
}

bool euler_triple(const motion::Joint& joint) {
  if (joint.rotation_order.size() != 3) return false;
  const auto axis = [&](int k) {
    return motion::axis_of(joint.channels[joint.rotation_order[static_cast<std::size_t>(k)]]);
  };
  return axis(0) != axis(1) && axis(1) != axis(2) && axis(0) != axis(2);
}

// Of `angles` (degrees, composition order) and, for an Euler triple, its equivalent triple, each
// angle moved by whole turns, the one nearest `previous`.
void nearest_equivalent(double* angles, std::size_t count, bool triple, const double* previous) {
  double best[3] = {0, 0, 0};
  double best_distance = INFINITY;
  for (int candidate = 0; candidate < (triple ? 2 : 1); ++candidate) {
    double trial[3];
    double distance = 0;
    for (std::size_t k = 0; k < count; ++k) {
      const double a = candidate == 0 ? angles[k] : (k == 1 ? 180.0 - angles[k] : angles[k] + 180.0);
      trial[k] = previous[k] + wrap180(a - previous[k]);
      distance += (trial[k] - previous[k]) * (trial[k] - previous[k]);
    }
    if (distance < best_distance) {
      best_distance = distance;
      std::copy(trial, trial + count, best);
    }
  }
  std::copy(best, best + count, angles);
}

// A joint whose rotation is handled as a quaternion: three rotation channels on distinct axes,
// at least one of them animated.
struct RotationJoint {
  int joint = 0;
  int columns[3] = {0, 0, 0};  // in composition order
  motion::EulerOrder order;
  bool blendable = false;  // below the path joint
};

// What each column of the shared channel layout is, and which joint carries the root path.
struct Layout {
  int channels = 0;
  std::size_t joints = 0;
  std::vector<char> rotation;   // per column
  std::vector<char> varying;    // per column: changes in at least one source
  std::vector<char> blendable;  // rotation columns of joints below the path joint
  std::vector<char> as_value;   // per column: interpolated as a value (not by a RotationJoint)
  std::vector<RotationJoint> rotations;
  int path[3] = {-1, -1, -1};    // the path joint's position column per axis (X, Y, Z), or -1
  double extent[3] = {0, 0, 0};  // largest range of each path column over the sources
  // Index into `rotations` of the path joint when the path can be turned about Y: it has an
  // Euler triple, X and Z positions, and no rotating ancestor (its frame is the world's); or -1.
  int turn = -1;
};

Layout layout_of(const SourceSet& sources) {
  const motion::Skeleton& skeleton = sources.clips.front().skeleton;
  Layout l;
  l.channels = skeleton.channel_count();
  l.joints = skeleton.joints.size();
  const auto columns = static_cast<std::size_t>(l.channels);
  l.rotation.assign(columns, 0);
  l.varying.assign(columns, 0);
  l.blendable.assign(columns, 0);
  l.as_value.assign(columns, 1);
  for (const motion::Clip& clip : sources.clips)
    for (int c = 0; c < l.channels; ++c)
      if (clip.values.col(c).maxCoeff() != clip.values.col(c).minCoeff() ||
          clip.values(0, c) != sources.clips.front().values(0, c))
        l.varying[static_cast<std::size_t>(c)] = 1;

  // The path joint: the first joint whose horizontal position moves (CMU: the root; Bandai-Namco:
  // Hips under a fixed joint_Root), else the first joint with position channels.
  int path_joint = -1;
  for (int pass = 0; pass < 2 && path_joint < 0; ++pass)
    for (std::size_t j = 0; j < skeleton.joints.size() && path_joint < 0; ++j) {
      const motion::Joint& joint = skeleton.joints[j];
      for (std::size_t c = 0; c < joint.channels.size(); ++c) {
        const int col = joint.first_channel + static_cast<int>(c);
        if (motion::is_rotation(joint.channels[c])) continue;
        if (pass == 1 ||
            (motion::axis_of(joint.channels[c]) != motion::Axis::Y && l.varying[static_cast<std::size_t>(col)]))
          path_joint = static_cast<int>(j);
      }
    }

  std::vector<char> above_path(skeleton.joints.size(), 0);  // the path joint and its ancestors
  for (int j = path_joint; j >= 0; j = skeleton.joints[static_cast<std::size_t>(j)].parent)
    above_path[static_cast<std::size_t>(j)] = 1;
  bool ancestors_still = true;
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const motion::Joint& joint = skeleton.joints[j];
    bool animated = false;
    for (std::size_t c = 0; c < joint.channels.size(); ++c) {
      const auto col = static_cast<std::size_t>(joint.first_channel) + c;
      if (motion::is_rotation(joint.channels[c])) {
        l.rotation[col] = 1;
        l.blendable[col] = !above_path[j];
        animated = animated || l.varying[col];
        if (above_path[j] && static_cast<int>(j) != path_joint && l.varying[col]) ancestors_still = false;
      } else if (static_cast<int>(j) == path_joint) {
        l.path[static_cast<int>(motion::axis_of(joint.channels[c]))] = static_cast<int>(col);
      }
    }
    // Joints that never move keep their exact values on the value path.
    if (!euler_triple(joint) || !animated) continue;
    RotationJoint r;
    r.joint = static_cast<int>(j);
    r.blendable = !above_path[j];
    for (std::size_t k = 0; k < 3; ++k) {
      r.columns[k] = joint.first_channel + joint.rotation_order[k];
      r.order.axes[k] = motion::axis_of(joint.channels[joint.rotation_order[k]]);
      l.as_value[static_cast<std::size_t>(r.columns[k])] = 0;
    }
    if (static_cast<int>(j) == path_joint) l.turn = static_cast<int>(l.rotations.size());
    l.rotations.push_back(r);
  }
  if (!ancestors_still || l.path[0] < 0 || l.path[2] < 0) l.turn = -1;
  for (int axis = 0; axis < 3; ++axis) {
    if (l.path[axis] < 0) continue;
    for (const motion::Clip& clip : sources.clips) {
      const auto column = clip.values.col(l.path[axis]);
      l.extent[axis] = std::max(l.extent[axis], column.maxCoeff() - column.minCoeff());
    }
  }
  return l;
}

// One frame being built: channel values, and the quaternions of the layout's RotationJoints.
struct Frame {
  std::vector<double> values;
  std::vector<Quaternion> rotations;
  explicit Frame(const Layout& l)
      : values(static_cast<std::size_t>(l.channels), 0.0), rotations(l.rotations.size(), Quaternion::Identity()) {}
};

// The heading of a rotation: the angle of its twist about Y, radians. Turning by δ about Y
// (premultiplying) adds exactly δ.
double heading(const Quaternion& q) { return 2.0 * std::atan2(q.y(), q.w()); }

// A stretch of one source replayed with a time warp, covering output frames [begin, end()), and
// placed on the floor: turned by `turn` about Y around `anchor_source`, which moves to
// `anchor_output`.
struct Segment {
  int clip = 0;  // index into the sources
  int begin = 0;
  int length = 0;
  double start = 0.0;  // source frame at output frame `begin`
  double speed = 1.0;
  double wobble = 0.0;  // relative speed variation, speed · (1 + wobble · sin(2π s / period))
  double period = 1.0;  // output frames
  double turn = 0.0;    // radians about Y
  double anchor_source[3] = {0.0, 0.0, 0.0};
  double anchor_output[3] = {0.0, 0.0, 0.0};

  int end() const { return begin + length; }
  // The integral of the warped speed: the source frame shown at output frame t.
  double source_frame(int t) const {
    const double s = t - begin;
    return start +
           speed * (s + wobble * period / (2.0 * motion::kPi) * (1.0 - std::cos(2.0 * motion::kPi * s / period)));
  }
};

// Everything a stream reads: the sources, their layout and their rotations.
struct Material {
  const SourceSet& sources;
  const Layout& layout;
  const std::vector<std::vector<Quaternion>>& rotations;
};

// Segment parameters; `rate` is the sources' fps / 120, so times are the same in seconds.
Segment draw_segment(const SourceSet& sources, int begin, double rate, int fade, std::mt19937_64& rng) {
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Segment g;
  g.clip = static_cast<int>(rng() % sources.clips.size());
  g.begin = begin;
  g.speed = 0.8 + 0.45 * unit(rng);
  g.wobble = 0.15 * unit(rng);
  g.period = std::max(8.0, (120.0 + 600.0 * unit(rng)) * rate);
  const double wanted = (240.0 + 2160.0 * unit(rng)) * rate;
  const double pick = unit(rng);
  const double last = sources.clips[static_cast<std::size_t>(g.clip)].frames() - 1;
  const double min_length = 3.0 * fade;  // so that at most two segments overlap at any frame
  const auto room = [&](double start) { return (last - start) / g.speed - g.wobble * g.period / motion::kPi; };
  if (room(0.0) < min_length) {  // a short source: play it slower and steadier
    g.wobble = 0.0;
    g.speed = std::min(g.speed, last / min_length);
  }
  g.length = std::max(3 * fade, static_cast<int>(std::floor(std::min(wanted, room(0.0)))));
  const double slack = last - g.speed * (g.length + g.wobble * g.period / motion::kPi);
  g.start = std::max(0.0, slack) * pick;
  return g;
}

// The segment's source frame at output frame t, interpolated between source frames, as is.
void sample_source(const Material& m, const Segment& g, int t, Frame& out) {
  const Layout& l = m.layout;
  const motion::Clip& clip = m.sources.clips[static_cast<std::size_t>(g.clip)];
  const double u = std::clamp(g.source_frame(t), 0.0, double(clip.frames() - 1));
  const int a = std::min(static_cast<int>(u), clip.frames() - 2);
  const double w = u - a;
  const double* ra = clip.values.row(a).data();
  const double* rb = clip.values.row(a + 1).data();
  for (std::size_t c = 0; c < out.values.size(); ++c) {
    const double d = rb[c] - ra[c];
    out.values[c] = ra[c] + w * (l.rotation[c] ? wrap180(d) : d);
  }
  const Quaternion* qa = m.rotations[static_cast<std::size_t>(g.clip)].data() + static_cast<std::size_t>(a) * l.joints;
  const Quaternion* qb = qa + l.joints;
  for (std::size_t r = 0; r < l.rotations.size(); ++r) {
    const auto j = static_cast<std::size_t>(l.rotations[r].joint);
    out.rotations[r] = nlerp(qa[j], qb[j], w);
  }
}

// Turns and moves a sampled frame's path into place.
void place(const Layout& l, const Segment& g, Frame& f) {
  if (l.path[0] >= 0 && l.path[2] >= 0) {
    const double c = std::cos(g.turn), s = std::sin(g.turn);
    double& x = f.values[static_cast<std::size_t>(l.path[0])];
    double& z = f.values[static_cast<std::size_t>(l.path[2])];
    const double dx = x - g.anchor_source[0];
    const double dz = z - g.anchor_source[2];
    x = g.anchor_output[0] + c * dx + s * dz;  // R_y(turn) · (dx, ·, dz)
    z = g.anchor_output[2] - s * dx + c * dz;
  } else {
    for (int axis : {0, 2})
      if (l.path[axis] >= 0)
        f.values[static_cast<std::size_t>(l.path[axis])] += g.anchor_output[axis] - g.anchor_source[axis];
  }
  if (l.turn >= 0 && g.turn != 0.0) {
    Quaternion& q = f.rotations[static_cast<std::size_t>(l.turn)];
    q = motion::axis_quaternion(motion::Axis::Y, g.turn) * q;
  }
}

// Consecutive segments covering [0, frames), each cross-faded into the next over `fade` frames.
// A `placed` stream turns and moves each segment so that the path and heading go on where the
// previous segment was; its first segment starts `offset` away from its source position,
// turned by `first_turn`.
class Stream {
 public:
  Stream(const Material& material, int frames, double rate, int fade, std::mt19937_64& rng, bool placed,
         const double* offset, double first_turn)
      : m_(material),
        fade_(fade),
        placed_(placed),
        old_(material.layout),
        probe_(material.layout),
        difference_(material.layout.as_value.size(), 0.0),
        hemisphere_(material.layout.rotations.size(), 1.0) {
    const Layout& l = m_.layout;
    segments_.push_back(draw_segment(m_.sources, 0, rate, fade, rng));
    if (placed_) {
      Segment& first = segments_.back();
      sample_source(m_, first, 0, probe_);
      for (int axis : {0, 2})
        if (l.path[axis] >= 0) {
          first.anchor_source[axis] = probe_.values[static_cast<std::size_t>(l.path[axis])];
          first.anchor_output[axis] = first.anchor_source[axis] + offset[axis];
        }
      first.turn = l.turn >= 0 ? first_turn : 0.0;
    }
    while (segments_.back().end() < frames) {
      const Segment& previous = segments_.back();
      Segment next = draw_segment(m_.sources, previous.end() - fade, rate, fade, rng);
      if (placed_) place_next(previous, next);
      segments_.push_back(next);
    }
  }

  // The stream's frame t; call with t increasing.
  void frame(int t, Frame& out) {
    while (current_ + 1 < segments_.size() && segments_[current_ + 1].begin <= t) ++current_;
    frame_of(segments_[current_], t, out);
    if (current_ == 0 || t >= segments_[current_ - 1].end()) return;
    frame_of(segments_[current_ - 1], t, old_);
    const bool fade_starts = t == segments_[current_].begin;
    const double w = smoothstep(double(t - segments_[current_].begin + 1) / (fade_ + 1));  // no velocity jumps
    const Layout& l = m_.layout;
    for (std::size_t c = 0; c < out.values.size(); ++c) {
      const double old = old_.values[c];
      double d = out.values[c] - old;
      if (l.rotation[c] && l.as_value[c]) {
        // The short way at the fade's first frame, then continuous: a difference that drifts
        // across ±180° during the fade must not flip the way round.
        d = fade_starts ? wrap180(d) : difference_[c] + wrap180(d - difference_[c]);
        difference_[c] = d;
      }
      out.values[c] = old + w * d;
    }
    for (std::size_t r = 0; r < out.rotations.size(); ++r) {
      // The hemisphere of the new rotation relative to the old, chosen at the fade's start and
      // then kept (each segment's quaternions are sign-continuous).
      if (fade_starts) hemisphere_[r] = old_.rotations[r].dot(out.rotations[r]) < 0.0 ? -1.0 : 1.0;
      Quaternion target;
      target.coeffs() = hemisphere_[r] * out.rotations[r].coeffs();
      out.rotations[r] = slerp_as_given(old_.rotations[r], target, w);
    }
  }

 private:
  void frame_of(const Segment& g, int t, Frame& out) {
    sample_source(m_, g, t, out);
    if (placed_) place(m_.layout, g, out);
  }

  // The next segment goes on from the previous one's path and heading at the frame it starts.
  void place_next(const Segment& previous, Segment& next) {
    const Layout& l = m_.layout;
    frame_of(previous, next.begin, probe_);
    const double old_heading = l.turn >= 0 ? heading(probe_.rotations[static_cast<std::size_t>(l.turn)]) : 0.0;
    for (int axis : {0, 2})
      if (l.path[axis] >= 0) next.anchor_output[axis] = probe_.values[static_cast<std::size_t>(l.path[axis])];
    sample_source(m_, next, next.begin, probe_);
    for (int axis : {0, 2})
      if (l.path[axis] >= 0) next.anchor_source[axis] = probe_.values[static_cast<std::size_t>(l.path[axis])];
    if (l.turn >= 0) next.turn = old_heading - heading(probe_.rotations[static_cast<std::size_t>(l.turn)]);
  }

  const Material& m_;
  int fade_;
  bool placed_;
  std::vector<Segment> segments_;
  std::size_t current_ = 0;
  Frame old_;                       // the fading-out segment's frame
  Frame probe_;                     // scratch for placing segments
  std::vector<double> difference_;  // per value column: new − old angle at the previous fade frame
  std::vector<double> hemisphere_;  // per rotation joint: ±1, the fade's sign for the new rotation
};

std::vector<Quaternion> clip_rotations(const motion::Clip& clip) {
  const std::size_t joints = clip.skeleton.joints.size();
  std::vector<Quaternion> out(static_cast<std::size_t>(clip.frames()) * joints, Quaternion::Identity());
  for (int t = 0; t < clip.frames(); ++t)
    for (std::size_t j = 0; j < joints; ++j) {
      if (clip.skeleton.joints[j].rotation_order.empty()) continue;
      Quaternion& q = out[static_cast<std::size_t>(t) * joints + j];
      q = motion::local_quaternion(clip.skeleton.joints[j], clip.values.row(t).data());
      // Sign-continuous in time (q and −q are one rotation), so replays and fades see smooth paths.
      if (t > 0 && q.dot(out[static_cast<std::size_t>(t - 1) * joints + j]) < 0.0) q.coeffs() = -q.coeffs();
    }
  return out;
}

}  // namespace

bool same_layout(const motion::Skeleton& a, const motion::Skeleton& b) {
  if (a.joints.size() != b.joints.size()) return false;
  for (std::size_t j = 0; j < a.joints.size(); ++j) {
    const motion::Joint& x = a.joints[j];
    const motion::Joint& y = b.joints[j];
    if (x.parent != y.parent || x.end_site != y.end_site || x.channels != y.channels ||
        x.rotation_order != y.rotation_order)
      return false;
  }
  return true;
}

void make_angles_continuous(motion::Clip& clip) {
  for (const motion::Joint& joint : clip.skeleton.joints) {
    const std::size_t count = joint.rotation_order.size();
    if (count == 0 || count > 3) continue;
    std::size_t cols[3];  // rotation columns in composition order
    for (std::size_t k = 0; k < count; ++k)
      cols[k] = static_cast<std::size_t>(joint.first_channel + joint.rotation_order[k]);
    const bool triple = euler_triple(joint);
    double previous[3] = {0, 0, 0};
    for (int t = 0; t < clip.frames(); ++t) {
      double* row = clip.values.row(t).data();
      double angles[3];
      for (std::size_t k = 0; k < count; ++k) angles[k] = row[cols[k]];
      if (t > 0) nearest_equivalent(angles, count, triple, previous);  // frame 0 keeps its own angles
      for (std::size_t k = 0; k < count; ++k) row[cols[k]] = previous[k] = angles[k];
    }
  }
}

std::vector<motion::Clip> split_at_glitches(const motion::Clip& clip, double max_heights_per_second, int min_frames) {
  std::vector<motion::Clip> pieces;
  const double limit = max_heights_per_second * motion::skeleton_height(clip.skeleton) * clip.frame_time;  // per frame
  const motion::ClipPositions p = motion::forward_kinematics(clip);
  const auto keep = [&](int from, int to) {  // frames [from, to)
    if (to - from < std::max(2, min_frames)) return;
    motion::Clip piece = clip;
    piece.values = clip.values.middleRows(from, to - from);
    if (from > 0 || to < clip.frames())
      piece.source = clip.source + " frames " + std::to_string(from) + "-" + std::to_string(to - 1);
    pieces.push_back(std::move(piece));
  };
  int from = 0;
  for (int t = 1; t < clip.frames() && limit > 0; ++t) {
    bool glitch = false;
    for (Eigen::Index j = 0; j + 2 < p.cols() && !glitch; j += 3)
      glitch = (p.row(t).segment<3>(j) - p.row(t - 1).segment<3>(j)).norm() > limit;
    if (!glitch) continue;
    keep(from, t);
    from = t;
  }
  keep(from, clip.frames());
  return pieces;
}

void prepare_rotations(SourceSet& sources) {
  sources.rotations.clear();
  for (const motion::Clip& clip : sources.clips) sources.rotations.push_back(clip_rotations(clip));
}

void check_sources(const SourceSet& sources) {
  if (sources.clips.empty()) throw std::invalid_argument("synthesize: no source clips");
  const motion::Clip& first = sources.clips.front();
  for (const motion::Clip& clip : sources.clips) {
    if (clip.frames() < 2)
      throw std::invalid_argument("synthesize: source " + clip.source + " has fewer than 2 frames");
    if (clip.channels() != first.skeleton.channel_count() || !same_layout(clip.skeleton, first.skeleton))
      throw std::invalid_argument("synthesize: source " + clip.source + " does not share the skeleton of " +
                                  first.source);
  }
  if (!sources.tpose.empty() && static_cast<int>(sources.tpose.size()) != first.channels())
    throw std::invalid_argument("synthesize: the T-pose has " + std::to_string(sources.tpose.size()) +
                                " values, the skeleton " + std::to_string(first.channels()) + " channels");
  if (sources.rotations.empty()) return;
  bool match = sources.rotations.size() == sources.clips.size();
  for (std::size_t i = 0; match && i < sources.clips.size(); ++i)
    match = sources.rotations[i].size() ==
            static_cast<std::size_t>(sources.clips[i].frames()) * first.skeleton.joints.size();
  if (!match)
    throw std::invalid_argument("synthesize: the rotations do not match the source clips (call prepare_rotations)");
}

motion::Clip synthesize_clip(const SourceSet& sources, const ClipRecipe& recipe, bool insert_tpose) {
  check_sources(sources);
  std::vector<std::vector<Quaternion>> computed;
  if (sources.rotations.empty())
    for (const motion::Clip& clip : sources.clips) computed.push_back(clip_rotations(clip));
  const Layout layout = layout_of(sources);
  const Material material{sources, layout, sources.rotations.empty() ? computed : sources.rotations};
  const motion::Clip& model = sources.clips.front();
  const double rate = model.fps() > 0 ? model.fps() / 120.0 : 1.0;
  const int fade = std::max(2, static_cast<int>(std::lround(kFadeSeconds * 120.0 * rate)));
  const int frames = std::max(2, recipe.frames);

  std::mt19937_64 rng(recipe.seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  const double blend = kMaxBlend * unit(rng);
  double offset[3] = {0.0, 0.0, 0.0};
  for (int axis : {0, 2}) offset[axis] = layout.extent[axis] * (unit(rng) - 0.5);
  const double turn = 2.0 * motion::kPi * (unit(rng) - 0.5);
  Stream primary(material, frames, rate, fade, rng, true, offset, turn);
  Stream secondary(material, frames, rate, fade, rng, false, offset, 0.0);
  std::normal_distribution<double> noise(0.0, kNoiseDeg);

  motion::Clip clip;
  clip.skeleton = model.skeleton;
  clip.frame_time = model.frame_time;
  clip.format = model.format;
  const bool tpose = insert_tpose && !sources.tpose.empty();
  const int first = tpose ? 1 : 0;
  clip.values.resize(frames + first, layout.channels);
  Frame mixed(layout), other(layout);
  std::vector<double> previous(layout.rotations.size() * 3, 0.0);  // last written Euler triples
  for (int t = 0; t < frames; ++t) {
    primary.frame(t, mixed);
    secondary.frame(t, other);
    double* row = clip.values.row(t + first).data();
    for (std::size_t c = 0; c < mixed.values.size(); ++c) {
      row[c] = mixed.values[c];
      if (layout.blendable[c] && layout.as_value[c]) {
        const double d = wrap180(other.values[c] - row[c]);
        row[c] += blend * blend_taper(d) * d;
      }
    }
    for (std::size_t r = 0; r < layout.rotations.size(); ++r) {
      const RotationJoint& rj = layout.rotations[r];
      Quaternion q = mixed.rotations[r];
      if (rj.blendable) q = nlerp(q, other.rotations[r], blend * rotation_blend_taper(q.dot(other.rotations[r])));
      // Back to the joint's channels: undo the ASF axis (local = C·M·C⁻¹), then Euler angles.
      const motion::Joint& joint = clip.skeleton.joints[static_cast<std::size_t>(rj.joint)];
      const Eigen::Vector3d e = motion::quaternion_to_euler(joint.axis.conjugate() * q * joint.axis, rj.order);
      double angles[3] = {motion::rad_to_deg(e[0]), motion::rad_to_deg(e[1]), motion::rad_to_deg(e[2])};
      double* last = previous.data() + 3 * r;
      if (t > 0) nearest_equivalent(angles, 3, true, last);  // frame 0: the canonical triple, in ±180°
      for (int k = 0; k < 3; ++k) row[rj.columns[k]] = last[k] = angles[k];
    }
    for (std::size_t c = 0; c < mixed.values.size(); ++c)
      if (layout.rotation[c] && layout.varying[c]) row[c] += noise(rng);
  }
  if (tpose) {
    // cgspeed-style: the sources' T-pose at the first motion frame's root position.
    std::copy(sources.tpose.begin(), sources.tpose.end(), clip.values.row(0).data());
    for (int axis = 0; axis < 3; ++axis)
      if (layout.path[axis] >= 0) clip.values(0, layout.path[axis]) = clip.values(1, layout.path[axis]);
  }
  return clip;
}

}  // namespace mocapkf::synth
