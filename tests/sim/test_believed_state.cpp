// The controller's believed state against Simbody: with the readings and the base estimate equal
// to a state of the plant, the feet from the legs' forward kinematics, the sole wrenches turned
// into the world, the mass centre and the feed-forward's inverse dynamics must be the plant's
// own, computed by Simbody on the plant's system.
#include "shipped_model.h"
#include "hydroleg/stack/believed_state.h"
#include "hydroleg/sim/simbody_dynamics.h"
#include "hydroleg/stack/tree_nominal_dynamics.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/model/tree_kinematics.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <random>

using namespace hydroleg;

namespace {

using hydroleg::test::model;

Eigen::Vector3d toEigen(const SimTK::Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }

/// A plant state of the free-standing robot with random joint angles and rates and a tilted,
/// moving pelvis, with the readings and the estimate that say exactly that.
struct Case {
    SimTK::State s;
    SensorReadings read;
    BaseEstimate base;
};

Case randomCase(const Humanoid& robot, std::mt19937_64& rng) {
    std::uniform_real_distribution<double> q(-0.4, 0.4), v(-1.0, 1.0);
    Case c;
    c.s = robot.system().getDefaultState();
    for (int i = 0; i < kNumJoints; ++i) {
        c.read.angle[i] = q(rng);
        c.read.rate[i] = v(rng);
        robot.jointBody(i).setOneQ(c.s, 0, c.read.angle[i]);
        robot.jointBody(i).setOneU(c.s, 0, c.read.rate[i]);
    }
    c.base.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * q(rng), Eigen::Vector3d::UnitX()) *
                                            Eigen::AngleAxisd(0.3 * q(rng), Eigen::Vector3d::UnitY()) *
                                            Eigen::AngleAxisd(2 * q(rng), Eigen::Vector3d::UnitZ()));
    c.base.position = Eigen::Vector3d(v(rng), v(rng), 0.9 + 0.1 * v(rng));
    c.base.velocity = Eigen::Vector3d(v(rng), v(rng), v(rng));
    const Eigen::Vector3d w(v(rng), v(rng), v(rng));  // world
    c.read.gyro = c.base.orientation.inverse() * w;   // the gyro's: pelvis frame
    const Eigen::Quaterniond& o = c.base.orientation;
    robot.pelvis().setQToFitTransform(
        c.s, SimTK::Transform(SimTK::Rotation(SimTK::Quaternion(o.w(), o.x(), o.y(), o.z())),
                              SimTK::Vec3(c.base.position.x(), c.base.position.y(), c.base.position.z())));
    robot.pelvis().setUToFitVelocity(
        c.s, SimTK::SpatialVec(SimTK::Vec3(w.x(), w.y(), w.z()),
                               SimTK::Vec3(c.base.velocity.x(), c.base.velocity.y(), c.base.velocity.z())));
    robot.system().realize(c.s, SimTK::Stage::Velocity);
    return c;
}

}  // namespace

TEST_CASE("the believed state of the exact readings and estimate is the plant's state, quantity by quantity") {
    Humanoid plant(model(), Support::Ground, 0);
    const NominalHumanoid nominal(model(), Support::Ground, 0);
    plant.system().realizeTopology();
    const TreeNominalDynamics dynamics(model(), true, weldedPelvisPose(nominal.humanoid()));  // as a run's
    BelievedState believed(model(), dynamics, true);
    std::mt19937_64 rng(7);
    for (int trial = 0; trial < 5; ++trial) {
        const Case c = randomCase(plant, rng);
        believed.update(&c.base, c.read);
        for (int f = 0; f < 2; ++f) {
            const SimTK::MobilizedBody& foot = plant.foot(f == 0);
            // the legs' forward kinematics against Simbody's tree (origins ~0.9 m from the pelvis)
            CHECK_ABS((believed.footOrigin(f) - toEigen(foot.getBodyOriginLocation(c.s))).norm(), 0.0, 1e-12);
            const SimTK::Rotation& R = foot.getBodyRotation(c.s);
            for (int i = 0; i < 3; ++i)
                for (int j = 0; j < 3; ++j) CHECK_ABS(believed.footRotation(f)(i, j), R[i][j], 1e-12);
            // a reading in the foot's frame comes back as the world wrench at the sensor
            const SimTK::Vec3 F_world(30, -20, 400), M_world(5, -3, 1);
            const FootWrench w = believed.soleWrench(f, toEigen(~R * F_world), toEigen(~R * M_world));
            CHECK_ABS((w.force - toEigen(F_world)).norm(), 0.0, 1e-10);
            CHECK_ABS((w.moment - toEigen(M_world)).norm(), 0.0, 1e-12);
            const SimTK::Vec3 sensor(model().soleSensor().x(), model().soleSensor().y(), model().soleSensor().z());
            CHECK_ABS((w.origin - toEigen(foot.findStationLocationInGround(c.s, sensor))).norm(), 0.0, 1e-12);
        }
        const Eigen::Vector3d com = toEigen(plant.matter().calcSystemMassCenterLocationInGround(c.s));
        CHECK_ABS((believed.massCentre() - com).norm(), 0.0, 1e-12);
        // the tree's kinematics alone, the pelvis upright at the origin, against Simbody's
        SimTK::State scratch = plant.system().getDefaultState();
        const TreeKinematics tree(model().tree, jointNames());
        CHECK_ABS((tree.massCentre(c.read.angle) - plant.massCentre(scratch, c.read.angle, Eigen::Vector3d::Zero())).norm(),
                  0.0, 1e-12);
        // the feed-forward (the tree's Newton-Euler) against Simbody's inverse dynamics on the
        // plant's own state (velocity terms included, so the base's angular velocity from the
        // gyro counts)
        std::array<double, kNumJoints> accel{};
        for (int i = 0; i < kNumJoints; ++i) accel[i] = 2.0 * std::sin(1.0 + i);
        const Eigen::Vector3d pelvis_accel(0.3, -0.2, 0.5);
        const auto expected = plant.supportTorques(c.s, {0.7, 0.3}, pelvis_accel, accel);
        const auto got = believed.supportTorques({0.7, 0.3}, pelvis_accel, accel);
        for (int i = 0; i < kNumJoints; ++i) CHECK_ABS(got[i], expected[i], 3e-13 * (1 + std::abs(expected[i])));  // observed 2.8e-14
    }
}

