// The motion part's own settings: a scenario's `motion:` block (docs/scenarios.md), its type and
// that motion's own keys, read strictly with the file, line and key of anything wrong.
#pragma once

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/motion/walking_pattern.h"
#include "hydroleg/motion/zmp_motion.h"

#include <string>

namespace hydroleg {

enum class MotionKind { WalkingGait, PelvisMotion, PelvisStep, ZmpControl, GroundWalking };

/// The motion a scenario asks for: its kind, and that kind's parameters (the others default).
struct MotionSettings {
    std::string type = "walking_gait";  ///< motion.type: its entry of motion_registry.h
    MotionKind kind = MotionKind::WalkingGait;
    WalkingGaitParams gait;        ///< walking_gait
    PelvisMotionParams pelvis;     ///< up_down | side_to_side
    PelvisStepParams pelvis_step;  ///< pelvis_step
    GroundWalkingParams walking;   ///< ground_walking
    ZmpControlParams zmp;          ///< zmp_control
};

/// Each motion's own keys of the `motion:` block, into its part of the settings (the readers of
/// motion_registry.cpp's table).
void readWalkingGaitKeys(YamlMap& block, MotionSettings& s);
void readUpDownKeys(YamlMap& block, MotionSettings& s);
void readSideToSideKeys(YamlMap& block, MotionSettings& s);
void readPelvisStepKeys(YamlMap& block, MotionSettings& s);
void readZmpControlKeys(YamlMap& block, MotionSettings& s);
void readGroundWalkingKeys(YamlMap& block, MotionSettings& s);

/// The required `motion:` block of the scenario file's top level `top`. `on_ground`: the robot
/// stands on the ground (every motion but walking_gait moves the pelvis over the feet and needs
/// it; walking_gait is an in-air trial and needs the pelvis fixed). Bad input is InputError.
MotionSettings readMotionSettings(YamlMap& top, bool on_ground);

}  // namespace hydroleg
