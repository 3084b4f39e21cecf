#include "hydroleg/control/walking_stabilizer.h"

#include <cmath>
#include <stdexcept>

namespace hydroleg {

WalkingStabilizer::WalkingStabilizer(const StabilizerGains& gains) : gains_(gains) {
    if (!(gains.zmp_time_s > 0) || !(gains.com_time_s > 0))
        throw std::invalid_argument("WalkingStabilizer: filter times must be > 0");
}

void WalkingStabilizer::update(double dt, const Eigen::Vector2d& zmp_error, const Eigen::Vector2d& com_error) {
    if (!(dt > 0)) return;
    zmp_filtered_ += (1 - std::exp(-dt / gains_.zmp_time_s)) * (zmp_error - zmp_filtered_);
    shift_ = gains_.zmp_gain * zmp_filtered_;
    if (gains_.com_gain == 0) return;  // (not even a zero added: the walks without it stay bit-for-bit)
    com_filtered_ += (1 - std::exp(-dt / gains_.com_time_s)) * (com_error - com_filtered_);
    shift_ += gains_.com_gain * com_filtered_;
}

}  // namespace hydroleg
