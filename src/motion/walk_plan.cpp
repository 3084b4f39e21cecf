#include "hydroleg/motion/walk_plan.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

WalkHeadings plannedHeadings(const FootstepPlan& plan, double t) {
    return feetHeadings(footYawAt(plan, true, t), footYawAt(plan, false, t));
}

LegIkResult walkingLegAngle(const LegGeometry& g, double leg_height_m, const Eigen::Vector3d& pelvis,
                            const Eigen::Vector3d& foot, double pelvis_rise_m, double pelvis_yaw, double foot_yaw,
                            const Eigen::Matrix3d* tilt) {
    const double c = std::cos(pelvis_yaw), s = std::sin(pelvis_yaw);
    const double dx = foot.x() - pelvis.x(), dy = foot.y() - pelvis.y();
    FootPose f;
    f.ankle = Eigen::Vector3d(c * dx + s * dy, -s * dx + c * dy,  // in the pelvis's heading
                              g.hip_in_pelvis.z() - leg_height_m + foot.z() - pelvis_rise_m);
    f.R = rotZ(foot_yaw - pelvis_yaw);
    if (tilt) {  // the same ankle and foot, seen from the tilted pelvis
        f.ankle = tilt->transpose() * f.ankle;
        f.R = tilt->transpose() * f.R;
    }
    return legInverseKinematics(g, f);
}

JointTargets walkingLegAngles(const LegGeometry& left, const LegGeometry& right, double leg_height_m,
                              const Eigen::Vector3d& pelvis, const Eigen::Vector3d& left_foot,
                              const Eigen::Vector3d& right_foot, double pelvis_rise_m, const WalkHeadings& yaw) {
    JointTargets out;
    for (const bool is_left : {true, false}) {
        const LegIkResult ik = walkingLegAngle(is_left ? left : right, leg_height_m, pelvis, is_left ? left_foot : right_foot,
                                               pelvis_rise_m, yaw.pelvis, is_left ? yaw.left : yaw.right);
        for (int i = 0; i < kJointsPerLeg; ++i) out.q[(is_left ? 0 : kJointsPerLeg) + i] = ik.q[i];
        (is_left ? out.left_reachable : out.right_reachable) = ik.reachable;
    }
    return out;
}

Eigen::Matrix3d tiltOf(const Eigen::Matrix3d& R, double share) {
    const double roll = std::atan2(R(2, 1), R(2, 2)), pitch = std::asin(std::clamp(-R(2, 0), -1.0, 1.0));
    return rotY(share * pitch) * rotX(share * roll);
}

Eigen::Vector2d hermiteThroughSamples(const std::vector<Eigen::Vector2d>& samples, double T, double t) {
    const int n = int(samples.size()) - 1;
    const double tt = std::clamp(t, 0.0, n * T);
    const int k = std::min(int(std::floor(tt / T)), n - 1);
    const double s = (tt - k * T) / T;
    auto at = [&](int i) { return samples[std::clamp(i, 0, n)]; };
    const Eigen::Vector2d m0 = 0.5 * (at(k + 1) - at(k - 1)), m1 = 0.5 * (at(k + 2) - at(k));
    const double h00 = 2 * s * s * s - 3 * s * s + 1, h10 = s * s * s - 2 * s * s + s,
                 h01 = -2 * s * s * s + 3 * s * s, h11 = s * s * s - s * s;
    return h00 * at(k) + h10 * m0 + h01 * at(k + 1) + h11 * m1;
}

}  // namespace hydroleg
