// What both walks compute alike (motion/walk_plan.h): the legs' angles for a turned pelvis and
// turned feet, checked by the leg's forward kinematics; the pelvis between its samples.
#include "hydroleg/motion/walk_plan.h"

#include "hydroleg/motion/leg_ik.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;
using Eigen::Vector3d;

namespace {
LegGeometry planLeg(double y) {
    LegGeometry g;
    g.hip_in_pelvis = Vector3d(0.0, y, -0.05);
    return g;
}

LegAngles legOf(const JointTargets& q, bool left) {
    LegAngles a{};
    for (int i = 0; i < kJointsPerLeg; ++i) a[i] = q.q[(left ? 0 : kJointsPerLeg) + i];
    return a;
}
}  // namespace

TEST_CASE("walkingLegAngles: a turned pelvis and turned feet, by the forward kinematics") {
    const LegGeometry left = planLeg(0.0889), right = planLeg(-0.0889);
    const Vector3d pelvis(0.3, 0.2, 0.8);
    const Vector3d lf(0.42, 0.33, 0.02), rf(0.25, 0.05, 0.0);  // plan x, y and height over the floor
    WalkHeadings yaw;
    yaw.pelvis = 0.3, yaw.left = 0.45, yaw.right = 0.15;
    const double leg_height = 0.70, rise = 0.01;
    const JointTargets q = walkingLegAngles(left, right, leg_height, pelvis, lf, rf, rise, yaw);
    REQUIRE(q.reachable());
    const double c = std::cos(yaw.pelvis), s = std::sin(yaw.pelvis);
    for (bool is_left : {true, false}) {
        const LegGeometry& g = is_left ? left : right;
        const Vector3d& foot = is_left ? lf : rf;
        const FootPose fk = legForwardKinematics(g, legOf(q, is_left));
        // the ankle in the pelvis frame: the plan offset turned back by the pelvis's heading
        const double dx = foot.x() - pelvis.x(), dy = foot.y() - pelvis.y();
        const Vector3d want(c * dx + s * dy, -s * dx + c * dy, g.hip_in_pelvis.z() - leg_height + foot.z() - rise);
        CHECK_ABS((fk.ankle - want).norm(), 0.0, 1e-10);
        // the foot level, turned by its heading less the pelvis's, on the hip yaw (ankle yaw 0)
        const double rel = (is_left ? yaw.left : yaw.right) - yaw.pelvis;
        CHECK_ABS((fk.R - rotZ(rel)).norm(), 0.0, 1e-10);
        CHECK_ABS(legOf(q, is_left)[4], 0.0, 1e-15);
    }
    // unturned, the same feet straight ahead: the hip yaws are 0
    const JointTargets straight = walkingLegAngles(left, right, leg_height, pelvis, lf, rf, rise);
    CHECK_ABS(straight.q[0], 0.0, 1e-12);
    CHECK_ABS(straight.q[kJointsPerLeg], 0.0, 1e-12);
}

TEST_CASE("walkingLegAngle under a tilted pelvis: the foot where the plan has it in the world, by the forward kinematics") {
    const LegGeometry left = planLeg(0.0889);
    const Vector3d pelvis(0.3, 0.2, 0.8), foot(0.42, 0.33, 0.02);
    const double leg_height = 0.70, rise = 0.01, pelvis_yaw = 0.3, foot_yaw = 0.45;
    const double roll = -0.06, pitch = 0.04;  // the pelvis rolled toward the right, pitched forward
    const Eigen::Matrix3d tilt = rotY(pitch) * rotX(roll);
    const LegIkResult tilted = walkingLegAngle(left, leg_height, pelvis, foot, rise, pelvis_yaw, foot_yaw, &tilt);
    const LegIkResult level = walkingLegAngle(left, leg_height, pelvis, foot, rise, pelvis_yaw, foot_yaw);
    REQUIRE(tilted.reachable);
    // the ankle and the foot's orientation, seen from the level heading frame, are the plan's
    const FootPose fk = legForwardKinematics(left, tilted.q);
    const FootPose flat = legForwardKinematics(left, level.q);
    CHECK_ABS((tilt * fk.ankle - flat.ankle).norm(), 0.0, 1e-10);
    CHECK_ABS((tilt * fk.R - rotZ(foot_yaw - pelvis_yaw)).norm(), 0.0, 1e-10);
    // (a level leg's ankle, seen so, would be over 4 cm off: the tilt is not a rounding)
    CHECK((tilt * flat.ankle - flat.ankle).norm() > 0.04);
    // without a tilt the leg is walkingLegAngles's, bit for bit
    const JointTargets both = walkingLegAngles(left, planLeg(-0.0889), leg_height, pelvis, foot, foot, rise,
                                               WalkHeadings{pelvis_yaw, foot_yaw, foot_yaw});
    for (int i = 0; i < kJointsPerLeg; ++i) CHECK(level.q[i] == both.q[i]);
}

TEST_CASE("tiltOf: the roll and pitch of an orientation, without its heading, and scaled") {
    const double yaw = 1.1, pitch = -0.07, roll = 0.05;
    const Eigen::Matrix3d R = rotZ(yaw) * rotY(pitch) * rotX(roll);
    CHECK_ABS((tiltOf(R) - rotY(pitch) * rotX(roll)).norm(), 0.0, 1e-14);
    CHECK_ABS((tiltOf(R, 0.5) - rotY(0.5 * pitch) * rotX(0.5 * roll)).norm(), 0.0, 1e-14);
    CHECK_ABS((tiltOf(R, 0.0) - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-15);
}
