#include "hydroleg/design/mimo_design.h"

#include "hydroleg/control/lqr.h"
#include "hydroleg/control/output_feedback.h"
#include "hydroleg/control/zoh.h"
#include "hydroleg/motion/leg_ik.h"
#include "hydroleg/motion/motion.h"

#include <cmath>
#include <stdexcept>
#include <tuple>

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

namespace {

/// The discrete design on the continuous leg model (Ac, Bc): d's A, B, Q, R, K, poles, residual
/// and coupling.
void solveDesign(LegLqrDesign& d, const Eigen::MatrixXd& Ac, const Eigen::MatrixXd& Bc,
                 const Eigen::Vector3d& q_weights, double r) {
    discretizeZoh(Ac, Bc, d.dt_s, d.A, d.B);
    constexpr int n = 3 * kJointsPerLeg;
    d.Q = Eigen::MatrixXd::Zero(n, n);
    for (int j = 0; j < kJointsPerLeg; ++j) d.Q.block(3 * j, 3 * j, 3, 3) = q_weights.asDiagonal();
    d.Q *= d.dt_s;
    d.R = Eigen::MatrixXd::Identity(kJointsPerLeg, kJointsPerLeg) * (r * d.dt_s);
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
}

void holdingPoint(LegLqrDesign& d, const SimTK::State& s, const Humanoid& robot) {
    for (int j = 0; j < kJointsPerLeg; ++j) {
        const int i = d.leg * kJointsPerLeg + j;
        d.angle0[j] = robot.actuator(i).getAngle(s);
        d.torque0[j] = robot.actuator(i).getTorque(s);
    }
}

std::array<double, kNumJoints> standardAngles(const RobotModel& model) {
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model.standardAngle(jointNames()[i]);
    return q;
}

}  // namespace

