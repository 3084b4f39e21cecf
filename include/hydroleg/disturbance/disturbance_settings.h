// The disturbances' own settings: a scenario's `disturbances:` list (docs/robustness.md), each
// item read by its type's reader (push, valve_fault, sensor_fault) strictly, with the file, line
// and key of anything wrong.
#pragma once

#include "hydroleg/disturbance/push.h"
#include "hydroleg/disturbance/sensor_fault.h"
#include "hydroleg/disturbance/valve_fault.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/util/joints.h"

#include <array>
#include <string>
#include <vector>

namespace hydroleg {

/// The actuated joints' names in angle order (the model's jointNames()): a fault names its joint.
using JointNames = std::array<std::string, kNumJoints>;

/// Each item of `list` appended to the vector of its type. `on_ground`: the robot stands on the
/// ground (a sole or IMU reading's fault needs it). Bad input is InputError.
void readDisturbanceSettings(const YamlField& list, bool on_ground, const JointNames& joint_names,
                             std::vector<Push>& pushes, std::vector<ValveFault>& valve_faults,
                             std::vector<SensorFault>& sensor_faults);

}  // namespace hydroleg
