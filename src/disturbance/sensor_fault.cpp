#include "hydroleg/disturbance/sensor_fault.h"

#include "hydroleg/util/joints.h"

#include <cmath>
#include <stdexcept>
#include <string>

namespace hydroleg {

namespace {
/// The one number of the readings a fault acts on.
double& channel(SensorReadings& r, const SensorFault& f) {
    switch (f.channel) {
        case SensorChannel::Angle: return r.angle[f.index];
        case SensorChannel::Rate: return r.rate[f.index];
        case SensorChannel::Torque: return r.torque[f.index];
        case SensorChannel::SoleForce: return r.sole_force[f.index][f.axis];
        case SensorChannel::SoleTorque: return r.sole_torque[f.index][f.axis];
        case SensorChannel::Gyro: return r.gyro[f.axis];
        case SensorChannel::SpecificForce: return r.specific_force[f.axis];
    }
    throw std::logic_error("sensor fault: unknown channel");
}
}  // namespace

const char* sensorChannelName(SensorChannel c) {
    switch (c) {
        case SensorChannel::Angle: return "angle";
        case SensorChannel::Rate: return "rate";
        case SensorChannel::Torque: return "torque";
        case SensorChannel::SoleForce: return "sole_force";
        case SensorChannel::SoleTorque: return "sole_torque";
        case SensorChannel::Gyro: return "gyro";
        case SensorChannel::SpecificForce: return "specific_force";
    }
    return "?";
}

const char* sensorFaultModeName(SensorFaultMode m) {
    switch (m) {
        case SensorFaultMode::Stuck: return "stuck";
        case SensorFaultMode::Dropout: return "dropout";
        case SensorFaultMode::Spike: return "spike";
    }
    return "?";
}

std::vector<std::string> sensorChannelNames() {
    std::vector<std::string> names;
    for (int c = 0; c <= static_cast<int>(SensorChannel::SpecificForce); ++c)
        names.push_back(sensorChannelName(static_cast<SensorChannel>(c)));
    return names;
}

std::vector<std::string> sensorFaultModeNames() {
    std::vector<std::string> names;
    for (int m = 0; m <= static_cast<int>(SensorFaultMode::Spike); ++m)
        names.push_back(sensorFaultModeName(static_cast<SensorFaultMode>(m)));
    return names;
}

void validate(const SensorFault& f) {
    const bool joint = isJointReading(f.channel), sole = isSoleReading(f.channel);
    if (joint && (f.index < 0 || f.index >= kNumJoints))
        throw std::invalid_argument("sensor fault: joint index " + std::to_string(f.index) + " out of range");
    if (sole && (f.index < 0 || f.index > 1)) throw std::invalid_argument("sensor fault: foot must be 0 or 1");
    if (!joint && (f.axis < 0 || f.axis > 2)) throw std::invalid_argument("sensor fault: axis must be x, y or z");
    if (!(std::isfinite(f.start_s) && f.start_s >= 0)) throw std::invalid_argument("sensor fault: start_s must be >= 0");
    if (!(f.duration_s > 0)) throw std::invalid_argument("sensor fault: duration_s must be > 0");
    if (!std::isfinite(f.value)) throw std::invalid_argument("sensor fault: value must be finite");
}

SensorFaults::SensorFaults(std::vector<SensorFault> faults) : faults_(std::move(faults)), held_(faults_.size()) {
    for (const SensorFault& f : faults_) validate(f);
}

void SensorFaults::apply(double t, SensorReadings& read) {
    for (std::size_t k = 0; k < faults_.size(); ++k) {
        const SensorFault& f = faults_[k];
        if (t < f.start_s - 1e-12 || t >= f.start_s + f.duration_s - 1e-12) continue;
        double& v = channel(read, f);
        switch (f.mode) {
            case SensorFaultMode::Stuck:
                if (!held_[k]) held_[k] = v;
                v = *held_[k];
                break;
            case SensorFaultMode::Dropout: v = f.value; break;
            case SensorFaultMode::Spike: v += f.value; break;
        }
    }
}

}  // namespace hydroleg
