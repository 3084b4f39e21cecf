#include "hydroleg/control/gain_scheduler.h"

#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

LegBlends scheduleGains(double zmp_y, double D, double boundary_fraction) {
    requireParam(std::isfinite(D) && D > 0, "gain scheduler", "D", D, "must be > 0");
    requireParam(std::isfinite(boundary_fraction) && boundary_fraction > 0, "gain scheduler",
                 "boundary_fraction", boundary_fraction, "must be > 0");
    const double s = std::clamp(zmp_y / (boundary_fraction * D), -1.0, 1.0);
    return {s, -s};
}

BlendSchedule::BlendSchedule(const ScheduleSettings& settings, double tick_s)
    : switching_(settings.switching),
      boundary_fraction_(settings.boundary_fraction),
      filter_s_(settings.filter_s),
      tick_s_(tick_s),
      blends_{blendOf(settings.fixed_mode), blendOf(settings.fixed_mode)} {}

LegBlends BlendSchedule::update(bool zmp_valid, double zmp_y, double D) {
    if (switching_ && zmp_valid) {
        const double tf = filter_s_;
        zmp_filtered_ = tf > 0 ? zmp_filtered_ + (1 - std::exp(-tick_s_ / tf)) * (zmp_y - zmp_filtered_) : zmp_y;
        blends_ = scheduleGains(zmp_filtered_, D, boundary_fraction_);
    }
    return blends_;
}

}  // namespace hydroleg
