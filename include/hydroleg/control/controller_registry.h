// The controllers by name, the values of the scenario's controller.type: each a factory of a
// Controller (controller.h) from one setup. A new controller is its own file (the class and its
// entry) and its include and line in the table of controller_registry.cpp; the scenario loader
// takes its choices from here. Designs that need the nominal model's linearization come through
// the setup's LegDesigner (mimo_lqr_controller.h), answered by design/controller_factory.h.
#pragma once

#include "hydroleg/control/controller.h"
#include "hydroleg/control/gain_scheduler.h"
#include "hydroleg/control/mimo_design_kind.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/gain_table.h"
#include "hydroleg/model/robot_model.h"

#include <array>
#include <memory>
#include <string>
#include <vector>

namespace hydroleg {

class LegDesigner;

/// Everything a controller's factory may read: the scenario's controller block, each joint's
/// gains, the nominal model (the model file's, never the plant's), the model file's control
/// settings and the tick.
struct ControlPlan {
    std::string type = "eq5";  ///< controller.type: an entry of controllerEntries()
    std::array<GainTable, kNumJoints> gains;
    ScheduleSettings schedule;  ///< how each leg's blend is chosen (the scenario's)
    /// Beyond the paper, for motions that plan their rates and support (walking): eq. (5) with k4
    /// replaced by the plan's feed-forward.
    bool feedforward = false;
    /// The robot stands on the ground: mimo_lqr's modes then take the designs of mimo_designs
    /// (in the air every mode is the swing leg's).
    bool ground = false;
    MimoDesignKind mimo_designs = MimoDesignKind::Swing;
    /// The posture the robot starts standing at (the motion's targets at its start): mimo_lqr's
    /// support modes are designed there.
    std::array<double, kNumJoints> ground_posture{};
    /// The motion is planned ahead (Motion::openLoop): mimo_lqr then feeds its targets'
    /// acceleration forward.
    bool open_loop_motion = true;
    const RobotModel* nominal = nullptr;    ///< the controller's model of the robot
    const ControlConfig* control = nullptr; ///< the model file's control settings (weights, blocks)
    double tick_s = 1e-3;                   ///< the control period [s]
    const LegDesigner* designer = nullptr;  ///< designs on the nominal model (mimo_lqr)
};

struct ControllerEntry {
    std::string name;  ///< its value of controller.type
    std::unique_ptr<Controller> (*make)(const ControlPlan& plan);
};

/// Every controller, the default (eq5) first.
const std::vector<ControllerEntry>& controllerEntries();
/// Their names, in that order (controller.type's choices).
std::vector<std::string> controllerNames();
/// The controller the plan names; throws std::invalid_argument for an unknown name.
std::unique_ptr<Controller> makeController(const ControlPlan& plan);

}  // namespace hydroleg
