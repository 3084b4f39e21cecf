// The shipped robot model (models/hydroleg_humanoid.yaml), loaded once for the tests that need it.
#pragma once

#include "hydroleg/model/robot_model.h"

#include <string>

namespace hydroleg::test {

inline const RobotModel& model() {
    static const RobotModel m = loadRobotModel(std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml");
    return m;
}

}  // namespace hydroleg::test
