#include "motion/fk.hpp"

#include <algorithm>
#include <cstring>
#include <stdexcept>
#include <string>

#include "motion/fast_trig.hpp"
#include "motion/quad.hpp"
#include "motion/target_clones.hpp"

namespace mocapkf::motion {

namespace {

// r ← r · R_axis(angle), touching only the two columns the rotation mixes (12 flops instead of a
// 3 × 3 product): the heart of FK's speed.
inline void rotate_columns(Eigen::Matrix3d& r, Axis axis, double degrees) {
  double s, c;
  sincos_degrees(degrees, s, c);
  const int i = (static_cast<int>(axis) + 1) % 3;  // X mixes columns Y, Z; Y mixes Z, X; Z mixes X, Y
  const int j = (static_cast<int>(axis) + 2) % 3;
  const Eigen::Vector3d a = r.col(i);
  const Eigen::Vector3d b = r.col(j);
  r.col(i) = c * a + s * b;
  r.col(j) = c * b - s * a;
}

bool has_bone_axis(const Joint& joint) {
  return !joint.axis.coeffs().isApprox(Eigen::Quaterniond::Identity().coeffs(), 1e-15);
}

}  // namespace

Eigen::Matrix3d local_rotation(const Joint& joint, const double* frame_values) {
  Eigen::Matrix3d r = Eigen::Matrix3d::Identity();
  for (std::uint8_t index : joint.rotation_order)
    rotate_columns(r, axis_of(joint.channels[index]), frame_values[joint.first_channel + index]);
  if (has_bone_axis(joint)) {
    const Eigen::Matrix3d c = joint.axis.toRotationMatrix();
    r = c * r * c.transpose();
  }
  return r;
}

Eigen::Quaterniond local_quaternion(const Joint& joint, const double* frame_values) {
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (std::uint8_t index : joint.rotation_order) {
    const double degrees = frame_values[joint.first_channel + index];
    q = q * axis_quaternion(axis_of(joint.channels[index]), deg_to_rad(degrees));
  }
  return joint.axis * q * joint.axis.conjugate();
}

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton)
    : skeleton_(&skeleton),
      channels_(static_cast<std::size_t>(skeleton.channel_count())),
      plan_(skeleton.joints.size()),
      global_(skeleton.joints.size(), Eigen::Matrix3d::Identity()) {
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    JointPlan& p = plan_[j];
    p.parent = joint.parent;
    p.offset = joint.offset;
    for (std::size_t c = 0; c < joint.channels.size(); ++c)
      if (!is_rotation(joint.channels[c]))
        p.position_column[static_cast<int>(axis_of(joint.channels[c]))] = joint.first_channel + static_cast<int>(c);
    for (std::uint8_t index : joint.rotation_order) {
      if (p.rotations == 3) break;  // a BVH joint lists at most 3 rotations; more would be a reader bug
      p.rotation_column[static_cast<std::size_t>(p.rotations)] = joint.first_channel + index;
      p.rotation_axis[static_cast<std::size_t>(p.rotations)] = axis_of(joint.channels[index]);
      ++p.rotations;
    }
    p.translates = p.position_column[0] >= 0 || p.position_column[1] >= 0 || p.position_column[2] >= 0;
    p.has_axis = has_bone_axis(joint);
    p.axis = joint.axis.toRotationMatrix();
  }
  for (JointPlan& p : plan_) p.leaf = true;
  for (const JointPlan& p : plan_)
    if (p.parent >= 0) plan_[static_cast<std::size_t>(p.parent)].leaf = false;
  for (const JointPlan& p : plan_) {
    slot_of_joint_.push_back(static_cast<int>(slot_column_.size()));
    for (int r = 0; r < p.rotations; ++r) slot_column_.push_back(p.rotation_column[static_cast<std::size_t>(r)]);
  }
  slot_quaternion_.assign(slot_column_.size(), 0);
  for (std::size_t k = 0; k < slot_column_.size(); ++k) every_slot_.push_back(k);
  angle_slots_ = every_slot_;
}

