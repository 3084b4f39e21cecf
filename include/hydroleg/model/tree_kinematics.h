// The URDF tree's forward kinematics as plain Eigen: each link's pose in the root (pelvis) frame
// for given actuated joint angles, and the whole robot's mass centre. The same tree Simbody
// builds (sim/humanoid.cpp), at a fraction of a realization's cost, for what needs only the mass
// centre: the walk's planner over thousands of poses, and the controller's believed state at
// every tick (tests/sim/test_believed_state.cpp checks it against Simbody).
#pragma once

#include "hydroleg/model/robot_model.h"
#include "hydroleg/model/tree_joints.h"
#include "hydroleg/util/joints.h"

#include <Eigen/Geometry>

#include <array>
#include <string>
#include <vector>

namespace hydroleg {

class TreeKinematics {
public:
    /// `actuated`: the actuated joints' names in angle order (jointNames()); the tree's other
    /// revolute joints stay at 0.
    TreeKinematics(const UrdfTree& tree, const std::array<std::string, kNumJoints>& actuated);
    /// The whole robot's mass centre in the root link's frame [m].
    Eigen::Vector3d massCentre(const std::array<double, kNumJoints>& q) const;
    /// The torques that hold the actuated joints still at q against gravity `g` (the root
    /// frame's vector, e.g. (0, 0, −9.81) for an upright root) when the root is held [N·m]:
    /// minus gravity's moment about each joint's axis of everything beyond it.
    std::array<double, kNumJoints> holdingTorques(const std::array<double, kNumJoints>& q,
                                                  const Eigen::Vector3d& g) const;

private:
    /// Each link's pose in the root frame at q.
    void linkPoses(const std::array<double, kNumJoints>& q, std::vector<Eigen::Isometry3d>& X) const;
    std::vector<TreeJoint> joints_;              ///< joints_[i] moves links[i + 1]
    std::vector<double> mass_;
    std::vector<Eigen::Vector3d> com_;           ///< in each link's frame
    double total_mass_ = 0;
    // reused by every call (one owner calls from one thread at a time): no allocation a tick
    mutable std::vector<Eigen::Isometry3d> poses_;
    mutable std::vector<double> subtree_mass_;
    mutable std::vector<Eigen::Vector3d> subtree_moment_;
};

}  // namespace hydroleg
