#pragma once
// One frame rebuilt from the two key frames around it; shared by reconstruct(), measure() and the
// budget selector so all three see bit-identical values.
#include <array>
#include <optional>
#include <vector>

#include <Eigen/Geometry>

#include "eval/hermite.hpp"
#include "eval/reconstruct.hpp"
#include "eval/rotation_tracks.hpp"
#include "motion/clip.hpp"

namespace mocapkf::eval {

// The values key frames hold and every other frame is rebuilt from: the clip's rotation channels
// unwrapped along time (Raw: the values as stored). O(T · C) to make, so an analysis makes it once
// per clip and hands it to every method that rebuilds the clip (SelectionInput::key_values).
struct KeyValues {
  KeyValues(const motion::Clip& clip, Interpolation interpolation);
  // The same, taking the values from `other` (the same clip's, for another interpolation) when
  // both are unwrapped (neither Raw): one unwrapping per clip for the linear and cubic methods.
  KeyValues(const motion::Clip& clip, Interpolation interpolation, const KeyValues& other);
  Interpolation interpolation;
  motion::ChannelMatrix values;
  // Cubic: every frame's rotation tracks (rotation_track_values of rotation_tracks(skeleton, true)),
  // what their tangents are fitted to; empty otherwise.
  motion::ChannelMatrix rotations;
};

class Interpolator {
 public:
  // Rebuilds from `shared` when it is given and holds this clip's values for this interpolation;
  // otherwise makes its own KeyValues (O(T · C)).
  Interpolator(const motion::Clip& clip, Interpolation interpolation, const KeyValues* shared = nullptr);
  // It may point at its own copy: not copyable, not movable.
  Interpolator(const Interpolator&) = delete;
  Interpolator& operator=(const Interpolator&) = delete;

  // Selects the key frames a < b whose frames in between come next (slerp: their quaternions;
  // cubic: the tangents fitted to frames a … b, O((b − a) · (C + R))).
  void set_segment(int a, int b);
  // Cubic: the segment [a, b] with tangents from moments of its frames carried over from the last
  // call and moved to [a, b] (O((C + R) · frames moved), not O((C + R) · (b − a))). They equal
  // set_segment's up to rounding (relative ~1e-11), so what frame() then rebuilds may only be used
  // to reject a segment beyond a margin far above that (SegmentChecker); never to accept one.
  // `joints` (one flag per joint, or nullptr: all): only the curves of the flagged joints'
  // channels and rotation tracks, what frame_of_joints with the same flags reads; the others are
  // left unfinished. `for_quaternions`: only what frame_of_joints with quaternions reads (not
  // the curves of the channels a quaternion track holds). The moments carry over only between
  // calls with the same flags.
  void estimate_segment(int a, int b, const char* joints = nullptr, bool for_quaternions = false);
  // Frame t (a ≤ t ≤ b) of the current segment into `out` (C values). Allocates nothing.
  void frame(int t, double* out) const;
  // Cubic: frame t with each quaternion track's rotation (unit, at its `first` in a row of
  // rotations()'s width) into `quaternions` instead of Euler angles into `out`: those tracks'
  // channels in `out` are left unfinished. For FK straight from the quaternions
  // (motion::ForwardKinematics with quaternion_joints()), which skips the angles and back.
  // `with_angles`: `out` gets those angles as well, as frame(t, out) gives them. Other
  // interpolations: frame(t, out), `quaternions` untouched.
  void frame(int t, double* out, double* quaternions, bool with_angles = false) const;
  // Cubic: frame(t, out, quaternions, true) without the last step: a quaternion track's channels
  // in `out` hold their own curves, the estimates by which set_euler_angles then picks each
  // rotation's Euler triple (so that a whole clip's are converted at once).
  void frame_with_estimates(int t, double* out, double* quaternions) const;
  // Cubic: every row's quaternion tracks from `quaternions` (rows of rotations()'s width) as Euler
  // angles into the rows of `out`, picked by the estimates those hold: frame_with_estimates then
  // this give frame(t, out)'s values bit for bit, in loops over the rows that vectorise.
  void set_euler_angles(const motion::ChannelMatrix& quaternions, motion::ChannelMatrix& out) const;
  // The same for `rows` rows from `quaternions` (rows of rotations()'s width) into `out` (rows of
  // C values), each row on its own: a clip's rows may go in blocks, to the same bits.
  void set_euler_angles(const double* quaternions, double* out, std::size_t rows) const;
  // The same values as frame() for the channels of the joints with joints[j] != 0 (the others
  // are left unfinished): cubic rebuilds a rotation track only for its joint, the dearest part of
  // a frame, so a check of one joint's chain pays for that chain alone.
  void frame_of_joints(int t, double* out, const char* joints) const;
  // The same as frame(t, out, quaternions) for those joints.
  void frame_of_joints(int t, double* out, double* quaternions, const char* joints) const;

  // The clip's values with rotation channels unwrapped along time (Raw: as stored): what a key frame holds.
  const motion::ChannelMatrix& unwrapped() const { return *values_; }
  // Cubic: every frame's rotation tracks (KeyValues::rotations); empty otherwise.
  const motion::ChannelMatrix& rotations() const { return *rotations_; }

