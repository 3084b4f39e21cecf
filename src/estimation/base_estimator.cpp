#include "hydroleg/estimation/base_estimator.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hydroleg {

namespace {

/// The rotation of the rotation vector w (angle |w| about w / |w|).
Eigen::Quaterniond expMap(const Eigen::Vector3d& w) {
    const double angle = w.norm();
    if (angle < 1e-12) return Eigen::Quaterniond(1, 0.5 * w.x(), 0.5 * w.y(), 0.5 * w.z()).normalized();
    return Eigen::Quaterniond(Eigen::AngleAxisd(angle, w / angle));
}

}  // namespace

void BaseEstimatorParams::validate() const {
    auto req = [](bool ok, const char* key) {
        if (!ok) throw std::invalid_argument(std::string("base estimator: ") + key + " must be >= 0 and finite");
    };
    req(std::isfinite(tilt_gain_per_s) && tilt_gain_per_s >= 0, "tilt_gain_per_s");
    req(std::isfinite(position_gain_per_s) && position_gain_per_s >= 0, "position_gain_per_s");
    req(std::isfinite(velocity_gain_per_s2) && velocity_gain_per_s2 >= 0, "velocity_gain_per_s2");
    req(std::isfinite(gravity_mps2) && gravity_mps2 > 0, "gravity_mps2");
    req(std::isfinite(acceleration_filter_s) && acceleration_filter_s > 0, "acceleration_filter_s");
    req(sole_point.allFinite(), "sole_point");
    req(std::isfinite(pad_compliance_m_per_N) && pad_compliance_m_per_N >= 0, "pad_compliance_m_per_N");
}

BaseEstimator::BaseEstimator(const BaseEstimatorParams& p, const LegGeometry& left, const LegGeometry& right,
                             double dt_s, const BaseEstimate& start)
    : p_(p), legs_{left, right}, dt_(dt_s), x_(start) {
    p.validate();
    if (!(dt_s > 0)) throw std::invalid_argument("base estimator: dt must be > 0");
}

Eigen::Vector3d BaseEstimator::ankleInPelvis(int foot, const std::array<double, kNumJoints>& angles) const {
    LegAngles q;
    for (int k = 0; k < kJointsPerLeg; ++k) q[k] = angles[foot * kJointsPerLeg + k];
    return legForwardKinematics(legs_[foot], q).ankle;
}

Eigen::Vector3d BaseEstimator::solePointInPelvis(int foot, const std::array<double, kNumJoints>& angles) const {
    LegAngles q;
    for (int k = 0; k < kJointsPerLeg; ++k) q[k] = angles[foot * kJointsPerLeg + k];
    const FootPose pose = legForwardKinematics(legs_[foot], q);
    return pose.ankle + pose.R * p_.sole_point;
}

void BaseEstimator::update(const Eigen::Vector3d& gyro, const Eigen::Vector3d& f,
                           const std::array<double, kNumJoints>& angles, const std::array<bool, 2>& contact,
                           const std::array<double, 2>& load_N) {
    const double g = p_.gravity_mps2;
    // 1. predict
    x_.orientation = (x_.orientation * expMap(gyro * dt_)).normalized();
    const Eigen::Matrix3d R = x_.orientation.toRotationMatrix();
    const Eigen::Vector3d a = R * f + Eigen::Vector3d(0, 0, -g);
    const Eigen::Vector3d v_before = x_.velocity;
    x_.position += x_.velocity * dt_ + 0.5 * a * dt_ * dt_;
    x_.velocity += a * dt_;
    // 2. tilt: the specific force the accelerometer feels, turned into the world, should be the
    //    acceleration the estimate itself has (its velocity's low-passed change, which the legs
    //    correct) minus gravity; the rotation between the two is the tilt error
    if (p_.tilt_gain_per_s > 0 && f.norm() > 0.5 * g) {
        const Eigen::Vector3d felt = (R * f).normalized();
        const Eigen::Vector3d expected = (accel_ + Eigen::Vector3d(0, 0, g)).normalized();
        x_.orientation = (expMap(p_.tilt_gain_per_s * dt_ * felt.cross(expected)) * x_.orientation).normalized();
    }
    // 3. the standing feet
    const Eigen::Matrix3d Rc = x_.orientation.toRotationMatrix();
    Eigen::Vector3d innovation = Eigen::Vector3d::Zero();
    int standing = 0;
    for (int foot = 0; foot < 2; ++foot) {
        if (!contact[foot]) {
            was_on_[foot] = false;
            continue;
        }
        const Eigen::Vector3d c = Rc * solePointInPelvis(foot, angles);
        const Eigen::Vector3d sink(0, 0, p_.pad_compliance_m_per_N * std::max(0.0, load_N[foot]));
        if (!was_on_[foot]) anchor_[foot] = x_.position + c + sink, was_on_[foot] = true;
        innovation += (anchor_[foot] - sink - c) - x_.position;
        ++standing;
    }
    if (standing > 0) {
        innovation /= standing;
        x_.position += p_.position_gain_per_s * dt_ * innovation;
        x_.velocity += p_.velocity_gain_per_s2 * dt_ * innovation;
    }
    const Eigen::Vector3d change = (x_.velocity - v_before) / dt_;  // the tick's acceleration, corrected
    accel_ += (1 - std::exp(-dt_ / p_.acceleration_filter_s)) * (change - accel_);
}

double tiltError(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
    const Eigen::Vector3d za = a * Eigen::Vector3d::UnitZ(), zb = b * Eigen::Vector3d::UnitZ();
    return std::atan2(za.cross(zb).norm(), za.dot(zb));
}

}  // namespace hydroleg
