#pragma once
// Euler angles, quaternions and matrices for every axis order.
//
// Convention (the BVH one, used everywhere in mocapkf): an EulerOrder {a0, a1, a2} with angles
// (t0, t1, t2) means the matrix R = R_a0(t0) · R_a1(t1) · R_a2(t2), i.e. the product in the order
// the channels are listed. Angles are in radians here; files store degrees and io converts.
#include <array>
#include <cstdint>
#include <string>
#include <string_view>

#include <Eigen/Geometry>

namespace mocapkf::motion {

enum class Axis : std::uint8_t { X = 0, Y = 1, Z = 2 };

struct EulerOrder {
  std::array<Axis, 3> axes{Axis::Z, Axis::Y, Axis::X};
  friend bool operator==(const EulerOrder&, const EulerOrder&) = default;
};

// All 12 orders: the 6 Tait-Bryan (XYZ, XZY, ...) and the 6 proper Euler (XYX, XZX, ...).
const std::array<EulerOrder, 12>& all_euler_orders();
std::string to_string(EulerOrder order);                         // "ZXY"
bool parse_euler_order(std::string_view text, EulerOrder& out);  // "zxy" or "ZXY"; false if invalid

Eigen::Matrix3d axis_rotation(Axis axis, double angle_rad);
Eigen::Quaterniond axis_quaternion(Axis axis, double angle_rad);

Eigen::Matrix3d euler_to_matrix(const Eigen::Vector3d& angles_rad, EulerOrder order);
Eigen::Quaterniond euler_to_quaternion(const Eigen::Vector3d& angles_rad, EulerOrder order);

// Inverse of euler_to_matrix: t1 in [0, pi] for proper orders, [-pi/2, pi/2] for Tait-Bryan,
// t0 and t2 in (-pi, pi]. At gimbal lock t2 is set to 0 and t0 carries the whole rotation.
Eigen::Vector3d matrix_to_euler(const Eigen::Matrix3d& rotation, EulerOrder order);
Eigen::Vector3d quaternion_to_euler(const Eigen::Quaterniond& rotation, EulerOrder order);

// Geodesic angle (radians, in [0, pi]) between two unit quaternions: 2·acos(|<a, b>|).
double quaternion_angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

constexpr double kPi = 3.14159265358979323846;
constexpr double deg_to_rad(double d) { return d * (kPi / 180.0); }
constexpr double rad_to_deg(double r) { return r * (180.0 / kPi); }

}  // namespace mocapkf::motion
