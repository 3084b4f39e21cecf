// The assembled Simbody system of one robot: matter built from the URDF tree, gravity, joint
// damping, joint range stops, and one hydraulic actuator per actuated joint. One object owns it
// all (the Simbody examples' Atlas pattern); scenarios build it, the controller reads it.
#pragma once

#include "hydroleg/sim/actuator_force.h"
#include "hydroleg/sim/contact_force.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/push_force.h"
#include "hydroleg/sim/scenario.h"

#include <Simbody.h>

#include <array>
#include <map>
#include <string>
#include <vector>

namespace hydroleg {

class Humanoid {
public:
    /// Builds the system. FixedPelvis welds the pelvis origin `pelvis_height_m` above the
    /// ground; Ground gives the pelvis a free joint and the soles compliant contact.
    /// The contact anchors move at the model's contact.anchor_update_hz, whatever the
    /// controller's rate.
    /// `terrain`: the floor the soles press on (Ground support; contact/terrain.h). `pushes`: the
    /// scripted pushes (sim/push_force.h), each on the URDF link it names (std::invalid_argument
    /// for a link the tree does not have).
    Humanoid(const RobotModel& model, Support support, double pelvis_height_m, const Terrain& terrain = Terrain(),
             const std::vector<Push>& pushes = {});
    Humanoid(const Humanoid&) = delete;
    Humanoid& operator=(const Humanoid&) = delete;

    SimTK::MultibodySystem& system() { return system_; }
    const SimTK::MultibodySystem& system() const { return system_; }
    const SimTK::SimbodyMatterSubsystem& matter() const { return matter_; }
    const RobotModel& model() const { return model_; }

    /// Mobilized body carrying actuated joint i (jointNames() order) as its mobilizer.
    const SimTK::MobilizedBody& jointBody(int i) const { return joint_bodies_[i]; }
    const ActuatedJoint& actuator(int i) const { return joints_->joint(i); }
    const SimTK::MobilizedBody& body(const std::string& link) const;
    const SimTK::MobilizedBody& pelvis() const { return body(model_.tree.root); }
    Support support() const { return support_; }
    /// The soles' contact (Ground support only, else nullptr); patch 0 left, 1 right.
    const GroundContactForce* contact() const { return contact_; }
    /// The scripted pushes (nullptr without any).
    const PushForce* pushes() const { return pushes_; }
    /// Gives the system a periodic event handler (the system owns it) and lists it.
    void addPeriodicHandler(SimTK::PeriodicEventHandler* handler);
    /// Every periodic handler the system holds (the contact anchors', then those added), in
    /// the order added: what a fixed-step integration must call (heun_stepper.h).
    const std::vector<const SimTK::PeriodicEventHandler*>& periodicHandlers() const { return periodic_; }
    const SimTK::MobilizedBody& foot(bool left) const { return body(left ? "l_foot" : "r_foot"); }
    /// Lowest point of a link that is not a foot or an ankle link — the corners of its URDF box —
    /// (the fall rule's "touches the ground") [m].
    double lowestNonFootHeight(const SimTK::State& s) const;

    /// A realized-to-Model state with the given joint angles, zero rates, valve commands zero and
    /// each actuator torque equal to what holds the posture against gravity (so a run starts in
    /// equilibrium rather than dropping while the torques build up).
    SimTK::State makeState(const std::array<double, kNumJoints>& q) const;

    /// Ground support: the joints at q, the pelvis upright at plan position (x, y) and at the
    /// height that puts both soles flat at the depth carrying the robot's weight, anchors seated,
    /// and the actuators at the torques that hold that stance (Simbody's inverse dynamics with
    /// the contact forces of that state).
    SimTK::State makeStandingState(const std::array<double, kNumJoints>& q) const;

    /// The whole robot's mass centre in the world with the joints at q and the pelvis origin at
    /// `pelvis` (upright; Ground support) [m]. `scratch` is a state of this system the call
    /// overwrites (reused across calls, so a planner's thousands of calls copy no state).
    Eigen::Vector3d massCentre(SimTK::State& scratch, const std::array<double, kNumJoints>& q,
                               const Eigen::Vector3d& pelvis) const;

    /// Joint torques that hold the state's posture still against gravity [N·m]: the inverse
    /// dynamics M·0 + c(q, 0) − g(q) from Simbody, for the 14 actuated mobilities.
    std::array<double, kNumJoints> holdingTorques(const SimTK::State& s) const;

    /// Joint torques that realise planned accelerations at the state's posture and rates
    /// (Simbody's inverse dynamics with gravity): the joints' `joint_accel` and the pelvis origin's
    /// `pelvis_accel` (no turn). On the ground the free joint's share of that inverse dynamics — the
    /// push W the ground must give — goes to the feet by `share` (left, right; summing to 1): force
    /// share·F at each sole centre and share of W's moment about their centre of pressure, so the
    /// stance leg carries the robot and the swing leg's reaction, and the swing leg its own motion
    /// [N·m]. `s` realized to Velocity; the call leaves it as it was.
    std::array<double, kNumJoints> supportTorques(const SimTK::State& s, const std::array<double, 2>& share,
                                                  const ::Eigen::Vector3d& pelvis_accel,
                                                  const std::array<double, kNumJoints>& joint_accel) const;

    /// Diagonal of the mass matrix at s: each joint's inertia with the others locked [kg·m²].
    std::array<double, kNumJoints> lockedInertias(const SimTK::State& s) const;

    /// ∂(holding torque)/∂θ of each joint alone: its gravity stiffness m·g·l [N·m/rad].
    std::array<double, kNumJoints> gravityStiffness(const SimTK::State& s) const;

private:
    // The constructor's parts, in the order Simbody numbers what they add.
    void addBodies(double pelvis_height_m);
    void findFallBodies();
    void addJointForces();
    void addGroundAndPushes(const Terrain& terrain, const std::vector<Push>& pushes);

    const RobotModel& model_;
    Support support_;
    SimTK::MultibodySystem system_;
    SimTK::SimbodyMatterSubsystem matter_;
    SimTK::GeneralForceSubsystem forces_;
    std::map<std::string, SimTK::MobilizedBody> bodies_;
    std::vector<SimTK::MobilizedBody> fall_bodies_;  ///< see lowestNonFootHeight()
    std::vector<std::vector<SimTK::Vec3>> fall_corners_;  ///< each fall body's box corners (body frame)
    std::array<SimTK::MobilizedBody, kNumJoints> joint_bodies_;
    const ActuatedJointsForce* joints_ = nullptr;  ///< owned by forces_
    const GroundContactForce* contact_ = nullptr;
    const PushForce* pushes_ = nullptr;  ///< owned by forces_
    SimTK::Force::Gravity gravity_;
    std::vector<const SimTK::PeriodicEventHandler*> periodic_;
};

/// The controller's model of the robot as a system of its own: the model file's, never a
/// scenario's plant. The walk plans on it and the control stack's belief evaluates its dynamics
/// on it (sim/simbody_dynamics.h). A type apart from the plant's Humanoid, so that the one
/// cannot be passed where the other is meant.
class NominalHumanoid {
public:
    /// `model_file`: the model as its file gives it (never scaled by a scenario's plant block).
    NominalHumanoid(const RobotModel& model_file, Support support, double pelvis_height_m)
        : robot_(model_file, support, pelvis_height_m) {}
    const Humanoid& humanoid() const { return robot_; }
    const RobotModel& model() const { return robot_.model(); }
    Support support() const { return robot_.support(); }

private:
    Humanoid robot_;
};

}  // namespace hydroleg
