// The paper's future work (issue 24): a multi-joint LQR for each leg, on the leg's coupled model.
// The leg's 7 joints × (θ, θ̇, τ) are cut from the plant's linearization (sim/linearize.h;
// the other leg's states held, as its own servo holds them), coupled through the leg's inertia
// and gravity; the design is the discrete LQR at the controller's rate (zero-order hold) with
// eq. (6)'s weights on every joint, the continuous cost sampled: Q·dt and R·dt.
#pragma once

#include "hydroleg/sim/linearize.h"

#include <Eigen/Dense>

#include <array>
#include <string>

namespace hydroleg {

struct LegLqrDesign {
    int leg = 0;           ///< 0 left, 1 right
    std::string mode;      ///< the support condition of the linearization ("swing": in the air)
    double dt_s = 0;
    Eigen::MatrixXd A, B;  ///< the discrete leg model the design used, state per joint [θ, θ̇, τ]
    Eigen::MatrixXd Q, R;
    Eigen::MatrixXd K;     ///< u = −K·x (7 × 21)
    Eigen::VectorXcd poles;
    double relative_residual = 0;
    /// ‖K's entries coupling different joints‖_F / ‖K's own-joint entries‖_F.
    double coupling = 0;
    /// The linearization's holding state: each joint's angle, torque and valve.
    std::array<double, 7> angle0{}, torque0{};
    /// ∂(holding torque)/∂θ over the leg (7 × 7), from the linearization: −M·∂θ̈/∂θ.
    Eigen::MatrixXd gravity_stiffness;
    /// The leg's mass matrix there (7 × 7, the other leg held): (∂θ̈/∂τ)⁻¹.
    Eigen::MatrixXd mass_matrix;
};

/// The leg's continuous model cut from L, joint-major [θ_j, θ̇_j, τ_j]; `decoupled` keeps only
/// each joint's own 3 × 3 block (and its own input).
void legModel(const Linearization& L, int leg, bool decoupled, Eigen::MatrixXd& A, Eigen::MatrixXd& B);

/// The design. `q_weights` are eq. (6)'s diag(Q) per joint, `r` its R.
LegLqrDesign designLegLqr(const Linearization& L, const SimTK::State& s, const Humanoid& robot, int leg,
                          const std::string& mode, double dt_s, const Eigen::Vector3d& q_weights, double r,
                          bool decoupled = false);

/// Both legs' swing designs on a model: its plant held still in the air at its standard
/// posture, eq. (6)'s weights from its lqr block, at the period dt_s.
std::array<LegLqrDesign, 2> swingDesigns(const RobotModel& model, double dt_s);
/// Both legs' double-support designs: the plant standing on both soles at its standard posture,
/// each leg's model cut with the pelvis, the other leg and the pads held.
std::array<LegLqrDesign, 2> doubleSupportDesigns(const RobotModel& model, double dt_s);

}  // namespace hydroleg
