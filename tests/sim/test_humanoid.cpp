// The assembled robot: mass, the joint-model calibration against the paper, and static torques
// from Simbody's inverse dynamics against closed forms from the URDF numbers.
#include "shipped_model.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/design/controller_factory.h"
#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/analysis/joint_report.h"
#include "hydroleg/motion/motion.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {
using hydroleg::test::control;
using hydroleg::test::model;
using hydroleg::test::modelFile;
int jointIndex(const std::string& name) {
    for (int i = 0; i < kNumJoints; ++i)
        if (jointNames()[i] == name) return i;
    return -1;
}
// Σ m·(depth of COM below the hip) over everything the left hip pitch moves (straight leg).
double legMassMoment() {
    const UrdfTree& t = model().tree;
    const double L1 = model().legGeometry(true).thigh_m, L2 = model().legGeometry(true).shank_m;
    double mz = 0;
    mz += t.link("l_thigh").mass * -t.link("l_thigh").com.z();
    mz += t.link("l_shank").mass * (L1 - t.link("l_shank").com.z());
    for (const char* n : {"l_ankle_yaw_link", "l_ankle_pitch_link", "l_foot"})
        mz += t.link(n).mass * (L1 + L2 - t.link(n).com.z());
    return mz;
}
// Σ m·(COM ahead of the hip) over the same bodies: only the foot's COM is ahead of its axis.
double legForwardMoment() {
    const UrdfTree& t = model().tree;
    double mx = 0;
    for (const char* n : {"l_thigh", "l_shank", "l_ankle_yaw_link", "l_ankle_pitch_link", "l_foot"})
        mx += t.link(n).mass * t.link(n).com.x();
    return mx;
}
}  // namespace

TEST_CASE("the robot weighs 80 kg and has Table I's leg geometry") {
    CHECK_REL(model().tree.totalMass(), 80.0, 1e-9);
    const LegGeometry l = model().legGeometry(true), r = model().legGeometry(false);
    CHECK(l.thigh_m == doctest::Approx(0.38174));
    CHECK(l.shank_m == doctest::Approx(0.38075));
    CHECK(l.hip_in_pelvis.y() - r.hip_in_pelvis.y() == doctest::Approx(0.1778));
}

TEST_CASE("joint models: hip pitch within 10%, hips and knee within 20% of the paper") {
    const auto joints = calibrateJoints(model());
    for (const auto& c : joints) {
        CAPTURE(c.name);
        const std::string g = jointGroup(c.name);
        const double dI = c.inertia / c.paper_inertia - 1;
        if (g == "hip_pitch") {
            CHECK(std::abs(dI) < 0.10);
            CHECK(std::abs(c.gravity_stiffness / c.paper_gravity_stiffness - 1) < 0.10);
        } else if (g == "hip_roll" || g == "knee_pitch") {
            CHECK(std::abs(dI) < 0.20);
            CHECK(std::abs(c.gravity_stiffness / c.paper_gravity_stiffness - 1) < 0.20);
        } else if (g == "hip_yaw") {
            CHECK(std::abs(dI) < 0.20);
            CHECK(std::abs(c.gravity_stiffness) < 1e-6);  // yaw about the vertical: no gravity
        } else if (g == "ankle_pitch" || g == "ankle_roll") {
            // Inertia matched; gravity stiffness cannot also be (README, "The model"): the
            // paper's ankle needs m·l ≈ 0.2 kg·m of foot, which its knee model cannot carry.
            CHECK(std::abs(dI) < 0.20);
            CHECK_REL(c.gravity_stiffness / c.paper_gravity_stiffness, 0.4128, 1e-3);  // observed 0.412776
        } else if (g == "ankle_yaw") {
            CHECK_REL(dI, -0.4126, 1e-3);  // observed -0.412605: bounded by Ixx + Iyy of the foot
        }
    }
}

