// A leg's lengths as the model file gives them (RobotModel::legGeometry) and the leg's
// kinematics reads them (motion/leg_ik.h).
#pragma once

#include <Eigen/Core>

namespace hydroleg {

struct LegGeometry {
    Eigen::Vector3d hip_in_pelvis{0, 0, 0};  ///< hip joint centre in the pelvis frame [m]
    double thigh_m = 0.38174;                ///< hip to knee (Table I upper leg) [m]
    double shank_m = 0.38075;                ///< knee to ankle (Table I lower leg) [m]
};

}  // namespace hydroleg
