// The readings carried over the transport delay (controller.predict_delay_ticks): the joint
// sensors reach the main computer N ticks late, so eq. (5) closes its torque loop through the
// actuator's fast pole with N ticks of lag (docs/sensors.md: two ticks ring, and one tick loses a
// third of the plausible plants' walks, docs/robustness.md). The controller knows what it sent in
// those N ticks and its model of each actuator, so it carries each joint's reading forward to the
// tick it acts at, one tick at a time, with the joint's rate held:
//
//   τ ← e^(−b·h)·τ + (1 − e^(−b·h))/b · (C(θ)·c·u − C(θ)²·a·θ̇)     (the actuator law, exact for θ̇ held)
//   θ ← θ + h·θ̇
//
// with u the command of that tick, saturated as the valve saturates it, and a, b, c, C the
// nominal model's (never the plant's). The rate is passed on as read: its change is the load's,
// which the joint's own model does not know. Nothing here knows Simbody.
#pragma once

#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/util/joints.h"

#include <array>
#include <vector>

namespace hydroleg {

/// One joint's reading carried forward by one tick `h` under the (saturated) command `u`, its
/// rate held; `angle` and `torque` are updated in place.
void carryJointForward(const ActuatorParams& p, double h, double u, double rate, double& angle, double& torque);

class DelayPredictor {
public:
    /// `actuators`: the controller's model of each joint's actuator; `tick_s`: the control period;
    /// `ticks`: how many ticks late the readings are (0: they pass unchanged).
    DelayPredictor(const std::array<ActuatorParams, kNumJoints>& actuators, double tick_s, int ticks);

    int ticks() const { return static_cast<int>(sent_.size()); }

    /// The readings of N ticks ago carried to now through the commands sent since (the oldest
    /// first; zero before the first N ticks, as the valves start closed). In place.
    void predict(std::array<double, kNumJoints>& angle, const std::array<double, kNumJoints>& rate,
                 std::array<double, kNumJoints>& torque) const;

    /// The commands this tick sent (before saturation), after the controller's step.
    void sent(const std::array<double, kNumJoints>& valve);

private:
    std::array<ActuatorParams, kNumJoints> actuators_;
    double tick_s_;
    std::vector<std::array<double, kNumJoints>> sent_;  ///< the last N commands, a ring
    int oldest_ = 0;                                     ///< the ring's oldest entry
};

}  // namespace hydroleg