TEST_CASE("locked inertia of the hip pitch is the parallel-axis sum over the leg") {
    const UrdfTree& t = model().tree;
    const double L1 = 0.38174, L2 = 0.38075;
    auto term = [&](const char* n, double dz) {
        const UrdfLink& k = t.link(n);
        const double z = dz - k.com.z(), x = k.com.x();
        return k.inertia_com(1, 1) + k.mass * (x * x + z * z);
    };
    const double I = term("l_thigh", 0) + term("l_shank", L1) + term("l_ankle_yaw_link", L1 + L2) +
                     term("l_ankle_pitch_link", L1 + L2) + term("l_foot", L1 + L2);
    const auto c = calibrateJoints(model());
    CHECK_REL(c[jointIndex("l_hip_pitch")].inertia, I, 1e-12);
}

TEST_CASE("static hip torque equals gravity's g*(mz*sin q - mx*cos q) from Simbody inverse dynamics") {
    Humanoid robot(model(), Support::FixedPelvis, 1.0);
    std::array<double, kNumJoints> q{};
    const double angle = 0.4;
    q[jointIndex("l_hip_pitch")] = angle;
    const SimTK::State s = robot.makeState(q);
    const auto hold = robot.holdingTorques(s);
    // A COM at depth d and forward offset x, turned by q about +y, needs m·g·(d·sin q − x·cos q).
    const double g = model().gravity_mps2;
    const double expected = g * (legMassMoment() * std::sin(angle) - legForwardMoment() * std::cos(angle));
    CHECK_REL(hold[jointIndex("l_hip_pitch")], expected, 1e-10);
    // The right leg still hangs straight: only the foot's forward COM loads its hip.
    CHECK_REL(hold[jointIndex("r_hip_pitch")], -g * legForwardMoment(), 1e-10);
    // The gravity stiffness at the zero pose is the same m·g·l.
    const auto k = robot.gravityStiffness(robot.makeState({}));
    CHECK_REL(k[jointIndex("l_hip_pitch")], model().gravity_mps2 * legMassMoment(), 1e-6);
}

TEST_CASE("makeState starts every actuator at its holding torque") {
    Humanoid robot(model(), Support::FixedPelvis, 1.0);
    std::array<double, kNumJoints> q{};
    q[jointIndex("r_knee_pitch")] = 0.8;
    q[jointIndex("r_hip_pitch")] = -0.4;
    const SimTK::State s = robot.makeState(q);
    const auto hold = robot.holdingTorques(s);
    for (int i = 0; i < kNumJoints; ++i) CHECK(robot.actuator(i).getTorque(s) == doctest::Approx(hold[i]));
    CHECK(std::abs(hold[jointIndex("r_knee_pitch")]) > 1.0);
}

TEST_CASE("standing at rest on the ground: actuator torques equal Simbody's inverse dynamics") {
    // Stand under eq. (5) for 2 s, then compare each actuator's torque with the torque that
    // holds that very state still (M·0 + c − g − contact forces), from Simbody itself.
    const NominalHumanoid nominal(model(), Support::Ground, 0);
    Humanoid robot(model(), Support::Ground, 0);
    PelvisMotionParams still;
    still.peak_to_peak_m = 0;
    const PelvisMotion motion(still, model().legGeometry(true), model().legGeometry(false));
    const ControlPlan plan = makeControlPlan(control(), GainMode::Middle, false);
    auto* handler = new JointControllerHandler(robot, nominal, motion, makeController(plan, modelFile(), 1000), 1000, 0, nullptr);
    robot.system().addEventHandler(handler);
    robot.system().realizeTopology();
    SimTK::State s = robot.makeStandingState(motion.targets(0).q);
    handler->update(s);
    SimTK::RungeKutta3Integrator integ(robot.system());
    integ.setAccuracy(1e-4);
    integ.setMaximumStepSize(1e-3);
    SimTK::TimeStepper ts(robot.system(), integ);
    ts.initialize(s);
    ts.stepTo(2.0);
    SimTK::State end = integ.getState();
    robot.system().realize(end, SimTK::Stage::Velocity);
    const auto hold = robot.holdingTorques(end);
    double worst_rate = 0;
    for (int i = 0; i < kNumJoints; ++i) worst_rate = std::max(worst_rate, std::abs(robot.actuator(i).getRate(end)));
    CHECK(worst_rate < 2e-3);  // at rest
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(jointNames()[i]);
        CHECK(robot.actuator(i).getTorque(end) == doctest::Approx(hold[i]).epsilon(0.02).scale(1.0));
    }
    const double knee = robot.actuator(jointIndex("l_knee_pitch")).getTorque(end);
    CHECK(std::abs(knee) > 10);  // the knees really carry the body
}

