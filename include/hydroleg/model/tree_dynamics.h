// The URDF tree's inverse dynamics as plain Eigen: recursive Newton-Euler on the floating (or
// welded) pelvis, in world coordinates. The same tree Simbody builds (sim/humanoid.cpp) and the
// same answer as Humanoid::supportTorques, at a fraction of a Simbody realization's cost: it is
// the walk's feed-forward at every tick (stack/tree_nominal_dynamics.h), and
// tests/sim/test_believed_state.cpp checks it against Simbody's on random states.
//
// Outward, each link's pose, velocity and acceleration from its parent's and its joint's angle,
// rate and acceleration. Inward, each link's wrench about its origin, m·(a_c − g) at its mass
// centre and I·α + ω × I·ω, its children's folded in, less any applied wrench. A joint's torque is
// its axis along the moment at the joint; what the pelvis still needs is the root's wrench.
#pragma once

#include "hydroleg/model/robot_model.h"
#include "hydroleg/model/tree_joints.h"
#include "hydroleg/util/joints.h"

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace hydroleg {

/// The root link's motion in the world.
struct RootMotion {
    Eigen::Matrix3d R = Eigen::Matrix3d::Identity();  ///< root → world
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< the root's origin [m]
    Eigen::Vector3d angvel = Eigen::Vector3d::Zero();    ///< [rad/s]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< the origin's [m/s]
    Eigen::Vector3d angaccel = Eigen::Vector3d::Zero();  ///< [rad/s²]
    Eigen::Vector3d accel = Eigen::Vector3d::Zero();     ///< the origin's [m/s²]
};

class TreeDynamics {
public:
    /// `actuated`: the actuated joints' names in angle order (jointNames()); the tree's other
    /// revolute joints are held at 0. `gravity`: the world's vector [m/s²].
    TreeDynamics(const UrdfTree& tree, const std::array<std::string, kNumJoints>& actuated, const Eigen::Vector3d& gravity);

    /// Newton-Euler at (root, q, qd, qdd): each link's pose and motion, and the wrenches the
    /// motion and gravity take, with nothing applied. Read them with the calls below.
    void compute(const RootMotion& root, const std::array<double, kNumJoints>& q,
                 const std::array<double, kNumJoints>& qd, const std::array<double, kNumJoints>& qdd);
    /// Adds a wrench applied to a link since compute(): `force` through the point `at` (world).
    void apply(int link, const Eigen::Vector3d& force, const Eigen::Vector3d& moment_about_at, const Eigen::Vector3d& at);
    /// The actuated joints' torques that make the motion of compute(), given what was applied [N·m].
    std::array<double, kNumJoints> jointTorques();
    /// What the root still needs of the world, the applied wrenches counted: its moment about the
    /// root's origin and its force (world) [N·m, N]. Valid after jointTorques().
    const Eigen::Vector3d& rootMoment() const { return n_[0]; }
    const Eigen::Vector3d& rootForce() const { return f_[0]; }

    int linkIndex(const std::string& name) const;
    /// A link's origin and rotation (link → world) after compute().
    const Eigen::Vector3d& origin(int link) const { return p_[link]; }
    const Eigen::Matrix3d& rotation(int link) const { return R_[link]; }

private:
    std::vector<std::string> names_;
    std::vector<TreeJoint> joints_;              ///< joints_[i] moves link i + 1
    std::vector<double> mass_;
    std::vector<Eigen::Vector3d> com_;           ///< in each link's frame
    std::vector<Eigen::Matrix3d> inertia_;       ///< about the mass centre, link frame
    Eigen::Vector3d gravity_;
    // per link, world: rotation, origin, the joint's axis, and each link's own wrench about its
    // origin (own_f_, own_n_) and the subtree's (f_, n_)
    std::vector<Eigen::Matrix3d> R_;
    std::vector<Eigen::Vector3d> p_, z_, own_f_, own_n_, f_, n_;
    // scratch of compute(): the links' angular velocity and acceleration, their origins' velocity
    // and acceleration (world)
    std::vector<Eigen::Vector3d> w_, v_, al_, a_;
};

}  // namespace hydroleg
