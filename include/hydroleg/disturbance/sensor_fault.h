// A timed fault of one sensor reading (scenario `disturbances:`, type sensor_fault), applied
// between the sensor models and the control stack: the controller reads the faulty value and is
// not told. One reading is one channel of SensorReadings: a joint's angle, rate or torque, one
// axis of a sole's force or torque, or one axis of the gyro or the accelerometer.
//   stuck:   the reading holds the value it had at the fault's first tick;
//   dropout: the reading is `value` (0 by default: a dead channel);
//   spike:   `value` is added to the reading.
// Each lasts `duration_s` from `start_s` (a spike of one tick: duration_s 0.001).
#pragma once

#include "hydroleg/sensors/sensor_suite.h"

#include <limits>
#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

enum class SensorChannel { Angle, Rate, Torque, SoleForce, SoleTorque, Gyro, SpecificForce };
enum class SensorFaultMode { Stuck, Dropout, Spike };

struct SensorFault {
    SensorChannel channel = SensorChannel::Angle;
    int index = 0;  ///< the joint (jointNames()) or the foot (0 left, 1 right); unused for the IMU
    int axis = 0;   ///< x, y, z of a vector reading; unused for a joint's
    SensorFaultMode mode = SensorFaultMode::Stuck;
    double start_s = 0;  ///< run time the fault begins [s]
    double duration_s = std::numeric_limits<double>::infinity();  ///< how long it lasts [s]
    double value = 0;    ///< dropout: the value read; spike: the value added (the reading's units)
};

/// The names of the scenario file: channel, mode; and every one, in the enums' order.
const char* sensorChannelName(SensorChannel c);
const char* sensorFaultModeName(SensorFaultMode m);
std::vector<std::string> sensorChannelNames();
std::vector<std::string> sensorFaultModeNames();

/// A joint's reading (angle, rate, torque: `index` a joint), or a sole's (`index` a foot).
inline bool isJointReading(SensorChannel c) {
    return c == SensorChannel::Angle || c == SensorChannel::Rate || c == SensorChannel::Torque;
}
inline bool isSoleReading(SensorChannel c) { return c == SensorChannel::SoleForce || c == SensorChannel::SoleTorque; }

/// Throws std::invalid_argument naming the field when a fault is not well formed.
void validate(const SensorFault& f);

/// The faults of a run, applied tick by tick to the readings.
class SensorFaults {
public:
    SensorFaults() = default;
    explicit SensorFaults(std::vector<SensorFault> faults);
    bool empty() const { return faults_.empty(); }
    /// The readings at run time t with every fault active then applied. Once a tick, in time order.
    void apply(double t, SensorReadings& read);

private:
    std::vector<SensorFault> faults_;
    std::vector<std::optional<double>> held_;  ///< per stuck fault: the value it holds, once it began
};

}  // namespace hydroleg
