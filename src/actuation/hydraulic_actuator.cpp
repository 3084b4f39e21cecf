#include "hydroleg/actuation/hydraulic_actuator.h"

#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydroleg {

void validate(const ActuatorParams& p) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "actuator parameter", field, v, rule);
    };
    require(std::isfinite(p.a) && p.a >= 0, "a", p.a, "must be finite and >= 0");
    require(std::isfinite(p.b) && p.b >= 0, "b", p.b, "must be finite and >= 0");
    require(std::isfinite(p.c) && p.c > 0, "c", p.c, "must be finite and > 0");
    require(std::isfinite(p.u_max) && p.u_max > 0, "u_max", p.u_max, "must be finite and > 0");
    require(std::isfinite(p.arm_c0) && p.arm_c0 > 0, "arm_c0", p.arm_c0, "must be finite and > 0");
    require(std::isfinite(p.arm_c1), "arm_c1", p.arm_c1, "must be finite");
}

double saturateValve(const ActuatorParams& p, double u) {
    return std::clamp(u, -p.u_max, p.u_max);
}

double momentArm(const ActuatorParams& p, double theta) { return p.arm_c0 + p.arm_c1 * theta; }

double torqueRate(const ActuatorParams& p, double theta, double theta_dot, double tau, double u) {
    const double C = momentArm(p, theta);
    return -C * C * p.a * theta_dot - p.b * tau + C * p.c * u;
}

double holdingValve(const ActuatorParams& p, double theta, double tau) {
    return p.b * tau / (momentArm(p, theta) * p.c);
}

double lockedStepResponse(const ActuatorParams& p, double u, double tau0, double t) {
    const double tau_inf = p.c * u / p.b;
    return tau_inf + (tau0 - tau_inf) * std::exp(-p.b * t);
}

}  // namespace hydroleg
