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

/// A run's disturbances, by type (the scenario's `disturbances:` list, docs/robustness.md).
struct Disturbances {
    std::vector<Push> pushes;                ///< type push
    std::vector<ValveFault> valve_faults;    ///< type valve_fault
    std::vector<SensorFault> sensor_faults;  ///< type sensor_fault
    bool empty() const;
};

/// What a disturbance's reader checks its item against.
struct DisturbanceReadContext {
    bool on_ground;  ///< the robot stands on the ground (a sole or IMU reading's fault needs it)
    const JointNames& joint_names;
};

/// One type of the list: its value of `type`, and its reader, which appends the item (its other
/// keys in `m`, the whole item for its position) to its kind's list. A new disturbance is its own
/// file in disturbance/ and its line in the table of disturbance_settings.cpp.
struct DisturbanceEntry {
    std::string name;
    void (*read)(YamlMap& m, const YamlField& item, const DisturbanceReadContext& c, Disturbances& out);
};

/// Every disturbance type, in the order `type` lists its choices.
const std::vector<DisturbanceEntry>& disturbanceEntries();
std::vector<std::string> disturbanceNames();

/// Each item of `list`, read by its type's entry. Bad input is InputError.
Disturbances readDisturbanceSettings(const YamlField& list, bool on_ground, const JointNames& joint_names);

}  // namespace hydroleg
