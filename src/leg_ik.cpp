#include "hydroleg/leg_ik.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

Eigen::Matrix3d rotX(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitX()).toRotationMatrix();
}
Eigen::Matrix3d rotY(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitY()).toRotationMatrix();
}
Eigen::Matrix3d rotZ(double a) {
    return Eigen::AngleAxisd(a, Eigen::Vector3d::UnitZ()).toRotationMatrix();
}

FootPose legForwardKinematics(const LegGeometry& g, const LegAngles& q) {
    const Eigen::Matrix3d R_hip = rotZ(q[0]) * rotX(q[1]) * rotY(q[2]);
    const Eigen::Vector3d knee = g.hip_in_pelvis + R_hip * Eigen::Vector3d(0, 0, -g.thigh_m);
    const Eigen::Matrix3d R_shank = R_hip * rotY(q[3]);
    FootPose out;
    out.ankle = knee + R_shank * Eigen::Vector3d(0, 0, -g.shank_m);
    out.R = R_shank * rotZ(q[4]) * rotY(q[5]) * rotX(q[6]);
    return out;
}

LegIkResult legInverseKinematics(const LegGeometry& g, const FootPose& target) {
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
    // The hip seen from the ankle in the shank frame is v; the ankle pitch turns v into w, the
    // ankle roll turns w into r.
    const double vx = -L1 * std::sin(knee), vz = L1 * std::cos(knee) + L2;
    // r_y = w_z·sin(roll), r_z = w_z·cos(roll): take the branch |roll| ≤ π/2 (a real ankle's),
    // which leaves w_z negative when the foot is pitched so far that the hip is "below" it.
    double ankle_roll = std::atan2(r.y(), r.z());
    if (ankle_roll > M_PI / 2) ankle_roll -= M_PI;
    if (ankle_roll < -M_PI / 2) ankle_roll += M_PI;
    const double wz = r.y() * std::sin(ankle_roll) + r.z() * std::cos(ankle_roll);
    double ankle_pitch = std::atan2(vx, vz) - std::atan2(r.x(), wz);
    ankle_pitch = std::remainder(ankle_pitch, 2 * M_PI);  // back into (−π, π]
    // Remaining rotation is the hip's: R_hip = R_foot · Rx(−roll) · Ry(−pitch − knee).
    const Eigen::Matrix3d R_hip = target.R * rotX(-ankle_roll) * rotY(-ankle_pitch - knee);
    const double hip_roll = std::asin(std::clamp(R_hip(2, 1), -1.0, 1.0));
    const double hip_yaw = std::atan2(-R_hip(0, 1), R_hip(1, 1));
    const double hip_pitch = std::atan2(-R_hip(2, 0), R_hip(2, 2));
    out.q = {hip_yaw, hip_roll, hip_pitch, knee, 0.0, ankle_pitch, ankle_roll};
    return out;
}

}  // namespace hydroleg
