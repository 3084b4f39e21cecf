// The controller seam: what any joint controller of the legs sees at a control tick and what it
// gives back. In: the sensor readings (joint angles, rates and actuator torques as the sensors
// report them, the ZMP from the sole sensors), the motion's desired angles, and — for motions
// that plan their accelerations, rates and support (walking) — the plan's feed-forward torques
// and rates. Out: the 14 valve commands, before saturation, and what the run records of the
// controller's choice (each leg's gain blend, the k1 applied). A controller's state is its own,
// held in the object and changed only by step(); the tick handler is plumbing around it
// (sim/controller_handler.h). Nothing here knows Simbody.
#pragma once

#include "hydroleg/util/joints.h"

#include <array>
#include <memory>
#include <stdexcept>
#include <string>

namespace hydroleg {

/// The plan's feed-forward at this tick (controller.feedforward): the torques the nominal model's
/// inverse dynamics gives for the planned accelerations and support, and the planned rates.
struct PlannedFeedforward {
    std::array<double, kNumJoints> torque{};  ///< [N·m]
    std::array<double, kNumJoints> rate{};    ///< [rad/s]
    /// False for a motion without a plan on the ground: then `torque` is the support the believed
    /// state needs standing still, shared as the sole sensors read the load, and `rate` is 0.
    bool planned = true;
};

struct ControlInput {
    double time = 0;  ///< simulated time of the tick [s]
    std::array<double, kNumJoints> angle{}, rate{}, torque{};  ///< the joint sensors [rad, rad/s, N·m]
    /// The ZMP from the sole sensors, in the ZMP frame (y from the feet's midpoint towards the
    /// left foot) with the frame's half distance D between the feet; not valid in the air or with
    /// (almost) no sole load.
    bool zmp_valid = false;
    double zmp_y = 0, zmp_D = 0;
    std::array<double, kNumJoints> target{};           ///< the motion's desired angles [rad]
    const PlannedFeedforward* plan = nullptr;          ///< the feed-forward, when the motion has one
};

struct ControlOutput {
    std::array<double, kNumJoints> valve{};  ///< commands before saturation [D/A units]
    double l_blend = 0, r_blend = 0;         ///< each leg's gain blend, −1 low … +1 high
    std::array<double, kNumJoints> k1{};     ///< the angle gain applied (the run's k4 fits read it)
    /// The gains applied to the rate and torque readings, u ∋ −k2·θ̇ − k3·τ (eq. (5)'s; with k1
    /// on the angle, 0 where a controller has no such term): the joints' sub-controllers close
    /// them between ticks (control/local_joint_loop.h).
    std::array<double, kNumJoints> k2{}, k3{};
};

/// Thrown by a controller's step() to end the run at this tick (its own failure: a Python
/// controller's exception): the run stops there and keeps its files, as after an interrupt, and
/// the summary's controller_error says why. Bad input (InputError) stays bad input.
class ControllerStopped : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

class Controller {
public:
    virtual ~Controller() = default;
    /// Whether the handler should compute the plan's feed-forward for this controller.
    virtual bool wantsPlan() const { return false; }
    /// Whether, on the ground and for a motion without a plan, it wants the support torques of
    /// standing still instead (PlannedFeedforward::planned false).
    virtual bool wantsSupport() const { return false; }
    /// One control tick: the commands for these readings. Called once a tick, in time order.
    virtual void step(const ControlInput& in, ControlOutput& out) = 0;
};

}  // namespace hydroleg
