// Analytic kinematics of one 7-joint leg, in the pelvis frame (x forward, y left, z up).
//
// Chain (docs/architecture.md): hip yaw (z), hip roll (x), hip pitch (y) — three axes through the hip point —
// then the knee (y) a thigh length below, then ankle yaw (z), ankle pitch (y), ankle roll (x)
// — three axes through the ankle point — a shank length below the knee. In the zero pose the
// leg hangs straight down with the foot flat and toes forward.
//
// The foot pose has six degrees of freedom and the leg seven, so the inverse takes the ankle
// yaw as given (the caller decides how the foot's heading is shared between hip and ankle yaw)
// and solves the remaining six joints in closed form: knee from the law of cosines, ankle roll
// and pitch from the hip seen in the foot frame, hip yaw/roll/pitch from the remaining
// rotation (Kajita et al.'s construction, extended by the ankle yaw and derived here for this
// chain's signs).
#pragma once

#include "hydroleg/model/leg_geometry.h"

#include <Eigen/Dense>
#include <array>
#include <cmath>

namespace hydroleg {

/// Leg joint vector in chain order: hip yaw, hip roll, hip pitch, knee, ankle yaw, pitch, roll.
using LegAngles = std::array<double, 7>;

/// Pose of the ankle-joint frame (attached to the foot) in the pelvis frame.
struct FootPose {
    Eigen::Vector3d ankle{0, 0, 0};
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();
};

FootPose legForwardKinematics(const LegGeometry& g, const LegAngles& q);

struct LegIkResult {
    LegAngles q{};
    bool reachable = true;  ///< false if the ankle was out of reach and the knee was clamped
};

/// Inverse of legForwardKinematics for a given ankle yaw [rad]. Out-of-reach targets clamp the
/// knee to straight (or to fully folded) and report reachable = false.
LegIkResult legInverseKinematics(const LegGeometry& g, const FootPose& target,
                                 double ankle_yaw = 0.0);

/// Rotations about the frame's x, y and z axes, written out (Eigen's general axis-angle form
/// puts (1 − cos a) + cos a on the axis's diagonal, not 1, and costs four times as much).
inline Eigen::Matrix3d rotX(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return (Eigen::Matrix3d() << 1, 0, 0, 0, c, -s, 0, s, c).finished();
}
inline Eigen::Matrix3d rotY(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return (Eigen::Matrix3d() << c, 0, s, 0, 1, 0, -s, 0, c).finished();
}
inline Eigen::Matrix3d rotZ(double a) {
    const double c = std::cos(a), s = std::sin(a);
    return (Eigen::Matrix3d() << c, -s, 0, s, c, 0, 0, 0, 1).finished();
}

}  // namespace hydroleg
