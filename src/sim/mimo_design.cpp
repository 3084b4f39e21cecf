#include "hydroleg/sim/mimo_design.h"

#include "hydroleg/control/lqr.h"
#include "hydroleg/control/zoh.h"

namespace hydroleg {

void legModel(const Linearization& L, int leg, bool decoupled, Eigen::MatrixXd& A, Eigen::MatrixXd& B) {
    constexpr int n = 3 * kJointsPerLeg;
    A = Eigen::MatrixXd::Zero(n, n);
    B = Eigen::MatrixXd::Zero(n, kJointsPerLeg);
    auto row = [&](int j, int k) {  // the linearization's index of joint j's state k (θ, θ̇, τ)
        const int i = leg * kJointsPerLeg + j;
        return k == 0 ? L.angle[i] : k == 1 ? L.rate[i] : L.torque[i];
    };
    for (int j = 0; j < kJointsPerLeg; ++j)
        for (int k = 0; k < 3; ++k) {
            for (int jj = 0; jj < kJointsPerLeg; ++jj) {
                if (decoupled && jj != j) continue;
                for (int kk = 0; kk < 3; ++kk) A(3 * j + k, 3 * jj + kk) = L.A(row(j, k), row(jj, kk));
                B(3 * j + k, jj) = L.B(row(j, k), leg * kJointsPerLeg + jj);
            }
        }
}

LegLqrDesign designLegLqr(const Linearization& L, const SimTK::State& s, const Humanoid& robot, int leg,
                          const std::string& mode, double dt_s, const Eigen::Vector3d& q_weights, double r,
                          bool decoupled) {
    LegLqrDesign d;
    d.leg = leg;
    d.mode = mode;
    d.dt_s = dt_s;
    Eigen::MatrixXd Ac, Bc;
    legModel(L, leg, decoupled, Ac, Bc);
    discretizeZoh(Ac, Bc, dt_s, d.A, d.B);
    constexpr int n = 3 * kJointsPerLeg;
    d.Q = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < kJointsPerLeg; ++j) d.Q.block(3 * j, 3 * j, 3, 3) = q_weights.asDiagonal();
    d.Q *= dt_s;
    d.R = Eigen::MatrixXd::Identity(kJointsPerLeg, kJointsPerLeg) * (r * dt_s);
    const DlqrResult res = solveDlqr(d.A, d.B, d.Q, d.R);
    d.K = res.K;
    d.poles = res.poles;
    d.relative_residual = res.relative_residual;
    double own = 0, cross = 0;
    for (int i = 0; i < kJointsPerLeg; ++i)
        for (int j = 0; j < kJointsPerLeg; ++j) {
            const double e = d.K.block(i, 3 * j, 1, 3).squaredNorm();
            (i == j ? own : cross) += e;
        }
    d.coupling = std::sqrt(cross / own);
    // the holding point and the gravity stiffness around it
    Eigen::MatrixXd Muq(kJointsPerLeg, kJointsPerLeg), Mut(kJointsPerLeg, kJointsPerLeg);
    for (int j = 0; j < kJointsPerLeg; ++j) {
        const int i = leg * kJointsPerLeg + j;
        d.angle0[j] = robot.actuator(i).getAngle(s);
        d.torque0[j] = robot.actuator(i).getTorque(s);
        for (int jj = 0; jj < kJointsPerLeg; ++jj) {
            const int ii = leg * kJointsPerLeg + jj;
            Muq(j, jj) = L.A(L.rate[i], L.angle[ii]);
            Mut(j, jj) = L.A(L.rate[i], L.torque[ii]);
        }
    }
    // θ̈ = Mut·(τ − τ_hold(θ)) near the holding point, so ∂τ_hold/∂θ = −Mut⁻¹·Muq
    d.gravity_stiffness = -Mut.partialPivLu().solve(Muq);
    d.mass_matrix = Mut.inverse();
    return d;
}

namespace {
std::array<LegLqrDesign, 2> designsAtStandard(const RobotModel& model, Support support, const char* mode, double dt_s) {
    Humanoid robot(model, support, 1.0);
    robot.system().realizeTopology();
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model.standardAngle(jointNames()[i]);
    const SimTK::State s = holdingState(robot, q);
    const Linearization L = linearize(robot, s);
    const Eigen::Vector3d w(model.lqr_Q(0, 0), model.lqr_Q(1, 1), model.lqr_Q(2, 2));
    return {designLegLqr(L, s, robot, 0, mode, dt_s, w, model.lqr_R),
            designLegLqr(L, s, robot, 1, mode, dt_s, w, model.lqr_R)};
}
}  // namespace

std::array<LegLqrDesign, 2> swingDesigns(const RobotModel& model, double dt_s) {
    return designsAtStandard(model, Support::FixedPelvis, "swing", dt_s);
}

std::array<LegLqrDesign, 2> doubleSupportDesigns(const RobotModel& model, double dt_s) {
    return designsAtStandard(model, Support::Ground, "double_support", dt_s);
}

}  // namespace hydroleg
