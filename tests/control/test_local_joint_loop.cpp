// The joints' sub-controllers (control/local_joint_loop.h) against hand-computed commands: with
// exact readings, the main command with the readings swapped (every term, or the torque term
// only); with the robot's sensor figures, the lag stepped at the local period and the rate
// differentiated over it; and gains of 0 passing the main command unchanged.
#include "hydroleg/control/local_joint_loop.h"

#include "approx.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {

constexpr double kLocalTick = 1.0 / 5000;  // Table I's 5 kHz

LocalHold mainTick() {
    LocalHold h;
    for (int i = 0; i < kNumJoints; ++i) {
        h.valve[i] = 100.0 + i;
        h.k1[i] = 2.0e4;
        h.k2[i] = 300.0;
        h.k3[i] = 4.0;
        h.angle[i] = 0.10;
        h.rate[i] = -0.50;
        h.torque[i] = 60.0;
    }
    return h;
}

JointTruth truthNow() {
    JointTruth t;
    for (int i = 0; i < kNumJoints; ++i) t.angle[i] = 0.1015, t.rate[i] = -0.40, t.torque[i] = 75.0;
    return t;
}

/// A SensorConfig with every figure exact but not `ideal`: the sensors exist and read the truth.
SensorConfig exactButReal() {
    SensorConfig c;
    c.ideal = false;
    return c;
}

}  // namespace

TEST_CASE("LocalJointLoop, exact readings: state swaps all three of eq. (5)'s readings, torque only k3's") {
    SensorConfig ideal;  // ideal: the local readings are the truth
    std::array<double, kNumJoints> u{};
    LocalJointLoop state(ideal, kLocalTick, LocalFeedback::State);
    state.hold(mainTick());
    state.command(truthNow(), u);
    // 100 + 2e4·(0.10 − 0.1015) + 300·(−0.50 + 0.40) + 4·(60 − 75) = 100 − 30 − 30 − 60 = −20 (joint 0)
    CHECK_REL(u[0], -20.0, 1e-12);
    CHECK_REL(u[13], -7.0, 1e-12);
    LocalJointLoop torque(ideal, kLocalTick, LocalFeedback::Torque);
    torque.hold(mainTick());
    torque.command(truthNow(), u);
    CHECK_REL(u[0], 100.0 - 60.0, 1e-12);  // 100 + 4·(60 − 75)
    // a controller without these terms: its command passes unchanged
    LocalHold none = mainTick();
    none.k1.fill(0), none.k2.fill(0), none.k3.fill(0);
    state.hold(none);
    state.command(truthNow(), u);
    for (int i = 0; i < kNumJoints; ++i) CHECK(u[i] == 100.0 + i);
}

TEST_CASE("LocalJointLoop, the robot's sensors: the force sensor's lag steps at the local period") {
    // a 200 Hz force sensor read five times at 5 kHz after a step of the true torque from 0 to
    // 100 N·m: 100·(1 − exp(−2π·200·5·0.2 ms)) = 71.5 N·m; stepped at the main 1 ms it would
    // have reached 99.8
    SensorConfig c = exactButReal();
    c.actuator_force.bandwidth_hz = 200;
    LocalJointLoop loop(c, kLocalTick, LocalFeedback::Torque);
    LocalHold h;
    h.k3.fill(1.0);  // u = τ_main − τ_local = −τ_local
    loop.hold(h);
    JointTruth t;
    std::array<double, kNumJoints> u{};
    loop.command(t, u);  // the lag starts at 0
    t.torque.fill(100.0);
    for (int n = 0; n < 5; ++n) loop.command(t, u);
    CHECK_REL(-u[0], 100.0 * (1 - std::exp(-2 * M_PI * 200 * 5 * kLocalTick)), 1e-12);
    CHECK_REL(-u[0], 71.54, 1e-3);
}

TEST_CASE("LocalJointLoop, the robot's sensors: the rate is the potentiometer differentiated over the local period") {
    SensorConfig c = exactButReal();  // no rate filter, no noise: the backward difference
    LocalJointLoop loop(c, kLocalTick, LocalFeedback::State);
    LocalHold h;
    h.k2.fill(1.0);  // u = θ̇_main − θ̇_local = −θ̇_local
    loop.hold(h);
    JointTruth t;
    std::array<double, kNumJoints> u{};
    for (int n = 0; n <= 3; ++n) {
        t.angle.fill(1e-3 * n);  // 1 mrad a local tick: 5 rad/s
        t.rate.fill(123.0);      // the true rate is not what a potentiometer reads
        loop.command(t, u);
    }
    CHECK_REL(-u[0], 1e-3 / kLocalTick, 1e-9);
}
