// What the fixed walk (ground_walking.h) and the adaptive one (adaptive_walking.h) compute alike
// from their plans: the legs' angles for a pelvis and two feet, the pelvis between its 5 ms
// samples, and the plan's rates and accelerations by central differences for the feed-forward.
#pragma once

#include "hydroleg/motion/leg_ik.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/motion/walking_pattern.h"

#include <Eigen/Core>

#include <algorithm>
#include <array>
#include <vector>

namespace hydroleg {

/// The headings about +z of the pelvis and the feet, in plan [rad].
struct WalkHeadings {
    double pelvis = 0, left = 0, right = 0;
};

/// The feet's headings, and the pelvis keeping their mean.
inline WalkHeadings feetHeadings(double left, double right) { return {0.5 * (left + right), left, right}; }

/// The headings a footstep plan asks at time t (pelvisYawAt, footYawAt).
WalkHeadings plannedHeadings(const FootstepPlan& plan, double t);

/// The joint targets that put the ankles at `left_foot`, `right_foot` (plan x, y and the height
/// above the stance floor) under a level pelvis at `pelvis` whose height is `pelvis_rise_m` over
/// its start, the legs' hip-to-ankle height `leg_height_m` when both are 0, with the pelvis and
/// the feet turned to `yaw` (the hip yaw takes a foot's heading relative to the pelvis; the ankle
/// yaw stays 0).
JointTargets walkingLegAngles(const LegGeometry& left, const LegGeometry& right, double leg_height_m,
                              const Eigen::Vector3d& pelvis, const Eigen::Vector3d& left_foot,
                              const Eigen::Vector3d& right_foot, double pelvis_rise_m = 0.0,
                              const WalkHeadings& yaw = {});

/// One leg of walkingLegAngles, its foot turned to foot_yaw under a pelvis turned to pelvis_yaw.
/// With `tilt` (the pelvis's roll and pitch: its frame → the level frame of its heading) the leg
/// puts the ankle where the plan has it in the world under a pelvis so tilted, not where it would
/// be under a level one; without it the pelvis is level.
LegIkResult walkingLegAngle(const LegGeometry& g, double leg_height_m, const Eigen::Vector3d& pelvis,
                            const Eigen::Vector3d& foot, double pelvis_rise_m, double pelvis_yaw, double foot_yaw,
                            const Eigen::Matrix3d* tilt = nullptr);

/// The roll and pitch of an orientation (body → world) as a rotation in its heading's level
/// frame: R = Rz(yaw)·Ry(pitch)·Rx(roll) gives Ry(pitch)·Rx(roll), scaled to share·roll, share·pitch.
Eigen::Matrix3d tiltOf(const Eigen::Matrix3d& R, double share = 1.0);

/// The cubic Hermite through samples taken every `sample_s` from t = 0, slopes by central
/// differences (C¹ between samples), at t clamped to the samples' span.
Eigen::Vector2d hermiteThroughSamples(const std::vector<Eigen::Vector2d>& samples, double sample_s, double t);

/// A plan's rates and accelerations at motion time t by central differences over ±1 ms:
/// `angles(τ)` the joint targets, `pelvis(τ)` the pelvis origin, `now` what targets(t) returned,
/// `share` the feet's support shares. Standing still before the motion (t ≤ 0) only the shares.
template <class Angles, class Pelvis>
PlannedMotion plannedByDifferences(double t, const JointTargets& now, const std::array<double, 2>& share,
                                   const Angles& angles, const Pelvis& pelvis) {
    PlannedMotion out;
    out.share = share;
    if (t <= 0) return out;
    constexpr double h = 1e-3;
    const JointTargets before = angles(std::max(t - h, 0.0)), after = angles(t + h);
    for (int i = 0; i < kNumJoints; ++i) {
        out.rate[i] = (after.q[i] - before.q[i]) / (2 * h);
        out.accel[i] = (after.q[i] - 2 * now.q[i] + before.q[i]) / (h * h);
    }
    out.pelvis_accel = (pelvis(t + h) - 2 * pelvis(t) + pelvis(std::max(t - h, 0.0))) / (h * h);
    return out;
}

}  // namespace hydroleg
