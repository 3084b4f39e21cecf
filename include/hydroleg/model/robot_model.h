// The robot's body as data: the kinematic tree and inertias from URDF (read with urdfdom), and
// the rest of the physics — actuators, the paper's joint models, feet, contact — from the model
// YAML that names the URDF. The same file's control settings (LQR weights, gain tables, each
// controller's block) are read into a ControlConfig beside it (control_config.h), never into
// this. Nothing here depends on Simbody; humanoid.h turns it into a system.
#pragma once

#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/model/leg_geometry.h"
#include "hydroleg/model/pendulum_params.h"
#include "hydroleg/util/joints.h"

#include <Eigen/Dense>
#include <array>
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

/// The 14 actuated joints in order (docs/architecture.md): left leg pelvis → foot, then the right leg.
const std::array<std::string, kNumJoints>& jointNames();
/// Joint name without its side prefix: "l_knee_pitch" → "knee_pitch".
std::string jointGroup(const std::string& joint_name);

/// One URDF link: mass properties in the link frame (inertia about the COM, link axes).
struct UrdfLink {
    std::string name;
    double mass = 0;
    Eigen::Vector3d com = Eigen::Vector3d::Zero();
    Eigen::Matrix3d inertia_com = Eigen::Matrix3d::Zero();
    /// Box geometry of the first <visual>, if any: size and centre in the link frame.
    bool has_box = false;
    Eigen::Vector3d box_size = Eigen::Vector3d::Zero(), box_center = Eigen::Vector3d::Zero();
};

/// One URDF joint; the child link frame coincides with the joint frame at q = 0.
struct UrdfJoint {
    std::string name, parent, child;
    bool revolute = true;  ///< revolute, or fixed
    Eigen::Vector3d origin_xyz = Eigen::Vector3d::Zero();
    Eigen::Matrix3d origin_R = Eigen::Matrix3d::Identity();
    Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();
    double lower = 0, upper = 0;  ///< range limits [rad]
};

/// A tree read from URDF, links in parent-before-child order.
struct UrdfTree {
    std::string file;  ///< the URDF it came from (named in its errors)
    std::string root;
    std::vector<UrdfLink> links;
    std::vector<UrdfJoint> joints;  ///< joints[i] has links[i + 1] as its child
    const UrdfLink& link(const std::string& name) const;
    const UrdfJoint& joint(const std::string& name) const;
    double totalMass() const;
};

/// Parses a URDF file; throws InputError naming the file on any problem.
UrdfTree loadUrdf(const std::string& path);

/// Linear joint model x = [θ, θ̇, τ], ẋ = A x + B u (paper eq. 1, 3, 4).
struct JointModel {
    Eigen::Matrix3d A = Eigen::Matrix3d::Zero();
    Eigen::Vector3d B = Eigen::Vector3d::Zero();
};

/// What the model YAML says about one joint group's body (mirrored over both legs); its gains
/// are the ControlConfig's (control_config.h).
struct JointGroupConfig {
    std::string actuator_class;  ///< key of RobotModel::actuator_classes
    std::string paper_model;     ///< key of RobotModel::paper_models
};

struct FeetConfig {
    double sole_length_m = 0.30, sole_width_m = 0.10;  ///< Table I foot size
    double ankle_height_m = 0.10;   ///< ankle joint above the sole [m]
    double sole_center_x_m = 0.05;  ///< sole centre ahead of the ankle [m]
    int contact_points_x = 4, contact_points_y = 2;  ///< grid of contact points over the sole
    double sensor_height_m = 0.03;  ///< 6-axis sensor origin above the sole centre [m]
};

struct RobotModel {
    std::string file;       ///< model YAML path
    std::string urdf_file;  ///< resolved URDF path
    std::string paper_results_file;  ///< resolved path of the paper's result tables
    UrdfTree tree;
    double gravity_mps2 = 9.81;
    double joint_damping = 4.45;    ///< viscous damping on every joint [N·m·s/rad]
    double limit_stiffness = 2e4;   ///< joint range stop stiffness [N·m/rad]
    double limit_dissipation = 1.0; ///< Hunt–Crossley-style stop dissipation [s/rad]
    std::map<std::string, ActuatorParams> actuator_classes;
    std::map<std::string, JointModel> paper_models;
    std::map<std::string, JointGroupConfig> groups;
    FeetConfig feet;
    ContactParams contact;
    /// How a sole's load is read (the model file's contact block): the same definitions for the
    /// controller's sensed contact and ZMP and for the logged truth, so the two compare.
    double contact_on_N = 60, contact_off_N = 20;  ///< a sole lands above on_N, lifts below off_N
    double contact_debounce_s = 0.05;  ///< a lift shorter than this is a bounce, not a step [s]
    double min_zmp_load_N = 20;  ///< below this total load the ZMP is undefined [N]
    std::map<std::string, double> standard_posture;  ///< joint → angle, default 0 [rad]
    /// The lateral inverted pendulum of the ZMP controller (IV.D), if identified
    /// (`hydroleg zmp-identify --write`), with where its numbers came from.
    std::optional<PendulumParams> zmp_pendulum;
    std::string zmp_pendulum_source;

    const JointGroupConfig& group(const std::string& joint_name) const;
    const ActuatorParams& actuator(const std::string& joint_name) const;
    /// Every joint's actuator, in jointNames()'s order.
    std::array<ActuatorParams, kNumJoints> jointActuators() const;
    LegGeometry legGeometry(bool left) const;
    double standardAngle(const std::string& joint_name) const;
    /// Contact points of one sole in the foot (ankle) frame: a grid over the sole's corners.
    std::vector<Eigen::Vector3d> solePoints() const;
    /// The sole's centre (on its underside) in the foot (ankle) frame.
    Eigen::Vector3d soleCentre() const;
    /// The sole sensor's origin in the foot (ankle) frame: above the sole's centre.
    Eigen::Vector3d soleSensor() const;
};

/// Loads and validates a model YAML and the URDF it names (relative to the YAML's folder), and
/// keeps the body: loadModelFile(path).robot (control_config.h).
RobotModel loadRobotModel(const std::string& path);

}  // namespace hydroleg