TEST_CASE("the tree's feed-forward equals Simbody's on the nominal system: floating, on the ground unestimated, welded") {
    std::mt19937_64 rng(23);
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    for (const Support support : {Support::Ground, Support::FixedPelvis}) {
        const NominalHumanoid nominal(model(), support, 1.0);
        const TreeNominalDynamics tree(model(), support == Support::Ground, weldedPelvisPose(nominal.humanoid()));
        for (int trial = 0; trial < 6; ++trial) {
            // a fresh one each time: Simbody's keeps the last pelvis it was given when the next
            // configuration has none, the tree's takes the welded pose (both: at rest, upright)
            const SimbodyNominalDynamics simbody(nominal);
            CHECK_ABS((tree.weldedPelvis().position - simbody.weldedPelvis().position).norm(), 0.0, 0.0);
            BelievedConfiguration at;
            for (int i = 0; i < kNumJoints; ++i) at.angle[i] = 0.5 * u(rng), at.rate[i] = 2 * u(rng);
            at.floating = support == Support::Ground && trial % 3 != 2;  // every third: no estimate
            if (at.floating) {
                at.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitX()) *
                                                    Eigen::AngleAxisd(0.3 * u(rng), Eigen::Vector3d::UnitY()) *
                                                    Eigen::AngleAxisd(u(rng), Eigen::Vector3d::UnitZ()));
                at.position = Eigen::Vector3d(u(rng), u(rng), 0.9);
                at.velocity = Eigen::Vector3d(u(rng), u(rng), u(rng));
                at.angvel = Eigen::Vector3d(u(rng), u(rng), u(rng));
            }
            std::array<double, kNumJoints> accel{};
            for (double& a : accel) a = 5 * u(rng);
            const Eigen::Vector3d pelvis_accel(u(rng), u(rng), u(rng));
            const double l = 0.5 + 0.5 * u(rng);
            const auto expected = simbody.supportTorques(at, {l, 1 - l}, pelvis_accel, accel);
            const auto got = tree.supportTorques(at, {l, 1 - l}, pelvis_accel, accel);
            for (int i = 0; i < kNumJoints; ++i) {
                CAPTURE(jointNames()[i]);
                CAPTURE(trial);
                CHECK_ABS(got[i], expected[i], 2e-13 * (1 + std::abs(expected[i])));  // observed 1.3e-14
            }
        }
    }
}

TEST_CASE("the believed feet follow the estimate: a base estimate 1 cm off moves them by 1 cm") {
    const NominalHumanoid nominal(model(), Support::Ground, 0);
    const TreeNominalDynamics dynamics(model(), true, weldedPelvisPose(nominal.humanoid()));
    BelievedState believed(model(), dynamics, true);
    SensorReadings read;
    BaseEstimate base;
    base.position = Eigen::Vector3d(0, 0, 0.9);
    believed.update(&base, read);
    const Eigen::Vector3d left = believed.footOrigin(0);
    const Eigen::Vector3d com = believed.massCentre();
    base.position.x() += 0.01;
    believed.update(&base, read);
    CHECK_ABS(believed.footOrigin(0).x() - left.x(), 0.01, 1e-12);
    CHECK_ABS(believed.massCentre().x() - com.x(), 0.01, 1e-12);
    // a tilt of the estimate about x swings the feet (0.85 m below) sideways: 0.85·sin(0.01)
    base.orientation = Eigen::Quaterniond(Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()));
    believed.update(&base, read);
    const Eigen::Vector3d r = left - Eigen::Vector3d(0, 0, 0.9);
    const Eigen::Vector3d expected = Eigen::Vector3d(0.01, 0, 0.9) + Eigen::AngleAxisd(0.01, Eigen::Vector3d::UnitX()) * r;
    CHECK_ABS((believed.footOrigin(0) - expected).norm(), 0.0, 1e-12);
    CHECK(std::abs(believed.footOrigin(0).y() - left.y()) > 0.005);
}

TEST_CASE("the tree's holding torques against Simbody's inverse dynamics, the pelvis welded, at random postures") {
    Humanoid robot(model(), Support::FixedPelvis, 1.0);
    robot.system().realizeTopology();
    const TreeKinematics tree(model().tree, jointNames());
    std::mt19937_64 rng(11);
    std::uniform_real_distribution<double> angle(-0.5, 0.5);
    for (int trial = 0; trial < 5; ++trial) {
        std::array<double, kNumJoints> q{};
        for (double& v : q) v = angle(rng);
        SimTK::State s = robot.makeState(q);
        robot.system().realize(s, SimTK::Stage::Position);
        const auto expected = robot.holdingTorques(s);
        const auto got = tree.holdingTorques(q, Eigen::Vector3d(0, 0, -model().gravity_mps2));
        for (int i = 0; i < kNumJoints; ++i) {
            CAPTURE(jointNames()[i]);
            CHECK_ABS(got[i], expected[i], 1e-13 * (1 + std::abs(expected[i])));  // observed 8.9e-15 N·m
        }
    }
}
