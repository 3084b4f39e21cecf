// The control tick inside Simbody: a PeriodicEventHandler that is only the plant's side of the
// tick. It reads the plant's truth from the state (sense), puts it through the sensor models,
// hands the readings to the control stack (stack/control_stack.h: contacts, estimator, belief,
// motion, controller), puts the stack's commands through the valve faults onto the actuators
// (saturated and held until the next tick), and hands the tick's sample to the observers (CSV,
// statistics, fall detection, frames). The controller comes built (design/controller_factory.h).
#pragma once

#include "hydroleg/stack/believed_state.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/sim/simbody_dynamics.h"
#include "hydroleg/stack/tree_nominal_dynamics.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/control/controller.h"
#include "hydroleg/estimation/base_estimator.h"
#include "hydroleg/stack/control_stack.h"
#include "hydroleg/sensors/sensor_suite.h"
#include "hydroleg/control/joint_controller.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/contact/touchdown.h"
#include "hydroleg/contact/zmp.h"
#include "hydroleg/disturbance/sensor_fault.h"
#include "hydroleg/disturbance/valve_fault.h"

#include <Simbody.h>

#include <array>
#include <optional>
#include <memory>
#include <vector>

namespace hydroleg {

/// What the controller saw and did at one tick.
struct TickSample {
    double time = 0;
    std::array<double, kNumJoints> des{}, pos{}, vel{}, tau{}, u{};
    std::array<double, kNumJoints> k1{};  ///< the blended k1 applied at this tick
    std::array<double, kNumJoints> tau_plan{};  ///< the feed-forward's planned torques (0 without it) [N·m]
    double l_blend = 0, r_blend = 0;  ///< gain blend per leg, −1 low … +1 high
    SimTK::Vec3 pelvis{0, 0, 0};      ///< pelvis origin in ground [m]
    bool zmp_valid = false;           ///< false in the air or with (almost) no sole load
    /// The plant's true ZMP in the ZMP frame, from the simulated sole wrenches and feet [m] (NaN
    /// when not valid); the controller reads `sensed_zmp` instead
    double zmp_x = 0, zmp_y = 0;
    double l_foot_fz = 0, r_foot_fz = 0;  ///< vertical force on each sole [N]
    double lowest_non_foot_z = 1e9;   ///< lowest body origin that is not a foot [m]
    std::array<Eigen::Vector2d, 2> foot_xy{};  ///< foot origins on the ground plane (left, right) [m]
    /// Each foot's roll: asin of its lateral axis' height, + when its left edge is higher [rad]
    std::array<double, 2> foot_roll{0, 0};
    /// Each foot's heading: the angle of its x axis about the world z, from world x [rad]
    std::array<double, 2> foot_yaw{0, 0};
    std::array<FootWrench, 2> soles{};  ///< sole sensor wrenches, world frame (left, right)
    Eigen::Vector2d zmp_world{0, 0};  ///< the ZMP on the ground in world x, y [m] (if valid)
    std::array<bool, 2> contact{false, false};  ///< each sole on the ground (force hysteresis)
    std::array<Eigen::Vector2d, 2> sole_centre{};  ///< each sole's centre in world x, y [m]
    Eigen::Vector3d com = Eigen::Vector3d::Zero();  ///< the whole robot's mass centre [m]
    /// On the ground: the floating base's full state, so another engine can replay the run —
    /// the pelvis orientation (quaternion w, x, y, z), its origin's velocity and its angular
    /// velocity, all in the world.
    std::array<double, 4> pelvis_quat{1, 0, 0, 0};
    Eigen::Quaterniond pelvisOrientation() const {
        return Eigen::Quaterniond(pelvis_quat[0], pelvis_quat[1], pelvis_quat[2], pelvis_quat[3]);
    }
    Eigen::Vector3d pelvis_vel = Eigen::Vector3d::Zero(), pelvis_angvel = Eigen::Vector3d::Zero();
    /// On the ground: the base-state estimator's view of the pelvis, from the IMU, the joint
    /// readings and the sole sensors' contacts (estimation/base_estimator.h); beside the truth
    /// above, for summary.json's estimator block and the CSV's est_* columns. What the controller
    /// derives from the base (the ZMP's frame, the world ZMP, the mass centre, the feed-forward)
    /// comes from it.
    bool estimate_valid = false;
    BaseEstimate estimate;
    double zmp_D = 0;                 ///< the ZMP frame's D at this tick [m] (if valid)
    /// The ZMP the control stack read this tick: from the sole sensors' readings and the believed
    /// feet (what the gain scheduler's blends and the motion's feedback were computed from)
    FramedZmp sensed_zmp;
    MotionAnnotation annotation;      ///< what a feedback motion reported (NaN otherwise)
    /// The state at this tick, realized to Velocity; valid only during onTick (renderers read it).
    const SimTK::State* state = nullptr;
};

/// Receives every tick; returning false ends the simulation (e.g. a fall).
class TickObserver {
public:
    virtual ~TickObserver() = default;
    virtual bool onTick(const TickSample& sample) = 0;
};

/// Hands every tick to several observers in order; all see every tick, and the run goes on
/// only while all of them agree.
class TickFanout final : public TickObserver {
public:
    void add(TickObserver* o) { observers_.push_back(o); }
    bool onTick(const TickSample& sample) override {
        bool go = true;
        for (TickObserver* o : observers_) go = o->onTick(sample) && go;
        return go;
    }

private:
    std::vector<TickObserver*> observers_;
};

class JointControllerHandler : public SimTK::PeriodicEventHandler {
public:
    /// The motion starts at `settle_s`; before that the targets hold the start posture.
    /// `sensors`: what the controller and a feedback motion read (ideal: the plant's values).
    /// `robot` is the plant; `nominal` the controller's model of it (the model file's), whose
    /// system serves only to evaluate the believed state (stack/believed_state.h).
    JointControllerHandler(const Humanoid& robot, const NominalHumanoid& nominal, const Motion& motion,
                           std::unique_ptr<Controller> controller,
                           double rate_hz, double settle_s, TickObserver* observer,
                           const SensorConfig& sensors = SensorConfig(), double local_rate_hz = 0,
                           LocalFeedback local_feedback = LocalFeedback::State);

