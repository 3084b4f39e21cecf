// The motion a scenario names (motion.type), built by its entry of motion/motion_registry.h with
// the plant's side's answer to where the standing robot's pelvis is. A new motion takes nothing
// here: it is its class, its keys' reader and its line in motion/motion_registry.cpp.
#pragma once

#include "hydroleg/model/robot_model.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/sim/scenario.h"

#include <memory>

namespace hydroleg {

/// Throws InputError (naming the scenario or model file) for a motion its inputs cannot make.
std::unique_ptr<Motion> makeMotion(const Scenario& sc, const RobotModel& model, const Humanoid& robot);

}  // namespace hydroleg
