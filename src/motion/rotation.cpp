#include "motion/rotation.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>

namespace mocapkf::motion {

const std::array<EulerOrder, 12>& all_euler_orders() {
  using A = Axis;
  static const std::array<EulerOrder, 12> orders{{
      {{A::X, A::Y, A::Z}},
      {{A::X, A::Z, A::Y}},
      {{A::Y, A::X, A::Z}},
      {{A::Y, A::Z, A::X}},
      {{A::Z, A::X, A::Y}},
      {{A::Z, A::Y, A::X}},
      {{A::X, A::Y, A::X}},
      {{A::X, A::Z, A::X}},
      {{A::Y, A::X, A::Y}},
      {{A::Y, A::Z, A::Y}},
      {{A::Z, A::X, A::Z}},
      {{A::Z, A::Y, A::Z}},
  }};
  return orders;
}

std::string to_string(EulerOrder order) {
  std::string s;
  for (Axis a : order.axes) s.push_back(static_cast<char>('X' + static_cast<int>(a)));
  return s;
}

bool parse_euler_order(std::string_view text, EulerOrder& out) {
  if (text.size() != 3) return false;
  EulerOrder order;
  for (int i = 0; i < 3; ++i) {
    const char c = static_cast<char>(std::toupper(static_cast<unsigned char>(text[i])));
    if (c < 'X' || c > 'Z') return false;
    order.axes[i] = static_cast<Axis>(c - 'X');
  }
  if (order.axes[0] == order.axes[1] || order.axes[1] == order.axes[2]) return false;
  out = order;
  return true;
}

Eigen::Matrix3d axis_rotation(Axis axis, double angle_rad) {
  const double c = std::cos(angle_rad);
  const double s = std::sin(angle_rad);
  Eigen::Matrix3d m;
  switch (axis) {
    case Axis::X: m << 1, 0, 0, 0, c, -s, 0, s, c; break;
    case Axis::Y: m << c, 0, s, 0, 1, 0, -s, 0, c; break;
    case Axis::Z: m << c, -s, 0, s, c, 0, 0, 0, 1; break;
  }
  return m;
}

Eigen::Quaterniond axis_quaternion(Axis axis, double angle_rad) {
  return Eigen::Quaterniond(Eigen::AngleAxisd(angle_rad, Eigen::Vector3d::Unit(static_cast<int>(axis))));
}

Eigen::Matrix3d euler_to_matrix(const Eigen::Vector3d& angles_rad, EulerOrder order) {
  return axis_rotation(order.axes[0], angles_rad[0]) * axis_rotation(order.axes[1], angles_rad[1]) *
         axis_rotation(order.axes[2], angles_rad[2]);
}

Eigen::Quaterniond euler_to_quaternion(const Eigen::Vector3d& angles_rad, EulerOrder order) {
  return axis_quaternion(order.axes[0], angles_rad[0]) * axis_quaternion(order.axes[1], angles_rad[1]) *
         axis_quaternion(order.axes[2], angles_rad[2]);
}

namespace {
// Sign of the permutation (i, j, k) of (0, 1, 2): +1 for cyclic (XYZ, YZX, ZXY), -1 otherwise.
double parity(int i, int j) { return ((j - i + 3) % 3 == 1) ? 1.0 : -1.0; }
}  // namespace

Eigen::Vector3d matrix_to_euler(const Eigen::Matrix3d& m, EulerOrder order) {
  const int i = static_cast<int>(order.axes[0]);
  const int j = static_cast<int>(order.axes[1]);
  const int k2 = static_cast<int>(order.axes[2]);
  const double e = parity(i, j);
  Eigen::Vector3d out;
  if (k2 != i) {
    // Tait-Bryan: R = Ri(a) Rj(b) Rk(c), k the third axis.
    const int k = k2;
    const double sb = std::clamp(e * m(i, k), -1.0, 1.0);
    out[1] = std::asin(sb);
    if (std::abs(sb) < 1.0 - 1e-12) {
      out[0] = std::atan2(-e * m(j, k), m(k, k));
      out[2] = std::atan2(-e * m(i, j), m(i, i));
    } else {  // gimbal lock: only a + c (or a - c) is defined
      out[0] = std::atan2(e * m(k, j), m(j, j));
      out[2] = 0.0;
    }
  } else {
    // Proper Euler: R = Ri(a) Rj(b) Ri(c); k is the remaining axis.
    const int k = 3 - i - j;
    const double cb = std::clamp(m(i, i), -1.0, 1.0);
    out[1] = std::acos(cb);
    if (std::abs(cb) < 1.0 - 1e-12) {
      out[0] = std::atan2(m(j, i), -e * m(k, i));
      out[2] = std::atan2(m(i, j), e * m(i, k));
    } else {
      out[0] = std::atan2(e * m(k, j), m(j, j));
      out[2] = 0.0;
    }
  }
  return out;
}

Eigen::Vector3d quaternion_to_euler(const Eigen::Quaterniond& q, EulerOrder order) {
  return matrix_to_euler(q.normalized().toRotationMatrix(), order);
}

double quaternion_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  const double d = std::min(1.0, std::abs(a.dot(b)));
  return 2.0 * std::acos(d);
}

}  // namespace mocapkf::motion
