// What the control stack needs of the nominal model that its kinematics alone cannot give: the
// inverse dynamics behind the feed-forward, and where the model holds a welded pelvis. The stack
// sees it only through this interface, so it links no multibody engine; sim/nominal_dynamics.h
// answers it from the nominal model's own Simbody system, and a test may answer it by hand.
#pragma once

#include "hydroleg/util/joints.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace hydroleg {

/// The robot as the controller believes it is at a tick: the joints at the readings, and on the
/// ground the pelvis at the base estimate, turning at the gyro's rate.
struct BelievedConfiguration {
    std::array<double, kNumJoints> angle{}, rate{};  ///< [rad], [rad/s]
    bool floating = false;  ///< the pelvis below is an estimate (on the ground); else it is welded
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< pelvis → world
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< pelvis origin, world [m]
    Eigen::Vector3d velocity = Eigen::Vector3d::Zero();  ///< pelvis origin, world [m/s]
    Eigen::Vector3d angvel = Eigen::Vector3d::Zero();    ///< pelvis, world [rad/s]
};

/// The pelvis's pose where the model welds it (in the air).
struct PelvisPose {
    Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
    Eigen::Vector3d position = Eigen::Vector3d::Zero();  ///< [m]
};

class NominalDynamics {
public:
    virtual ~NominalDynamics() = default;
    /// Where the nominal model holds its pelvis when it is welded.
    virtual PelvisPose weldedPelvis() const = 0;
    /// The joint torques that realise `joint_accel` and the pelvis origin's `pelvis_accel` at the
    /// configuration, the ground's push shared between the feet by `share` (left, right) [N·m].
    virtual std::array<double, kNumJoints> supportTorques(const BelievedConfiguration& at,
                                                          const std::array<double, 2>& share,
                                                          const Eigen::Vector3d& pelvis_accel,
                                                          const std::array<double, kNumJoints>& joint_accel) const = 0;
};

}  // namespace hydroleg
