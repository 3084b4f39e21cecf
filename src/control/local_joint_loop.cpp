#include "hydroleg/control/local_joint_loop.h"

namespace hydroleg {

namespace {
// The sub-controllers' own samples of the joint sensors: streams of the sensors' seed apart from
// sensor_suite.cpp's (0, 100, 200, 300), so that they move no other sensor's noise.
constexpr std::uint64_t kLocalForceStream = 400, kLocalPotStream = 500;
}  // namespace

LocalJointLoop::LocalJointLoop(const SensorConfig& sensors, double local_tick_s, LocalFeedback feedback)
    : feedback_(feedback) {
    if (!sensors.ideal) sensors_.emplace(sensors, local_tick_s, kLocalPotStream, kLocalForceStream);
}

void LocalJointLoop::command(const JointTruth& truth, std::array<double, kNumJoints>& valve) {
    for (int i = 0; i < kNumJoints; ++i) {
        double angle = truth.angle[i], rate = truth.rate[i], tau = truth.torque[i];
        if (sensors_) sensors_->read(i, truth.angle[i], truth.torque[i], angle, rate, tau);
        double u = main_.valve[i] + main_.k3[i] * (main_.torque[i] - tau);
        if (feedback_ == LocalFeedback::State)
            u += main_.k1[i] * (main_.angle[i] - angle) + main_.k2[i] * (main_.rate[i] - rate);
        valve[i] = u;
    }
}

}  // namespace hydroleg
