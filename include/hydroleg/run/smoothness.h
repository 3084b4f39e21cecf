// How smoothly a run commands its joints (issue 33: "joint targets do not jump, and the valves
// stay as smooth as today's walk"), from the sequence of control ticks alone:
// - the largest change of any joint's target from one tick to the next, with the joint and the
//   tick's time;
// - the valves' roughness: the RMS over ticks and joints of the valve commands' second difference,
//   u(k) − 2·u(k−1) + u(k−2), in D/A units (docs/walking.md).
// Plain arithmetic, unit-tested on sampled closed forms (tests/run/test_smoothness.cpp).
#pragma once

#include "hydroleg/util/joints.h"

#include <array>

namespace hydroleg {

class Smoothness {
public:
    using Values = std::array<double, kNumJoints>;
    /// One tick's targets [rad] and valve commands [D/A units] at time t [s], in tick order.
    void add(double t, const Values& target, const Values& valve);
    /// Ticks seen; the target step needs two, the roughness three.
    long ticks() const { return ticks_; }
    double maxTargetStep() const { return max_step_; }   ///< [rad]
    int maxTargetStepJoint() const { return max_joint_; }  ///< −1 before two ticks
    double maxTargetStepTime() const { return max_time_; }  ///< the later tick's [s]
    double valveSecondDifferenceRms() const;  ///< NaN before three ticks

private:
    long ticks_ = 0;
    Values target_prev_{}, valve_prev_{}, valve_prev2_{};
    double max_step_ = 0, max_time_ = 0;
    int max_joint_ = -1;
    double sum_sq_ = 0;  ///< of the second differences
    long terms_ = 0;
};

}  // namespace hydroleg
