// The shipped robot model (models/hydroleg_humanoid.yaml), loaded once for the tests that need it:
// its body (model()) and its control settings (control()).
#pragma once

#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"

#include <string>

namespace hydroleg::test {

inline const ModelFile& modelFile() {
    static const ModelFile m = loadModelFile(std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml");
    return m;
}
inline const RobotModel& model() { return modelFile().robot; }
inline const ControlConfig& control() { return modelFile().control; }

}  // namespace hydroleg::test
