#include "hydroleg/motion/leg_ik.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

FootPose legForwardKinematics(const LegGeometry& g, const LegAngles& q) {
    const Eigen::Matrix3d R_hip = rotZ(q[0]) * rotX(q[1]) * rotY(q[2]);
    const Eigen::Vector3d knee = g.hip_in_pelvis + R_hip * Eigen::Vector3d(0, 0, -g.thigh_m);
    const Eigen::Matrix3d R_shank = R_hip * rotY(q[3]);
    FootPose out;
    out.ankle = knee + R_shank * Eigen::Vector3d(0, 0, -g.shank_m);
    out.R = R_shank * rotZ(q[4]) * rotY(q[5]) * rotX(q[6]);
    return out;
}

LegIkResult legInverseKinematics(const LegGeometry& g, const FootPose& target, double ankle_yaw) {
    LegIkResult out;
    const double L1 = g.thigh_m, L2 = g.shank_m;
    // Hip centre seen from the ankle, in the foot frame.
    const Eigen::Vector3d r = target.R.transpose() * (g.hip_in_pelvis - target.ankle);
    const double C = r.norm();
    double cos_knee = (C * C - L1 * L1 - L2 * L2) / (2 * L1 * L2);
    if (cos_knee > 1.0 || cos_knee < -1.0) {
        out.reachable = false;
        cos_knee = std::clamp(cos_knee, -1.0, 1.0);
    }
    const double knee = std::acos(cos_knee);  // ≥ 0: flexion moves the foot backwards
    // The hip seen from the ankle in the shank frame is v = (vx, 0, vz); the ankle yaw turns it
    // into v', and r = Rx(−roll)·Ry(−pitch)·v', i.e. Ry(−pitch)·v' = Rx(roll)·r.
    const double vx = -L1 * std::sin(knee), vz = L1 * std::cos(knee) + L2;
    const Eigen::Vector3d vp(vx * std::cos(ankle_yaw), -vx * std::sin(ankle_yaw), vz);
    // y rows: v'_y = r_y·cos(roll) − r_z·sin(roll) = ρ·cos(roll + φ), ρ = |(r_y, r_z)|.
    const double rho = std::hypot(r.y(), r.z()), phi = std::atan2(r.z(), r.y());
    const double c = rho > 0 ? std::clamp(vp.y() / rho, -1.0, 1.0) : 0.0;
    // The two roots give w = Rx(roll)·r with opposite w_z; take the one with the hip above the
    // ankle in the pitch joint's frame (w_z ≥ 0), the branch every standing or walking pose is on.
    double ankle_roll = std::remainder(std::acos(c) - phi, 2 * M_PI);
    if ((rotX(ankle_roll) * r).z() < 0) ankle_roll = std::remainder(-std::acos(c) - phi, 2 * M_PI);
    const Eigen::Vector3d w = rotX(ankle_roll) * r;  // = Ry(−pitch)·v'
    // x–z rows: w = Ry(−pitch)·v' turns the angle atan2(x, z) of v' by −pitch.
    const double ankle_pitch =
        std::remainder(std::atan2(vp.x(), vp.z()) - std::atan2(w.x(), w.z()), 2 * M_PI);
    // Remaining rotation is the hip's: R_hip = R_foot · Rx(−roll) · Ry(−pitch) · Rz(−yaw) · Ry(−knee).
    const Eigen::Matrix3d R_hip = target.R * rotX(-ankle_roll) * rotY(-ankle_pitch) *
                                  rotZ(-ankle_yaw) * rotY(-knee);
    const double hip_roll = std::asin(std::clamp(R_hip(2, 1), -1.0, 1.0));
    const double hip_yaw = std::atan2(-R_hip(0, 1), R_hip(1, 1));
    const double hip_pitch = std::atan2(-R_hip(2, 0), R_hip(2, 2));
    out.q = {hip_yaw, hip_roll, hip_pitch, knee, ankle_yaw, ankle_pitch, ankle_roll};
    return out;
}

}  // namespace hydroleg
