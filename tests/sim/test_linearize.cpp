// The plant's linearization against what is known of it: the actuator rows are eq. (1)'s
// coefficients exactly; the rigid rows are Simbody's mass matrix (M·∂u̇/∂τ = I) and its gravity
// stiffness (the diagonal of M·∂u̇/∂q); the two step sizes agree.
#include "shipped_model.h"
#include "hydroleg/sim/linearize.h"
#include "hydroleg/model/robot_model.h"

#include "approx.h"
#include <doctest/doctest.h>

using namespace hydroleg;

namespace {
using hydroleg::test::model;
std::array<double, kNumJoints> standard() {
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model().standardAngle(jointNames()[i]);
    return q;
}
}  // namespace

TEST_CASE("linearization in the air: eq. (1)'s actuator rows, Simbody's mass matrix and gravity stiffness") {
    Humanoid robot(model(), Support::FixedPelvis, 1.0);
    robot.system().realizeTopology();
    const SimTK::State s = holdingState(robot, standard());
    const Linearization L = linearize(robot, s);
    REQUIRE(L.A.rows() == 3 * kNumJoints);
    MESSAGE("step residual " << L.step_residual);
    CHECK(L.step_residual < 1e-9);  // observed 3.2e-11
    SimTK::State sp = s;
    robot.system().realize(sp, SimTK::Stage::Position);
    SimTK::Matrix Ms;
    robot.matter().calcM(sp, Ms);
    Eigen::MatrixXd M(kNumJoints, kNumJoints), Aut(kNumJoints, kNumJoints), Auq(kNumJoints, kNumJoints);
    const auto kg = robot.gravityStiffness(sp);
    for (int i = 0; i < kNumJoints; ++i)
        for (int j = 0; j < kNumJoints; ++j) {
            const int ui = robot.jointBody(i).getFirstUIndex(sp), uj = robot.jointBody(j).getFirstUIndex(sp);
            M(i, j) = Ms(ui, uj);
            Aut(i, j) = L.A(L.rate[i], L.torque[j]);
            Auq(i, j) = L.A(L.rate[i], L.angle[j]);
        }
    const Eigen::MatrixXd MA = M * Aut;
    CHECK_ABS((MA - Eigen::MatrixXd::Identity(kNumJoints, kNumJoints)).cwiseAbs().maxCoeff(), 0.0, 1e-9);  // observed 8.2e-11
    const Eigen::MatrixXd MQ = M * Auq;
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(jointNames()[i]);
        const ActuatorParams& p = robot.actuator(i).params();
        const double C = momentArm(p, standard()[i]);
        // eq. (1)'s torque row: τ̇ = −C²a·θ̇ − b·τ + C·c·u, nothing else
        CHECK_REL(L.A(L.torque[i], L.rate[i]), -C * C * p.a, 1e-12);  // observed 2.9e-14
        CHECK_REL(L.A(L.torque[i], L.torque[i]), -p.b, 2e-9);         // 1.6e-10: a 1e-6 relative step on τ
        CHECK_REL(L.B(L.torque[i], i), C * p.c, 1e-14);
        double others = 0;
        for (int k = 0; k < L.A.cols(); ++k)
            if (k != L.rate[i] && k != L.torque[i] && k != L.angle[i]) others = std::max(others, std::abs(L.A(L.torque[i], k)));
        CHECK(others == 0);
        // the angle row: θ̇ = u
        CHECK_REL(L.A(L.angle[i], L.rate[i]), 1.0, 1e-12);
        // the gravity stiffness: held still, a joint's own ∂(M·u̇)/∂θ is −∂(holding torque)/∂θ
        // (observed 1.7e-10 relative, 1.2e-11 N·m/rad absolute; both sides are differences)
        if (std::abs(kg[i]) > 1.0) CHECK_REL(-MQ(i, i), kg[i], 2e-9);
        else CHECK_ABS(-MQ(i, i), kg[i], 2e-10);
    }
}

TEST_CASE("linearization standing on the ground: the free pelvis in Euler angles, the pads as states") {
    Humanoid robot(model(), Support::Ground, 0);
    robot.system().realizeTopology();
    const SimTK::State s = holdingState(robot, standard());
    const Linearization L = linearize(robot, s);
    MESSAGE("standing: " << L.A.rows() << " states, step residual " << L.step_residual);
    CHECK(L.A.rows() == 2 * (kNumJoints + 6) + kNumJoints + int(2 * model().solePoints().size()));
    CHECK(std::count(L.states.begin(), L.states.end(), "q:pelvis_z") == 1);
    CHECK(L.step_residual < 2e-9);  // observed 1.1e-10
    for (int i = 0; i < kNumJoints; ++i)
        CHECK_REL(L.B(L.torque[i], i), momentArm(robot.actuator(i).params(), standard()[i]) * robot.actuator(i).params().c,
                  1e-12);  // observed 1.4e-14
    // standing still: nothing grows faster than the slowest pad relaxes (a standing robot is
    // not a stable system without its controller, but its fast modes are)
    const Eigen::VectorXcd ev = L.eigenvalues();
    int unstable = 0;
    for (Eigen::Index k = 0; k < ev.size(); ++k) unstable += ev(k).real() > 1e-6;
    MESSAGE("open-loop eigenvalues with a positive real part: " << unstable);
}
