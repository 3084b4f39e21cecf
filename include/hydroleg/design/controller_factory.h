// The controller a run asks for, built on the nominal model: the plan (each joint's gains and
// how each leg's blend is chosen) from the scenario and the model file, and the controller of
// controller.type behind the seam (control/controller.h). Design code sits here, above the
// plant's linearization (sim/linearize.h) and below the runs: mimo_lqr's per-leg designs
// (design/mimo_design.h) are made on the nominal model, never the plant.
#pragma once

#include "hydroleg/control/controller.h"
#include "hydroleg/model/gain_table.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/mimo_design_kind.h"
#include "hydroleg/sim/scenario.h"

#include <array>
#include <memory>

namespace hydroleg {

/// Gains of every joint for this run, and how each leg's blend is chosen.
struct ControlPlan {
    ControllerType type = ControllerType::Eq5;
    std::array<GainTable, kNumJoints> gains;
    GainMode fixed_mode = GainMode::Low;
    bool gain_switching = false;     ///< blends from the ZMP scheduler instead of fixed_mode
    double boundary_fraction = 0.8;  ///< scheduler boundaries at ±this·D
    /// First-order low-pass on the ZMP the scheduler reads (0: the raw ZMP) [s]; the CSV keeps
    /// the raw ZMP.
    double scheduler_filter_s = 0;
    /// Beyond the paper, for motions that plan their rates and support (walking): eq. (5) with k4
    /// replaced by the plan's feed-forward, loadFeedforward() of Humanoid::supportTorques and
    /// rateFeedforward() of the planned rates.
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
};

/// Builds the plan from the model's gain table (Table II on the knees if asked).
ControlPlan makeControlPlan(const RobotModel& model, GainMode fixed_mode, bool paper_knee_gains,
                            bool gain_switching = false);

/// The controller a plan asks for, its model the nominal one (`nominal`: the model file's, never
/// the plant's): today eq. (5) (control/eq5_controller.h). A new controller is one file in
/// control/, one case here and one value of controller.type (sim/scenario.cpp).
std::unique_ptr<Controller> makeController(const ControlPlan& plan, const RobotModel& nominal, double rate_hz);

}  // namespace hydroleg
