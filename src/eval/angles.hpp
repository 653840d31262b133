#pragma once
// Degree arithmetic for rotation channels: wrapping differences and unwrapping curves in time.
#include <cmath>

#include <Eigen/Dense>

#include "motion/clip.hpp"
#include "motion/rotation.hpp"

namespace mocapkf::eval {

// `degrees` moved into (−180, 180] by whole turns.
inline double wrap_degrees(double degrees) {
  // degrees − 360·ceil((degrees − 180) / 360), rounding with the 1.5·2^52 trick instead of a
  // libm call: this runs for every rotation value of every method, so it must inline.
  constexpr double kRound = 6755399441055744.0;
  const double x = (degrees - 180.0) * (1.0 / 360.0);
  double n = (x + kRound) - kRound;  // nearest integer
  n += n < x ? 1.0 : 0.0;            // → ceiling (branch-free, so loops over it vectorise)
  return degrees - 360.0 * n;
}

// std::round(x) (ties away from zero), inline, where std::round is a library call on this target
// (most of a cubic frame's rebuild is these and the Euler angles). Ties must go as std::round's:
// a value exactly half a turn from its reference (170 → −170 through 180) keeps the file's branch.
// One expression of selects, so loops over it vectorise.
inline double round_near(double x) {
  constexpr double kShift = 6755399441055744.0;  // 1.5 · 2^52: adding it leaves no fraction bits
  const double nearest = (x + kShift) - kShift;  // ties to even; exact for |x| < 2^51
  const double rounded = std::abs(x - nearest) == 0.5 ? x + std::copysign(0.5, x) : nearest;
  return std::abs(x) < 0x1p51 ? rounded : x;
}

// `degrees` moved by whole turns to the value nearest `reference`.
inline double nearest_turn(double degrees, double reference) {
  return degrees + 360.0 * round_near((reference - degrees) / 360.0);
}

// std::atan2(y, x) to within about 2 ulp (a rational approximation on reduced arguments, no
// libm call and no table), for the Euler angles of every rebuilt frame: libm's atan2 was most of
// a cubic rebuild's angles. Signed zeros and the quadrants as std::atan2; not for NaN or infinities.
inline double atan2_fast(double y, double x) {
  // Cephes' atan: on |u| <= 0.66 atan(u) = u + u · z · P(z) / Q(z), z = u², to about 1e-16; above
  // 0.66 (up to 1) through atan(t) = π/4 + atan((t − 1) / (t + 1)). The quotient of the smaller
  // magnitude by the larger is in [0, 1]; π/2 − r and π − r undo the swap and the sign of x, with
  // the low bits of π/4 (kMoreBits) carried as Cephes does.
  using motion::kPi;
  constexpr double kMoreBits = 6.123233995736765886130e-17;  // π/2 − double(π/2)
  const double ax = std::abs(x);
  const double ay = std::abs(y);
  const bool swapped = ay > ax;
  const double small = swapped ? ax : ay;
  const double large = swapped ? ay : ax;
  // Selects around the divisions, not divisions in a branch, so that loops over this vectorise
  // (x / 1 = x exactly).
  const bool nonzero = large > 0.0;
  const double t = (nonzero ? small : 0.0) / (nonzero ? large : 1.0);
  const bool high = t > 0.66;
  const double u = (high ? t - 1.0 : t) / (high ? t + 1.0 : 1.0);
  const double z = u * u;
  const double p =
      (((-8.750608600031904122785e-1 * z - 1.615753718733365076637e1) * z - 7.500855792314704667340e1) * z -
       1.228866684490136173410e2) *
          z -
      6.485021904942025371773e1;
  const double q =
      ((((z + 2.485846490142306297962e1) * z + 1.650270098316988542046e2) * z + 4.328810604912902668951e2) * z +
       4.853903996359136964868e2) *
          z +
      1.945506571482613964425e2;
  const double r0 = u * (z * p / q) + u;
  const double r1 = high ? (r0 + 0.5 * kMoreBits) + kPi / 4 : r0;
  const double r2 = swapped ? (kMoreBits - r1) + kPi / 2 : r1;
  const bool negative_x =
      (x < 0.0) | ((x == 0.0) & (std::copysign(1.0, x) < 0.0));  // no branch, no signbit: vectorises
  const double r3 = negative_x ? (2.0 * kMoreBits - r2) + kPi : r2;
  return std::copysign(r3, y);
}

// The Euler angles (radians) of the unit quaternion with coefficients `xyzw` (Eigen's coeffs()
// order) for `order`: motion::quaternion_to_euler's convention and branches (t1 from asin or acos
// as there, gimbal lock alike, the same rotation matrix bit for bit), within a few ulp of it
// (atan2_fast).
Eigen::Vector3d quaternion_to_euler_fast(const double* xyzw, motion::EulerOrder order);

// Throws std::invalid_argument unless the skeleton's channel lists cover exactly the clip's columns.
void check_channel_columns(const motion::Clip& clip);

// The clip's channel values with every rotation channel unwrapped along time: each step from
// frame t − 1 to t becomes the shortest turn (a 179° → −179° step is +2°, so the curve goes on
// to 181°). Rows differ from the stored ones by whole turns only; position channels are copied.
motion::ChannelMatrix unwrap_rotation_channels(const motion::Clip& clip);

}  // namespace mocapkf::eval
