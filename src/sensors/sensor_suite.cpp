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

SensorSuite::SensorSuite(const SensorConfig& config, double tick_s) : config_(config) {
    if (config.ideal) return;
    config.potentiometer.validate("sensors.potentiometer");
    config.actuator_force.validate("sensors.actuator_force");
    for (int i = 0; i < kNumJoints; ++i) {
        pots_.emplace_back(config.potentiometer, tick_s, SensorNoise(config.seed, kPotStream + i));
        forces_.emplace_back(config.actuator_force, tick_s, SensorNoise(config.seed, kForceStream + i));
        rates_.emplace_back(config.rate_filter_hz, tick_s);
    }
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
    for (int i = 0; i < kNumJoints; ++i) {
        now.angle[i] = pots_[i].read(truth.angle[i]);
        now.rate[i] = rates_[i].read(now.angle[i]);  // the robot differentiates its potentiometer
        now.torque[i] = forces_[i].read(truth.torque[i]);
    }
    for (int f = 0; f < 2; ++f) soles_[f].read(truth.sole_force[f], truth.sole_torque[f], now.sole_force[f], now.sole_torque[f]);
    imu_->read(truth.gyro, truth.specific_force, now.gyro, now.specific_force);
    out = delay_->push(now);
}

}  // namespace hydroleg
