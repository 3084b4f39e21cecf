// The paper's future work (issue 24): a multi-joint LQR for each leg, on the leg's coupled model
// of 7 joints × (θ, θ̇, τ), coupled through the leg's inertia and gravity, one design per support
// condition (the paper's three gain modes):
// - swing (low): the leg in the air, cut from the plant's linearization held still in the air
//   (sim/linearize.h; the other leg's states held, as its own servo holds them);
// - stance (high) and double support (middle): the leg standing on its sole and carrying the body
//   above it (anchoredLeg): the foot held where it stands, the pelvis's pose following from the
//   leg's angles, the other leg held and carried. In single stance the leg carries all of it; in
//   double support half, the other leg pushing alike: inertia and gravity stiffness × 1/2.
// Each is the discrete LQR at the controller's rate (zero-order hold) with eq. (6)'s weights on
// every joint, the continuous cost sampled: Q·dt and R·dt. The actuator rows are eq. (1)'s in
// every mode.
#pragma once

#include "hydroleg/control/output_feedback.h"
#include "hydroleg/sim/linearize.h"
#include "hydroleg/control/mimo_design_kind.h"
#include "hydroleg/model/control_config.h"

#include <Eigen/Dense>

#include <array>
#include <string>

namespace hydroleg {

struct LegLqrDesign {
    int leg = 0;           ///< 0 left, 1 right
    std::string mode;      ///< the support condition of the linearization ("swing": in the air)
    double dt_s = 0;
    /// The discrete model the design used: swing, the leg's own, state per joint [θ, θ̇, τ];
    /// double support and stance, the whole standing plant's (sim/linearize.h's states), which
    /// the controller sees through C.
    Eigen::MatrixXd A, B;
    Eigen::MatrixXd C;     ///< standing designs: y = C·x, both legs' joints' [θ, θ̇, τ] (empty: x itself)
    Eigen::MatrixXd Q, R;
    Eigen::MatrixXd K;     ///< u = −K·x (7 × 21), the leg's own joints
    Eigen::MatrixXd F;     ///< standing designs: both legs' gains, 14 × 42, u = −F·y
    Eigen::VectorXcd poles;  ///< the closed loop's: the leg model's, or the whole standing plant's
    double relative_residual = 0;  ///< the DARE's (swing)
    /// standing designs: the output-feedback cost tr(P·X0) from the swing gains and at the design
    double cost_start = 0, cost = 0;
    /// ‖K's entries coupling different joints‖_F / ‖K's own-joint entries‖_F.
    double coupling = 0;
    /// The linearization's holding state: each joint's angle, torque and valve.
    std::array<double, 7> angle0{}, torque0{};
    /// ∂(holding torque)/∂θ over the leg (7 × 7), from the linearization: −M·∂θ̈/∂θ.
    Eigen::MatrixXd gravity_stiffness;
    /// The leg's mass matrix there (7 × 7, the other leg held): (∂θ̈/∂τ)⁻¹.
    Eigen::MatrixXd mass_matrix;
};

/// A leg standing on its sole at `s` (a standing state of a Ground robot): the foot held, the
/// pelvis carried by the leg, the other leg held and carried with it.
struct AnchoredLeg {
    /// Tᵀ·M·T (7 × 7), M Simbody's mass matrix and T the map from the leg's joint rates to every
    /// mobility's rate that keeps the foot still (the other leg's rates 0) [kg·m²].
    Eigen::MatrixXd mass_matrix;
    Eigen::MatrixXd rate_map;  ///< T (nu × 7)
    /// ∂²V/∂θ² (7 × 7), V gravity's potential over the poses that keep the foot where it is: the
    /// holding torques' stiffness, negative where the body would topple [N·m/rad].
    Eigen::MatrixXd gravity_stiffness;
    /// The Hessian's largest change between the steps h and h/2, relative to its largest entry.
    double step_residual = 0;
};
AnchoredLeg anchoredLeg(const Humanoid& robot, const SimTK::State& s, int leg);
/// `s` (a state of the same system) set to s0 with the leg's angles moved by dq and the pelvis
/// placed so that the leg's foot stands where it stood in s0; realized to Position.
void placeAnchored(const Humanoid& robot, const SimTK::State& s0, int leg, const std::array<double, kJointsPerLeg>& dq,
                   SimTK::State& s);

/// The leg's continuous model cut from L, joint-major [θ_j, θ̇_j, τ_j]; `decoupled` keeps only
/// each joint's own 3 × 3 block (and its own input).
void legModel(const Linearization& L, int leg, bool decoupled, Eigen::MatrixXd& A, Eigen::MatrixXd& B);

/// The design. `q_weights` are eq. (6)'s diag(Q) per joint, `r` its R.
LegLqrDesign designLegLqr(const Linearization& L, const SimTK::State& s, const Humanoid& robot, int leg,
                          const std::string& mode, double dt_s, const Eigen::Vector3d& q_weights, double r,
                          bool decoupled = false);

/// The design on a standing leg's mechanics carrying `share` of the body (1 stance, 1/2 double
/// support): θ̈ = (share·M)⁻¹·(τ − share·K·θ − c·θ̇), c the joints' damping, and each joint's
/// actuator row (τ̇ = −a·θ̇ − b·τ + c·u) from L (any linearization of the same model).
LegLqrDesign designAnchoredLegLqr(const AnchoredLeg& mech, double share, double joint_damping, const Linearization& L,
                                  const SimTK::State& s, const Humanoid& robot, int leg, const std::string& mode,
                                  double dt_s, const Eigen::Vector3d& q_weights, double r);

/// Both legs' swing designs on a model: its plant held still in the air at its standard
/// posture, with eq. (6)'s weights (the model file's lqr block), at the period dt_s.
std::array<LegLqrDesign, 2> swingDesigns(const RobotModel& model, const LqrWeights& weights, double dt_s);
/// Both legs' gains closed on the whole plant standing at `s` (sim/linearize.h, zero-order hold
/// at dt_s): the closed loop's largest |z| and that pole's frequency [Hz].
struct StandingLoop {
    double radius = 0, frequency_hz = 0;
};
StandingLoop closeOnStandingPlant(const Humanoid& robot, const SimTK::State& s, const std::array<LegLqrDesign, 2>& d,
                                  double dt_s);

/// How far the left ankle sits below its hip with the joints at q [m] (pelvisOffsetAngles's
/// leg_height_m of that posture).
double standingLegHeight(const RobotModel& model, const std::array<double, kNumJoints>& q);

/// A leg's K seen from the other side: the right leg's from the left's (roll and yaw change sign).
Eigen::MatrixXd mirrorLegGain(const Eigen::MatrixXd& K);

/// Both legs' gains on the whole plant standing at `s` (control/output_feedback.h): each leg's
/// valves from its own joints' (θ, θ̇, τ), eq. (6)'s weights on every joint's (sampled: ·dt) and
/// X0 = I, starting from `start`'s gains; a leg not `free` keeps its start.
struct StandingDesign {
    std::array<Eigen::MatrixXd, 2> K;
    OutputFeedbackResult result;
    Eigen::MatrixXd A, B, C, Q, R;
    Eigen::VectorXcd poles;  ///< of A − B·F·C
};
StandingDesign designStandingLegs(const Humanoid& robot, const SimTK::State& s, const std::array<LegLqrDesign, 2>& start,
                                  const std::array<bool, 2>& free, double dt_s, const Eigen::Vector3d& q_weights,
                                  double r);

/// The three modes' designs for both legs.
struct ModeDesigns {
    std::array<LegLqrDesign, 2> swing, double_support, stance;
};
/// How double support and stance are designed (controller.mimo_designs):
/// - Swing: as the swing leg, every mode alike;
/// - Anchored: each leg's own model standing on a rigid sole and carrying the body (anchoredLeg,
///   share 1/2 and 1);
/// - Standing: the whole plant standing on its pads (designStandingLegs): double support at the
///   standard posture, both legs' gains together from the swing gains; stance with the pelvis
///   over the left sole at boundary_fraction·D (the left leg fully high, the right fully low),
///   the left leg's gain designed with the right's held at its swing design, the right leg's
///   stance its mirror.
/// Swing is always the leg's own model from the plant held still in the air at the standard
/// posture. The support modes are designed standing at `ground_posture` (nullptr: the standard
/// posture; a run passes its motion's start, as the standing design is stable at the posture
/// it was made for and not always at another: 1.0008 at a leg height of 0.70 m for the design at
/// the standard 0.76 m). The inertias for θ̈d on the ground are the anchored leg's carrying half
/// and all of the body, whichever the gains.
ModeDesigns modeDesigns(const RobotModel& model, const LqrWeights& weights, double dt_s, MimoDesignKind kind,
                        double boundary_fraction = 0.8, const std::array<double, kNumJoints>* ground_posture = nullptr);

}  // namespace hydroleg
