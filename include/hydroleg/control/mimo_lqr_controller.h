// The paper's future work behind the seam (controller.type: mimo_lqr): each leg's valves from
// one multi-joint gain matrix on all of its joints' (θ, θ̇, τ), designed on the leg's coupled
// model (design/mimo_design.h), instead of eq. (5) joint by joint.
//
//   u = u_hold(τ_ref) − K·[θ − θd; θ̇ − θ̇d; τ − τ_ref] (joint-major)
//
// The steady state is a load feed-forward, not eq. (5)'s k4: τ_ref is the torque the desired
// motion needs — the plan's feed-forward torque where the motion has one; else, on the ground,
// the support the believed state needs standing still (PlannedFeedforward::planned false), and
// in the air the nominal model's holding torques at the desired angles (model/tree_kinematics.h,
// the pelvis upright); either plus the leg's inertia times the targets' second difference,
// τ_hold(θd) + M·θ̈d — and u_hold
// the valve that holds τ_ref (holdingValve). θ̇d is the plan's rate, else the targets'
// change over the last tick (the controller's state: the last targets and their rates): without it the design's rate
// gains, 18577 against 217296 on the hip pitch, hold a moving joint back by k_θ̇/k_θ = 85 ms of
// its motion (0.127 rad in the air).
//
// Each leg has a design per gain mode (low: swing, middle: double support, high: stance; in the
// air all three are the swing design), and K and M are blended from the ZMP as eq. (5)'s gain
// rows are (BlendSchedule, modeWeight: continuous in the blend, so in time).
#pragma once

#include "hydroleg/actuation/hydraulic_actuator.h"
#include "hydroleg/control/controller.h"
#include "hydroleg/control/controller_registry.h"
#include "hydroleg/control/gain_scheduler.h"
#include "hydroleg/model/tree_kinematics.h"

#include <Eigen/Dense>

#include <array>
#include <memory>

namespace hydroleg {

/// One leg's design in one mode.
struct MimoModeGains {
    Eigen::MatrixXd K;            ///< 7 × 21, joint-major (θ, θ̇, τ)
    Eigen::MatrixXd mass_matrix;  ///< 7 × 7: the inertia for θ̈d [kg·m²]
};

/// Each leg's gains in each mode, [leg][mode] with the mode indexed by GainMode.
using MimoModes = std::array<std::array<MimoModeGains, 3>, 2>;

/// The per-leg designs on the nominal model that mimo_lqr runs (design/controller_factory.h
/// answers them from the nominal model's linearization): in the air every mode is the swing
/// leg's; on the ground low swing, middle double support and high stance, as the plan's
/// mimo_designs says, at its tick and ground posture.
class LegDesigner {
public:
    virtual ~LegDesigner() = default;
    virtual MimoModes mimoModes(const ControlPlan& plan) const = 0;
};

struct MimoLqrConfig {
    /// [leg][mode], the mode indexed by GainMode (low, middle, high)
    MimoModes modes;
    std::array<ActuatorParams, kNumJoints> actuators;  ///< the nominal model's
    std::shared_ptr<const TreeKinematics> tree;        ///< the nominal model's, for τ_hold(θd)
    Eigen::Vector3d gravity{0, 0, -9.81};              ///< in the pelvis frame [m/s²]
    ScheduleSettings schedule{GainMode::Middle};  ///< how each leg's blend is chosen
    bool feedforward = false;        ///< the plan's torques and rates, where there is a plan
    /// M·θ̈d in τ_ref from the targets' second difference: for a motion planned ahead (open
    /// loop). A feedback motion's targets (ZMP control) are its law's output, and their second
    /// difference is that law's roughness: through a standing leg's inertia it fell ZMP control
    /// at 3.5 s, and without it the trial holds 0.0078 / 0.0017 rad.
    bool acceleration_reference = true;
    double tick_s = 1e-3;            ///< the control period [s]
};

class MimoLqrController final : public Controller {
public:
    explicit MimoLqrController(const MimoLqrConfig& config);
    bool wantsPlan() const override { return config_.feedforward; }
    bool wantsSupport() const override { return true; }
    void step(const ControlInput& in, ControlOutput& out) override;

private:
    using LegGain = Eigen::Matrix<double, kJointsPerLeg, 3 * kJointsPerLeg>;
    using LegMass = Eigen::Matrix<double, kJointsPerLeg, kJointsPerLeg>;
    MimoLqrConfig config_;
    std::array<std::array<LegGain, 3>, 2> K_;     ///< config_.modes' gains, fixed-size
    std::array<std::array<LegMass, 3>, 2> mass_;  ///< and inertias
    BlendSchedule schedule_;
    std::array<double, kNumJoints> last_target_{}, last_rate_{};
    int ticks_ = 0;
};

/// controller.type: mimo_lqr (controller_registry.h); its plan needs a designer.
ControllerEntry mimoLqrControllerEntry();

}  // namespace hydroleg
