// Gait shapes: the start ramp, the swing quintic, periodicity, step length, and IK-driven targets.
#include "hydroleg/motion/motion.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>
#include <string>

using namespace hydroleg;

namespace {
WalkingGaitParams paperGait() {
    WalkingGaitParams p;  // defaults: 1 s/step, 0.25 m
    p.ramp_s = 1.0;
    return p;
}
LegGeometry motionLeg(double y) {
    LegGeometry g;
    g.hip_in_pelvis = Eigen::Vector3d(0, y, 0);
    return g;
}
}  // namespace

TEST_CASE("start ramp: phase time starts at rest and joins t - ramp/2 smoothly") {
    const double R = 1.0, h = 1e-6;
    CHECK(rampedPhaseTime(0, R) == 0);
    CHECK(rampedPhaseTime(h, R) / h < 1e-12);  // zero initial rate
    CHECK(rampedPhaseTime(R, R) == doctest::Approx(0.5 * R));
    CHECK(rampedPhaseTime(3.0, R) == doctest::Approx(2.5));
    const double rate_end = (rampedPhaseTime(R + h, R) - rampedPhaseTime(R - h, R)) / (2 * h);
    CHECK_REL(rate_end, 1.0, 1e-8);
    const double rate_mid = (rampedPhaseTime(0.5 + h, R) - rampedPhaseTime(0.5 - h, R)) / (2 * h);
    CHECK_REL(rate_mid, 0.5, 1e-8);  // smoothstep(½) = ½
}

TEST_CASE("quintic Hermite meets its end positions and velocities") {
    const double h = 1e-6;
    CHECK(quinticHermite(0, -0.1, 0.3, 0.2, -0.4) == doctest::Approx(-0.1));
    CHECK(quinticHermite(1, -0.1, 0.3, 0.2, -0.4) == doctest::Approx(0.2));
    CHECK_REL((quinticHermite(h, -0.1, 0.3, 0.2, -0.4) - (-0.1)) / h, 0.3, 1e-5);
    CHECK_REL((0.2 - quinticHermite(1 - h, -0.1, 0.3, 0.2, -0.4)) / h, -0.4, 1e-5);
}

TEST_CASE("gait is periodic over a stride once the ramp is over") {
    const WalkingGait gait(paperGait(), 0.0889);
    for (double t : {1.3, 2.05, 3.77}) {
        const FeetPoses a = gait.feet(t), b = gait.feet(t + 2.0);
        CHECK((a.left.ankle - b.left.ankle).norm() < 1e-12);
        CHECK((a.right.R - b.right.R).norm() < 1e-12);
    }
}

TEST_CASE("feet are a step length apart at touch-down and the stance foot moves at walking speed") {
    WalkingGaitParams p = paperGait();
    p.lateral_sway_m = 0;
    p.pelvis_yaw_rad = 0;
    const WalkingGait gait(p, 0.0889);
    // Phase time τ = t − ramp/2 after the ramp; the left foot touches down at τ = 2 s.
    const double t_touch = 2.0 + 0.5 * p.ramp_s;
    const FeetPoses f = gait.feet(t_touch);
    CHECK(f.left.ankle.x() - f.right.ankle.x() == doctest::Approx(p.step_length_m));
    const double v = (gait.feet(t_touch + 0.3).left.ankle.x() - f.left.ankle.x()) / 0.3;
    CHECK(v == doctest::Approx(-p.step_length_m / p.step_period_s));
    CHECK(f.left.ankle.z() == doctest::Approx(-p.leg_height_m));
}

TEST_CASE("the swing foot clears the ground by foot_lift_m at mid-swing") {
    WalkingGaitParams p = paperGait();
    const WalkingGait gait(p, 0.0889);
    // The left swing spans τ ∈ [T(1+d), 2T]; its middle is T(1+d) + T(1−d)/2.
    const double T = p.step_period_s, d = p.double_support_fraction;
    const double tau_mid = T * (1 + d) + 0.5 * T * (1 - d);
    const FeetPoses f = gait.feet(tau_mid + 0.5 * p.ramp_s);
    CHECK(f.left.ankle.z() == doctest::Approx(-p.leg_height_m + p.foot_lift_m));
}

TEST_CASE("gait parameters are validated") {
    WalkingGaitParams p = paperGait();
    p.step_period_s = 0;
    CHECK_THROWS_WITH_AS(validate(p), "walking gait step_period_s = 0: must be > 0",
                         std::invalid_argument);
    p = paperGait();
    p.double_support_fraction = 0.95;
    CHECK_THROWS_AS(WalkingGait(p, 0.1), std::invalid_argument);
}