ForwardKinematics::ForwardKinematics(const Skeleton& skeleton, const std::vector<int>& quaternion_first,
                                     std::size_t width)
    : ForwardKinematics(skeleton) {
  quaternion_width_ = width;
  for (std::size_t j = 0; j < plan_.size() && j < quaternion_first.size(); ++j) {
    JointPlan& p = plan_[j];
    // Three rotations make a whole quaternion; fewer keep their angles.
    if (quaternion_first[j] < 0 || p.rotations != 3) continue;
    p.quaternion = quaternion_first[j];
    for (int r = 0; r < p.rotations; ++r) slot_quaternion_[static_cast<std::size_t>(slot_of_joint_[j] + r)] = 1;
  }
  angle_slots_.clear();
  for (const std::size_t k : every_slot_)
    if (!slot_quaternion_[k]) angle_slots_.push_back(k);
}

Eigen::Vector3d ForwardKinematics::joint_position(const double* frame_values, int joint) {
  return joint_position(frame_values, nullptr, joint);
}

Eigen::Vector3d ForwardKinematics::joint_position(const double* frame_values, const double* quaternion_row, int joint) {
  chain_.clear();
  for (int j = joint; j >= 0; j = plan_[static_cast<std::size_t>(j)].parent) chain_.push_back(j);
  Eigen::Matrix3d g = Eigen::Matrix3d::Identity();
  Eigen::Vector3d x = Eigen::Vector3d::Zero();
  for (auto it = chain_.rbegin(); it != chain_.rend(); ++it) {
    const JointPlan& p = plan_[static_cast<std::size_t>(*it)];
    Eigen::Vector3d translation = p.offset;
    for (int axis = 0; axis < 3; ++axis)
      if (p.position_column[static_cast<std::size_t>(axis)] >= 0)
        translation[axis] = frame_values[p.position_column[static_cast<std::size_t>(axis)]];
    if (p.parent < 0) {
      x = translation;
      g = p.has_axis ? p.axis : Eigen::Matrix3d::Identity();
    } else {
      x += g * translation;
      if (p.has_axis) g = g * p.axis;
    }
    if (*it == joint) break;  // its own rotation moves only its children
    if (quaternion_row != nullptr && p.quaternion >= 0) {
      const double* q = quaternion_row + p.quaternion;
      g = g * Eigen::Quaterniond(q[3], q[0], q[1], q[2]).toRotationMatrix();
    } else {
      for (int r = 0; r < p.rotations; ++r)
        rotate_columns(g, p.rotation_axis[static_cast<std::size_t>(r)],
                       frame_values[p.rotation_column[static_cast<std::size_t>(r)]]);
    }
    if (p.has_axis) g = g * p.axis.transpose();
  }
  return x;
}

void ForwardKinematics::frame(const double* frame_values, Eigen::Ref<FramePositions> positions) {
  for (std::size_t j = 0; j < plan_.size(); ++j) {
    const JointPlan& p = plan_[j];
    Eigen::Vector3d translation = p.offset;
    for (int axis = 0; axis < 3; ++axis)
      if (p.position_column[static_cast<std::size_t>(axis)] >= 0)
        translation[axis] = frame_values[p.position_column[static_cast<std::size_t>(axis)]];

    // World rotation = parent's · C · R1 · R2 · R3 · Cᵀ, built in place column by column.
    Eigen::Matrix3d& g = global_[j];
    if (p.parent < 0) {
      positions.col(static_cast<Eigen::Index>(j)) = translation;
      g = p.has_axis ? p.axis : Eigen::Matrix3d::Identity();
    } else {
      const Eigen::Matrix3d& parent = global_[static_cast<std::size_t>(p.parent)];
      positions.col(static_cast<Eigen::Index>(j)) = positions.col(p.parent) + parent * translation;
      g = p.has_axis ? Eigen::Matrix3d(parent * p.axis) : parent;
    }
    for (int r = 0; r < p.rotations; ++r)
      rotate_columns(g, p.rotation_axis[static_cast<std::size_t>(r)],
                     frame_values[p.rotation_column[static_cast<std::size_t>(r)]]);
    if (p.has_axis) g = g * p.axis.transpose();
  }
}

void ForwardKinematics::BlockWorkspace::resize(std::size_t joints, std::size_t slots, std::size_t width) {
  rotation.resize(joints * 9 * width);
  position.resize(joints * 3 * width);
  angle.resize(slots * width);
  sin.resize(slots * width);
  cos.resize(slots * width);
}

