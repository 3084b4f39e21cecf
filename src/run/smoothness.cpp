#include "hydroleg/run/smoothness.h"

#include <cmath>
#include <limits>

namespace hydroleg {

void Smoothness::add(double t, const Values& target, const Values& valve) {
    if (ticks_ >= 1)
        for (int j = 0; j < kNumJoints; ++j) {
            const double step = std::abs(target[j] - target_prev_[j]);
            if (step > max_step_) max_step_ = step, max_joint_ = j, max_time_ = t;
        }
    if (ticks_ >= 2)
        for (int j = 0; j < kNumJoints; ++j) {
            const double d2 = valve[j] - 2 * valve_prev_[j] + valve_prev2_[j];
            sum_sq_ += d2 * d2;
            ++terms_;
        }
    if (ticks_ >= 1 && max_joint_ < 0) max_joint_ = 0;  // every target held still: joint 0, step 0
    valve_prev2_ = valve_prev_;
    valve_prev_ = valve;
    target_prev_ = target;
    ++ticks_;
}

double Smoothness::valveSecondDifferenceRms() const {
    return terms_ > 0 ? std::sqrt(sum_sq_ / double(terms_)) : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace hydroleg