TEST_CASE("gait motion: IK targets reproduce the feet") {
    const WalkingGaitParams p = paperGait();
    const LegGeometry L = motionLeg(0.0889), R = motionLeg(-0.0889);
    const WalkingGaitMotion motion(p, L, R);
    const double t = 2.37;
    const JointTargets q = motion.targets(t);
    CHECK(q.reachable());
    LegAngles left{};
    for (int i = 0; i < 7; ++i) left[i] = q.q[i];
    const FootPose fk = legForwardKinematics(L, left);
    const FeetPoses feet = motion.gait().feet(t);
    CHECK((fk.ankle - feet.left.ankle).norm() < 1e-9);
    // Before the motion starts the targets hold the start posture.
    CHECK(motion.targets(-0.5).q[3] == doctest::Approx(motion.targets(0).q[3]));
}

TEST_CASE("pelvis motions: smooth start, amplitude, direction, and feet that stay put") {
    PelvisMotionParams p;
    p.type = PelvisMotionType::SideToSide;
    p.peak_to_peak_m = 0.12;
    p.frequency_hz = 0.5;
    p.ramp_s = 2.0;
    const LegGeometry L = motionLeg(0.0889), R = motionLeg(-0.0889);
    const PelvisMotion m(p, L, R);
    const double h = 1e-6;
    CHECK(m.pelvisOffset(0).norm() == 0);
    CHECK((m.pelvisOffset(h) - m.pelvisOffset(0)).norm() / h < 1e-6);  // starts at rest
    // After the ramp: sin at full amplitude, lateral only.
    CHECK(m.pelvisOffset(2.5).y() == doctest::Approx(0.06 * std::sin(2 * M_PI * 0.5 * 2.5)));
    CHECK(m.pelvisOffset(2.5).z() == 0);
    // The joints put each ankle back at its stance place: FK(q) + pelvis offset is constant.
    for (double t : {0.0, 1.3, 2.5, 3.7}) {
        const JointTargets q = m.targets(t);
        LegAngles l{};
        for (int i = 0; i < 7; ++i) l[i] = q.q[i];
        const Eigen::Vector3d world = legForwardKinematics(L, l).ankle + m.pelvisOffset(t);
        CHECK((world - Eigen::Vector3d(0, 0.0889, -p.leg_height_m)).norm() < 1e-9);
    }
    PelvisMotionParams ud = p;
    ud.type = PelvisMotionType::UpDown;
    CHECK(PelvisMotion(ud, L, R).pelvisOffset(2.5).z() == doctest::Approx(0.06 * std::sin(2 * M_PI * 0.5 * 2.5)));
    ud.frequency_hz = 0;
    CHECK_THROWS_AS(PelvisMotion(ud, L, R), std::invalid_argument);
}

TEST_CASE("a pose out of reach is found before the run, with the time and the leg") {
    // Up and down by ±0.05 m over ankles 0.72 m below the hips: the straight leg is
    // thigh + shank = 0.76249 m, reached where 0.72 + 0.05·sin(π·t) = 0.76249.
    PelvisMotionParams p;
    p.type = PelvisMotionType::UpDown;
    p.peak_to_peak_m = 0.10;
    p.frequency_hz = 0.5;
    p.leg_height_m = 0.72;
    p.ramp_s = 0;
    const LegGeometry L = motionLeg(0.0889), R = motionLeg(-0.0889);
    const double reach = L.thigh_m + L.shank_m;
    const double t_star = std::asin((reach - 0.72) / 0.05) / M_PI;  // 0.3495 s
    const double dt = 1e-3;
    try {
        checkReachable(PelvisMotion(p, L, R), 3.0, dt);
        FAIL("expected the pose to be out of reach");
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        CAPTURE(what);
        CHECK(what.find("out of reach of the left and right legs") != std::string::npos);
        const double t = std::stod(what.substr(what.find("motion time ") + 12));
        CHECK(t >= t_star);
        CHECK(t <= t_star + dt + 1e-9);  // the first 1 ms sample past the crossing
    }
    // A shorter left thigh: only the left leg runs out, and earlier.
    LegGeometry short_left = L;
    short_left.thigh_m -= 0.01;
    try {
        checkReachable(PelvisMotion(p, short_left, R), 3.0, dt);
        FAIL("expected the left leg to be out of reach");
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        CHECK(what.find("out of reach of the left leg ") != std::string::npos);
        const double t = std::stod(what.substr(what.find("motion time ") + 12));
        CHECK_REL(t, std::asin((reach - 0.01 - 0.72) / 0.05) / M_PI, 0.01);  // observed 0.38 %: the check's 10 ms grid
    }
    // Within reach: ±0.02 m passes over the whole motion.
    p.peak_to_peak_m = 0.04;
    CHECK_NOTHROW(checkReachable(PelvisMotion(p, L, R), 3.0, dt));
}