// The block kernel below is written on Quads (motion/quad.hpp), so 4-wide lanes() and 64-wide
// clip() agree to the bit. GCC reports its ABI note for a 32-byte vector in the baseline clone
// where the translation unit ends; it does not apply, since a Quad never crosses a call.
#pragma GCC diagnostic ignored "-Wpsabi"

template <std::size_t B>
[[gnu::always_inline]] inline void ForwardKinematics::block(const double* rows, std::size_t columns,
                                                            const double* quaternions, int n, BlockWorkspace& ws,
                                                            double* out) {
  static_assert(B % kQuadLanes == 0, "a block is whole quads of frames");
  // Rotation element (row a, column b) of joint j for block frame i: rotation[(j·9 + 3b + a)·B + i].
  double* const rotation = ws.rotation.data();
  double* const position = ws.position.data();
  // Frames n … filled − 1 pad the last quad: angle 0 and the offsets, computed and ignored.
  const std::size_t frames = static_cast<std::size_t>(n);
  const std::size_t filled = (frames + kQuadLanes - 1) / kQuadLanes * kQuadLanes;

  // Every angle of the block at once: one vectorised sincos pass (none for a joint given as a quaternion).
  const std::vector<std::size_t>& slots = quaternions != nullptr ? angle_slots_ : every_slot_;
  for (const std::size_t k : slots) {
    for (std::size_t i = 0; i < frames; ++i)
      ws.angle[k * B + i] = rows[i * columns + static_cast<std::size_t>(slot_column_[k])];
    for (std::size_t i = frames; i < filled; ++i) ws.angle[k * B + i] = 0.0;
  }
  for (const std::size_t k : slots) {
    for (std::size_t i = 0; i < filled; ++i) {
      const std::size_t u = k * B + i;
      sincos_degrees(ws.angle[u], ws.sin[u], ws.cos[u]);
    }
  }

  double translation[3][B];
  for (std::size_t j = 0; j < plan_.size(); ++j) {
    const JointPlan& p = plan_[j];
    double* g = rotation + j * 9 * B;
    double* x = position + j * 3 * B;
    // A joint without position channels (most) is moved by its offset alone: splatted below.
    if (p.translates || p.parent < 0)
      for (int a = 0; a < 3; ++a) {
        const int column = p.position_column[static_cast<std::size_t>(a)];
        std::size_t i = 0;
        if (column >= 0)
          for (; i < frames; ++i) translation[a][i] = rows[i * columns + static_cast<std::size_t>(column)];
        for (; i < filled; ++i) translation[a][i] = p.offset[a];
      }
    if (p.parent < 0) {
      for (std::size_t a = 0; a < 3; ++a)
#pragma GCC unroll 4
        for (std::size_t i = 0; i < filled; i += kQuadLanes) store_quad(x + a * B + i, load_quad(&translation[a][i]));
      for (std::size_t e = 0; e < 9; ++e) {
        const double value = p.has_axis ? p.axis(static_cast<Eigen::Index>(e % 3), static_cast<Eigen::Index>(e / 3))
                                        : (e % 4 == 0 ? 1.0 : 0.0);
#pragma GCC unroll 4
        for (std::size_t i = 0; i < filled; i += kQuadLanes) store_quad(g + e * B + i, splat_quad(value));
      }
    } else {
      const double* pg = rotation + static_cast<std::size_t>(p.parent) * 9 * B;
      const double* px = position + static_cast<std::size_t>(p.parent) * 3 * B;
      if (p.translates) {
        for (std::size_t a = 0; a < 3; ++a)
#pragma GCC unroll 4
          for (std::size_t i = 0; i < filled; i += kQuadLanes)
            store_quad(x + a * B + i, load_quad(px + a * B + i) +
                                          load_quad(pg + a * B + i) * load_quad(&translation[0][i]) +
                                          load_quad(pg + (3 + a) * B + i) * load_quad(&translation[1][i]) +
                                          load_quad(pg + (6 + a) * B + i) * load_quad(&translation[2][i]));
      } else {  // the same sum with the offset in every lane
        const Quad o0 = splat_quad(p.offset[0]), o1 = splat_quad(p.offset[1]), o2 = splat_quad(p.offset[2]);
        for (std::size_t a = 0; a < 3; ++a)
#pragma GCC unroll 4
          for (std::size_t i = 0; i < filled; i += kQuadLanes)
            store_quad(x + a * B + i, load_quad(px + a * B + i) + load_quad(pg + a * B + i) * o0 +
                                          load_quad(pg + (3 + a) * B + i) * o1 + load_quad(pg + (6 + a) * B + i) * o2);
      }
      if (p.leaf) continue;  // end sites and other leaves: only their position matters
      if (p.has_axis) {      // g = parent · C
        for (std::size_t b = 0; b < 3; ++b)
          for (std::size_t a = 0; a < 3; ++a) {
            const auto column = static_cast<Eigen::Index>(b);
            const Quad c0 = splat_quad(p.axis(0, column)), c1 = splat_quad(p.axis(1, column)),
                       c2 = splat_quad(p.axis(2, column));
#pragma GCC unroll 4
            for (std::size_t i = 0; i < filled; i += kQuadLanes)
              store_quad(g + (3 * b + a) * B + i, load_quad(pg + a * B + i) * c0 +
                                                      load_quad(pg + (3 + a) * B + i) * c1 +
                                                      load_quad(pg + (6 + a) * B + i) * c2);
          }
      }
    }
    // g ← source · R_axis(angle) for each rotation, mixing two columns (see rotate_columns). The
    // first rotation reads the parent's rotation directly, so nothing is copied but the column
    // it leaves alone.
    const double* source = (p.parent < 0 || p.has_axis) ? g : rotation + static_cast<std::size_t>(p.parent) * 9 * B;
    if (quaternions != nullptr && p.quaternion >= 0) {
      // g ← source · M(q), M the rotation matrix of the unit quaternion (x, y, z, w); padding
      // frames take the identity.
      // Each frame's (x, y, z, w) is one quad; four frames' transposed give a quad per component.
      const double* const first = quaternions + static_cast<std::size_t>(p.quaternion);
      const Quad identity{0.0, 0.0, 0.0, 1.0};
      auto frame_quaternion = [&](std::size_t i) {
        return i < frames ? load_quad(first + i * quaternion_width_) : identity;
      };
#pragma GCC unroll 4
      for (std::size_t i = 0; i < filled; i += kQuadLanes) {
        Quad x, y, z, w;
        transpose_quads(frame_quaternion(i), frame_quaternion(i + 1), frame_quaternion(i + 2), frame_quaternion(i + 3),
                        x, y, z, w);
        const Quad one = splat_quad(1.0), two = splat_quad(2.0);
        // M(row, column), column-major as the workspace stores rotations.
        const Quad m[9] = {one - two * (y * y + z * z), two * (x * y + z * w),       two * (x * z - y * w),
                           two * (x * y - z * w),       one - two * (x * x + z * z), two * (y * z + x * w),
                           two * (x * z + y * w),       two * (y * z - x * w),       one - two * (x * x + y * y)};
        Quad f[9];
        for (std::size_t e = 0; e < 9; ++e) f[e] = load_quad(source + e * B + i);
        for (std::size_t b = 0; b < 3; ++b)
          for (std::size_t a = 0; a < 3; ++a)
            store_quad(g + (3 * b + a) * B + i, f[a] * m[3 * b] + f[3 + a] * m[3 * b + 1] + f[6 + a] * m[3 * b + 2]);
      }
    } else if (source != g && p.rotations == 0) {
      std::copy(source, source + 9 * B, g);
    }
    for (int r = 0; r < p.rotations && !(quaternions != nullptr && p.quaternion >= 0); ++r) {
      const std::size_t slot = static_cast<std::size_t>(slot_of_joint_[j] + r);
      const double* s = &ws.sin[slot * B];
      const double* c = &ws.cos[slot * B];
      const int axis = static_cast<int>(p.rotation_axis[static_cast<std::size_t>(r)]);
      const std::size_t ci = static_cast<std::size_t>((axis + 1) % 3);
      const std::size_t cj = static_cast<std::size_t>((axis + 2) % 3);
      const double* from = r == 0 ? source : g;
      if (r == 0 && from != g) {
        const std::size_t kept = 3 * static_cast<std::size_t>(axis) * B;
        for (std::size_t e = 0; e < 3 * B; e += kQuadLanes) store_quad(g + kept + e, load_quad(from + kept + e));
      }
      for (std::size_t a = 0; a < 3; ++a) {
        const double* fi = from + (3 * ci + a) * B;
        const double* fj = from + (3 * cj + a) * B;
        double* gi = g + (3 * ci + a) * B;
        double* gj = g + (3 * cj + a) * B;
#pragma GCC unroll 4
        for (std::size_t i = 0; i < filled; i += kQuadLanes) {
          const Quad vi = load_quad(fi + i), vj = load_quad(fj + i), ci4 = load_quad(c + i), si4 = load_quad(s + i);
          store_quad(gi + i, ci4 * vi + si4 * vj);
          store_quad(gj + i, ci4 * vj - si4 * vi);
        }
      }
    }
    if (p.has_axis) {  // g ← g · Cᵀ
#pragma GCC unroll 4
      for (std::size_t i = 0; i < filled; i += kQuadLanes) {
        Quad m[9];
        for (std::size_t e = 0; e < 9; ++e) m[e] = load_quad(g + e * B + i);
        for (std::size_t b = 0; b < 3; ++b) {
          const auto row = static_cast<Eigen::Index>(b);
          const Quad c0 = splat_quad(p.axis(row, 0)), c1 = splat_quad(p.axis(row, 1)), c2 = splat_quad(p.axis(row, 2));
          for (std::size_t a = 0; a < 3; ++a)
            store_quad(g + (3 * b + a) * B + i, m[a] * c0 + m[3 + a] * c1 + m[6 + a] * c2);
        }
      }
    }
  }
  // The positions (3J rows of B frames) transposed into `out` (a row of 3J per frame), in 4 × 4
  // tiles, then the last rows of fewer than 4 one by one.
  const std::size_t out_columns = 3 * plan_.size();
  const std::size_t tiled = out_columns / 4 * 4;
  for (std::size_t i = 0; i < frames; i += kQuadLanes) {
    const std::size_t lanes = std::min(kQuadLanes, frames - i);
    for (std::size_t e = 0; e < tiled; e += 4) {
      Quad o0, o1, o2, o3;
      transpose_quads(load_quad(position + e * B + i), load_quad(position + (e + 1) * B + i),
                      load_quad(position + (e + 2) * B + i), load_quad(position + (e + 3) * B + i), o0, o1, o2, o3);
      double* row = out + i * out_columns + e;
      store_quad(row, o0);
      if (lanes > 1) store_quad(row + out_columns, o1);
      if (lanes > 2) store_quad(row + 2 * out_columns, o2);
      if (lanes > 3) store_quad(row + 3 * out_columns, o3);
    }
    for (std::size_t k = 0; k < lanes; ++k)
      for (std::size_t e = tiled; e < out_columns; ++e) out[(i + k) * out_columns + e] = position[e * B + i + k];
  }
}

