// controller.type pid: the law by hand against its closed form, the integral's freeze in
// saturation, the design rule against closed-loop poles computed here from the paper's joint
// models, and the model file's rows against that rule.
#include "shipped_model.h"
#include "hydroleg/control/pid_controller.h"

#include "hydroleg/model/robot_model.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace hydroleg;

namespace {

using hydroleg::test::control;
using hydroleg::test::model;

PidConfig oneGain(double kp, double ki, double kd, double limit = 32000) {
    PidConfig c;
    for (PidGains& g : c.gains) g = {kp, ki, kd};
    c.valve_limit = limit;
    c.tick_s = 1e-3;
    return c;
}

/// The least damping ratio of the joint model (θ, θ̇, τ) closed by u = kp·e + ki·∫e − kd·θ̇, the
/// matrix written out entry by entry (θd = 0, so e = −θ and the integral's rate is −θ).
double leastDampingByHand(const JointModel& m, const PidGains& g) {
    const double c = m.B(2);
    Eigen::Matrix4d M;
    M << m.A(0, 0), m.A(0, 1), m.A(0, 2), 0,                                 //
        m.A(1, 0), m.A(1, 1), m.A(1, 2), 0,                                  //
        m.A(2, 0) - c * g.kp, m.A(2, 1) - c * g.kd, m.A(2, 2), c * g.ki,     //
        -1, 0, 0, 0;
    const Eigen::Vector4cd p = Eigen::EigenSolver<Eigen::Matrix4d>(M).eigenvalues();
    double zeta = 1;
    for (int k = 0; k < 4; ++k) zeta = std::min(zeta, -p[k].real() / std::abs(p[k]));
    return zeta;
}

}  // namespace

TEST_CASE("pid: one tick is kp·e + ki·e·dt − kd·θ̇, and the integral sums the error over the ticks") {
    PidController pid(oneGain(2000, 1e4, 300));
    ControlInput in;
    for (int i = 0; i < kNumJoints; ++i) in.target[i] = 0.1, in.angle[i] = 0.1 - 0.01 * (i + 1), in.rate[i] = 0.5;
    ControlOutput out;
    pid.step(in, out);
    for (int i = 0; i < kNumJoints; ++i) {
        const double e = 0.01 * (i + 1);
        CHECK_REL(out.valve[i], 2000 * e + 1e4 * e * 1e-3 - 300 * 0.5, 1e-12);
        CHECK(out.k1[i] == 2000);
    }
    for (int k = 1; k < 100; ++k) pid.step(in, out);  // 100 ticks of the same error: ∫e = 100·e·dt
    CHECK_REL(out.valve[0], 2000 * 0.01 + 1e4 * 0.01 * 0.1 - 150, 1e-12);
    CHECK(out.l_blend == 0);
    CHECK(out.r_blend == 0);
}

TEST_CASE("pid: the integral freezes while the command saturates the way the error pushes, and integrates again inside the valve's range") {
    PidController pid(oneGain(1e5, 1e6, 0, 32000));
    ControlInput in;
    for (double& t : in.target) t = 1.0;  // e = 1 rad: kp·e alone is 1e5, far past 32000
    ControlOutput out;
    for (int k = 0; k < 50; ++k) pid.step(in, out);
    CHECK_REL(out.valve[0], 1e5, 1e-12);  // nothing integrated
    for (double& t : in.target) t = -0.5;  // saturated the other way: still frozen
    pid.step(in, out);
    CHECK_REL(out.valve[0], -0.5e5, 1e-12);
    for (double& t : in.target) t = -0.1;  // inside the range: one tick's error integrated
    pid.step(in, out);
    CHECK_REL(out.valve[0], -1e4 + 1e6 * -0.1e-3, 1e-12);
}

