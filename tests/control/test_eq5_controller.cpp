// Eq. (5) behind the controller seam, driven without Simbody: hand-made readings in, each valve
// command checked against eq. (5) worked by hand, with a fixed mode, with the ZMP scheduler's
// blends (and their hold when the ZMP is lost, and the filter's exact step), and with the plan's
// feed-forward in k4's place.
#include "hydroleg/control/eq5_controller.h"

#include "approx.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {

GainTable table() {
    GainTable t;
    t.low = {100, 10, 1, -1};
    t.middle = {200, 20, 2, -2};
    t.high = {400, 40, 4, -4};
    return t;
}

Eq5Config config() {
    Eq5Config c;
    c.gains.fill(table());
    ActuatorParams p;
    p.a = 4000, p.b = 14, p.c = 2;  // constant moment arm: C = 1
    c.actuators.fill(p);
    c.schedule.fixed_mode = GainMode::Middle;
    return c;
}

ControlInput readings() {
    ControlInput in;
    for (int i = 0; i < kNumJoints; ++i) {
        in.target[i] = 0.1 + 0.01 * i;
        in.angle[i] = 0.09 + 0.01 * i;
        in.rate[i] = 0.5;
        in.torque[i] = 30;
    }
    return in;
}

}  // namespace

TEST_CASE("eq5 controller, middle mode fixed: u = k1(θd − θ) − k2θ̇ − k3τ + k4θd on every joint") {
    Eq5Controller c(config());
    CHECK_FALSE(c.wantsPlan());
    ControlOutput out;
    const ControlInput in = readings();
    c.step(in, out);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(i);
        // 200·0.01 − 20·0.5 − 2·30 − 2·θd
        CHECK_REL(out.valve[i], 2.0 - 10.0 - 60.0 - 2.0 * in.target[i], 1e-12);
        CHECK(out.k1[i] == 200);
    }
    CHECK(out.l_blend == 0);
    CHECK(out.r_blend == 0);
}

TEST_CASE("eq5 controller, switching: the ZMP halfway to the left boundary blends left half high, right half low") {
    Eq5Config cfg = config();
    cfg.schedule.switching = true;
    Eq5Controller c(cfg);
    ControlInput in = readings();
    in.zmp_valid = true;
    in.zmp_D = 0.1;
    in.zmp_y = 0.5 * 0.8 * 0.1;  // boundaries at ±0.8·D
    ControlOutput out;
    c.step(in, out);
    CHECK_REL(out.l_blend, 0.5, 1e-12);
    CHECK_REL(out.r_blend, -0.5, 1e-12);
    // left: halfway middle → high {300, 30, 3, −3}; right: halfway middle → low {150, 15, 1.5, −1.5}
    CHECK_REL(out.valve[0], 300 * 0.01 - 30 * 0.5 - 3 * 30 - 3 * in.target[0], 1e-12);
    CHECK_REL(out.valve[kJointsPerLeg], 150 * 0.01 - 15 * 0.5 - 1.5 * 30 - 1.5 * in.target[kJointsPerLeg], 1e-12);
    CHECK(out.k1[0] == 300);
    CHECK(out.k1[kJointsPerLeg] == 150);
    // the ZMP lost (in the air, no load): the blends hold
    in.zmp_valid = false;
    in.zmp_y = -1;
    c.step(in, out);
    CHECK_REL(out.l_blend, 0.5, 1e-12);
    CHECK_REL(out.r_blend, -0.5, 1e-12);
}

TEST_CASE("eq5 controller, filtered scheduler: the ZMP it reads steps by 1 − exp(−dt/τ) a tick") {
    Eq5Config cfg = config();
    cfg.schedule.switching = true;
    cfg.schedule.filter_s = 0.02;
    cfg.tick_s = 1e-3;
    Eq5Controller c(cfg);
    ControlInput in = readings();
    in.zmp_valid = true;
    in.zmp_D = 0.1;
    in.zmp_y = 0.08;  // a step to the left boundary
    ControlOutput out;
    const double a = 1 - std::exp(-1e-3 / 0.02);
    for (int k = 1; k <= 20; ++k) {
        c.step(in, out);
        CHECK_REL(out.l_blend, 1 - std::pow(1 - a, k), 1e-12);  // the filtered ZMP over 0.08
    }
}

TEST_CASE("eq5 controller with the feed-forward: k4 out, the load and flow terms in, and eq. (5) alone without a plan") {
    Eq5Config cfg = config();
    cfg.feedforward = true;
    Eq5Controller c(cfg);
    CHECK(c.wantsPlan());
    ControlInput in = readings();
    ControlOutput out;
    c.step(in, out);  // no plan this tick: eq. (5) with k4
    CHECK_REL(out.valve[3], 200 * 0.01 - 20 * 0.5 - 2 * 30 - 2 * in.target[3], 1e-12);
    PlannedFeedforward plan;
    plan.torque.fill(40);
    plan.rate.fill(0.25);
    in.plan = &plan;
    c.step(in, out);
    // eq. (5) without k4, + (b/c + k3)·τ_plan + (a/c + k2)·θ̇_plan with C = 1
    const double expected = 200 * 0.01 - 20 * 0.5 - 2 * 30 + (14.0 / 2 + 2) * 40 + (4000.0 / 2 + 20) * 0.25;
    CHECK_REL(out.valve[3], expected, 1e-12);
}
