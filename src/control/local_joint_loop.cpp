#include "hydroleg/control/local_joint_loop.h"

namespace hydroleg {

namespace {
// The sub-controllers' own samples of the joint sensors: streams of the sensors' seed apart from
// sensor_suite.cpp's (0, 100, 200, 300), so that they move no other sensor's noise.
constexpr std::uint64_t kLocalForceStream = 400, kLocalPotStream = 500;
}  // namespace

LocalJointLoop::LocalJointLoop(const SensorConfig& sensors, double local_tick_s, LocalFeedback feedback)
    : ideal_(sensors.ideal), feedback_(feedback) {
    if (ideal_) return;
    sensors.potentiometer.validate("sensors.potentiometer");
    sensors.actuator_force.validate("sensors.actuator_force");
    for (int i = 0; i < kNumJoints; ++i) {
        forces_.emplace_back(sensors.actuator_force, local_tick_s, SensorNoise(sensors.seed, kLocalForceStream + i));
        pots_.emplace_back(sensors.potentiometer, local_tick_s, SensorNoise(sensors.seed, kLocalPotStream + i));
        rates_.emplace_back(sensors.rate_filter_hz, local_tick_s);
    }
}

void LocalJointLoop::command(const JointTruth& truth, std::array<double, kNumJoints>& valve) {
    for (int i = 0; i < kNumJoints; ++i) {
        const double tau = ideal_ ? truth.torque[i] : forces_[i].read(truth.torque[i]);
        double u = main_.valve[i] + main_.k3[i] * (main_.torque[i] - tau);
        if (feedback_ == LocalFeedback::State) {
            const double angle = ideal_ ? truth.angle[i] : pots_[i].read(truth.angle[i]);
            const double rate = ideal_ ? truth.rate[i] : rates_[i].read(angle);
            u += main_.k1[i] * (main_.angle[i] - angle) + main_.k2[i] * (main_.rate[i] - rate);
        }
        valve[i] = u;
    }
}

}  // namespace hydroleg
