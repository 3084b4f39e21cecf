#include "hydroleg/design/controller_factory.h"

#include "hydroleg/design/mimo_design.h"

#include <stdexcept>

namespace hydroleg {

ControlPlan makeControlPlan(const ControlConfig& control, GainMode fixed_mode, bool paper_knee_gains,
                            bool gain_switching) {
    ControlPlan plan;
    plan.schedule.fixed_mode = fixed_mode;
    plan.schedule.switching = gain_switching;
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& name = jointNames()[i];
        plan.gains[i] = (paper_knee_gains && jointGroup(name) == "knee_pitch")
                            ? control.paper_knee_gains
                            : control.gains(name).table;
    }
    return plan;
}

MimoModes NominalLegDesigner::mimoModes(const ControlPlan& plan) const {
    // the designs on the nominal model at its standard posture: in the air every mode is the
    // swing leg's; on the ground low swing, middle double support and high stance
    MimoModes modes;
    auto set = [&](int leg, GainMode mode, const LegLqrDesign& d) {
        modes[leg][static_cast<int>(mode)] = {d.K, d.mass_matrix};
    };
    if (plan.ground) {
        const ModeDesigns m = modeDesigns(*plan.nominal, plan.control->lqr, plan.tick_s, plan.mimo_designs, plan.schedule.boundary_fraction,
                                           &plan.ground_posture);
        for (int leg = 0; leg < 2; ++leg) {
            set(leg, GainMode::Low, m.swing[leg]);
            set(leg, GainMode::Middle, m.double_support[leg]);
            set(leg, GainMode::High, m.stance[leg]);
        }
    } else {
        const std::array<LegLqrDesign, 2> swing = swingDesigns(*plan.nominal, plan.control->lqr, plan.tick_s);
        for (int leg = 0; leg < 2; ++leg)
            for (GainMode mode : {GainMode::Low, GainMode::Middle, GainMode::High}) set(leg, mode, swing[leg]);
    }
    return modes;
}

std::unique_ptr<Controller> makeController(ControlPlan plan, const ModelFile& nominal, double rate_hz) {
    static const NominalLegDesigner designer;
    plan.nominal = &nominal.robot;
    plan.control = &nominal.control;
    plan.tick_s = 1.0 / rate_hz;
    plan.designer = &designer;
    return makeController(static_cast<const ControlPlan&>(plan));
}

}  // namespace hydroleg
