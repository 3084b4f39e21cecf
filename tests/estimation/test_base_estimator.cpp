// The base-state estimator on synthetic motions with a known answer: the pelvis swaying over two
// feet fixed on the ground, the joint angles from the exact inverse kinematics, the IMU's gyro
// and specific force from the motion's derivatives in closed form. Started right it stays right;
// started 1 cm and 0.03 rad off it converges; with sensor noise it stays within millimetres; in
// the air it dead-reckons.
#include "hydroleg/estimation/base_estimator.h"
#include "hydroleg/sensors/sensor_models.h"

#include "approx.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {

constexpr double kDt = 1e-3, kG = 9.81;

LegGeometry leg(bool left) {
    LegGeometry g;
    g.hip_in_pelvis = Eigen::Vector3d(0, left ? 0.0889 : -0.0889, 0);
    return g;
}

/// Side to side with a roll: p = (0, A·sin ωt, h + B·sin 2ωt), R = rotX(φ0·sin ωt).
struct Sway {
    double A = 0.05, B = 0.01, h = 0.70, w = 2 * M_PI * 0.5, phi0 = 0.03;
    Eigen::Vector3d p(double t) const { return {0, A * std::sin(w * t), h + B * std::sin(2 * w * t)}; }
    Eigen::Vector3d pdd(double t) const { return {0, -A * w * w * std::sin(w * t), -4 * B * w * w * std::sin(2 * w * t)}; }
    double phi(double t) const { return phi0 * std::sin(w * t); }
    double phid(double t) const { return phi0 * w * std::cos(w * t); }
    Eigen::Matrix3d R(double t) const { return rotX(phi(t)); }
    Eigen::Vector3d pd(double t) const { return {0, A * w * std::cos(w * t), 2 * B * w * std::cos(2 * w * t)}; }
};

/// The joint angles that put both ankles where the feet stand (flat, at y = ±0.0889, z = 0).
std::array<double, kNumJoints> angles(const Sway& m, double t) {
    std::array<double, kNumJoints> q{};
    for (int f = 0; f < 2; ++f) {
        const Eigen::Vector3d ankle_world(0, f == 0 ? 0.0889 : -0.0889, 0);
        FootPose target;
        target.ankle = m.R(t).transpose() * (ankle_world - m.p(t));
        target.R = m.R(t).transpose();
        const LegIkResult ik = legInverseKinematics(leg(f == 0), target, 0.0);
        REQUIRE(ik.reachable);
        for (int k = 0; k < kJointsPerLeg; ++k) q[f * kJointsPerLeg + k] = ik.q[k];
    }
    return q;
}

BaseEstimate truth(const Sway& m, double t) {
    BaseEstimate x;
    x.orientation = Eigen::Quaterniond(m.R(t));
    x.position = m.p(t);
    x.velocity = m.pd(t);
    return x;
}

struct Errors {
    double position_rms = 0, tilt_rms = 0, velocity_rms = 0, final_position = 0, final_tilt = 0;
};

/// Runs the estimator over [0, T] from `start`, with optional noise on the readings.
Errors run(const Sway& m, double T, const BaseEstimate& start, double gyro_sd = 0, double accel_sd = 0,
           double angle_sd = 0, bool contact = true) {
    BaseEstimator est(BaseEstimatorParams(), leg(true), leg(false), kDt, start);
    SensorNoise noise(5, 0);
    Errors e;
    long n = 0;
    for (long k = 1; k * kDt <= T + 1e-12; ++k) {
        const double t = k * kDt;
        // the IMU over the tick just ended: the rates at its middle
        const double tm = t - 0.5 * kDt;
        Eigen::Vector3d gyro(m.phid(tm), 0, 0);
        Eigen::Vector3d f = m.R(tm).transpose() * (m.pdd(tm) + Eigen::Vector3d(0, 0, kG));
        std::array<double, kNumJoints> q = angles(m, t);
        for (int a = 0; a < 3; ++a) gyro[a] += gyro_sd * noise.normal(), f[a] += accel_sd * noise.normal();
        for (double& v : q) v += angle_sd * noise.normal();
        est.update(gyro, f, q, {contact, contact});
        const BaseEstimate& x = est.estimate();
        const BaseEstimate tr = truth(m, t);
        if (t >= 1.0) {  // past the start-up
            e.position_rms += (x.position - tr.position).squaredNorm();
            e.velocity_rms += (x.velocity - tr.velocity).squaredNorm();
            e.tilt_rms += std::pow(tiltError(x.orientation, tr.orientation), 2);
            ++n;
        }
        e.final_position = (x.position - tr.position).norm();
        e.final_tilt = tiltError(x.orientation, tr.orientation);
    }
    e.position_rms = std::sqrt(e.position_rms / n);
    e.velocity_rms = std::sqrt(e.velocity_rms / n);
    e.tilt_rms = std::sqrt(e.tilt_rms / n);
    return e;
}

}  // namespace

