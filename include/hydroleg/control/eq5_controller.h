// The paper's controller behind the seam (controller.type: eq5, the default): eq. (5) on every
// joint with the gains of its leg's mode, the modes blended online from the ZMP (section III.C)
// through an optional first-order filter, or one mode fixed; and, beyond the paper, the plan's
// load and rate feed-forward in place of k4 (controller.feedforward, walking). Its state — the
// two legs' blends, held while there is no ZMP, and the filtered ZMP — is its own.
#pragma once

#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/control/controller.h"
#include "hydroleg/control/controller_registry.h"
#include "hydroleg/control/gain_scheduler.h"
#include "hydroleg/control/joint_controller.h"

#include <array>

namespace hydroleg {

struct Eq5Config {
    std::array<GainTable, kNumJoints> gains;  ///< each joint's three modes
    /// The controller's model of each actuator (the nominal model file's): the feed-forward's
    /// holding and flow terms read it, never the plant's.
    std::array<ActuatorParams, kNumJoints> actuators;
    ScheduleSettings schedule;       ///< how each leg's blend is chosen
    bool feedforward = false;        ///< k4 replaced by the plan's feed-forward where there is one
    double tick_s = 1e-3;            ///< the control period [s]
};

class Eq5Controller final : public Controller {
public:
    explicit Eq5Controller(const Eq5Config& config);
    bool wantsPlan() const override { return config_.feedforward; }
    void step(const ControlInput& in, ControlOutput& out) override;
    const Eq5Config& config() const { return config_; }

private:
    Eq5Config config_;
    BlendSchedule schedule_;
};

/// controller.type: eq5, the default (controller_registry.h).
ControllerEntry eq5ControllerEntry();

}  // namespace hydroleg