void ForwardKinematics::clip(const ChannelMatrix& values, ClipPositions& positions) {
  clip_rows(values, nullptr, positions);
}

void ForwardKinematics::clip(const ChannelMatrix& values, const ChannelMatrix& quaternions, ClipPositions& positions) {
  if (quaternions.rows() != values.rows() || static_cast<std::size_t>(quaternions.cols()) != quaternion_width_)
    throw std::invalid_argument("forward kinematics: " + std::to_string(quaternions.rows()) + " × " +
                                std::to_string(quaternions.cols()) + " quaternion values for " +
                                std::to_string(values.rows()) + " frames of " + std::to_string(quaternion_width_));
  clip_rows(values, quaternions.data(), positions);
}

void ForwardKinematics::clip_rows(const ChannelMatrix& values, const double* quaternions, ClipPositions& positions) {
  const Eigen::Index joints = joint_count();
  positions.resize(values.rows(), 3 * joints);
  const auto columns = static_cast<std::size_t>(values.cols());
  // A kBlock-wide workspace costs ~10 KB per joint: beyond a few thousand joints (raised read
  // limits) it would dwarf the clip, so such skeletons go kLanes frames at a time, the same
  // arithmetic in a workspace 16 times smaller.
  const std::size_t per_frame = sizeof(double) * (12 * plan_.size() + 3 * slot_column_.size());
  if (per_frame * kBlock > kMaxBlockWorkspaceBytes) {
    std::vector<double> rows(kLanes * columns), out(kLanes * 3 * plan_.size());
    std::vector<double> quaternion_rows(quaternions != nullptr ? kLanes * quaternion_width_ : 0);
    for (Eigen::Index first = 0; first < values.rows(); first += kLanes) {
      const auto n = static_cast<std::size_t>(std::min<Eigen::Index>(kLanes, values.rows() - first));
      std::copy_n(values.data() + static_cast<std::size_t>(first) * columns, n * columns, rows.data());
      if (quaternions != nullptr)
        std::copy_n(quaternions + static_cast<std::size_t>(first) * quaternion_width_, n * quaternion_width_,
                    quaternion_rows.data());
      lanes_block(rows.data(), columns, quaternions != nullptr ? quaternion_rows.data() : nullptr, out.data());
      std::copy_n(out.data(), n * 3 * plan_.size(), positions.row(first).data());
    }
    return;
  }
  clip_workspace_.resize(plan_.size(), slot_column_.size(), kBlock);
  for (Eigen::Index first = 0; first < values.rows(); first += kBlock)
    clip_block(values.data() + static_cast<std::size_t>(first) * columns, columns,
               quaternions != nullptr ? quaternions + static_cast<std::size_t>(first) * quaternion_width_ : nullptr,
               static_cast<int>(std::min<Eigen::Index>(kBlock, values.rows() - first)), positions.row(first).data());
}