TEST_CASE("base estimator: ankle forward kinematics of the readings, and tilt between orientations") {
    BaseEstimator est(BaseEstimatorParams(), leg(true), leg(false), kDt, BaseEstimate());
    std::array<double, kNumJoints> q{};
    CHECK_ABS((est.ankleInPelvis(0, q) - Eigen::Vector3d(0, 0.0889, -0.38174 - 0.38075)).norm(), 0.0, 1e-12);
    CHECK_REL(tiltError(Eigen::Quaterniond(rotX(0.03)), Eigen::Quaterniond::Identity()), 0.03, 1e-12);
    CHECK_ABS(tiltError(Eigen::Quaterniond(rotZ(0.5)), Eigen::Quaterniond::Identity()), 0.0, 1e-12);  // yaw is no tilt
}

TEST_CASE("base estimator on a sway over two standing feet: started right it stays within a tenth of a millimetre") {
    const Sway m;
    const Errors e = run(m, 4.0, truth(m, 0));
    MESSAGE("exact: position rms " << e.position_rms << " m, velocity rms " << e.velocity_rms << " m/s, tilt rms "
                                   << e.tilt_rms << " rad");
    // observed 1.1e-4 m, 3.4e-4 m/s and 1.6e-4 rad: the tilt filter's lag behind the sway's
    // acceleration (0.16 mrad) leaning 0.7 m of leg
    CHECK(e.position_rms < 3e-4);
    CHECK(e.velocity_rms < 1e-3);
    CHECK(e.tilt_rms < 5e-4);
    // without the accelerometer's pull, gyro and legs alone are exact to the integration's order
    BaseEstimatorParams gyro_only;
    gyro_only.tilt_gain_per_s = 0;
    BaseEstimator est(gyro_only, leg(true), leg(false), kDt, truth(m, 0));
    for (long k = 1; k <= 2000; ++k) {
        const double t = k * kDt, tm = t - 0.5 * kDt;
        est.update(Eigen::Vector3d(m.phid(tm), 0, 0), m.R(tm).transpose() * (m.pdd(tm) + Eigen::Vector3d(0, 0, kG)),
                   angles(m, t), {true, true});
    }
    CHECK(tiltError(est.estimate().orientation, truth(m, 2.0).orientation) < 1e-7);
    CHECK((est.estimate().position - m.p(2.0)).norm() < 1e-5);
}

TEST_CASE("base estimator: started 1.1 cm and 0.01 rad off, the position keeps its offset and the tilt decays as exp(−k·t)") {
    const Sway m;
    BaseEstimate start = truth(m, 0);
    start.position += Eigen::Vector3d(0, 0.01, -0.005);
    start.orientation = Eigen::Quaterniond(rotY(0.01) * m.R(0));  // pitched 0.01 rad
    const Errors e = run(m, 4.0, start);
    MESSAGE("from off: final position " << e.final_position << " m, final tilt " << e.final_tilt << " rad");
    // where the robot stands is not observable from its legs: the feet are anchored where the
    // estimate first puts them, so the 11.2 mm offset stays (observed 11.8 mm: the last 0.0045 rad
    // of tilt leans the legs' view by up to 3.5 mm), and it does not grow
    CHECK(e.final_position > 0.007);
    CHECK(e.final_position < 0.016);
    const double k = BaseEstimatorParams().tilt_gain_per_s;
    CHECK_REL(e.final_tilt, 0.01 * std::exp(-k * 4.0), 0.3);  // first order at its gain, within 30 %
}

