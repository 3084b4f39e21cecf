// The model against the paper: each joint's locked inertia and gravity stiffness computed from
// the Simbody model (`hydroleg joints`), and the LQR design on the paper's five joint models
// (`hydroleg lqr`).
#pragma once

#include "hydroleg/control/lqr.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"

#include <nlohmann/json.hpp>

#include <array>
#include <string>

namespace hydroleg {

struct JointCalibration {
    std::string name, paper_model;
    double inertia = 0, gravity_stiffness = 0;              ///< from Simbody [kg·m²], [N·m/rad]
    double paper_inertia = 0, paper_gravity_stiffness = 0;  ///< 1/A[1][2], −A[1][0]/A[1][2]
    double paper_damping = 0;                               ///< −A[1][1]/A[1][2] [N·m·s/rad]
};

/// Pelvis fixed, all joints at the model's standard posture, every other joint locked.
std::array<JointCalibration, kNumJoints> calibrateJoints(const RobotModel& model);

/// Linear model ẋ = A x + B u of one joint of our robot (x = [θ, θ̇, τ]): the calibrated inertia
/// and gravity stiffness, the joint damping, and the joint's actuator — eq. (2)'s form.
JointModel ownJointModel(const JointCalibration& c, double damping, const ActuatorParams& act);

/// Poles of the continuous closed loop A − B·[k1, k2, k3] (k4 only shifts the set point).
Eigen::VectorXcd closedLoopPoles(const JointModel& m, const GainRow& k);

/// Smallest damping ratio −Re(p)/|p| over the poles (1 for real poles, < 0 if unstable).
double minDampingRatio(const Eigen::VectorXcd& poles);

/// LQR with the model file's weights (its lqr block) on one of the paper's joint models.
LqrResult designLqr(const ModelFile& model, const std::string& paper_model);

nlohmann::json jointsJson(const std::array<JointCalibration, kNumJoints>& joints);
nlohmann::json lqrJson(const ModelFile& model);

/// Every gain row against the physics it has to meet (`hydroleg gains`): per group and mode the
/// row, its quasi-static budget (servo_analysis.h), the least damping ratio on the joint's own
/// model and, sampled at `rate_hz`, the damping and frequency of the robot swaying on that joint
/// (stanceJointModel with the model's zmp_pendulum mass and height). The paper's Table II knee
/// rows are reported alike under "paper_table_ii_knee". Throws InputError without zmp_pendulum.
nlohmann::json gainsJson(const ModelFile& model, double rate_hz);

}  // namespace hydroleg
