// The per-leg MIMO design (issue 24) on the plant's linearization in the air: with the coupling
// removed from the leg's model it is eq. (6)'s design joint by joint (the discrete LQR on each
// joint's own 3 × 3 block), and with the coupling its gains couple the joints by the little the
// linearization says.
#include "shipped_model.h"
#include "hydroleg/design/mimo_design.h"
#include "hydroleg/control/lqr.h"
#include "hydroleg/control/zoh.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/motion/motion.h"

#include "approx.h"
#include <algorithm>
#include <vector>
#include <doctest/doctest.h>

using namespace hydroleg;

namespace {
using hydroleg::test::control;
using hydroleg::test::model;
}  // namespace

TEST_CASE("MIMO design: without the coupling it is each joint's own discrete LQR, with it, gains nearly diagonal") {
    Humanoid robot(model(), Support::FixedPelvis, 1.0);
    robot.system().realizeTopology();
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model().standardAngle(jointNames()[i]);
    const SimTK::State s = holdingState(robot, q);
    const Linearization L = linearize(robot, s);
    const Eigen::Vector3d w = control().lqr.diagonal();
    const double dt = 1e-3;
    for (int leg = 0; leg < 2; ++leg) {
        const LegLqrDesign decoupled = designLegLqr(L, s, robot, leg, "swing", dt, w, control().lqr.R, true);
        CHECK(decoupled.coupling == 0);
        Eigen::MatrixXd Ac, Bc;
        legModel(L, leg, true, Ac, Bc);
        for (int j = 0; j < kJointsPerLeg; ++j) {
            CAPTURE(jointNames()[leg * kJointsPerLeg + j]);
            Eigen::MatrixXd Phi, Gamma;
            discretizeZoh(Eigen::MatrixXd(Ac.block(3 * j, 3 * j, 3, 3)), Eigen::MatrixXd(Bc.block(3 * j, j, 3, 1)), dt,
                          Phi, Gamma);
            const DlqrResult own = solveDlqr(Phi, Gamma, Eigen::Matrix3d(w.asDiagonal()) * dt,
                                             Eigen::MatrixXd::Constant(1, 1, control().lqr.R * dt));
            const Eigen::RowVectorXd k = decoupled.K.block(j, 3 * j, 1, 3);
            CHECK((k - own.K).norm() <= 1e-9 * own.K.norm());
        }
        const LegLqrDesign coupled = designLegLqr(L, s, robot, leg, "swing", dt, w, control().lqr.R);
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

TEST_CASE("An anchored leg: its rate map keeps the foot still, its inertia is the kinetic energy's, its stiffness the inverse dynamics'") {
    Humanoid robot(model(), Support::Ground, 1.0);
    robot.system().realizeTopology();
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model().standardAngle(jointNames()[i]);
    const SimTK::State s0 = robot.makeStandingState(q);
    std::array<AnchoredLeg, 2> a;
    for (int leg = 0; leg < 2; ++leg) {
        CAPTURE(leg);
        a[leg] = anchoredLeg(robot, s0, leg);
        const AnchoredLeg& m = a[leg];
        MESSAGE("leg " << leg << ": Hessian step residual " << m.step_residual);
        CHECK(m.step_residual < 2e-6);  // observed 1.3e-7
        CHECK((m.mass_matrix - m.mass_matrix.transpose()).norm() < 1e-12 * m.mass_matrix.norm());
        CHECK((m.gravity_stiffness - m.gravity_stiffness.transpose()).norm() < 1e-6 * m.gravity_stiffness.norm());
        // rates θ̇ through T: the foot stands still, and ½·θ̇ᵀ·M·θ̇ is Simbody's kinetic energy
        SimTK::State s = s0;
        Eigen::Matrix<double, kJointsPerLeg, 1> rate;
        for (int j = 0; j < kJointsPerLeg; ++j) rate[j] = 0.3 - 0.07 * j;
        const Eigen::VectorXd u = m.rate_map * rate;
        for (int k = 0; k < s.getNU(); ++k) s.updU()[k] = u[k];
        robot.system().realize(s, SimTK::Stage::Velocity);
        const SimTK::SpatialVec V = robot.foot(leg == 0).getBodyVelocity(s);
        CHECK(V[0].norm() + V[1].norm() < 1e-12);
        const double ke = robot.matter().calcKineticEnergy(s);
        CHECK_REL(0.5 * rate.dot(m.mass_matrix * rate), ke, 1e-14);  // observed 3.7e-16
        // the gravity stiffness is the change of the torques that hold the robot on this one foot
        // (Simbody's inverse dynamics, all of the load on it) over the poses that keep it planted
        const double h = 1e-4;
        Eigen::MatrixXd dtau(kJointsPerLeg, kJointsPerLeg);
        const std::array<double, 2> share = leg == 0 ? std::array<double, 2>{1, 0} : std::array<double, 2>{0, 1};
        for (int k = 0; k < kJointsPerLeg; ++k) {
            std::array<double, kJointsPerLeg> p{}, n{};
            p[k] = h, n[k] = -h;
            SimTK::State sp = s0, sn = s0;
            placeAnchored(robot, s0, leg, p, sp);
            placeAnchored(robot, s0, leg, n, sn);
            robot.system().realize(sp, SimTK::Stage::Velocity);
            robot.system().realize(sn, SimTK::Stage::Velocity);
            const auto tp = robot.supportTorques(sp, share, Eigen::Vector3d::Zero(), {});
            const auto tn = robot.supportTorques(sn, share, Eigen::Vector3d::Zero(), {});
            for (int j = 0; j < kJointsPerLeg; ++j)
                dtau(j, k) = (tp[leg * kJointsPerLeg + j] - tn[leg * kJointsPerLeg + j]) / (2 * h);
        }
        const double err = (dtau - m.gravity_stiffness).cwiseAbs().maxCoeff() / m.gravity_stiffness.cwiseAbs().maxCoeff();
        MESSAGE("leg " << leg << ": stiffness against the inverse dynamics' change " << err);
        CHECK(err < 2e-6);  // observed 1.7e-7
        // closed form for the ankle's two joints: turning joint j about its axis (point p,
        // direction n) with the foot held swings everything inboard of it as one rigid body,
        // whose potential's curvature is −m·g·(v_z − (n·v)·n_z), v from p to that body's centre
        robot.system().realize(s0, SimTK::Stage::Position);
        for (int j : {5, 6}) {
            CAPTURE(j);
            const SimTK::MobilizedBody& mj = robot.jointBody(leg * kJointsPerLeg + j);
            const SimTK::Transform X_GM = mj.getBodyTransform(s0) * mj.getOutboardFrame(s0);
            double m_still = 0;
            SimTK::Vec3 mc_still(0);
            std::vector<SimTK::MobilizedBodyIndex> still;
            for (int k = j; k < kJointsPerLeg; ++k) still.push_back(robot.jointBody(leg * kJointsPerLeg + k).getMobilizedBodyIndex());
            still.push_back(robot.foot(leg == 0).getMobilizedBodyIndex());
            std::sort(still.begin(), still.end());
            still.erase(std::unique(still.begin(), still.end()), still.end());
            for (SimTK::MobilizedBodyIndex b : still) {
                const SimTK::MobilizedBody& mb = robot.matter().getMobilizedBody(b);
                m_still += mb.getBodyMass(s0);
                mc_still += mb.getBodyMass(s0) * mb.findStationLocationInGround(s0, mb.getBodyMassCenterStation(s0));
            }
            const double mass = robot.matter().calcSystemMass(s0) - m_still;
            const SimTK::Vec3 c = (robot.matter().calcSystemMass(s0) * robot.matter().calcSystemMassCenterLocationInGround(s0) - mc_still) / mass;
            const SimTK::Vec3 v = c - X_GM.p();
            const SimTK::UnitVec3 n = X_GM.z();
            const double k = -mass * model().gravity_mps2 * (v[2] - SimTK::dot(n, v) * n[2]);
            MESSAGE("leg " << leg << " joint " << j << ": " << m.gravity_stiffness(j, j) << " against " << k);
            CHECK_REL(m.gravity_stiffness(j, j), k, 1e-6);  // observed 8.3e-8
        }
    }
    // the robot is symmetric: the two legs alike to the model's round-off
    CHECK((a[0].mass_matrix.diagonal() - a[1].mass_matrix.diagonal()).cwiseAbs().maxCoeff() <
          1e-9 * a[0].mass_matrix.norm());
}

TEST_CASE("MIMO designs in three modes, anchored: half the share half the plant, on the pads they ring at the tick rate") {
    const ModeDesigns d = modeDesigns(model(), control().lqr, 1e-3, MimoDesignKind::Anchored);
    for (int leg = 0; leg < 2; ++leg) {
        CAPTURE(leg);
        for (const LegLqrDesign* x : {&d.swing[leg], &d.double_support[leg], &d.stance[leg]}) {
            MESSAGE("leg " << leg << " " << x->mode << ": gain coupling " << x->coupling << ", residual "
                           << x->relative_residual);
            CHECK(x->relative_residual < 1e-12);  // observed 9.3e-14
            CHECK(x->poles.cwiseAbs().maxCoeff() < 1);
        }
        CHECK((d.double_support[leg].mass_matrix * 2 - d.stance[leg].mass_matrix).norm() <
              1e-12 * d.stance[leg].mass_matrix.norm());
        CHECK((d.double_support[leg].gravity_stiffness * 2 - d.stance[leg].gravity_stiffness).norm() <
              1e-12 * d.stance[leg].gravity_stiffness.norm());
        // carrying the body couples the joints more than swinging free does (0.22 against 0.013)
        CHECK(d.stance[leg].coupling > 10 * d.swing[leg].coupling);
    }
    // the robot is symmetric: the right leg's gains are the left's mirrored
    for (const auto* x : {&d.swing, &d.double_support, &d.stance})
        CHECK(((*x)[1].K - mirrorLegGain((*x)[0].K)).norm() < 1e-6 * (*x)[0].K.norm());
    // closed on the whole plant standing on its pads (the foot free to rock on them), the swing
    // gains are stable and the anchored ones are not: the rigid sole they were designed on
    // misses the foot's rocking, and their ankle rate gains (62155 against 143) drive it at
    // 322 Hz (double support) and 383 Hz (stance) — docs/gains.md
    Humanoid g(model(), Support::Ground, 1.0);
    g.system().realizeTopology();
    std::array<double, kNumJoints> q{};
    for (int i = 0; i < kNumJoints; ++i) q[i] = model().standardAngle(jointNames()[i]);
    const SimTK::State s = holdingState(g, q);
    const StandingLoop sw = closeOnStandingPlant(g, s, d.swing, 1e-3), ds = closeOnStandingPlant(g, s, d.double_support, 1e-3),
                       st = closeOnStandingPlant(g, s, d.stance, 1e-3);
    MESSAGE("standing closed loop: swing " << sw.radius << ", double support " << ds.radius << " at " << ds.frequency_hz
                                           << " Hz, stance " << st.radius << " at " << st.frequency_hz << " Hz");
    CHECK(sw.radius < 1);
    CHECK(ds.radius > 1.1);  // observed 1.172
    CHECK(ds.frequency_hz > 250);
    CHECK(st.radius > 1.3);  // observed 1.461
}

TEST_CASE("MIMO designs, standing: output feedback on the whole plant, stable, cheaper than the swing gains there") {
    const ModeDesigns d = modeDesigns(model(), control().lqr, 1e-3, MimoDesignKind::Standing);
    for (const LegLqrDesign* x : {&d.double_support[0], &d.stance[0]}) {
        MESSAGE(x->mode << ": cost " << x->cost_start << " -> " << x->cost << ", radius "
                        << x->poles.cwiseAbs().maxCoeff() << ", coupling " << x->coupling);
        CHECK(x->poles.cwiseAbs().maxCoeff() < 1);
        CHECK(x->cost < 0.9 * x->cost_start);  // observed 0.63 (double support) and 0.78 (stance)
    }
    // the legs' K, closed on the plant standing at the standard posture by closeOnStandingPlant
    // (its own linearization and its own placing of each K in the 14-valve gain), give the
    // design's poles: the K the controller runs are the whole-plant design's gains
    Humanoid standard(model(), Support::Ground, 1.0);
    standard.system().realizeTopology();
    std::array<double, kNumJoints> q0{};
    for (int i = 0; i < kNumJoints; ++i) q0[i] = model().standardAngle(jointNames()[i]);
    const StandingLoop closed = closeOnStandingPlant(standard, holdingState(standard, q0), d.double_support, 1e-3);
    CHECK_REL(closed.radius, d.double_support[0].poles.cwiseAbs().maxCoeff(), 1e-9);
    CHECK_REL(closed.radius, d.double_support[1].poles.cwiseAbs().maxCoeff(), 1e-9);
    // and swapping the legs' gains (each leg on the other's) does not: the check sees which is which
    const std::array<LegLqrDesign, 2> swapped{d.double_support[1], d.double_support[0]};
    CHECK(std::abs(closeOnStandingPlant(standard, holdingState(standard, q0), swapped, 1e-3).radius - closed.radius) >
          1e-6);
    // the stance design keeps the unloaded (right) leg on its swing gains; the right leg's stance
    // is the left's mirrored
    CHECK((d.stance[0].F.block(kJointsPerLeg, 3 * kJointsPerLeg, kJointsPerLeg, 3 * kJointsPerLeg) - d.swing[1].K).norm() == 0);
    CHECK((d.stance[1].K - mirrorLegGain(d.stance[0].K)).norm() == 0);
    // made for the standard posture (leg height 0.76 m), the double-support gains are not stable
    // standing lower, at the trials' 0.70 m: why a run designs at its own start posture
    Humanoid g(model(), Support::Ground, 1.0);
    g.system().realizeTopology();
    const JointTargets low = pelvisOffsetAngles(model().legGeometry(true), model().legGeometry(false), 0.70,
                                                Eigen::Vector3d::Zero());
    const StandingLoop there = closeOnStandingPlant(g, holdingState(g, low.q), d.double_support, 1e-3);
    MESSAGE("the standard posture's double-support gains at a leg height of 0.70 m: |z| " << there.radius);
    CHECK(there.radius > 1.0004);  // observed 1.00082
}
