// The run's observers, each alone on hand-made ticks: the fall rule's three reasons and its
// thresholds, the tracking statistics over the motion phase only, and the estimator's errors.
#include "hydroleg/run/run_observers.h"

#include "approx.h"
#include <doctest/doctest.h>

using namespace hydroleg;

namespace {
TickSample tick(double t) {
    TickSample s;
    s.time = t;
    s.pelvis = SimTK::Vec3(0, 0, 0.9);
    return s;
}
}  // namespace

TEST_CASE("fall rule: the pelvis's drop is measured from the floor under it") {
    // a floor 0.2 m lower from x = 1 m: walking down onto it is no fall; sinking 0.15 m toward it is
    RunSummary sum;
    sum.terrain.steps.push_back(FloorStep{1.0, -0.2});
    FallRule rule(true, 1.0, sum);
    CHECK(rule.onTick(tick(0), true));
    TickSample s = tick(2.0);
    s.pelvis = SimTK::Vec3(1.5, 0, 0.9 - 0.2 - 0.149);  // 0.149 m lower over the lower floor
    CHECK(rule.onTick(s, false));
    CHECK_FALSE(sum.fell);
    s.pelvis[2] = 0.9 - 0.2 - 0.151;
    CHECK_FALSE(rule.onTick(s, false));
    CHECK(sum.fell);
    // on the upper floor the same height is a fall by 0.2 m more
    RunSummary flat;
    flat.terrain.steps.push_back(FloorStep{1.0, -0.2});
    FallRule upper(true, 1.0, flat);
    upper.onTick(tick(0), true);
    TickSample u = tick(2.0);
    u.pelvis = SimTK::Vec3(0.5, 0, 0.9 - 0.151);
    CHECK_FALSE(upper.onTick(u, false));
}

TEST_CASE("fall rule: the pelvis's drop, a link on the ground, a joint's error, each at its threshold") {
    {
        RunSummary sum;
        FallRule rule(true, 1.0, sum);
        CHECK(rule.onTick(tick(0), true));
        TickSample s = tick(0.5);
        s.pelvis[2] = 0.9 - 0.149;
        CHECK(rule.onTick(s, false));
        s.pelvis[2] = 0.9 - 0.151;
        CHECK_FALSE(rule.onTick(s, false));
        CHECK(sum.fell);
        CHECK(sum.fall_time_s == 0.5);
        CHECK(sum.fall_reason == "during settle, before the motion started: the pelvis dropped more than 0.15 m");
    }
    {
        RunSummary sum;
        FallRule rule(true, 1.0, sum);
        rule.onTick(tick(0), true);
        TickSample s = tick(2.0);
        s.lowest_non_foot_z = -1e-4;
        s.des[3] = 0.31;  // and a tracking error: the first reason is the one kept
        CHECK_FALSE(rule.onTick(s, false));
        CHECK(sum.fall_reason == "a link other than a foot touched the ground");
    }
    {
        RunSummary sum;
        FallRule rule(false, 1.0, sum);  // in the air: only the tracking error counts
        rule.onTick(tick(0), true);
        TickSample s = tick(0.5);
        s.des[3] = 0.31;  // during settle: not a fall
        s.lowest_non_foot_z = -1;
        CHECK(rule.onTick(s, false));
        s.time = 1.0;
        s.des[3] = 0.299;
        CHECK(rule.onTick(s, false));
        s.des[3] = 0.301;
        CHECK_FALSE(rule.onTick(s, false));
        CHECK(sum.fall_reason == "tracking error of joint " + jointNames()[3] + " passed 0.3 rad");
    }
}

TEST_CASE("tracking statistics: max and mean error, desired range and slip over the motion phase only") {
    RunSummary sum;
    TrackingStats stats(1.0, 0.8, sum);
    TickSample s = tick(0.5);
    s.des[0] = 5.0;  // during settle: not counted
    stats.onTick(s);
    for (int k = 0; k < 4; ++k) {
        TickSample m = tick(1.0 + 0.001 * k);
        m.des[0] = 0.01 * (k + 1);  // errors 0.01, 0.02, 0.03, 0.04
        m.foot_xy[1] = Eigen::Vector2d(0.003 * k, 0);
        m.zmp_valid = true;
        m.zmp_y = 0.01 * k - 0.01;
        m.zmp_D = 0.1;
        stats.onTick(m);
    }
    CHECK(sum.joints[0].samples == 4);
    CHECK_REL(sum.joints[0].max_abs_error, 0.04, 1e-12);
    CHECK_REL(sum.joints[0].meanAbsError(), 0.025, 1e-12);
    CHECK(sum.joints[0].des_min == 0.01);
    CHECK(sum.joints[0].des_max == 0.04);
    CHECK_REL(sum.foot_slip_m[1], 0.009, 1e-12);
    CHECK(sum.foot_slip_m[0] == 0);
    CHECK_REL(sum.zmp_boundary_m, 0.08, 1e-12);
    CHECK_REL(sum.zmp_y_min, -0.01, 1e-12);
    CHECK_REL(sum.zmp_y_max, 0.02, 1e-12);
}

TEST_CASE("estimator errors: the RMS of the estimate against the truth, motion phase, ground ticks only") {
    RunSummary sum;
    EstimatorErrors errors(1.0, sum);
    TickSample s = tick(1.0);
    errors.onTick(s);  // no estimate on this tick
    CHECK_FALSE(sum.estimator.has_value());
    s.estimate_valid = true;
    s.estimate.position = Eigen::Vector3d(0.003, 0, 0.9 + 0.004);  // 5 mm off
    errors.onTick(s);
    s.estimate.position = Eigen::Vector3d(0, 0, 0.9);
    errors.onTick(s);
    REQUIRE(sum.estimator.has_value());
    CHECK(sum.estimator->samples == 2);
    CHECK_REL(sum.estimator->sum_position2, 25e-6, 1e-12);
}