    /// Valve faults (disturbance/valve_fault.h) between the controller's commands and the valves.
    void setValveFaults(std::vector<ValveFault> faults) { faults_ = ValveFaults(std::move(faults)); }
    /// Sensor faults (disturbance/sensor_fault.h) between the sensor models and the control stack.
    void setSensorFaults(std::vector<SensorFault> faults) { sensor_faults_ = SensorFaults(std::move(faults)); }
    /// controller.predict_delay_ticks (ControlStack::compensateDelay); before the first tick.
    void compensateDelay(int ticks) { stack_.compensateDelay(ticks); }

    /// One control tick at the state's time: sample, compute, hold. Returns false to stop.
    bool update(SimTK::State& s) const;

    void handleEvent(SimTK::State& s, SimTK::Real accuracy, bool& shouldTerminate) const override;

    /// With a local rate above the control rate (controller.local_rate_hz): the joints'
    /// sub-controllers as a handler of their own, to add to the system after this one (the
    /// system owns it); nullptr without. At a control tick this handler has already run them.
    SimTK::PeriodicEventHandler* makeLocalLoopHandler() const;
    /// One sub-controller tick at the state's time: the valves from the sub-controllers' readings.
    void localTick(SimTK::State& s) const;

private:
    /// The plant's truth as the run records it: pelvis, lowest body, sole forces, the ZMP (in the
    /// ZMP frame of the true feet), the mass centre.
    void sense(const SimTK::State& s, TickSample& sample) const;
    /// The truth in the sensors' units and frames.
    PlantTruth plantTruth(const SimTK::State& s, const TickSample& sample) const;
    /// The stack's commands through the valve faults onto the actuators, and into the sample.
    void actuate(SimTK::State& s, const ValveCommands& commands, TickSample& sample) const;
    /// The joints' angles, rates and torques as they are.
    JointTruth jointTruth(const SimTK::State& s) const;
    /// Commands through the valve faults onto the actuators.
    void applyValves(SimTK::State& s, const std::array<double, kNumJoints>& valve) const;

    const Humanoid& robot_;
    TreeNominalDynamics dynamics_;  ///< the nominal model's tree, for the stack's feed-forward
    double tick_s_;
    TickObserver* observer_;
    // The plant side's own memory (Simbody calls handlers through const methods):
    mutable double last_tick_ = -1;           ///< the tick already handled (a repeated call is skipped)
    mutable bool started_ = false;            ///< the first tick has been handled
    mutable std::array<ContactHysteresis, 2> contact_state_;  ///< each sole's true touchdown state
    mutable SensorSuite sensors_;             ///< the sensors' noise streams, filters and delay line
    mutable ValveFaults faults_;              ///< the valves' faults, with their held spools
    mutable SensorFaults sensor_faults_;      ///< the readings' faults, with their held values
    mutable Eigen::Vector3d last_pelvis_vel_ = Eigen::Vector3d::Zero();  ///< for the IMU's acceleration
    mutable ControlStack stack_;              ///< the robot's side: readings in, commands out
    double local_tick_s_ = 0;                 ///< the sub-controllers' period (0: none)
    mutable std::optional<LocalJointLoop> local_;  ///< the joints' sub-controllers, if any
};

}  // namespace hydroleg
