#include "hydroleg/sensors/sensor_suite.h"

namespace hydroleg {

namespace {
// Stream numbers of the one seed: each sensor its own, so adding one moves no other's noise.
constexpr std::uint64_t kPotStream = 0, kForceStream = 100, kSoleStream = 200, kImuStream = 300;
}  // namespace

SensorReadings exactReadings(const PlantTruth& truth) {
    SensorReadings r;
    r.angle = truth.angle;
    r.rate = truth.rate;
    r.torque = truth.torque;
    r.sole_force = truth.sole_force;
    r.sole_torque = truth.sole_torque;
    r.gyro = truth.gyro;
    r.specific_force = truth.specific_force;
    return r;
}

JointSensors::JointSensors(const SensorConfig& config, double dt_s, std::uint64_t pot_stream,
                           std::uint64_t force_stream) {
    config.potentiometer.validate("sensors.potentiometer");
    config.actuator_force.validate("sensors.actuator_force");
    for (int i = 0; i < kNumJoints; ++i) {
        pots_.emplace_back(config.potentiometer, dt_s, SensorNoise(config.seed, pot_stream + i));
        forces_.emplace_back(config.actuator_force, dt_s, SensorNoise(config.seed, force_stream + i));
        rates_.emplace_back(config.rate_filter_hz, dt_s);
    }
}

void JointSensors::read(int i, double angle, double torque, double& angle_read, double& rate_read,
                        double& torque_read) {
    angle_read = pots_[i].read(angle);
    rate_read = rates_[i].read(angle_read);  // the robot differentiates its potentiometer
    torque_read = forces_[i].read(torque);
}

SensorSuite::SensorSuite(const SensorConfig& config, double tick_s) : config_(config) {
    if (config.ideal) return;
    joints_.emplace(config, tick_s, kPotStream, kForceStream);
    for (int f = 0; f < 2; ++f) soles_.emplace_back(config.sole, tick_s, config.seed, kSoleStream + f);
    imu_.emplace(config.imu, tick_s, config.seed, kImuStream);
    delay_.emplace(config.delay_ticks);
}

void SensorSuite::read(const PlantTruth& truth, SensorReadings& out) {
    if (config_.ideal) {
        out = exactReadings(truth);
        return;
    }
    SensorReadings now;
    for (int i = 0; i < kNumJoints; ++i)
        joints_->read(i, truth.angle[i], truth.torque[i], now.angle[i], now.rate[i], now.torque[i]);
    for (int f = 0; f < 2; ++f) soles_[f].read(truth.sole_force[f], truth.sole_torque[f], now.sole_force[f], now.sole_torque[f]);
    imu_->read(truth.gyro, truth.specific_force, now.gyro, now.specific_force);
    out = delay_->push(now);
}

}  // namespace hydroleg
