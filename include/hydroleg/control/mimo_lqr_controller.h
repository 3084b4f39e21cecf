// The paper's future work behind the seam (controller.type: mimo_lqr): each leg's valves from
// one multi-joint gain matrix on all of its joints' (θ, θ̇, τ), designed on the leg's coupled
// model (sim/mimo_design.h), instead of eq. (5) joint by joint.
//
//   u = u_hold(τ_ref) − K·[θ − θd; θ̇ − θ̇d; τ − τ_ref] (joint-major)
//
// The steady state is a load feed-forward, not eq. (5)'s k4: τ_ref is the torque the desired
// motion needs — the plan's feed-forward torque where the motion has one, else the nominal
// model's holding torques at the desired angles (model/tree_kinematics.h, the pelvis upright)
// plus the leg's inertia times the targets' second difference, τ_hold(θd) + M·θ̈d — and u_hold
// the valve that holds τ_ref (holdingValve). θ̇d is the plan's rate, else the targets'
// change over the last tick (the controller's state: the last targets and their rates): without it the design's rate
// gains, 18577 against 217296 on the hip pitch, hold a moving joint back by k_θ̇/k_θ = 85 ms of
// its motion (0.127 rad in the air). So far the design has one mode, the swing leg's (in the air).
#pragma once

#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/control/controller.h"
#include "hydroleg/model/tree_kinematics.h"

#include <Eigen/Dense>

#include <array>
#include <memory>

namespace hydroleg {

struct MimoLqrConfig {
    std::array<Eigen::MatrixXd, 2> K;                  ///< per leg, 7 × 21, joint-major (θ, θ̇, τ)
    std::array<ActuatorParams, kNumJoints> actuators;  ///< the nominal model's
    std::shared_ptr<const TreeKinematics> tree;        ///< the nominal model's, for τ_hold(θd)
    Eigen::Vector3d gravity{0, 0, -9.81};              ///< in the pelvis frame [m/s²]
    std::array<Eigen::MatrixXd, 2> mass_matrix;        ///< per leg, 7 × 7: the inertia for θ̈d
    bool feedforward = false;                          ///< the plan's torques and rates, where there is a plan
    double tick_s = 1e-3;                              ///< the control period [s]
};

class MimoLqrController final : public Controller {
public:
    explicit MimoLqrController(const MimoLqrConfig& config);
    bool wantsPlan() const override { return config_.feedforward; }
    void step(const ControlInput& in, ControlOutput& out) override;

private:
    MimoLqrConfig config_;
    std::array<double, kNumJoints> last_target_{}, last_rate_{};
    int ticks_ = 0;
};

}  // namespace hydroleg
