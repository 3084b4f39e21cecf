// The URDF tree's joints as the plain-Eigen walks over it take them (model/tree_kinematics.h,
// model/tree_dynamics.h): each joint's parent link, its actuated angle's index, its frame in the
// parent's and its axis, checked once for the order those walks need (a parent before its child,
// joint i moving link i + 1).
#pragma once

#include "hydroleg/model/joint_axis.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/util/joints.h"

#include <array>
#include <string>
#include <vector>

namespace hydroleg {

struct TreeJoint {
    int parent = 0;   ///< link index of the parent
    int angle = -1;   ///< index into the actuated angles (-1: held at 0)
    Eigen::Matrix3d origin_R = Eigen::Matrix3d::Identity();  ///< the joint frame in the parent's
    Eigen::Vector3d origin_p = Eigen::Vector3d::Zero();
    bool turned = false;  ///< origin_R is not the identity
    JointAxis axis;       ///< joint frame

    /// The joint frame's rotation (→ world, or → root) given its parent link's.
    Eigen::Matrix3d frame(const Eigen::Matrix3d& R_parent) const {
        return turned ? Eigen::Matrix3d(R_parent * origin_R) : R_parent;
    }
};

/// The tree's joints in link order; `actuated`: the actuated joints' names in angle order (a
/// revolute joint not named is held at 0). Throws std::invalid_argument, naming `who`, when the
/// tree is not one joint per link in parent-before-child order.
std::vector<TreeJoint> treeJoints(const UrdfTree& tree, const std::array<std::string, kNumJoints>& actuated,
                                  const std::string& who);

}  // namespace hydroleg
