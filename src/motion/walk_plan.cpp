#include "hydroleg/motion/walk_plan.h"

#include <cmath>

namespace hydroleg {

WalkHeadings plannedHeadings(const FootstepPlan& plan, double t) {
    return feetHeadings(footYawAt(plan, true, t), footYawAt(plan, false, t));
}

JointTargets walkingLegAngles(const LegGeometry& left, const LegGeometry& right, double leg_height_m,
                              const Eigen::Vector3d& pelvis, const Eigen::Vector3d& left_foot,
                              const Eigen::Vector3d& right_foot, double pelvis_rise_m, const WalkHeadings& yaw) {
    JointTargets out;
    int base = 0;
    const double c = std::cos(yaw.pelvis), s = std::sin(yaw.pelvis);
    for (const LegGeometry* g : {&left, &right}) {
        const bool is_left = g == &left;
        const Eigen::Vector3d& foot = is_left ? left_foot : right_foot;
        const double dx = foot.x() - pelvis.x(), dy = foot.y() - pelvis.y();
        FootPose f;
        f.ankle = Eigen::Vector3d(c * dx + s * dy, -s * dx + c * dy,  // in the pelvis's heading
                                  g->hip_in_pelvis.z() - leg_height_m + foot.z() - pelvis_rise_m);
        const double relative = (is_left ? yaw.left : yaw.right) - yaw.pelvis;
        f.R = rotZ(relative);
        const LegIkResult ik = legInverseKinematics(*g, f);
        for (int i = 0; i < kJointsPerLeg; ++i) out.q[base + i] = ik.q[i];
        (is_left ? out.left_reachable : out.right_reachable) = ik.reachable;
        base += kJointsPerLeg;
    }
    return out;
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
