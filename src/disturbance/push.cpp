#include "hydroleg/disturbance/push.h"

#include "hydroleg/util/validation.h"

#include <cmath>

namespace hydroleg {

void validate(const Push& p) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "push", field, v, rule);
    };
    require(p.point.allFinite(), "point", p.point.norm(), "must be finite");
    require(p.force_N.allFinite(), "force_N", p.force_N.norm(), "must be finite");
    require(std::isfinite(p.start_s) && p.start_s >= 0, "start_s", p.start_s, "must be >= 0");
    require(std::isfinite(p.duration_s) && p.duration_s > 0, "duration_s", p.duration_s, "must be > 0");
    require(std::isfinite(p.period_s) && p.period_s >= 0, "period_s", p.period_s, "must be >= 0");
    require(p.period_s == 0 || p.period_s >= p.duration_s, "period_s", p.period_s,
            "must be at least duration_s (pushes do not overlap)");
    require(p.count >= 0, "count", p.count, "must be >= 0");
    require(p.period_s > 0 || p.count == 1, "count", p.count, "needs period_s (a single push is count 1)");
}

bool pushActive(const Push& p, double t) {
    // Instants within kSame of an edge are taken for it, as the integration takes event times,
    // so a push from 0.2 s for 0.1 s covers the ticks 0.200 … 0.299 however 0.3 is rounded.
    constexpr double kSame = 1e-9;
    const double since = t - p.start_s;
    if (since < -kSame) return false;
    if (p.period_s <= 0) return since < p.duration_s - kSame;
    const double k = std::floor((since + kSame) / p.period_s);
    if (p.count > 0 && k >= p.count) return false;
    return since - k * p.period_s < p.duration_s - kSame;
}

Eigen::Vector3d pushImpulse(const Push& p) { return p.force_N * p.duration_s; }

Push horizontalPush(double impulse_Ns, double heading_rad, double start_s, double duration_s) {
    Push p;
    p.body = "pelvis";
    p.start_s = start_s;
    p.duration_s = duration_s;
    const double f = impulse_Ns / duration_s;
    p.force_N = Eigen::Vector3d(f * std::cos(heading_rad), f * std::sin(heading_rad), 0);
    return p;
}

}  // namespace hydroleg
