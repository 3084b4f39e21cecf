// The readings carried over the transport delay (control/delay_predictor.h): one tick against the
// actuator's closed-form locked response and against a fine Runge–Kutta integration of its law,
// the valve's saturation, the ring's order over several ticks, and what it is for: the paper's
// knee model under Table II's gains, sampled at 1 kHz with its readings a tick late, loses its
// stability under a valve stronger than the model and keeps it with the readings carried forward.
#include "hydroleg/control/delay_predictor.h"
#include "hydroleg/control/zoh.h"

#include "approx.h"

#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <cmath>

using namespace hydroleg;

namespace {

constexpr double kPredictTick = 1e-3;

ActuatorParams otherClass() {  // models/hydroleg_humanoid.yaml, actuator_classes.other (paper eq. (3)-(4))
    ActuatorParams p;
    p.a = 4441.3, p.b = 14.14, p.c = 1.97;
    return p;
}

/// τ over `h` under the actuator law with θ held for the arm and θ̇ held, by 10⁴ RK4 steps.
double integratedTorque(const ActuatorParams& p, double theta, double rate, double tau, double u, double h) {
    const int n = 10000;
    const double dt = h / n;
    for (int k = 0; k < n; ++k) {
        const double k1 = torqueRate(p, theta, rate, tau, u);
        const double k2 = torqueRate(p, theta, rate, tau + 0.5 * dt * k1, u);
        const double k3 = torqueRate(p, theta, rate, tau + 0.5 * dt * k2, u);
        const double k4 = torqueRate(p, theta, rate, tau + dt * k3, u);
        tau += dt / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
    }
    return tau;
}

/// The spectral radius of the paper's knee model (x = [θ, θ̇, τ], models/hydroleg_humanoid.yaml's
/// paper_joint_models.knee_pitch) under u_k = −K·x̂_k at 1 kHz, its valve gain scaled by
/// `c_scale`, the readings x_{k−1} (one tick late), carried forward by the predictor's law with
/// the nominal a, b, c when `carried` (x̂ = P·x_{k−1} + q·u_{k−1}) and as read otherwise. The
/// plant is the exact zero-order hold of the whole 3-state model (the predictor holds θ̇).
double kneeLoopRadius(const Eigen::Vector3d& K, double c_scale, bool carried, double inertia_scale = 1) {
    const ActuatorParams p = otherClass();
    Eigen::Matrix3d A;
    A << 0, 1, 0, -45.42, -13.833, 3.11, 0, -p.a, -p.b;
    A.row(1) /= inertia_scale;
    Eigen::Matrix<double, 3, 1> B(0, 0, p.c * c_scale);
    Eigen::Matrix3d Phi;
    Eigen::Matrix<double, 3, 1> G;
    discretizeZoh<3, 1>(A, B, kPredictTick, Phi, G);
    Eigen::Matrix3d P = Eigen::Matrix3d::Identity();
    Eigen::Vector3d q = Eigen::Vector3d::Zero();
    if (carried) {  // the predictor's one tick, column by column: its response to each state and to u
        for (int j = 0; j < 3; ++j) {
            double angle = j == 0 ? 1 : 0, torque = j == 2 ? 1 : 0;
            carryJointForward(p, kPredictTick, 0.0, j == 1 ? 1 : 0, angle, torque);
            P.col(j) << angle, (j == 1 ? 1 : 0), torque;
        }
        double angle = 0, torque = 0;
        carryJointForward(p, kPredictTick, 1.0, 0.0, angle, torque);
        q << angle, 0, torque;
    }
    // z_k = [x_k, x_{k−1}, u_{k−1}]: x_{k+1} = Φ x_k + G u_k, u_k = −K (P x_{k−1} + q u_{k−1})
    Eigen::Matrix<double, 7, 7> Z = Eigen::Matrix<double, 7, 7>::Zero();
    const Eigen::RowVector3d KP = K.transpose() * P;
    const double Kq = K.dot(q);
    Z.block<3, 3>(0, 0) = Phi;
    Z.block<3, 3>(0, 3) = -G * KP;
    Z.block<3, 1>(0, 6) = -G * Kq;
    Z.block<3, 3>(3, 0) = Eigen::Matrix3d::Identity();
    Z.block<1, 3>(6, 3) = -KP;
    Z(6, 6) = -Kq;
    return Z.eigenvalues().cwiseAbs().maxCoeff();
}

}  // namespace

TEST_CASE("carryJointForward, joint at rest: the actuator's closed-form locked response") {
    const ActuatorParams p = otherClass();
    for (double u : {-5000.0, 0.0, 1200.0, 31000.0}) {
        double angle = 0.3, torque = -40.0;
        carryJointForward(p, kPredictTick, u, 0.0, angle, torque);
        CHECK_REL(torque, lockedStepResponse(p, u, -40.0, kPredictTick), 1e-12);
        CHECK(angle == 0.3);
    }
}