TEST_CASE("base estimator with noisy sensors: within millimetres and tenths of a degree") {
    const Sway m;
    const Errors e = run(m, 4.0, truth(m, 0), 2e-3, 0.05, 1e-4);  // a MEMS gyro's 2 mrad/s at 1 kHz
    MESSAGE("noisy: position rms " << e.position_rms << " m, tilt rms " << e.tilt_rms << " rad");
    // observed 1.2e-4 m and 1.6e-4 rad; the walk's targets (issue 23) are 5 mm and 0.3°
    CHECK(e.position_rms < 1e-3);
    CHECK(e.tilt_rms < 1e-3);
}

TEST_CASE("base estimator in the air: no feet to lean on, it dead-reckons the IMU") {
    const Sway m;
    const Errors e = run(m, 2.0, truth(m, 0), 0, 0, 0, false);
    MESSAGE("in the air: final position " << e.final_position << " m");
    CHECK(e.final_position < 5e-3);  // observed 1.3 mm after 2 s: the acceleration's mid-tick sampling, integrated twice
}

TEST_CASE("base estimator on feet that sink into their pads as they load: the compliance keeps the landings from adding up") {
    // The pelvis stands still at 0.70 m and shifts its weight from foot to foot at 0.5 Hz. Each
    // sole sinks c·F into its pads under its load F; a foot whose load falls below 15 % of the
    // weight lifts (its sensor says so), and lands again, 0.15·W·c deep, when the load returns.
    constexpr double W = 800, c = 2e-5;  // 800 N, 0.02 mm/N: 16 mm under the whole weight
    const double w = 2 * M_PI * 0.5;
    auto load = [&](int f, double t) { return W * (0.5 + (f == 0 ? 0.45 : -0.45) * std::sin(w * t)); };
    auto run_with = [&](double compliance) {
        BaseEstimatorParams p;
        p.pad_compliance_m_per_N = compliance;
        p.sole_point = Eigen::Vector3d(0.03, 0, -0.08);  // a sole centre ahead of and below the ankle
        const Eigen::Vector3d pelvis(0, 0, 0.70);
        BaseEstimate start;
        start.position = pelvis;
        BaseEstimator est(p, leg(true), leg(false), kDt, start);
        for (long k = 1; k <= 8000; ++k) {  // 8 s: four landings of each foot
            const double t = k * kDt;
            std::array<double, kNumJoints> q{};
            std::array<bool, 2> on{};
            std::array<double, 2> F{};
            for (int f = 0; f < 2; ++f) {
                F[f] = load(f, t);
                on[f] = F[f] > 0.15 * W;
                // the sole point sinks c·F below the ground (z = 0), so the ankle sits at 0.08 − c·F
                FootPose target;
                target.ankle = Eigen::Vector3d(-0.03, f == 0 ? 0.0889 : -0.0889, 0.08 - c * F[f]) - pelvis;
                const LegIkResult ik = legInverseKinematics(leg(f == 0), target, 0.0);
                REQUIRE(ik.reachable);
                for (int j = 0; j < kJointsPerLeg; ++j) q[f * kJointsPerLeg + j] = ik.q[j];
            }
            est.update(Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, kG), q, on, F);
        }
        return (est.estimate().position - pelvis).norm();
    };
    const double compliant = run_with(c), rigid = run_with(0);
    MESSAGE("after 8 s: with the pads' compliance " << compliant << " m, rigid soles " << rigid << " m");
    // rigid: each foot sinks up to 12.8 mm after it is anchored, and the next landing anchors on
    // the estimate that sinking has lifted, so the error ratchets up landing by landing (observed
    // 85 mm after eight); with the compliance the anchors hold exactly (observed 2.5e-16 m)
    CHECK(rigid > 0.03);
    CHECK(compliant < 1e-9);
}