  // Cubic: the current segment's curves. Per channel c, the Hermite from unwrapped()(a, c) to
  // unwrapped()(b, c) with tangents channel_m0[c], channel_m1[c]; per rotation track (tracks()),
  // components k = first … first + size − 1 from rotation_p0[k] to rotation_p1[k] (p1 on p0's side
  // of the sphere) with tangents rotation_m0[k], rotation_m1[k], normalised. Tangents are per unit
  // of s = (t − a) / (b − a). A channel that belongs to a rotation track takes its value from the
  // track; its own curve only picks which of the rotation's Euler triples (in whole turns) it gets.
  struct CubicSegment {
    const double* channel_m0;
    const double* channel_m1;
    const double* rotation_p0;
    const double* rotation_p1;
    const double* rotation_m0;
    const double* rotation_m1;
  };
  CubicSegment cubic_segment() const;
  // The rotation tracks rebuilt on a sphere: slerp's quaternions, or cubic's quaternion and axis tracks.
  const std::vector<RotationTrack>& tracks() const { return tracks_; }
  // Per joint, the first component of its quaternion track in a row of rotations(), or −1 (cubic;
  // all −1 otherwise): the joints frame(t, out, quaternions) gives as quaternions.
  std::vector<int> quaternion_joints(std::size_t joints) const;

 private:
  void set_slerp_segment();
  void set_cubic_segment();
  // The cubic key values and tangents of [a_, b_] from the interior frames' weighted sums, which
  // channel_m*_ and rotation_m*_ hold on entry: of every channel and track, or (estimate_segment)
  // those in estimate_channels_ and estimate_tracks_.
  void finish_cubic_segment(bool estimated = false);
  // Adds (sign +1) or removes (−1) frames from … to of the moments about estimate_a_, in the
  // estimate's columns.
  void move_moments(int from, int to, double sign);
  // The estimate's columns for `joints` (as estimate_segment); false when they are the last call's.
  bool select_estimate_columns(const char* joints, bool for_quaternions);
  // `joints`: as frame_of_joints (nullptr: all); `quaternions`: as frame(t, out, quaternions,
  // with_angles) (nullptr: Euler angles into `out`); `estimates` (with quaternions, without
  // angles): every channel's own curve as well, as frame_with_estimates.
  void cubic_frame(int t, double* out, const char* joints, double* quaternions, bool with_angles,
                   bool estimates = false) const;

  Interpolation interpolation_;
  std::optional<KeyValues> owned_;          // when no shared KeyValues fits
  const motion::ChannelMatrix* values_;     // owned_ or the shared KeyValues' values
  const motion::ChannelMatrix* rotations_;  // owned_ or the shared KeyValues' rotations (cubic)
  std::vector<RotationTrack> tracks_;
  int a_ = 0;
  int b_ = 0;
  // Slerp, per track: the current segment's key rotations (qb_ on qa_'s side of the sphere, so the
  // arc is the shorter one) and the arc's angle and sine: per frame only two sines remain.
  std::vector<Eigen::Quaterniond> qa_, qb_;
  std::vector<double> arc_, arc_sin_;
  // Cubic: the least-squares weights of the current length, the channels' tangents (C each) and
  // the rotation tracks' key components and tangents (R each).
  TangentWeights& weights(int length);  // the cache's weights for this length, made if not held
  // The same for estimate_segment, which reads only the sums and polynomials: many more lengths
  // held (its probes range over many), each a few doubles, the slots made on first use.
  const TangentWeights& estimate_weights(int length);
  static constexpr std::size_t kEstimateWeightSlots = 1024;
  std::vector<TangentWeights> estimate_weight_cache_;
  const TangentWeights* weights_ = nullptr;  // the current segment's
  // Weights by length, direct-mapped: budget's checks come back to the same few lengths, and
  // making them is O(length).
  std::array<TangentWeights, 32> weight_cache_;
  std::vector<double> channel_m0_, channel_m1_;
  std::vector<double> rotation_p0_, rotation_p1_, rotation_m0_, rotation_m1_;
  // estimate_segment: the moments Σ (t − estimate_a_)^j · y_t (j = 0 … 3) of frames
  // estimate_a_ + 1 … estimate_b_ − 1, per value column then rotation component, a column's four
  // side by side (column k at 4k … 4k + 3, k ≥ C for component k − C), so each frame moves them
  // in one vector operation per column.
  std::vector<double> moments_;
  std::vector<int> angle_free_channels_;  // cubic: the channels no quaternion track holds
  std::vector<char> angle_free_;          // per channel: in angle_free_channels_
  std::vector<int> channel_joint_;        // per channel, its joint
  std::size_t joint_count_ = 0;
  // Cubic: how many tracks from the first are quaternion tracks whose components are 4i … 4i + 3
  // (all of them: rotation_tracks puts them first), normalised together in cubic_frame.
  std::size_t leading_quaternions_ = 0;
  // estimate_segment's flags (empty: all joints), their channels, their tracks' components (in
  // rows of rotations()) and their tracks (indices into tracks_).
  std::vector<char> estimate_joints_;
  std::vector<int> estimate_channels_, estimate_components_, estimate_tracks_;
  struct ColumnRun {
    int first;  // a channel, or a component in a row of rotations()
    int count;  // consecutive ones from it
  };
  std::vector<ColumnRun> estimate_channel_runs_, estimate_component_runs_;  // the two lists above, as runs
  bool estimate_all_ = false;                                               // estimate_joints_ meant every joint
  bool estimate_for_quaternions_ = false;                                   // and no channel a quaternion track holds
  bool estimate_selected_ = false;  // the columns above were chosen at least once
  int estimate_a_ = -1;
  int estimate_b_ = -1;
  int estimate_updates_ = 0;  // since the moments were last summed afresh
};

}  // namespace mocapkf::eval
