// The per-leg MIMO design (issue 24) on the plant's linearization in the air: with the coupling
// removed from the leg's model it is eq. (6)'s design joint by joint (the discrete LQR on each
// joint's own 3 × 3 block), and with the coupling its gains couple the joints by the little the
// linearization says.
#include "hydroleg/sim/mimo_design.h"
#include "hydroleg/control/lqr.h"
#include "hydroleg/control/zoh.h"
#include "hydroleg/model/robot_model.h"

#include "approx.h"
#include <doctest/doctest.h>

using namespace hydroleg;

namespace {
const RobotModel& model() {
    static const RobotModel m = loadRobotModel(std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml");
    return m;
}
}  // namespace

TEST_CASE("MIMO design: without the coupling it is each joint's own discrete LQR; with it, gains nearly diagonal") {
    Humanoid robot(model(), Support::FixedPelvis, 1.0);
    robot.system().realizeTopology();
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model().standardAngle(jointNames()[i]);
    const SimTK::State s = holdingState(robot, q);
    const Linearization L = linearize(robot, s);
    const Eigen::Vector3d w(model().lqr_Q(0, 0), model().lqr_Q(1, 1), model().lqr_Q(2, 2));
    const double dt = 1e-3;
    for (int leg = 0; leg < 2; ++leg) {
        const LegLqrDesign decoupled = designLegLqr(L, s, robot, leg, "swing", dt, w, model().lqr_R, true);
        CHECK(decoupled.coupling == 0);
        Eigen::MatrixXd Ac, Bc;
        legModel(L, leg, true, Ac, Bc);
        for (int j = 0; j < kJointsPerLeg; ++j) {
            CAPTURE(jointNames()[leg * kJointsPerLeg + j]);
            Eigen::MatrixXd Phi, Gamma;
            discretizeZoh(Eigen::MatrixXd(Ac.block(3 * j, 3 * j, 3, 3)), Eigen::MatrixXd(Bc.block(3 * j, j, 3, 1)), dt,
                          Phi, Gamma);
            const DlqrResult own = solveDlqr(Phi, Gamma, Eigen::Matrix3d(w.asDiagonal()) * dt,
                                             Eigen::MatrixXd::Constant(1, 1, model().lqr_R * dt));
            const Eigen::RowVectorXd k = decoupled.K.block(j, 3 * j, 1, 3);
            CHECK((k - own.K).norm() <= 1e-9 * own.K.norm());
        }
        const LegLqrDesign coupled = designLegLqr(L, s, robot, leg, "swing", dt, w, model().lqr_R);
        MESSAGE("leg " << leg << ": gain coupling " << coupled.coupling << ", residual " << coupled.relative_residual);
        CHECK(coupled.relative_residual < 1e-12);
        CHECK(coupled.poles.cwiseAbs().maxCoeff() < 1);
        // observed 0.013: the stiff torque loops leave little for the inertial coupling to do
        CHECK(coupled.coupling > 0.005);
        CHECK(coupled.coupling < 0.03);
        // the mass matrix the feed-forward uses: M·(∂θ̈/∂τ) = I
        Eigen::MatrixXd Mut(kJointsPerLeg, kJointsPerLeg);
        for (int i = 0; i < kJointsPerLeg; ++i)
            for (int j = 0; j < kJointsPerLeg; ++j)
                Mut(i, j) = L.A(L.rate[leg * kJointsPerLeg + i], L.torque[leg * kJointsPerLeg + j]);
        CHECK((coupled.mass_matrix * Mut - Eigen::MatrixXd::Identity(kJointsPerLeg, kJointsPerLeg)).norm() < 1e-9);
    }
}

TEST_CASE("MIMO design standing on both soles: the closed chain through the ground couples the gains") {
    const std::array<LegLqrDesign, 2> d = doubleSupportDesigns(model(), 1e-3);
    for (int leg = 0; leg < 2; ++leg) {
        MESSAGE("leg " << leg << ": gain coupling " << d[leg].coupling << ", residual " << d[leg].relative_residual);
        CHECK(d[leg].relative_residual < 1e-12);  // observed 9.5e-14
        CHECK(d[leg].poles.cwiseAbs().maxCoeff() < 1);
        // observed 0.83, against 0.013 in the air: the feet on their pads tie the joints together
        CHECK(d[leg].coupling > 0.4);
    }
    // the robot is symmetric: the two legs' designs are mirror images, alike in their coupling
    CHECK_REL(d[0].coupling, d[1].coupling, 1e-6);
}
