#include "hydroleg/control/delay_predictor.h"

#include <cmath>
#include <stdexcept>

namespace hydroleg {

void carryJointForward(const ActuatorParams& p, double h, double u, double rate, double& angle, double& torque) {
    const double arm = momentArm(p, angle);
    const double decay = std::exp(-p.b * h);
    // ∫0^h e^(−b·(h−s)) ds, which tends to h as b → 0
    const double gain = p.b > 0 ? -std::expm1(-p.b * h) / p.b : h;
    torque = decay * torque + gain * (arm * p.c * saturateValve(p, u) - arm * arm * p.a * rate);
    angle += h * rate;
}

DelayPredictor::DelayPredictor(const std::array<ActuatorParams, kNumJoints>& actuators, double tick_s, int ticks)
    : actuators_(actuators), tick_s_(tick_s), sent_(static_cast<size_t>(ticks < 0 ? 0 : ticks)) {
    if (ticks < 0) throw std::invalid_argument("DelayPredictor: a negative delay");
    if (!(tick_s > 0)) throw std::invalid_argument("DelayPredictor: the tick must be positive");
}

void DelayPredictor::predict(std::array<double, kNumJoints>& angle, const std::array<double, kNumJoints>& rate,
                             std::array<double, kNumJoints>& torque) const {
    const int n = ticks();
    for (int k = 0; k < n; ++k) {
        const std::array<double, kNumJoints>& u = sent_[static_cast<size_t>((oldest_ + k) % n)];
        for (int i = 0; i < kNumJoints; ++i) carryJointForward(actuators_[i], tick_s_, u[i], rate[i], angle[i], torque[i]);
    }
}

void DelayPredictor::sent(const std::array<double, kNumJoints>& valve) {
    const int n = ticks();
    if (n == 0) return;
    sent_[static_cast<size_t>(oldest_)] = valve;  // the oldest leaves, the newest takes its place
    oldest_ = (oldest_ + 1) % n;
}

}  // namespace hydroleg