LegLqrDesign designLegLqr(const Linearization& L, const SimTK::State& s, const Humanoid& robot, int leg,
                          const std::string& mode, double dt_s, const Eigen::Vector3d& q_weights, double r,
                          bool decoupled) {
    LegLqrDesign d;
    d.leg = leg;
    d.mode = mode;
    d.dt_s = dt_s;
    Eigen::MatrixXd Ac, Bc;
    legModel(L, leg, decoupled, Ac, Bc);
    solveDesign(d, Ac, Bc, q_weights, r);
    holdingPoint(d, s, robot);
    // the gravity stiffness around the holding point
    Eigen::MatrixXd Muq(kJointsPerLeg, kJointsPerLeg), Mut(kJointsPerLeg, kJointsPerLeg);
    for (int j = 0; j < kJointsPerLeg; ++j) {
        const int i = leg * kJointsPerLeg + j;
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

void placeAnchored(const Humanoid& robot, const SimTK::State& s0, int leg, const std::array<double, kJointsPerLeg>& dq,
                   SimTK::State& s) {
    using namespace SimTK;
    const MobilizedBody& foot = robot.foot(leg == 0);
    const MobilizedBody& pelvis = robot.pelvis();
    robot.system().realize(s0, Stage::Position);
    const Transform X_GF0 = foot.getBodyTransform(s0);
    s.updQ() = s0.getQ();
    for (int j = 0; j < kJointsPerLeg; ++j) {
        const int qi = robot.jointBody(leg * kJointsPerLeg + j).getFirstQIndex(s);
        s.updQ()[qi] = s0.getQ()[qi] + dq[j];
    }
    robot.system().realize(s, Stage::Position);
    const Transform X_PF = ~pelvis.getBodyTransform(s) * foot.getBodyTransform(s);  // the foot in the pelvis's frame
    pelvis.setQToFitTransform(s, X_GF0 * ~X_PF);
    robot.system().realize(s, Stage::Position);
}

AnchoredLeg anchoredLeg(const Humanoid& robot, const SimTK::State& s0, int leg) {
    using namespace SimTK;
    const SimbodyMatterSubsystem& matter = robot.matter();
    State s = s0;
    robot.system().realize(s, Stage::Position);
    const MobilizedBody& foot = robot.foot(leg == 0);
    const MobilizedBody& pelvis = robot.pelvis();
    const int nu = s.getNU(), p0 = pelvis.getFirstUIndex(s);
    std::array<int, kJointsPerLeg> uj{};
    for (int j = 0; j < kJointsPerLeg; ++j) uj[j] = robot.jointBody(leg * kJointsPerLeg + j).getFirstUIndex(s);
    // T: the leg's rates to every mobility's with the foot still, J_pelvis·u_pelvis = −J_leg·θ̇
    Matrix JF;
    matter.calcFrameJacobian(s, foot.getMobilizedBodyIndex(), Vec3(0), JF);  // 6 × nu: ω, v
    Eigen::MatrixXd J(6, nu);
    for (int r = 0; r < 6; ++r)
        for (int c = 0; c < nu; ++c) J(r, c) = JF(r, c);
    const Eigen::PartialPivLU<Eigen::MatrixXd> Jp(J.middleCols(p0, 6));
    Eigen::MatrixXd T = Eigen::MatrixXd::Zero(nu, kJointsPerLeg);
    for (int j = 0; j < kJointsPerLeg; ++j) {
        T(uj[j], j) = 1;
        T.block(p0, j, 6, 1) = -Jp.solve(J.col(uj[j]));
    }
    Matrix Ms;
    matter.calcM(s, Ms);
    Eigen::MatrixXd M(nu, nu);
    for (int r = 0; r < nu; ++r)
        for (int c = 0; c < nu; ++c) M(r, c) = Ms(r, c);
    AnchoredLeg a;
    a.mass_matrix = T.transpose() * M * T;
    a.rate_map = T;
    // V over the poses that keep the foot where it stands
    const double mg = matter.calcSystemMass(s) * robot.model().gravity_mps2;
    auto V = [&](const std::array<double, kJointsPerLeg>& dq) {
        placeAnchored(robot, s0, leg, dq, s);
        return mg * matter.calcSystemMassCenterLocationInGround(s)[2];
    };
    auto hessian = [&](double h) {
        Eigen::MatrixXd H(kJointsPerLeg, kJointsPerLeg);
        const double v0 = V({});
        for (int j = 0; j < kJointsPerLeg; ++j) {
            std::array<double, kJointsPerLeg> p{}, m{};
            p[j] = h, m[j] = -h;
            H(j, j) = (V(p) - 2 * v0 + V(m)) / (h * h);
            for (int k = 0; k < j; ++k) {
                std::array<double, kJointsPerLeg> pp{}, pm{}, mp{}, mm{};
                pp[j] = pp[k] = h;
                pm[j] = h, pm[k] = -h;
                mp[j] = -h, mp[k] = h;
                mm[j] = mm[k] = -h;
                H(j, k) = H(k, j) = (V(pp) - V(pm) - V(mp) + V(mm)) / (4 * h * h);
            }
        }
        return H;
    };
    // 1 mrad: the truncation (about h²/12 of V's fourth derivative) and the rounding (about
    // ε·V/h²) both far below 1e-6 of the entries
    const double h = 1e-3;
    a.gravity_stiffness = hessian(h);
    a.step_residual =
        (a.gravity_stiffness - hessian(h / 2)).cwiseAbs().maxCoeff() / a.gravity_stiffness.cwiseAbs().maxCoeff();
    return a;
}

LegLqrDesign designAnchoredLegLqr(const AnchoredLeg& mech, double share, double joint_damping, const Linearization& L,
                                  const SimTK::State& s, const Humanoid& robot, int leg, const std::string& mode,
                                  double dt_s, const Eigen::Vector3d& q_weights, double r) {
    if (!(share > 0 && share <= 1)) throw std::invalid_argument("designAnchoredLegLqr: the share must be in (0, 1]");
    LegLqrDesign d;
    d.leg = leg;
    d.mode = mode;
    d.dt_s = dt_s;
    d.mass_matrix = share * mech.mass_matrix;
    d.gravity_stiffness = share * mech.gravity_stiffness;
    const Eigen::MatrixXd Minv = d.mass_matrix.inverse();
    const Eigen::MatrixXd MK = Minv * d.gravity_stiffness;
    constexpr int n = 3 * kJointsPerLeg;
    Eigen::MatrixXd Ac = Eigen::MatrixXd::Zero(n, n), Bc = Eigen::MatrixXd::Zero(n, kJointsPerLeg);
    for (int j = 0; j < kJointsPerLeg; ++j) {
        const int i = leg * kJointsPerLeg + j;
        Ac(3 * j, 3 * j + 1) = 1;
        for (int jj = 0; jj < kJointsPerLeg; ++jj) {
            Ac(3 * j + 1, 3 * jj) = -MK(j, jj);
            Ac(3 * j + 1, 3 * jj + 1) = -joint_damping * Minv(j, jj);
            Ac(3 * j + 1, 3 * jj + 2) = Minv(j, jj);
        }
        // eq. (1)'s row of the joint's own actuator
        Ac(3 * j + 2, 3 * j) = L.A(L.torque[i], L.angle[i]);
        Ac(3 * j + 2, 3 * j + 1) = L.A(L.torque[i], L.rate[i]);
        Ac(3 * j + 2, 3 * j + 2) = L.A(L.torque[i], L.torque[i]);
        Bc(3 * j + 2, j) = L.B(L.torque[i], i);
    }
    solveDesign(d, Ac, Bc, q_weights, r);
    holdingPoint(d, s, robot);
    return d;
}

std::array<LegLqrDesign, 2> swingDesigns(const RobotModel& model, const LqrWeights& weights, double dt_s) {
    Humanoid robot(model, Support::FixedPelvis, 1.0);
    robot.system().realizeTopology();
    const SimTK::State s = holdingState(robot, standardAngles(model));
    const Linearization L = linearize(robot, s);
    return {designLegLqr(L, s, robot, 0, "swing", dt_s, weights.diagonal(), weights.R),
            designLegLqr(L, s, robot, 1, "swing", dt_s, weights.diagonal(), weights.R)};
}

StandingLoop closeOnStandingPlant(const Humanoid& robot, const SimTK::State& s, const std::array<LegLqrDesign, 2>& d,
                                  double dt_s) {
    const Linearization L = linearize(robot, s);
    Eigen::MatrixXd A, B;
    discretizeZoh(L.A, L.B, dt_s, A, B);
    Eigen::MatrixXd K = Eigen::MatrixXd::Zero(kNumJoints, A.rows());
    for (int leg = 0; leg < 2; ++leg)
        for (int j = 0; j < kJointsPerLeg; ++j)
            for (int jj = 0; jj < kJointsPerLeg; ++jj) {
                const int i = leg * kJointsPerLeg + jj, row = leg * kJointsPerLeg + j;
                K(row, L.angle[i]) = d[leg].K(j, 3 * jj);
                K(row, L.rate[i]) = d[leg].K(j, 3 * jj + 1);
                K(row, L.torque[i]) = d[leg].K(j, 3 * jj + 2);
            }
    const Eigen::VectorXcd z = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * K, false).eigenvalues();
    Eigen::Index worst = 0;
    z.cwiseAbs().maxCoeff(&worst);
    return {std::abs(z(worst)), std::abs(std::arg(z(worst))) / (2 * M_PI * dt_s)};
}

Eigen::MatrixXd mirrorLegGain(const Eigen::MatrixXd& K) {
    // a reflection through the sagittal plane turns the roll and yaw angles' signs and keeps the
    // pitch's; each joint's θ, θ̇ and τ alike
    static constexpr std::array<double, kJointsPerLeg> sign{-1, -1, 1, 1, -1, 1, -1};
    Eigen::MatrixXd M = K;
    for (int j = 0; j < kJointsPerLeg; ++j)
        for (int jj = 0; jj < kJointsPerLeg; ++jj) M.block(j, 3 * jj, 1, 3) *= sign[j] * sign[jj];
    return M;
}

StandingDesign designStandingLegs(const Humanoid& robot, const SimTK::State& s, const std::array<LegLqrDesign, 2>& start,
                                  const std::array<bool, 2>& free, double dt_s, const Eigen::Vector3d& q_weights,
                                  double r) {
    const Linearization L = linearize(robot, s);
    StandingDesign out;
    Eigen::MatrixXd A, B;
    discretizeZoh(L.A, L.B, dt_s, A, B);
    const Eigen::Index n = A.rows();
    constexpr int nm = 3 * kNumJoints;
    // y: each joint's (θ, θ̇, τ), joint-major, left leg then right: the legs' K layout side by side
    Eigen::MatrixXd C = Eigen::MatrixXd::Zero(nm, n), Qy = Eigen::MatrixXd::Zero(nm, nm);
    for (int i = 0; i < kNumJoints; ++i) {
        C(3 * i, L.angle[i]) = C(3 * i + 1, L.rate[i]) = C(3 * i + 2, L.torque[i]) = 1;
        for (int k = 0; k < 3; ++k) Qy(3 * i + k, 3 * i + k) = q_weights[k] * dt_s;
    }
    const Eigen::MatrixXd Q = C.transpose() * Qy * C;
    const Eigen::MatrixXd R = Eigen::MatrixXd::Identity(kNumJoints, kNumJoints) * (r * dt_s);
    Eigen::MatrixXd F0 = Eigen::MatrixXd::Zero(kNumJoints, nm);
    std::vector<GainBlock> blocks;
    for (int leg = 0; leg < 2; ++leg) {
        F0.block(leg * kJointsPerLeg, leg * 3 * kJointsPerLeg, kJointsPerLeg, 3 * kJointsPerLeg) = start[leg].K;
        blocks.push_back({leg * kJointsPerLeg, kJointsPerLeg, leg * 3 * kJointsPerLeg, 3 * kJointsPerLeg, free[leg]});
    }
    out.result = solveOutputFeedbackLqr(A, B, C, Q, R, Eigen::MatrixXd::Identity(n, n), blocks, F0, 200, 1e-9);
    out.poles = Eigen::EigenSolver<Eigen::MatrixXd>(A - B * out.result.F * C, false).eigenvalues();
    out.A = A, out.B = B, out.C = C, out.Q = Q, out.R = R;
    for (int leg = 0; leg < 2; ++leg)
        out.K[leg] = out.result.F.block(leg * kJointsPerLeg, leg * 3 * kJointsPerLeg, kJointsPerLeg, 3 * kJointsPerLeg);
    return out;
}

namespace {

/// d's gain and model the standing design's (K the leg's block, or its mirror)
void takeStanding(LegLqrDesign& d, const Eigen::MatrixXd& K, const StandingDesign& st) {
    d.K = K;
    d.F = st.result.F;
    d.A = st.A, d.B = st.B, d.C = st.C, d.Q = st.Q, d.R = st.R;
    d.poles = st.poles;
    d.relative_residual = 0;
    d.cost_start = st.result.cost_start;
    d.cost = st.result.cost;
    double own = 0, cross = 0;
    for (int i = 0; i < kJointsPerLeg; ++i)
        for (int j = 0; j < kJointsPerLeg; ++j) (i == j ? own : cross) += K.block(i, 3 * j, 1, 3).squaredNorm();
    d.coupling = std::sqrt(cross / own);
}

}  // namespace

double standingLegHeight(const RobotModel& model, const std::array<double, kNumJoints>& q) {
    const LegGeometry g = model.legGeometry(true);
    LegAngles ql{};
    for (int j = 0; j < kJointsPerLeg; ++j) ql[j] = q[j];
    return (g.hip_in_pelvis - legForwardKinematics(g, ql).ankle).z();
}


ModeDesigns modeDesigns(const RobotModel& model, const LqrWeights& weights, double dt_s, MimoDesignKind kind,
                        double boundary_fraction, const std::array<double, kNumJoints>* ground_posture) {
    ModeDesigns m;
    Humanoid air(model, Support::FixedPelvis, 1.0);
    air.system().realizeTopology();
    const SimTK::State sa = holdingState(air, standardAngles(model));
    const Linearization La = linearize(air, sa);  // the swing design, and the anchored ones' actuator rows
    for (int leg = 0; leg < 2; ++leg)
        m.swing[leg] = designLegLqr(La, sa, air, leg, "swing", dt_s, weights.diagonal(), weights.R);
    Humanoid ground(model, Support::Ground, 1.0);
    ground.system().realizeTopology();
    const std::array<double, kNumJoints> q0 = ground_posture ? *ground_posture : standardAngles(model);
    const SimTK::State sd = holdingState(ground, q0);
    for (int leg = 0; leg < 2; ++leg) {
        const AnchoredLeg mech = anchoredLeg(ground, sd, leg);
        if (kind == MimoDesignKind::Swing) {
            // the swing leg's gains and model, with the anchored leg's inertia for θ̈d
            for (const auto& [d, mode, share] : {std::make_tuple(&m.double_support[leg], "double_support", 0.5),
                                                 std::make_tuple(&m.stance[leg], "stance", 1.0)}) {
                *d = m.swing[leg];
                d->mode = mode;
                d->mass_matrix = share * mech.mass_matrix;
                d->gravity_stiffness = share * mech.gravity_stiffness;
            }
            continue;
        }
        m.double_support[leg] = designAnchoredLegLqr(mech, 0.5, model.joint_damping, La, sd, ground, leg,
                                                     "double_support", dt_s, weights.diagonal(), weights.R);
        m.stance[leg] = designAnchoredLegLqr(mech, 1.0, model.joint_damping, La, sd, ground, leg, "stance", dt_s,
                                             weights.diagonal(), weights.R);
    }
    if (kind != MimoDesignKind::Standing) return m;
    // double support: standing on both soles at q0, both legs designed together
    const StandingDesign ds = designStandingLegs(ground, sd, m.swing, {true, true}, dt_s, weights.diagonal(), weights.R);
    // stance: q0's leg height, the pelvis over the left sole at the scheduler's outer boundary
    const LegGeometry gl = model.legGeometry(true), gr = model.legGeometry(false);
    const double leg_height = standingLegHeight(model, q0);
    const double D = 0.5 * (gl.hip_in_pelvis.y() - gr.hip_in_pelvis.y());
    const JointTargets over_left =
        pelvisOffsetAngles(gl, gr, leg_height, Eigen::Vector3d(0, boundary_fraction * D, 0));
    const SimTK::State ss = holdingState(ground, over_left.q);
    const StandingDesign st = designStandingLegs(ground, ss, m.swing, {true, false}, dt_s, weights.diagonal(), weights.R);
    for (int leg = 0; leg < 2; ++leg) {
        takeStanding(m.double_support[leg], ds.K[leg], ds);
        // the right leg's stance is the left's mirrored (the robot is symmetric)
        takeStanding(m.stance[leg], leg == 0 ? st.K[0] : mirrorLegGain(st.K[0]), st);
    }
    return m;
}

}  // namespace hydroleg
