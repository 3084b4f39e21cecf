#include "hydroleg/control/joint_controller.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

GainRow blendGains(const GainTable& table, double s) {
    s = std::clamp(s, -1.0, 1.0);
    const GainRow& other = s >= 0 ? table.high : table.low;
    const double w = std::abs(s);
    const GainRow& m = table.middle;
    return {m.k1 + w * (other.k1 - m.k1), m.k2 + w * (other.k2 - m.k2),
            m.k3 + w * (other.k3 - m.k3), m.k4 + w * (other.k4 - m.k4)};
}

double modeWeight(GainMode mode, double s) {
    s = std::clamp(s, -1.0, 1.0);
    switch (mode) {
        case GainMode::Low: return std::max(0.0, -s);
        case GainMode::High: return std::max(0.0, s);
        case GainMode::Middle: break;
    }
    return 1.0 - std::abs(s);
}

double stateFeedback(const GainRow& k, double theta_desired, double theta, double theta_dot,
                     double tau) {
    return k.k1 * (theta_desired - theta) - k.k2 * theta_dot - k.k3 * tau + k.k4 * theta_desired;
}

double loadFeedforward(const GainRow& k, const ActuatorParams& p, double theta, double tau_load) {
    return holdingValve(p, theta, tau_load) + k.k3 * tau_load;
}

double rateFeedforward(const GainRow& k, const ActuatorParams& p, double theta, double rate_planned) {
    return (momentArm(p, theta) * p.a / p.c + k.k2) * rate_planned;
}

}  // namespace hydroleg
