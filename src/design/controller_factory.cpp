#include "hydroleg/design/controller_factory.h"

#include "hydroleg/control/eq5_controller.h"
#include "hydroleg/control/mimo_lqr_controller.h"
#include "hydroleg/design/mimo_design.h"

#include <stdexcept>

namespace hydroleg {

ControlPlan makeControlPlan(const RobotModel& model, GainMode fixed_mode, bool paper_knee_gains,
                            bool gain_switching) {
    ControlPlan plan;
    plan.fixed_mode = fixed_mode;
    plan.gain_switching = gain_switching;
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& name = jointNames()[i];
        plan.gains[i] = (paper_knee_gains && jointGroup(name) == "knee_pitch")
                            ? model.paper_knee_gains
                            : model.group(name).gains;
    }
    return plan;
}

std::unique_ptr<Controller> makeController(const ControlPlan& plan, const RobotModel& nominal, double rate_hz) {
    switch (plan.type) {
        case ControllerType::Eq5: {
            Eq5Config c;
            c.gains = plan.gains;
            for (int i = 0; i < kNumJoints; ++i) c.actuators[i] = nominal.actuator(jointNames()[i]);
            c.fixed_mode = plan.fixed_mode;
            c.gain_switching = plan.gain_switching;
            c.boundary_fraction = plan.boundary_fraction;
            c.scheduler_filter_s = plan.scheduler_filter_s;
            c.feedforward = plan.feedforward;
            c.tick_s = 1.0 / rate_hz;
            return std::make_unique<Eq5Controller>(c);
        }
        case ControllerType::MimoLqr: {
            // the designs on the nominal model at its standard posture: in the air every mode is
            // the swing leg's; on the ground low swing, middle double support and high stance
            MimoLqrConfig c;
            auto set = [&](int leg, GainMode mode, const LegLqrDesign& d) {
                c.modes[leg][static_cast<int>(mode)] = {d.K, d.mass_matrix};
            };
            if (plan.ground) {
                const ModeDesigns m = modeDesigns(nominal, 1.0 / rate_hz, plan.mimo_designs, plan.boundary_fraction,
                                                   &plan.ground_posture);
                for (int leg = 0; leg < 2; ++leg) {
                    set(leg, GainMode::Low, m.swing[leg]);
                    set(leg, GainMode::Middle, m.double_support[leg]);
                    set(leg, GainMode::High, m.stance[leg]);
                }
            } else {
                const std::array<LegLqrDesign, 2> swing = swingDesigns(nominal, 1.0 / rate_hz);
                for (int leg = 0; leg < 2; ++leg)
                    for (GainMode mode : {GainMode::Low, GainMode::Middle, GainMode::High}) set(leg, mode, swing[leg]);
            }
            c.fixed_mode = plan.fixed_mode;
            c.gain_switching = plan.gain_switching;
            c.boundary_fraction = plan.boundary_fraction;
            c.scheduler_filter_s = plan.scheduler_filter_s;
            c.acceleration_reference = plan.open_loop_motion;
            c.tree = std::make_shared<TreeKinematics>(nominal.tree, jointNames());
            c.gravity = ::Eigen::Vector3d(0, 0, -nominal.gravity_mps2);
            for (int i = 0; i < kNumJoints; ++i) c.actuators[i] = nominal.actuator(jointNames()[i]);
            c.feedforward = plan.feedforward;
            c.tick_s = 1.0 / rate_hz;
            return std::make_unique<MimoLqrController>(c);
        }
    }
    throw std::logic_error("makeController: unknown controller type");
}

}  // namespace hydroleg
