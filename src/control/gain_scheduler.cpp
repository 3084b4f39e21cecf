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

}  // namespace hydroleg
