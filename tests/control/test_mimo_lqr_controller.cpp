// The MIMO controller behind the seam, driven without Simbody: on the reference (angles at the
// targets, rates at the targets' change, torques at the tree's holding torques) it commands
// exactly the holding valves; a leg's angle error moves that leg's valves by −K's column and
// leaves the other leg's alone.
#include "hydroleg/control/mimo_lqr_controller.h"
#include "hydroleg/model/robot_model.h"

#include "approx.h"
#include <doctest/doctest.h>

using namespace hydroleg;

namespace {
MimoLqrConfig mimoConfig() {
    static const RobotModel m = loadRobotModel(std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml");
    MimoLqrConfig c;
    for (int leg = 0; leg < 2; ++leg)
        for (int m = 0; m < 3; ++m) {
            // the modes' gains differ by their factor (1, 2, 3): a blend shows in the commands
            Eigen::MatrixXd K = Eigen::MatrixXd::Zero(kJointsPerLeg, 3 * kJointsPerLeg);
            for (int i = 0; i < kJointsPerLeg; ++i)
                for (int j = 0; j < 3 * kJointsPerLeg; ++j) K(i, j) = (m + 1) * (100.0 * (leg + 1) + 10.0 * i + j);
            c.modes[leg][m] = {K, Eigen::MatrixXd::Identity(kJointsPerLeg, kJointsPerLeg) * 2.0 * (m + 1)};
        }
    for (int i = 0; i < kNumJoints; ++i) c.actuators[i] = m.actuator(jointNames()[i]);
    c.tree = std::make_shared<TreeKinematics>(m.tree, jointNames());
    c.gravity = Eigen::Vector3d(0, 0, -9.81);
    return c;
}
}  // namespace

TEST_CASE("mimo_lqr controller: the holding valves on the reference, −K's column for an angle error") {
    MimoLqrConfig c = mimoConfig();
    c.schedule.fixed_mode = GainMode::Low;  // the first mode's gains and inertia throughout
    const auto K = [&](int leg) { return c.modes[leg][0].K; };
    MimoLqrController ctl(c);
    ControlInput in;
    ControlOutput out;
    for (int i = 0; i < kNumJoints; ++i) in.target[i] = 0.1 + 0.01 * i;
    // first tick: no rate reference yet; on the reference the commands are the holding valves
    auto hold = c.tree->holdingTorques(in.target, c.gravity);
    in.angle = in.target;
    in.torque = hold;
    ctl.step(in, out);
    for (int i = 0; i < kNumJoints; ++i) CHECK_REL(out.valve[i], holdingValve(c.actuators[i], in.angle[i], hold[i]), 1e-12);
    // second tick: the targets moved by 1e-4 rad, so the rate reference is 0.1 rad/s
    for (int i = 0; i < kNumJoints; ++i) in.target[i] += 1e-4, in.rate[i] = 0.1;
    hold = c.tree->holdingTorques(in.target, c.gravity);
    in.angle = in.target;
    in.torque = hold;
    in.angle[3] += 0.01;  // the left knee 0.01 rad past its target
    ctl.step(in, out);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(i);
        const int leg = i / kJointsPerLeg, j = i % kJointsPerLeg;
        const double expected = holdingValve(c.actuators[i], in.angle[i], hold[i]) - (leg == 0 ? K(0)(j, 9) * 0.01 : 0.0);
        CHECK_ABS(out.valve[i], expected, 1e-9 * (1 + std::abs(expected)));
        CHECK(out.k1[i] == K(leg)(j, 3 * j));
    }
    // third tick: the rates' change is a reference acceleration, carried by M into τ_ref
    for (int i = 0; i < kNumJoints; ++i) in.target[i] += 3e-4;  // rate 0.3 rad/s: 200 rad/s² from 0.1
    ControlInput on = in;
    hold = c.tree->holdingTorques(on.target, c.gravity);
    for (int i = 0; i < kNumJoints; ++i) on.angle[i] = on.target[i], on.rate[i] = 0.3, on.torque[i] = hold[i] + 2.0 * 200;
    ctl.step(on, out);
    for (int i = 0; i < kNumJoints; ++i)
        CHECK_REL(out.valve[i], holdingValve(c.actuators[i], on.angle[i], hold[i] + 400), 1e-9);
}

TEST_CASE("mimo_lqr controller: the gains and inertias of the modes blended from the ZMP as eq. (5)'s rows") {
    MimoLqrConfig c = mimoConfig();
    c.schedule.switching = true;
    c.schedule.boundary_fraction = 0.8;
    MimoLqrController ctl(c);
    ControlInput in;
    ControlOutput out;
    for (int i = 0; i < kNumJoints; ++i) in.target[i] = 0.1;
    const auto hold = c.tree->holdingTorques(in.target, c.gravity);
    in.angle = in.target;
    in.torque = hold;
    in.angle[0] += 0.01;  // the left hip yaw off by 0.01 rad, the right leg's first joint too
    in.angle[7] += 0.01;
    in.zmp_valid = true;
    in.zmp_D = 0.1;
    in.zmp_y = 0.02;  // s = 0.02 / 0.08 = 0.25: the left leg 1/4 high, the right 1/4 low
    ctl.step(in, out);
    CHECK_REL(out.l_blend, 0.25, 1e-12);
    CHECK_REL(out.r_blend, -0.25, 1e-12);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(i);
        const int leg = i / kJointsPerLeg, j = i % kJointsPerLeg;
        // middle's factor 2 blended a quarter toward high's 3 (left) or low's 1 (right)
        const double factor = leg == 0 ? 2.25 : 1.75;
        const double k = factor * (100.0 * (leg + 1) + 10.0 * j + 0);
        CHECK_REL(out.valve[i], holdingValve(c.actuators[i], in.angle[i], hold[i]) - k * 0.01, 1e-9);
        CHECK_REL(out.k1[i], factor * (100.0 * (leg + 1) + 10.0 * j + 3 * j), 1e-12);
    }
    // without a ZMP the blends are held
    const double l = out.l_blend, r = out.r_blend;
    in.zmp_valid = false;
    ctl.step(in, out);
    CHECK(out.l_blend == l);
    CHECK(out.r_blend == r);
}
