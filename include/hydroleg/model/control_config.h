// What the model file says about controlling the robot, kept apart from what it says about the
// body (robot_model.h): eq. (6)'s LQR weights, each joint group's gain table with its provenance,
// the paper's Table II, and each controller's own block. The plant is built from a RobotModel
// alone, so no gain can reach the simulated physics, and a controller reads its settings from here,
// never from the plant. Both come from one YAML (models/hydroleg_humanoid.yaml): loadModelFile.
#pragma once

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/gain_table.h"
#include "hydroleg/model/robot_model.h"

#include <Eigen/Dense>
#include <array>
#include <map>
#include <string>

namespace hydroleg {

/// Eq. (6)'s weights on x = [θ, θ̇, τ] and on the valve command.
struct LqrWeights {
    Eigen::Matrix3d Q = Eigen::Matrix3d::Zero();
    double R = 0.1;
    /// Q's diagonal (the model file gives Q as its diagonal).
    Eigen::Vector3d diagonal() const { return Q.diagonal(); }
};

/// One joint group's three gain modes (mirrored over both legs) and where each row came from.
struct GroupGains {
    GainTable table;
    std::array<std::string, 3> source;  ///< provenance of the low, middle, high rows
};

struct ControlConfig {
    LqrWeights lqr;
    std::map<std::string, GroupGains> groups;  ///< by joint group (jointGroup())
    GainTable paper_knee_gains;                ///< Table II, the paper's result for its robot
    /// Each controller's own block of the model file (`controllers: {NAME: ...}`), as written:
    /// the controller of that name reads and checks it when it is built (control/controller_registry.h).
    std::map<std::string, YamlField> controller_blocks;

    /// The gains of the joint's group; throws std::out_of_range for an unknown joint.
    const GroupGains& gains(const std::string& joint_name) const;
};

/// One model YAML: the body (what the plant simulates and the nominal model believes) and the
/// control settings beside it.
struct ModelFile {
    RobotModel robot;
    ControlConfig control;
};

/// Loads and validates a model YAML and the URDF it names (relative to the YAML's folder).
/// Errors name the file, line and key (InputError).
ModelFile loadModelFile(const std::string& path);

}  // namespace hydroleg
