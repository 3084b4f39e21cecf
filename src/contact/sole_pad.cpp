#include "hydroleg/contact/sole_pad.h"

#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

namespace {
constexpr double kTwoPi = 6.283185307179586;
}

void validate(const PadMaterial& m) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "contact", field, v, rule);
    };
    require(std::isfinite(m.stiffness_N_per_m) && m.stiffness_N_per_m > 0, "stiffness_N_per_m",
            m.stiffness_N_per_m, "must be > 0");
    require(std::isfinite(m.loss_factor) && m.loss_factor >= 0, "loss_factor", m.loss_factor,
            "must be >= 0");
    require(std::isfinite(m.reference_frequency_hz) && m.reference_frequency_hz > 0,
            "reference_frequency_hz", m.reference_frequency_hz, "must be > 0");
    require(std::isfinite(m.relaxation_time_s) && m.relaxation_time_s > 0, "relaxation_time_s",
            m.relaxation_time_s, "must be > 0");
    const double r = kTwoPi * m.reference_frequency_hz * m.relaxation_time_s;
    require(m.loss_factor * r < 1, "loss_factor", m.loss_factor,
            "times 2π·reference_frequency_hz·relaxation_time_s must be < 1 (a Zener solid with that "
            "loss at that frequency needs a shorter relaxation time)");
}

PadSprings padSprings(const PadMaterial& m) {
    validate(m);
    const double r = kTwoPi * m.reference_frequency_hz * m.relaxation_time_s;
    PadSprings p;
    p.relaxation_time_s = m.relaxation_time_s;
    p.arm_N_per_m = m.loss_factor * m.stiffness_N_per_m * (1 + r * r) / r;
    p.relaxed_N_per_m = m.stiffness_N_per_m * (1 - m.loss_factor * r);
    return p;
}

double storageStiffness(const PadSprings& p, double omega) {
    const double r = omega * p.relaxation_time_s;
    return p.relaxed_N_per_m + p.arm_N_per_m * r * r / (1 + r * r);
}

double lossFactor(const PadSprings& p, double omega) {
    const double r = omega * p.relaxation_time_s;
    return p.arm_N_per_m * r / (1 + r * r) / storageStiffness(p, omega);
}

namespace {
/// Where the unloaded pad's surface sits while its arm, at stroke w, recovers: k_a·w/(k_r + k_a).
double freeDeflection(const PadSprings& p, double arm) {
    return p.arm_N_per_m > 0 ? p.arm_N_per_m * arm / (p.relaxed_N_per_m + p.arm_N_per_m) : 0.0;
}
}  // namespace

PadResponse padResponse(const PadSprings& p, double depth, double arm) {
    const double kr = p.relaxed_N_per_m, ka = p.arm_N_per_m;
    const double x_free = freeDeflection(p, arm);
    PadResponse out;
    if (depth > x_free) {
        out.in_contact = true;
        out.force_N = kr * depth + ka * (depth - arm);
        out.arm_rate_mps = (depth - arm) / p.relaxation_time_s;
    } else {
        out.arm_rate_mps = (x_free - arm) / p.relaxation_time_s;
    }
    return out;
}

double padEnergy(const PadSprings& p, double depth, double arm) {
    const double kr = p.relaxed_N_per_m, ka = p.arm_N_per_m;
    const double x = std::max(depth, freeDeflection(p, arm));
    return 0.5 * kr * x * x + 0.5 * ka * (x - arm) * (x - arm);
}

}  // namespace hydroleg
