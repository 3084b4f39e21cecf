// Table I's sub-controllers (controller.local_rate_hz, controller.local_feedback): each joint's
// closes eq. (5)'s feedback from its own sensors at the local rate (the paper's 5 kHz), between
// the main computer's ticks. The main computer computes eq. (5) (and any feed-forward) at its
// tick, from readings a transport delay late, and sends the command, the gains it applied and
// the readings it applied them to; a sub-controller holds them and swaps its own readings in:
//
//   torque: u(t) = u_main + k3·(τ_main − τ_local(t))                      (the torque term only)
//   state:  u(t) = u_main + k1·(θ_main − θ_local(t)) + k2·(θ̇_main − θ̇_local(t))
//                         + k3·(τ_main − τ_local(t))              (eq. (5)'s whole state feedback)
//
// The targets, the blended gains and the feed-forward stay the main computer's, held. A local
// reading is the joint's sensor as the sub-controller samples it: the same figures as the main
// computer's (noise, bias, resolution, bandwidth), its lag stepped at the local rate, its own
// noise stream, no transport delay; the local rate is the potentiometer differentiated over the
// local period through the same rate filter. With a gain of 0 (a controller without that term)
// the main command passes unchanged. The plant side puts the valve faults after it; the sensor
// faults act on the main computer's readings only. Nothing here knows Simbody.
#pragma once

#include "hydroleg/sensors/sensor_suite.h"
#include "hydroleg/util/joints.h"

#include <array>
#include <optional>

namespace hydroleg {

enum class LocalFeedback { Torque, State };

/// What the main computer sends each joint's sub-controller at a tick.
struct LocalHold {
    std::array<double, kNumJoints> valve{};                     ///< its command [D/A units]
    std::array<double, kNumJoints> k1{}, k2{}, k3{};            ///< the gains the command applied
    std::array<double, kNumJoints> angle{}, rate{}, torque{};   ///< the readings it applied them to
};

/// The joints as the plant is at a local tick.
struct JointTruth {
    std::array<double, kNumJoints> angle{}, rate{}, torque{};  ///< [rad, rad/s, N·m]
};

class LocalJointLoop {
public:
    /// `sensors`: the robot's sensor figures (ideal: the local readings are the truth);
    /// `local_tick_s`: the sub-controllers' period.
    LocalJointLoop(const SensorConfig& sensors, double local_tick_s, LocalFeedback feedback);
    /// At a main tick, before its command goes out.
    void hold(const LocalHold& main) { main_ = main; }
    /// At a local tick (the main tick's own included, after hold): each joint read from the truth
    /// by its local sensors, and the command with the feedback closed on those readings.
    void command(const JointTruth& truth, std::array<double, kNumJoints>& valve);

private:
    LocalFeedback feedback_;
    std::optional<JointSensors> sensors_;  ///< none with ideal sensors: the readings are the truth
    LocalHold main_;
};

}  // namespace hydroleg
