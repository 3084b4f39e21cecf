// The controller a run asks for, built on the nominal model: the plan (each joint's gains and
// how each leg's blend is chosen) from the scenario and the model file, and the controller of
// controller.type behind the seam (control/controller.h). Design code sits here, above the
// plant's linearization (sim/linearize.h) and below the runs: mimo_lqr's per-leg designs
// (design/mimo_design.h) are made on the nominal model, never the plant.
#pragma once

#include "hydroleg/control/controller.h"
#include "hydroleg/control/controller_registry.h"
#include "hydroleg/control/mimo_lqr_controller.h"
#include "hydroleg/model/gain_table.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"

#include <array>
#include <memory>

namespace hydroleg {

/// mimo_lqr's designs on the nominal model (design/mimo_design.h).
class NominalLegDesigner final : public LegDesigner {
public:
    MimoModes mimoModes(const ControlPlan& plan) const override;
};

/// Builds the plan from the model file's gain tables (Table II on the knees if asked).
ControlPlan makeControlPlan(const ControlConfig& control, GainMode fixed_mode, bool paper_knee_gains,
                            bool gain_switching = false);

/// The controller the plan's type names (control/controller_registry.h), on the nominal model
/// (`nominal.robot`: the model file's body, never the plant's) with the file's control settings
/// at `rate_hz`, its designs by NominalLegDesigner.
std::unique_ptr<Controller> makeController(ControlPlan plan, const ModelFile& nominal, double rate_hz);

}  // namespace hydroleg
