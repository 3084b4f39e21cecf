// The motions by name, the values of the scenario's motion.type: each with its reader of the
// motion: block's keys (motion_settings.h) and its factory of a Motion from one context. A new
// motion is its own file (the class), its keys' reader, and its line in the table of
// motion_registry.cpp; the scenario loader takes its choices from here. Nothing here sees Simbody:
// what the plant's side knows (where the standing robot's pelvis is) comes in the context.
#pragma once

#include "hydroleg/model/robot_model.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/motion/motion_settings.h"

#include <array>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace hydroleg {

/// Everything a motion's factory may read.
struct MotionContext {
    const RobotModel* model = nullptr;  ///< the controller's model of the robot (never the plant's)
    double tick_s = 1e-3;               ///< the control period [s]
    std::string scenario_file;          ///< for the errors of a motion the file asks for
    /// The pelvis origin of the robot set down standing with these joint angles [m, world]
    /// (the plant's side answers it: sim/motion_factory.cpp).
    std::function<Eigen::Vector3d(const std::array<double, kNumJoints>& q)> standing_pelvis;
};

struct MotionEntry {
    std::string name;  ///< its value of motion.type
    MotionKind kind;
    bool in_air;  ///< an in-air trial (support: fixed_pelvis); every other moves the pelvis over the feet
    void (*read)(YamlMap& block, MotionSettings& s);  ///< its keys of the motion: block
    std::unique_ptr<Motion> (*make)(const MotionSettings& s, const MotionContext& c);
};

/// Every motion, in the order motion.type lists its choices.
const std::vector<MotionEntry>& motionEntries();
/// Their names, in that order.
std::vector<std::string> motionNames();
/// The entry of that name; throws std::invalid_argument for an unknown name.
const MotionEntry& motionEntry(const std::string& name);
/// The motion the settings name (their type's entry). Bad input the file could not show before the motion is built (a walk
/// out of the legs' reach, a zmp_control without the model's pendulum) is InputError.
std::unique_ptr<Motion> makeMotion(const MotionSettings& s, const MotionContext& c);

}  // namespace hydroleg