TEST_CASE("the fall rule sees a kneeling robot: a shank's box below the ground while every joint centre is above it") {
    const RobotModel model = loadRobotModel(std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml");
    Humanoid robot(model, Support::Ground, 1.0);
    robot.system().realizeTopology();
    std::array<double, kNumJoints> q{};
    for (int leg = 0; leg < 2; ++leg) {  // kneel: thighs forward, shanks back and nearly level
        q[leg * kJointsPerLeg + 2] = -1.2;  // hip pitch
        q[leg * kJointsPerLeg + 3] = 2.4;   // knee
    }
    SimTK::State s = robot.makeState(q);
    robot.system().realize(s, SimTK::Stage::Position);
    // the lowest joint centre, then the pelvis lowered until it sits 1 cm above the ground
    auto lowestOrigin = [&](const SimTK::State& st) {
        double lo = 1e9;
        for (int i = 0; i < kNumJoints; ++i)
            if (jointNames()[i].find("ankle") == std::string::npos)
                lo = std::min(lo, robot.jointBody(i).getBodyOriginLocation(st)[2]);
        return lo;
    };
    const double drop = lowestOrigin(s) - 0.01;
    robot.pelvis().setQToFitTranslation(s, robot.pelvis().getBodyOriginLocation(s) - SimTK::Vec3(0, 0, drop));
    robot.system().realize(s, SimTK::Stage::Position);
    CHECK_REL(lowestOrigin(s), 0.01, 1e-6);
    CHECK(robot.lowestNonFootHeight(s) < 0.0);  // the links' boxes reach through the ground
}

namespace {
// The weight moment m·g·((c − p) × ẑ) about joint j's axis, summed over the leg links from
// `first` to `last` of jointNames()' chain order (each link carried by the joint of that index).
double weightMoment(const Humanoid& robot, const SimTK::State& s, int j, int first, int last) {
    const SimTK::MobilizedBody& child = robot.jointBody(j);
    const SimTK::Vec3 p = child.getBodyOriginLocation(s);  // link frames sit at the joint centres
    const Eigen::Vector3d a = model().tree.joint(jointNames()[j]).axis;
    const SimTK::Vec3 axis = child.getBodyRotation(s) * SimTK::Vec3(a.x(), a.y(), a.z());
    double moment = 0;
    for (int b = first; b <= last; ++b) {
        const SimTK::MobilizedBody& mb = robot.jointBody(b);
        const SimTK::Vec3 c = mb.findStationLocationInGround(s, mb.getBodyMassCenterStation(s));
        moment += mb.getBodyMass(s) * model().gravity_mps2 * SimTK::dot(axis, (c - p) % SimTK::Vec3(0, 0, 1));
    }
    return moment;
}
}  // namespace

TEST_CASE("support torques, standing on the left foot: each joint carries the weight of what is above it") {
    // At rest, all of the weight on the left sole: the left leg's joint j must hold up everything
    // that is not below it — its torque is the weight moment of the pelvis, the right leg and the
    // left links above j, −Σ m·g·((c − p_j) × ẑ)·axis (the ground pushes the robot's weight up
    // through its mass centre); the right leg's joint j holds only the links below it.
    Humanoid robot(model(), Support::Ground, 0);
    robot.system().realizeTopology();
    std::array<double, kNumJoints> q{};
    for (int side = 0; side < 2; ++side) {  // a bent stance, turned a little in every joint
        const int o = side * kJointsPerLeg;
        q[o + 0] = 0.05, q[o + 1] = 0.04, q[o + 2] = -0.45, q[o + 3] = 0.8, q[o + 4] = -0.03,
        q[o + 5] = -0.33, q[o + 6] = -0.05;
    }
    q[kJointsPerLeg + 2] = -0.1;  // the right leg forward, off the ground
    SimTK::State s = robot.makeStandingState(q);
    s.updU() = 0;
    robot.system().realize(s, SimTK::Stage::Velocity);
    const auto tau = robot.supportTorques(s, {1.0, 0.0}, Eigen::Vector3d::Zero(), {});
    const SimTK::MobilizedBody& pel = robot.pelvis();
    for (int j = 0; j < kJointsPerLeg; ++j) {
        CAPTURE(jointNames()[j]);
        // everything not beyond j: the pelvis, the right leg, the left links j−1 … 0 above it
        SimTK::Vec3 p = robot.jointBody(j).getBodyOriginLocation(s);
        const Eigen::Vector3d a = model().tree.joint(jointNames()[j]).axis;
        const SimTK::Vec3 axis = robot.jointBody(j).getBodyRotation(s) * SimTK::Vec3(a.x(), a.y(), a.z());
        const SimTK::Vec3 cp = pel.findStationLocationInGround(s, pel.getBodyMassCenterStation(s));
        double above = pel.getBodyMass(s) * model().gravity_mps2 * SimTK::dot(axis, (cp - p) % SimTK::Vec3(0, 0, 1));
        above += weightMoment(robot, s, j, kJointsPerLeg, kNumJoints - 1);
        if (j > 0) above += weightMoment(robot, s, j, 0, j - 1);
        CHECK(tau[j] == doctest::Approx(-above).epsilon(1e-11).scale(1.0));
        const int r = kJointsPerLeg + j;  // the swinging right leg
        CHECK(tau[r] == doctest::Approx(weightMoment(robot, s, r, r, kNumJoints - 1)).epsilon(1e-11).scale(1.0));
    }
    CHECK(std::abs(tau[jointIndex("l_knee_pitch")]) > 100);  // the stance knee carries the robot
}

TEST_CASE("support torques are an inverse dynamics: applied, they give back the planned accelerations") {
    // The pelvis welded: no ground push, the torques are M·q̈ + c(q, q̇) − g(q); Simbody's forward
    // dynamics (the articulated-body pass, another algorithm than the residual's) must return q̈.
    Humanoid robot(model(), Support::FixedPelvis, 1.2);
    std::array<double, kNumJoints> q{}, accel{};
    for (int i = 0; i < kNumJoints; ++i) {
        q[i] = 0.1 * std::sin(1.3 * i + 0.4);
        accel[i] = 3.0 * std::cos(0.7 * i + 0.2);
    }
    q[jointIndex("l_knee_pitch")] = q[jointIndex("r_knee_pitch")] = 0.6;
    SimTK::State s = robot.makeState(q);
    for (int i = 0; i < kNumJoints; ++i) robot.jointBody(i).setOneU(s, 0, 0.0);  // no damping force
    robot.system().realize(s, SimTK::Stage::Velocity);
    const auto tau = robot.supportTorques(s, {0.5, 0.5}, Eigen::Vector3d::Zero(), accel);
    for (int i = 0; i < kNumJoints; ++i) robot.actuator(i).setTorque(s, tau[i]);
    robot.system().realize(s, SimTK::Stage::Acceleration);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(jointNames()[i]);
        CHECK(robot.jointBody(i).getOneUDot(s, 0) == doctest::Approx(accel[i]).epsilon(1e-11).scale(1.0));
    }
}
