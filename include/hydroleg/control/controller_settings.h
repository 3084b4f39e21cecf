// The controller part's own settings: a scenario's `controller:` block (docs/scenarios.md), read
// strictly with the file, line and key of anything wrong. The gains themselves are the model
// file's (models/README.md).
#pragma once

#include "hydroleg/control/gain_scheduler.h"
#include "hydroleg/control/local_joint_loop.h"
#include "hydroleg/control/mimo_design_kind.h"
#include "hydroleg/io/yaml_check.h"

#include <string>

namespace hydroleg {

struct ControllerConfig {
    /// eq5: the paper's eq. (5) and its ZMP scheduler; mimo_lqr: each leg's multi-joint LQR
    /// (control/mimo_lqr_controller.h)
    std::string type = "eq5";
    /// mimo_lqr on the ground: how its double-support and stance modes are designed
    /// (controller.mimo_designs: swing, the default; anchored; standing — design/mimo_design.h)
    MimoDesignKind mimo_designs = MimoDesignKind::Swing;
    double rate_hz = 1000;        ///< eq. (5) update rate, zero-order hold between ticks [Hz]
    /// The joints' sub-controllers' rate (Table I: 5 kHz), closing eq. (5)'s feedback between
    /// ticks (control/local_joint_loop.h); 0, or rate_hz: none [Hz]
    double local_rate_hz = 0;
    /// what they close (controller.local_feedback): eq. (5)'s whole state feedback, or its torque term
    LocalFeedback local_feedback = LocalFeedback::State;
    /// The joint readings carried this many ticks forward through the nominal actuators and the
    /// commands sent, before the controller reads them (control/delay_predictor.h); 0: as read
    int predict_delay_ticks = 0;
    /// gain_switching, fixed_mode and scheduler_filter_s (the boundaries stay at 0.8·D)
    ScheduleSettings schedule;
    bool paper_knee_gains = false;  ///< run Table II verbatim on both knees
    bool feedforward = false;  ///< eq. (5) plus the plan's load and rate feed-forward (walking)
};

/// The required `controller:` block of the scenario file's top level `top`. `on_ground`: the
/// robot stands on the ground (gain switching needs its ZMP); `ground_walking`: the motion is a
/// planned walk (the feed-forward needs its rates). Bad input is InputError.
ControllerConfig readControllerSettings(YamlMap& top, bool on_ground, bool ground_walking);

}  // namespace hydroleg
