// The robot's side of a control tick, as a part with readings in and valve commands out: the
// sole sensors' contacts, the base-state estimator, the belief (the nominal model at the estimate
// and the readings), the motion, the feed-forward it plans, and the controller. This is all the
// program runs that a real robot would run, so it sees only SensorReadings (never PlantTruth),
// the nominal model (never the plant's) and its dynamics through NominalDynamics. It links no
// multibody engine (tests/test_layout.cpp, the hydroleg_control target); sim/controller_handler.h
// is the simulator's plumbing around it.
//
//   readings → contacts → estimator → belief → motion (observe, targets, plan)
//            → the joint readings carried over the delay (optional) → controller → valves
#pragma once

#include "hydroleg/contact/touchdown.h"
#include "hydroleg/contact/zmp.h"
#include "hydroleg/control/controller.h"
#include "hydroleg/control/delay_predictor.h"
#include "hydroleg/control/local_joint_loop.h"
#include "hydroleg/estimation/base_estimator.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/sensors/sensor_suite.h"
#include "hydroleg/stack/believed_state.h"
#include "hydroleg/stack/nominal_dynamics.h"

#include <array>
#include <memory>
#include <optional>

namespace hydroleg {

/// The valve commands of one tick, before saturation [D/A units].
struct ValveCommands {
    std::array<double, kNumJoints> valve{};
    /// For the joints' sub-controllers (controller.local_rate_hz, control/local_joint_loop.h):
    /// the command again with the gains it applied (eq. (5)'s k1, k2, k3; 0 for a controller
    /// without such a term) and the readings it applied them to.
    LocalHold local;
};

/// What the stack saw and chose at a tick, for the run's record.
struct StackRecord {
    std::array<double, kNumJoints> target{};    ///< the motion's desired angles [rad]
    std::array<double, kNumJoints> k1{};        ///< the blended k1 applied
    std::array<double, kNumJoints> tau_plan{};  ///< the feed-forward's torques (0 without it) [N·m]
    double l_blend = 0, r_blend = 0;            ///< each leg's gain blend, −1 low … +1 high
    std::array<bool, 2> contact{false, false};  ///< each sole on the ground, by its sensor
    bool estimate_valid = false;                ///< on the ground: the base estimate below
    BaseEstimate estimate;
    FramedZmp zmp;                              ///< the ZMP the controller read (sole sensors, belief)
    MotionAnnotation annotation;                ///< what a feedback motion reported (NaN otherwise)
};

/// The base-state estimator's settings for a nominal model: its gravity, the sole point it
/// anchors and its pads' compliance.
BaseEstimatorParams estimatorParams(const RobotModel& nominal);

/// Standing still: each foot's share of the load as the believed mass centre `c` sits between
/// the feet `left`, `right` (the statics of a body on two supports; plan x, y) — left, right.
std::array<double, 2> standingShare(const Eigen::Vector2d& c, const Eigen::Vector2d& left, const Eigen::Vector2d& right);

class ControlStack {
public:
    /// `nominal` and `dynamics`: the controller's model of the robot and its inverse dynamics;
    /// `ground`: it stands on the ground (else its pelvis is welded and there are no soles to
    /// read). The motion starts at `settle_s`; before that its targets hold the start posture.
    /// `nominal`, `dynamics` and `motion` outlive the stack.
    ControlStack(const RobotModel& nominal, bool ground, const NominalDynamics& dynamics, const Motion& motion,
                 std::unique_ptr<Controller> controller, double tick_s, double settle_s);

    /// On the ground: where the robot is set down, the estimator's start (its initial alignment,
    /// as a robot is started at a known pose). Called before the first step.
    void alignBase(const BaseEstimate& start) { start_ = start; }

    /// controller.predict_delay_ticks: the controller's joint readings carried `ticks` ticks
    /// forward through the nominal actuators and the commands sent (control/delay_predictor.h);
    /// 0, the default, passes them as read. Called before the first step.
    void compensateDelay(int ticks);

    /// One tick at time `t`: the commands for these readings, and what was seen and chosen.
    /// Called once a tick, in time order. Throws std::runtime_error if a feedback motion asks for
    /// a pose out of reach.
    void step(const SensorReadings& read, double t, ValveCommands& out, StackRecord& record);

    const Controller& controller() const { return *controller_; }

private:
    /// The sole readings' ZMP at the believed feet (on the floors found, for a motion that asks).
    FramedZmp sensedZmp(const SensorReadings& read) const;
    /// Each sole's floor, where the believed sole centre was at its latest touchdown (at the
    /// first tick for the soles the robot is set down on).
    void findFloors(const std::array<bool, 2>& on);
    /// The feed-forward the controller asks for: the plan's, or the support of standing still.
    bool feedforward(double motion_t, const JointTargets& target, PlannedFeedforward& ff) const;

    const RobotModel& nominal_;
    bool ground_;
    const Motion& motion_;
    std::unique_ptr<Controller> controller_;  ///< its state is its own; step() is its only change
    DelayPredictor predictor_;                ///< the controller's readings over the delay
    double tick_s_, settle_s_;
    std::array<ContactHysteresis, 2> contact_;  ///< each sole by its sensor's load
    std::optional<BaseEstimate> start_;
    std::optional<BaseEstimator> estimator_;  ///< on the ground, from the first tick
    BelievedState believed_;
    std::array<double, 2> floor_z_{};  ///< each sole's floor as found (findFloors) [m]
    std::array<bool, 2> was_on_{};
    bool floors_found_ = false;
};

}  // namespace hydroleg
