// The robot as its controller believes it is: the nominal model (the model file's, never the
// plant's) put in the state the robot's own measurements give — the base-state estimator's
// pelvis pose and velocity, the gyro's rate, and the joint readings. Whatever the controller or
// a feedback motion derives from the body's geometry comes from here, never from the simulated
// state: the feet that frame the ZMP, the sole sensors' wrenches turned into the world, the world
// ZMP, the mass centre, and the feed-forward's inverse dynamics.
//
// The feet come from the legs' forward kinematics (motion/leg_ik.h) and the mass centre from the
// tree's (model/tree_kinematics.h), a few hundred flops each; the inverse dynamics through the
// NominalDynamics interface (stack/nominal_dynamics.h), asked only when the feed-forward needs it.
// With the pelvis welded (in the air) the base is where the model puts it and only the joints
// come from the readings.
#pragma once

#include "hydroleg/contact/zmp.h"
#include "hydroleg/estimation/base_estimator.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/model/tree_kinematics.h"
#include "hydroleg/motion/leg_ik.h"
#include "hydroleg/sensors/sensor_suite.h"
#include "hydroleg/stack/nominal_dynamics.h"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>

namespace hydroleg {

class BelievedState {
public:
    /// `nominal`: the controller's model; `dynamics`: its inverse dynamics (both outlive this);
    /// `ground`: the model stands on the ground, its pelvis floating.
    BelievedState(const RobotModel& nominal, const NominalDynamics& dynamics, bool ground);

    /// Puts the nominal model in the measured state: the joints at the readings' angles and
    /// rates, and (on the ground, `base` given) the pelvis at the estimate, turning at the gyro's
    /// rate.
    void update(const BaseEstimate* base, const SensorReadings& read);

    /// The foot's origin (its ankle joint) in the world [m], and its orientation (foot → world).
    const Eigen::Vector3d& footOrigin(int foot) const { return feet_[foot].ankle; }
    const Eigen::Matrix3d& footRotation(int foot) const { return feet_[foot].R; }
    /// A sole sensor's reading (force and moment about the sensor, in the foot's frame) as the
    /// world-frame wrench the ZMP functions take, at the believed foot pose.
    FootWrench soleWrench(int foot, const Eigen::Vector3d& force, const Eigen::Vector3d& moment) const;
    /// The whole robot's mass centre [m].
    Eigen::Vector3d massCentre() const;
    /// The feed-forward's inverse dynamics at the believed state (NominalDynamics::supportTorques).
    std::array<double, kNumJoints> supportTorques(const std::array<double, 2>& share,
                                                  const Eigen::Vector3d& pelvis_accel,
                                                  const std::array<double, kNumJoints>& joint_accel) const;

private:
    const NominalDynamics& dynamics_;
    std::array<LegGeometry, 2> legs_;
    TreeKinematics tree_;
    Eigen::Vector3d sole_sensor_;  ///< the sensor's origin in the foot frame [m]
    bool ground_;                  ///< the nominal model stands on the ground (its pelvis floats)
    BelievedConfiguration at_;
    std::array<FootPose, 2> feet_{};  ///< world
};

}  // namespace hydroleg
