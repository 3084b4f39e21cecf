#include "hydroleg/model/control_config.h"

#include <stdexcept>

// loadModelFile reads the whole file, body and control, in the file's order (model/robot_model.cpp),
// so that its errors come in the order they always have.

namespace hydroleg {

const GroupGains& ControlConfig::gains(const std::string& joint_name) const {
    const auto it = groups.find(jointGroup(joint_name));
    if (it == groups.end()) throw std::out_of_range("no joint group for '" + joint_name + "'");
    return it->second;
}

}  // namespace hydroleg
