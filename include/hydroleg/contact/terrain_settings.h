// The terrain's own settings: a scenario's `terrain:` list (docs/robustness.md) of floor steps,
// slopes and soft patches, read strictly with the file, line and key of anything wrong.
#pragma once

#include "hydroleg/contact/terrain.h"
#include "hydroleg/io/yaml_check.h"

namespace hydroleg {

/// The floor a `terrain:` list describes. Bad input is InputError.
Terrain readTerrainSettings(const YamlField& list);

}  // namespace hydroleg
