#include "hydroleg/actuation/joint_stop.h"

#include <algorithm>

namespace hydroleg {

double stopTorque(const JointPassive& p, double q, double qdot) {
    if (p.stop_stiffness == 0) return 0;
    if (q > p.upper) {
        const double x = q - p.upper;  // > 0
        return std::min(0.0, -(p.stop_stiffness * x * (1 + p.stop_dissipation * qdot)));
    }
    if (q < p.lower) {
        const double x = q - p.lower;  // < 0
        return std::max(0.0, -(p.stop_stiffness * x * (1 - p.stop_dissipation * qdot)));
    }
    return 0;
}

double stopEnergy(const JointPassive& p, double q) {
    const double x = q > p.upper ? q - p.upper : q < p.lower ? q - p.lower : 0.0;
    return 0.5 * p.stop_stiffness * x * x;
}

}  // namespace hydroleg
