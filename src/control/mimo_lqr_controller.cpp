#include "hydroleg/control/mimo_lqr_controller.h"

#include <stdexcept>

namespace hydroleg {

MimoLqrController::MimoLqrController(const MimoLqrConfig& config) : config_(config) {
    for (int leg = 0; leg < 2; ++leg) {
        if (config_.K[leg].rows() != kJointsPerLeg || config_.K[leg].cols() != 3 * kJointsPerLeg)
            throw std::invalid_argument("mimo_lqr: each leg's K must be 7 x 21");
        if (config_.mass_matrix[leg].rows() != kJointsPerLeg || config_.mass_matrix[leg].cols() != kJointsPerLeg)
            throw std::invalid_argument("mimo_lqr: each leg's mass matrix must be 7 x 7");
    }
    if (!(config_.tick_s > 0)) throw std::invalid_argument("mimo_lqr: the tick must be > 0");
    if (!config_.tree) throw std::invalid_argument("mimo_lqr: no model tree for the holding torques");
}

void MimoLqrController::step(const ControlInput& in, ControlOutput& out) {
    std::array<double, kNumJoints> rate_ref{}, accel_ref{};
    for (int i = 0; i < kNumJoints; ++i) {
        if (ticks_ >= 1) rate_ref[i] = (in.target[i] - last_target_[i]) / config_.tick_s;
        if (ticks_ >= 2) accel_ref[i] = (rate_ref[i] - last_rate_[i]) / config_.tick_s;
    }
    const std::array<double, kNumJoints> hold = in.plan ? std::array<double, kNumJoints>{}
                                                        : config_.tree->holdingTorques(in.target, config_.gravity);
    for (int leg = 0; leg < 2; ++leg) {
        Eigen::Matrix<double, 3 * kJointsPerLeg, 1> e;
        Eigen::Matrix<double, kJointsPerLeg, 1> accel, tau_ref;
        for (int j = 0; j < kJointsPerLeg; ++j) accel[j] = accel_ref[leg * kJointsPerLeg + j];
        tau_ref = config_.mass_matrix[leg] * accel;
        for (int j = 0; j < kJointsPerLeg; ++j) {
            const int i = leg * kJointsPerLeg + j;
            tau_ref[j] += hold[i];
            if (in.plan) tau_ref[j] = in.plan->torque[i];
            e[3 * j] = in.angle[i] - in.target[i];
            e[3 * j + 1] = in.rate[i] - (in.plan ? in.plan->rate[i] : rate_ref[i]);
            e[3 * j + 2] = in.torque[i] - tau_ref[j];
        }
        const Eigen::Matrix<double, kJointsPerLeg, 1> du = -config_.K[leg] * e;
        for (int j = 0; j < kJointsPerLeg; ++j) {
            const int i = leg * kJointsPerLeg + j;
            out.valve[i] = holdingValve(config_.actuators[i], in.angle[i], tau_ref[j]) + du[j];
            out.k1[i] = config_.K[leg](j, 3 * j);
        }
    }
    out.l_blend = out.r_blend = 0;
    last_target_ = in.target;
    last_rate_ = rate_ref;
    ++ticks_;
}

}  // namespace hydroleg