TEST_CASE("designPid: the rule's gains keep every paper joint model at least 0.1 damped, and 3 % more bandwidth does not") {
    for (const auto& [name, jm] : model().paper_models) {
        CAPTURE(name);
        const PidDesign d = designPid(jm.A, jm.B, 0.1, 100);
        REQUIRE(d.bandwidth > 1);
        const double a = -jm.A(2, 1), c = jm.B(2);
        CHECK_REL(d.gains.kp, d.bandwidth * a / c, 1e-12);
        CHECK_REL(d.gains.ki, d.gains.kp * d.bandwidth / 5, 1e-12);
        CHECK(leastDampingByHand(jm, d.gains) >= 0.1);
        if (d.bandwidth < 95) {  // below the cap the rule stopped at the damping bound
            PidGains more = d.gains;
            more.kp *= 1.03;
            more.ki = more.kp * (1.03 * d.bandwidth) / 5;
            CHECK(leastDampingByHand(jm, more) < 0.1);
        }
    }
    // without torque feedback the knee's hydraulic resonance (√(a/I) = 118 rad/s, 19 Hz) allows
    // only a slow position loop: 4.3 rad/s
    const PidDesign knee = designPid(model().paper_models.at("knee_pitch").A, model().paper_models.at("knee_pitch").B, 0.1, 100);
    CHECK_REL(knee.bandwidth, 4.33, 0.01);
    // and asked for 0.2, the rule finds nothing from 1 rad/s up at the knee or either yaw (docs/trials.md)
    for (const char* m : {"knee_pitch", "hip_yaw", "ankle_yaw"})
        CHECK(designPid(model().paper_models.at(m).A, model().paper_models.at(m).B, 0.2, 100).bandwidth == 0);
}

TEST_CASE("the model file's pid rows are the design rule's on each group's paper joint model") {
    const auto gains = readPidGains(control().controller_blocks.at("pid"));
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& joint = jointNames()[i];
        CAPTURE(joint);
        const JointModel& jm = model().paper_models.at(model().group(joint).paper_model);
        const PidDesign d = designPid(jm.A, jm.B, 0.1, 100);
        CHECK_REL(gains[i].kp, d.gains.kp, 1e-5);  // the file keeps 6 digits
        CHECK_REL(gains[i].ki, d.gains.ki, 1e-5);
        CHECK_ABS(gains[i].kd, d.gains.kd, 1e-5 * (1 + d.gains.kd));
    }
}

TEST_CASE("controllers by name: the three, and pid's block checked where it is read") {
    CHECK(controllerNames() == std::vector<std::string>{"eq5", "mimo_lqr", "pid"});
    ControlPlan plan;
    plan.nominal = &model();
    plan.control = &control();
    plan.type = "pid";
    CHECK(makeController(plan) != nullptr);
    plan.type = "pi";
    CHECK_THROWS_WITH_AS(makeController(plan), doctest::Contains("unknown controller 'pi'"), std::invalid_argument);
    plan.type = "mimo_lqr";  // its designs need a designer (design/controller_factory.h)
    CHECK_THROWS_AS(makeController(plan), std::invalid_argument);
    // a block without a group, or with a negative gain: InputError naming the file, line and key
    const std::string text = "pid:\n  source: x\n  groups:\n    hip_yaw: {kp: 1, ki: 0, kd: -1}\n";
    const YamlField block(YAML::Load(text)["pid"], "m.yaml", "controllers.pid");
    CHECK_THROWS_WITH_AS(readPidGains(block), doctest::Contains("controllers.pid.groups.hip_yaw.kd"), InputError);
    const YamlField one(YAML::Load("pid:\n  source: x\n  groups:\n    hip_yaw: {kp: 1, ki: 0, kd: 1}\n")["pid"], "m.yaml",
                        "controllers.pid");
    CHECK_THROWS_WITH_AS(readPidGains(one), doctest::Contains("missing joint group 'hip_roll'"), InputError);
    ControlConfig without = control();
    without.controller_blocks.clear();
    plan.control = &without;
    plan.type = "pid";
    CHECK_THROWS_WITH_AS(makeController(plan), doctest::Contains("controllers.pid: missing"), InputError);
}
