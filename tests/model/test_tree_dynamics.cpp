// The tree's Newton-Euler (model/tree_dynamics.h) on trees whose answers are known in closed
// form: one pendulum among massless links, and a body falling free. Against Simbody on the
// shipped robot: tests/sim/test_believed_state.cpp.
#include "hydroleg/model/tree_dynamics.h"
#include "hydroleg/model/robot_model.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {

constexpr double kMass = 3.0, kLength = 0.4, kIxx = 0.05, kG = 9.81;

/// A root of 2 kg and, on joint 0 (the first of jointNames(), axis x at (0.1, 0, 0) in the root),
/// a pendulum of kMass with its mass centre kLength below the axis and kIxx about it; the other
/// actuated joints move massless links on the root.
UrdfTree pendulumTree() {
    UrdfTree t;
    t.root = "root";
    UrdfLink root;
    root.name = "root";
    root.mass = 2.0;
    root.inertia_com = Eigen::Vector3d(0.1, 0.2, 0.3).asDiagonal();
    t.links.push_back(root);
    for (int i = 0; i < kNumJoints; ++i) {
        UrdfLink l;
        l.name = "link" + std::to_string(i);
        UrdfJoint j;
        j.name = jointNames()[i];
        j.parent = "root";
        j.child = l.name;
        if (i == 0) {
            l.mass = kMass;
            l.com = Eigen::Vector3d(0, 0, -kLength);
            l.inertia_com = Eigen::Vector3d(kIxx, 0.07, 0.02).asDiagonal();
            j.origin_xyz = Eigen::Vector3d(0.1, 0, 0);
            j.axis = Eigen::Vector3d::UnitX();
        } else {
            j.origin_xyz = Eigen::Vector3d(0, 0.01 * i, 0);
            j.axis = Eigen::Vector3d::UnitY();
        }
        t.links.push_back(l);
        t.joints.push_back(j);
    }
    return t;
}

}  // namespace

TEST_CASE("tree dynamics: a pendulum's torque is (I + m·l²)·q̈ + m·g·l·sin q + m·l·a_y·cos q, about a fixed axis") {
    TreeDynamics tree(pendulumTree(), jointNames(), Eigen::Vector3d(0, 0, -kG));
    for (const double q : {0.0, 0.3, -1.1, 2.0})
        for (const double qd : {0.0, 2.5})
            for (const double qdd : {0.0, -4.0}) {
                for (const double ay : {0.0, 1.5}) {
                    RootMotion root;
                    root.position = Eigen::Vector3d(0.3, -0.2, 1.0);  // where the root is does not matter
                    root.accel = Eigen::Vector3d(0, ay, 0);
                    std::array<double, kNumJoints> qa{}, qda{}, qdda{};
                    qa[0] = q, qda[0] = qd, qdda[0] = qdd;
                    tree.compute(root, qa, qda, qdda);
                    const auto tau = tree.jointTorques();
                    const double expected = (kIxx + kMass * kLength * kLength) * qdd +
                                            kMass * kG * kLength * std::sin(q) + kMass * kLength * ay * std::cos(q);
                    CAPTURE(q);
                    CAPTURE(qd);
                    CHECK_ABS(tau[0], expected, 1e-12);
                    for (int i = 1; i < kNumJoints; ++i) CHECK_ABS(tau[i], 0.0, 1e-12);  // massless
                    // the root's push: the whole weight and the pendulum's mass-centre acceleration
                    // (tangential q̈·l and centripetal q̇²·l toward the axis, in the y-z plane)
                    const Eigen::Vector3d r(0, kLength * std::sin(q), -kLength * std::cos(q));
                    const Eigen::Vector3d t(0, std::cos(q), std::sin(q)), in = -r / kLength;
                    const Eigen::Vector3d a_c = Eigen::Vector3d(0, ay, 0) + kLength * qdd * t + kLength * qd * qd * in;
                    const Eigen::Vector3d F = 2.0 * Eigen::Vector3d(0, ay, kG) + kMass * (a_c + Eigen::Vector3d(0, 0, kG));
                    CHECK_ABS((tree.rootForce() - F).norm(), 0.0, 1e-11);
                }
            }
}

