// The floating base's state from what the robot measures: the pelvis IMU and the stance legs'
// kinematics, with the contacts from the sole sensors — the usual kinematic-inertial fusion, as a
// complementary observer (no Simbody; tests/estimation/test_base_estimator.cpp).
//
// At every tick:
//   1. Predict with the IMU: R ← R·Exp(ω·dt) (ω the gyro, in the pelvis frame); the world
//      acceleration a = R·f + g (f the accelerometer's specific force); v ← v + a·dt,
//      p ← p + v·dt + a·dt²/2.
//   2. Tilt: the specific force turned into the world, R·f, should point along the estimate's own
//      acceleration minus gravity, a_est + g·z (a_est: the low-passed change of the estimated
//      velocity, which the legs correct). The rotation between the two directions, times
//      tilt_gain·dt, turns R towards it. Comparing with a_est rather than with z alone keeps a
//      swaying or walking robot's lateral acceleration from passing for tilt. Yaw, about z, is not
//      observable from gravity and integrates the gyro.
//   3. Leg odometry: a foot that lands anchors the ground under it where the estimate puts it,
//      G = p + R·c + δ·z, with c its sole point (the sole's centre, from leg forward kinematics of
//      the joint readings) and δ = compliance·F its pads' deflection under the load F its sole
//      sensor reads. While it stands, it says where the pelvis is: p_leg = G − δ·z − R·c. The
//      feet's mean innovation e = p_leg − p corrects p ← p + Lp·dt·e and v ← v + Lv·dt·e: a
//      second-order observer of natural frequency √Lv and damping Lp / (2·√Lv). Anchoring the
//      ankle instead, with rigid soles, lets every landing add the millimetre its foot then sinks
//      into its pads, and what it rolls onto them: 0.95 mm up and 0.5 mm forward a step on the
//      walk (docs/sensors.md).
#pragma once

#include "hydroleg/motion/leg_ik.h"
#include "hydroleg/util/joints.h"

#include <Eigen/Geometry>

#include <array>

namespace hydroleg {

struct BaseEstimatorParams {
    /// The accelerometer's pull on the tilt [1/s]. The loop through the legs' velocity
    /// corrections turns unstable above about 1/s on the test's sway (2/s diverged), so the
    /// default is slow; a tilt error decays as exp(−gain·t).
    double tilt_gain_per_s = 0.2;
    double position_gain_per_s = 40.0;    ///< Lp [1/s]
    double velocity_gain_per_s2 = 400.0;  ///< Lv [1/s²]
    double gravity_mps2 = 9.81;
    double acceleration_filter_s = 0.02;  ///< the low-pass on the estimate's own acceleration [s]
    /// The point of the foot the odometry anchors, in the foot's frame (zero: the ankle) [m].
    Eigen::Vector3d sole_point = Eigen::Vector3d::Zero();
    /// The sole's deflection into its pads per newton of its load (0: rigid soles) [m/N].
    double pad_compliance_m_per_N = 0;
    void validate() const;
};

struct BaseEstimate {
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< pelvis → world
    Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< pelvis origin, world [m]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();               ///< its velocity, world [m/s]
};

class BaseEstimator {
public:
    BaseEstimator(const BaseEstimatorParams& p, const LegGeometry& left, const LegGeometry& right, double dt_s,
                  const BaseEstimate& start);
    /// One tick: the IMU's gyro [rad/s] and specific force [m/s²] in the pelvis frame, the joint
    /// angle readings, which soles are on the ground, and the normal load each sole sensor
    /// reads [N].
    void update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& specific_force,
                const std::array<double, kNumJoints>& angles, const std::array<bool, 2>& contact,
                const std::array<double, 2>& load_N = {0, 0});
    const BaseEstimate& estimate() const { return x_; }

    /// The foot's ankle in the pelvis frame, from the joint angles (leg forward kinematics).
    Eigen::Vector3d ankleInPelvis(int foot, const std::array<double, kNumJoints>& angles) const;
    /// The foot's sole point (params' sole_point) in the pelvis frame.
    Eigen::Vector3d solePointInPelvis(int foot, const std::array<double, kNumJoints>& angles) const;

private:
    BaseEstimatorParams p_;
    std::array<LegGeometry, 2> legs_;
    double dt_;
    BaseEstimate x_;
    Eigen::Vector3d accel_ = Eigen::Vector3d::Zero();  ///< the estimate's low-passed acceleration, world
    std::array<bool, 2> was_on_{false, false};
    std::array<Eigen::Vector3d, 2> anchor_{Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero()};
};

/// The angle between two orientations' z axes (the tilt error) [rad].
double tiltError(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

}  // namespace hydroleg
