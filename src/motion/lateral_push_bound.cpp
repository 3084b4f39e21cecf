#include "hydroleg/motion/lateral_push_bound.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

namespace {

void check(const LateralPushCase& c) {
    if (!(c.omega > 0 && c.mass_kg > 0 && c.push_s > 0 && c.half_width_m > 0))
        throw std::invalid_argument("lateral push bound: omega, mass, push duration and half width must be > 0");
    if (!(c.dcm_at_push_m < c.half_width_m))
        throw std::invalid_argument("lateral push bound: the DCM must start inside the sole's outer edge");
}

/// M·ω²·d / (e − 1): newton-seconds per metre of ξ1 beyond the ankle's case
double impulsePerMetre(const LateralPushCase& c) {
    const double e = std::exp(c.omega * c.push_s);
    return c.mass_kg * c.omega * c.omega * c.push_s / (e - 1);
}

/// J_ankle plus what `metres` more of room, reached `after_s` after the push ends, catches
double ankleAnd(const LateralPushCase& c, double metres, double after_s) {
    return ankleImpulseBound(c) + impulsePerMetre(c) * metres * std::exp(-c.omega * after_s);
}

}  // namespace

double ankleImpulseBound(const LateralPushCase& c) {
    check(c);
    const double e = std::exp(c.omega * c.push_s);
    return impulsePerMetre(c) * (c.half_width_m - c.dcm_at_push_m) * e;
}

double crossStepImpulseBound(const LateralPushCase& c, const CrossStep& s) {
    if (!(s.lift_after_push_s >= 0 && s.swing_s >= 0))
        throw std::invalid_argument("cross step: lift-off delay and swing must be >= 0");
    if (!(s.min_width_m > 0 && s.max_width_m > 0)) throw std::invalid_argument("cross step: widths must be > 0");
    return ankleAnd(c, s.max_width_m * std::exp(-c.omega * s.swing_s) - s.min_width_m, s.lift_after_push_s);
}

double stanceSidePushBound(const LateralPushCase& c, const CrossStep& s) {
    return std::max(ankleImpulseBound(c), crossStepImpulseBound(c, s));
}

double steppingImpulseBound(const LateralPushCase& c, double landing_after_push_s, double reach_m) {
    if (!(landing_after_push_s >= 0 && reach_m > 0))
        throw std::invalid_argument("stepping bound: the landing time must be >= 0 and the reach > 0");
    return ankleAnd(c, reach_m, landing_after_push_s);
}

double crossStepSwingLimit(double omega, double min_width_m, double max_width_m) {
    if (!(omega > 0 && min_width_m > 0 && max_width_m > 0))
        throw std::invalid_argument("cross step swing limit: omega and widths must be > 0");
    return std::log(max_width_m / min_width_m) / omega;
}

}  // namespace hydroleg
