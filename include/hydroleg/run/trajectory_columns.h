// The columns of trajectory.csv, in the order a run writes them (docs/outputs.md describes each).
#pragma once

#include <string>
#include <vector>

namespace hydroleg {

/// The trajectory.csv column names: time, per joint _des/_pos/_vel/_tau/_u, the blends, the
/// ZMP (in the ZMP frame; nan without ground load), the sole forces, the pelvis position and
/// the feet's roll;
/// `annotated` (feedback and identification motions) adds the commanded pelvis offset, the
/// reference ZMP and the ZMP observer's lean estimates; `ground` (support: ground) adds each sole's
/// contact (0/1, force hysteresis) and centre in the world, the whole robot's mass centre, the
/// measured ZMP in the world and the motion's reference ZMP (walking; nan otherwise);
/// `feedforward` (controller.feedforward) adds each joint's planned torque, <joint>_tau_ff.
std::vector<std::string> trajectoryHeader(bool annotated = false, bool ground = false, bool feedforward = false);

}  // namespace hydroleg
