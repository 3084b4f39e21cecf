// The sensors part's own settings: a scenario's `sensors:` block (docs/sensors.md) read into a
// SensorConfig, strictly, with the file, line and key of anything wrong. Its preset comes from
// models/sensor_presets.yaml beside the scenario's model file; the block's own figures go on top.
#pragma once

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/sensors/sensor_suite.h"

#include <string>

namespace hydroleg {

/// The `sensors:` block of the scenario file's top level `top` (ideal without one): its preset
/// (ideal unless named) from sensor_presets.yaml beside `model_file`, then its own figures.
/// Any figure that is not exact makes the suite real. Bad input is InputError.
SensorConfig readSensorSettings(YamlMap& top, const std::string& model_file);

}  // namespace hydroleg
