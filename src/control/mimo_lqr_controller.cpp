#include "hydroleg/control/mimo_lqr_controller.h"

#include "hydroleg/control/joint_controller.h"

#include <stdexcept>

namespace hydroleg {

MimoLqrController::MimoLqrController(const MimoLqrConfig& config)
    : config_(config),
      schedule_(config.schedule, config.tick_s) {
    for (int leg = 0; leg < 2; ++leg)
        for (int m = 0; m < 3; ++m) {
            const MimoModeGains& g = config_.modes[leg][m];
            if (g.K.rows() != kJointsPerLeg || g.K.cols() != 3 * kJointsPerLeg)
                throw std::invalid_argument("mimo_lqr: each leg's K must be 7 x 21 in every mode");
            if (g.mass_matrix.rows() != kJointsPerLeg || g.mass_matrix.cols() != kJointsPerLeg)
                throw std::invalid_argument("mimo_lqr: each leg's mass matrix must be 7 x 7 in every mode");
            K_[leg][m] = g.K;
            mass_[leg][m] = g.mass_matrix;
        }
    if (!(config_.tick_s > 0)) throw std::invalid_argument("mimo_lqr: the tick must be > 0");
    if (!config_.tree) throw std::invalid_argument("mimo_lqr: no model tree for the holding torques");
}

void MimoLqrController::step(const ControlInput& in, ControlOutput& out) {
    const LegBlends blends = schedule_.update(in.zmp_valid, in.zmp_y, in.zmp_D);
    std::array<double, kNumJoints> rate_ref{}, accel_ref{};
    for (int i = 0; i < kNumJoints; ++i) {
        if (ticks_ >= 1) rate_ref[i] = (in.target[i] - last_target_[i]) / config_.tick_s;
        if (ticks_ >= 2 && config_.acceleration_reference)
            accel_ref[i] = (rate_ref[i] - last_rate_[i]) / config_.tick_s;
    }
    const std::array<double, kNumJoints> hold = in.plan ? std::array<double, kNumJoints>{}
                                                        : config_.tree->holdingTorques(in.target, config_.gravity);
    for (int leg = 0; leg < 2; ++leg) {
        // the leg's gain and inertia at its blend: the modes' weighted sum (weights summing to 1)
        const double blend = leg == 0 ? blends.left : blends.right;
        LegGain K = LegGain::Zero();
        LegMass M = LegMass::Zero();
        for (GainMode mode : {GainMode::Low, GainMode::Middle, GainMode::High}) {
            const double w = modeWeight(mode, blend);
            if (w == 0) continue;
            K += w * K_[leg][static_cast<int>(mode)];
            M += w * mass_[leg][static_cast<int>(mode)];
        }
        Eigen::Matrix<double, 3 * kJointsPerLeg, 1> e;
        Eigen::Matrix<double, kJointsPerLeg, 1> accel, tau_ref;
        for (int j = 0; j < kJointsPerLeg; ++j) accel[j] = accel_ref[leg * kJointsPerLeg + j];
        tau_ref = M * accel;
        for (int j = 0; j < kJointsPerLeg; ++j) {
            const int i = leg * kJointsPerLeg + j;
            tau_ref[j] += hold[i];
            // a plan's torque is the whole reference; standing support stands in for the holding torques
            if (in.plan) tau_ref[j] = in.plan->torque[i] + (in.plan->planned ? 0.0 : tau_ref[j] - hold[i]);
            e[3 * j] = in.angle[i] - in.target[i];
            e[3 * j + 1] = in.rate[i] - (in.plan && in.plan->planned ? in.plan->rate[i] : rate_ref[i]);
            e[3 * j + 2] = in.torque[i] - tau_ref[j];
        }
        const Eigen::Matrix<double, kJointsPerLeg, 1> du = -K * e;
        for (int j = 0; j < kJointsPerLeg; ++j) {
            const int i = leg * kJointsPerLeg + j;
            out.valve[i] = holdingValve(config_.actuators[i], in.angle[i], tau_ref[j]) + du[j];
            out.k1[i] = K(j, 3 * j);
        }
    }
    out.l_blend = blends.left;
    out.r_blend = blends.right;
    last_target_ = in.target;
    last_rate_ = rate_ref;
    ++ticks_;
}

ControllerEntry mimoLqrControllerEntry() {
    ControllerEntry e;
    e.name = "mimo_lqr";
    e.make = [](const ControlPlan& plan) -> std::unique_ptr<Controller> {
        if (!plan.designer) throw std::invalid_argument("mimo_lqr: the plan has no designer for its leg designs");
        MimoLqrConfig c;
        c.modes = plan.designer->mimoModes(plan);
        c.schedule = plan.schedule;
        c.acceleration_reference = plan.open_loop_motion;
        c.tree = std::make_shared<TreeKinematics>(plan.nominal->tree, jointNames());
        c.gravity = Eigen::Vector3d(0, 0, -plan.nominal->gravity_mps2);
        c.actuators = plan.nominal->jointActuators();
        c.feedforward = plan.feedforward;
        c.tick_s = plan.tick_s;
        return std::make_unique<MimoLqrController>(c);
    };
    return e;
}

}  // namespace hydroleg