TEST_CASE("tree dynamics: a tree falling free with gravity's acceleration needs no torque and no push") {
    // every link falls at g (the joints still, nothing turning): m·(a − g) = 0 link by link
    const UrdfTree tree_file = pendulumTree();
    TreeDynamics tree(tree_file, jointNames(), Eigen::Vector3d(0, 0, -kG));
    RootMotion root;
    root.R = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    root.velocity = Eigen::Vector3d(1, -2, 0.5);
    root.accel = Eigen::Vector3d(0, 0, -kG);
    std::array<double, kNumJoints> q{}, qd{}, qdd{};
    q[0] = 0.7;
    tree.compute(root, q, qd, qdd);
    const auto tau = tree.jointTorques();
    for (int i = 0; i < kNumJoints; ++i) CHECK_ABS(tau[i], 0.0, 1e-12);
    CHECK_ABS(tree.rootForce().norm(), 0.0, 1e-12);
    CHECK_ABS(tree.rootMoment().norm(), 0.0, 1e-12);
}

TEST_CASE("tree dynamics: a wrench applied to a link is what the root and the joints no longer supply") {
    TreeDynamics tree(pendulumTree(), jointNames(), Eigen::Vector3d(0, 0, -kG));
    std::array<double, kNumJoints> q{}, qd{}, qdd{};
    q[0] = 0.5;
    RootMotion root;
    tree.compute(root, q, qd, qdd);
    const auto held = tree.jointTorques();
    const Eigen::Vector3d F0 = tree.rootForce();
    // hold the pendulum's mass centre up with its weight: joint 0 needs nothing, the root carries the rest
    const int link = tree.linkIndex("link0");
    const Eigen::Vector3d c = tree.origin(link) + tree.rotation(link) * Eigen::Vector3d(0, 0, -kLength);
    tree.apply(link, Eigen::Vector3d(0, 0, kMass * kG), Eigen::Vector3d::Zero(), c);
    const auto tau = tree.jointTorques();
    CHECK_REL(held[0], kMass * kG * kLength * std::sin(0.5), 1e-12);
    CHECK_ABS(tau[0], 0.0, 1e-12);
    CHECK_ABS((tree.rootForce() - (F0 - Eigen::Vector3d(0, 0, kMass * kG))).norm(), 0.0, 1e-12);
    CHECK_ABS(tree.rootForce().z(), 2.0 * kG, 1e-12);
}

TEST_CASE("tree dynamics: a tree that lacks an actuated joint is refused") {
    UrdfTree t = pendulumTree();
    t.joints[3].name = "not_a_joint";
    CHECK_THROWS_AS(TreeDynamics(t, jointNames(), Eigen::Vector3d(0, 0, -kG)), std::invalid_argument);
}

TEST_CASE("a joint axis turns a matrix as Eigen's axis-angle product does: x, y, z and a general axis") {
    const Eigen::Matrix3d R = Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, -2, 0.5).normalized()).toRotationMatrix();
    for (const Eigen::Vector3d& a : {Eigen::Vector3d::UnitX().eval(), Eigen::Vector3d::UnitY().eval(),
                                     Eigen::Vector3d::UnitZ().eval(), Eigen::Vector3d(0.3, 0.4, -0.2)})
        for (const double q : {-2.5, -0.3, 0.0, 0.9, 3.0}) {
            const JointAxis axis(a);
            const Eigen::Matrix3d expected = R * Eigen::AngleAxisd(q, a.normalized()).toRotationMatrix();
            CHECK_ABS((axis.turned(R, q) - expected).norm(), 0.0, 1e-15);  // observed 1.7e-16
        }
    CHECK(JointAxis(Eigen::Vector3d::UnitY()).unit == 1);
    CHECK(JointAxis(-Eigen::Vector3d::UnitY()).unit == -1);  // the general form
}