void ForwardKinematics::lanes(const double* rows, double* out) { lanes_block(rows, channels_, nullptr, out); }

void ForwardKinematics::lanes(const double* rows, const double* quaternion_rows, double* out) {
  lanes_block(rows, channels_, quaternion_rows, out);
}

// The two entry points of the blocked kernel, each compiled for AVX2 and for the x86-64 baseline
// and picked at load time (like sincos_degrees): the kernel is inlined into both, so a lane of
// lanes() and a row of clip() go through the same instructions' arithmetic.
MOCAPKF_AVX2_CLONES
void ForwardKinematics::clip_block(const double* rows, std::size_t columns, const double* quaternions, int n,
                                   double* out) {
  block<kBlock>(rows, columns, quaternions, n, clip_workspace_, out);
}

MOCAPKF_AVX2_CLONES
void ForwardKinematics::lanes_block(const double* rows, std::size_t columns, const double* quaternions, double* out) {
  // Sized on first use; judged by the positions, which every joint has (a skeleton with no
  // rotation channel has no angles, so their size cannot tell).
  if (lanes_workspace_.position.size() != plan_.size() * 3 * kLanes)
    lanes_workspace_.resize(plan_.size(), slot_column_.size(), kLanes);
  // n is the constant kLanes here: every loop over the frames has a fixed trip count.
  block<kLanes>(rows, columns, quaternions, kLanes, lanes_workspace_, out);
}

ClipPositions forward_kinematics(const Clip& clip) {
  ForwardKinematics fk(clip.skeleton);
  ClipPositions positions;
  fk.clip(clip.values, positions);
  return positions;
}

FramePositions rest_positions(const Skeleton& skeleton) {
  FramePositions positions(3, static_cast<Eigen::Index>(skeleton.joints.size()));
  for (std::size_t j = 0; j < skeleton.joints.size(); ++j) {
    const Joint& joint = skeleton.joints[j];
    positions.col(static_cast<Eigen::Index>(j)) =
        joint.parent < 0 ? joint.offset : Eigen::Vector3d(positions.col(joint.parent) + joint.offset);
  }
  return positions;
}

double skeleton_height(const Skeleton& skeleton) {
  if (skeleton.joints.empty()) return 0.0;
  const FramePositions rest = rest_positions(skeleton);
  return rest.row(1).maxCoeff() - rest.row(1).minCoeff();
}

}  // namespace mocapkf::motion