TEST_CASE("carryJointForward, moving joint with a moment arm: a fine integration of the law") {
    ActuatorParams p = otherClass();
    p.arm_c0 = 0.9, p.arm_c1 = 0.4;  // C(θ) = 0.9 + 0.4·θ
    double angle = 0.25, torque = 80.0;
    carryJointForward(p, kPredictTick, 2500.0, -0.6, angle, torque);
    // RK4 at 0.1 µs leaves ~1e-13 relative; the closed form is exact for θ and θ̇ held
    CHECK_REL(torque, integratedTorque(p, 0.25, -0.6, 80.0, 2500.0, kPredictTick), 1e-10);
    CHECK_REL(angle, 0.25 - 0.6 * kPredictTick, 1e-14);
    // −C²·a·θ̇·h + C·c·u·h − b·τ·h ≈ +2.66 + 4.93 − 1.13 N·m: a 5 % error in any term shows
    CHECK(std::abs(torque - 80.0) > 6.0);
}

TEST_CASE("carryJointForward saturates the command as the valve does") {
    const ActuatorParams p = otherClass();
    double a1 = 0, t1 = 10, a2 = 0, t2 = 10;
    carryJointForward(p, kPredictTick, 50000.0, 0.1, a1, t1);
    carryJointForward(p, kPredictTick, p.u_max, 0.1, a2, t2);
    CHECK(t1 == t2);
    CHECK(t1 != 10.0);
}

TEST_CASE("DelayPredictor: no delay passes the readings, N ticks apply the last N commands, oldest first") {
    std::array<ActuatorParams, kNumJoints> act;
    act.fill(otherClass());
    std::array<double, kNumJoints> angle, rate{}, torque;
    angle.fill(0.1);
    torque.fill(20.0);

    DelayPredictor none(act, kPredictTick, 0);
    none.sent(std::array<double, kNumJoints>{});
    auto a0 = angle, t0 = torque;
    none.predict(a0, rate, t0);
    CHECK(a0 == angle);
    CHECK(t0 == torque);

    DelayPredictor two(act, kPredictTick, 2);
    auto a = angle, t = torque;
    two.predict(a, rate, t);  // before any command: the valves start closed
    CHECK_REL(t[0], lockedStepResponse(act[0], 0.0, lockedStepResponse(act[0], 0.0, 20.0, kPredictTick), kPredictTick), 1e-12);
    std::array<double, kNumJoints> u1, u2, u3;
    u1.fill(3000.0), u2.fill(-8000.0), u3.fill(500.0);
    two.sent(u1), two.sent(u2), two.sent(u3);  // u1 has left the ring
    a = angle, t = torque;
    two.predict(a, rate, t);
    const double after_u2 = lockedStepResponse(act[0], -8000.0, 20.0, kPredictTick);
    CHECK_REL(t[0], lockedStepResponse(act[0], 500.0, after_u2, kPredictTick), 1e-12);
    // the other order differs by far more than the tolerance (b·h ≈ 1.4 % decay between them)
    const double swapped = lockedStepResponse(act[0], -8000.0, lockedStepResponse(act[0], 500.0, 20.0, kPredictTick), kPredictTick);
    CHECK(std::abs(swapped - t[0]) > 1e-3 * std::abs(t[0]));
    CHECK(a[0] == 0.1);
}

TEST_CASE("DelayPredictor: Table II's knee loop a tick late, unstable under a stronger valve and stable carried") {
    // Table II's low row (models/hydroleg_humanoid.yaml, paper_table_ii_knee_gains): its torque
    // term closes through the actuator's fast pole, at b + c·k3 ≈ 888/s, and a tick of delay
    // leaves it little margin. Observed radii, as read / carried: c × 1 0.9809 / 0.9805,
    // c × 1.2 1.0278 / 0.9825, c × 1.45 1.1288 / 0.9841 (J × 10 and × 100 alike).
    const Eigen::Vector3d low(540840.897, 1882.937, 443.566);
    CHECK(kneeLoopRadius(low, 1.0, false) < 0.99);
    CHECK(kneeLoopRadius(low, 1.0, true) < 0.99);
    for (double inertia : {1.0, 10.0, 100.0}) {
        CAPTURE(inertia);
        CHECK(kneeLoopRadius(low, 1.2, false, inertia) > 1.01);
        CHECK(kneeLoopRadius(low, 1.45, false, inertia) > 1.1);
        CHECK(kneeLoopRadius(low, 1.2, true, inertia) < 1.0);
        CHECK(kneeLoopRadius(low, 1.45, true, inertia) < 1.0);
    }
}
