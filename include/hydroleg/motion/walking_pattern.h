// A walk on the ground as data, pure functions: the footsteps, the ZMP reference they imply,
// and the swing foot's path. Times are motion times (0 = the motion starts).
//
// The robot starts standing with its feet side by side at x = 0, y = ±width/2. After an initial
// double support (`start_s`, the mass centre moves over the first stance foot) it takes `steps`
// steps, right foot first, each of one single support (the swing, (1 − d)·T) and one double
// support (d·T). The first step is half a step length ahead of the other foot and the last brings
// the trailing foot alongside the leading one — the usual way a pattern starts and stops, so that
// the mass centre never has to accelerate a whole step's worth at once. A final double support
// (`end_s`) brings the ZMP back between the feet, where the walk ends standing.
#pragma once

#include "hydroleg/control/walking_stabilizer.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/motion/step_adjustment.h"

#include <Eigen/Dense>

#include <array>
#include <optional>
#include <vector>

namespace hydroleg {

/// How `footsteps: adaptive` reacts (motion.adaptive; motion/adaptive_walking.h). The step box is
/// relative to the stance ankle; widths are ankle to ankle, sideways.
struct AdaptiveStepSettings {
    double cycle_s = 0.01;             ///< the step QP's period [s]
    /// The DCM error left to the ankles and the stabilizer, x and y: the undisturbed walk's
    /// error reaches 0.028 / 0.018 m in single support; 0.05 / 0.03 bisected best of six pairs
    /// against pushes at 5.94 s (docs/walking.md) [m]
    Eigen::Vector2d dcm_deadband_m{0.05, 0.03};
    /// The DCM error's growth to the touchdown counted over at most this long: e^(ωT) is 16 at
    /// the shipped walk's 0.8 s swing, and a 3 cm error would move the step 0.5 m [s]
    double horizon_s = 0.3;
    double bias_s = 1.0;               ///< the mass centre's slow error from the plan: its low-pass [s]
    double min_width_m = 0.14;         ///< no crossing: the feet's least lateral distance [m]
    double max_width_m = 0.45;         ///< [m]
    double max_forward_m = 0.40, max_backward_m = 0.25;  ///< [m]
    double min_swing_s = 0.45, max_swing_s = 1.2;        ///< a swing's duration bounds [s]
    double min_remaining_s = 0.12;     ///< a swing ends no sooner than this after a change [s]
    double freeze_phase = 0.8;         ///< no change once the swing is this far through [-]
    double step_threshold_m = 0.005, timing_threshold_s = 0.01;  ///< smaller answers are left
    /// The share of the sensed error a replanned mass centre starts from (0: the plan's own state) [-]
    double replan_gain = 0.0;
    double blend_s = 0.3;              ///< a replanned pelvis joins the new plan over this [s]
    double rate_filter_s = 0.03;       ///< the mass centre's velocity: its low-pass [s]
    double touchdown_phase = 0.5;      ///< a contact sensed after this phase ends the swing [-]
    double early_clearance_m = 0.005;  ///< ... if the foot was meant to be this high; lower is on time [m]
    /// From the planned touchdown on, a sole loaded past this has landed (the shipped walk's
    /// soles carry 12-24 N in the last 40 ms before it, and reach the 60 N contact 50 ms after) [N]
    double touch_N = 20.0;
    /// ... and one not loaded this long after it is late: it is lowered on from then, and the
    /// plan waits for it (the shipped walk's soles load 66-74 ms after the planned touchdown) [s]
    double late_after_s = 0.1;
    double reach_down_mps = 0.15, reach_down_m = 0.05;   ///< a late foot lowered, to this depth
    /// A landed foot is taken from where it touched to its floor (the one it left, or with
    /// follow_floor the one found) in settle_s, or at settle_mps if that is slower; onto a new
    /// floor found above it, with the pelvis over the pelvis's rise (follow_floor). A pushed
    /// robot's swing foot touches up to centimetres above the plan's floor; taken down in 50 ms,
    /// the 3.3 cm after 20 N·s toward the stance side launched the robot off both feet. 0.2 m/s
    /// was the best of 0.15, 0.2, 0.25 and 0.3 against pushes at 5.94 s (docs/robustness.md) [s], [m/s]
    double settle_s = 0.05, settle_mps = 0.2;
    /// Whether a touchdown's floor sets the next stance's pelvis height and the foot's next lift
    /// (off: it fells the 1 cm step up that the walk survives without it, and takes 9 N·s off the
    /// forward push threshold, docs/robustness.md); a floor found within floor_band_m of the last
    /// is the same floor
    bool follow_floor = false;
    double floor_band_m = 0.005;       ///< [m]
    double early_confirm_s = 0.005;    ///< an early contact counts once it has lasted this long (a bounce does not) [s]
    /// The share of the believed pelvis's roll and pitch a swinging leg undoes, so that its foot
    /// follows the plan in the world and not in the tilted pelvis, weighted by sin(π·phase) so
    /// that it starts and ends with the swing (0: off; 1: 59.4 / 45.6 / 55.6 / 18.8 N·s forward
    /// / swing side / back / stance side against the shipped 56.9 / 38.8 / 50.6 / 20.6, and the
    /// 20 N·s stance-side trial falls, docs/robustness.md; measured before swing_tilt_fade_s) [-]
    double swing_tilt_share = 0.0;
    /// A swing that lands before its planned touchdown keeps the share it had there and lets it
    /// go over this time (a quintic smoothstep): dropped at once, the leg's targets jumped by up to
    /// 0.17 rad in a tick (the 3 cm step down, docs/robustness.md) [s]
    double swing_tilt_fade_s = 0.2;
    StepAdjustmentWeights weights;
};

enum class FootstepMode { Fixed, Adaptive };

/// A walking command (motion.commands): `steps` steps, each turning the walk's midline by
/// turn_deg and moving it by (forward_m, sideways_m) in its heading, the walk's first step by
/// half of both.
struct WalkCommand {
    int steps = 1;
    double forward_m = 0, sideways_m = 0;
    double turn_deg = 0;  ///< + to the left (about +z) [deg]
};

struct GroundWalkingParams {
    int steps = 10;
    double step_length_m = 0.25;
    double step_period_s = 1.0;
    double double_support_fraction = 0.2;
    std::optional<double> step_width_m;  ///< lateral distance between the feet (default: the stance's)
    double foot_lift_m = 0.04;
    double leg_height_m = 0.70;          ///< hip-to-ankle height of the stance [m]
    double start_s = 1.0;                ///< double support before the first step [s]
    double end_s = 1.5;                  ///< double support after the last step [s]
    // the ZMP preview controller: Kajita's weights; a 2.0 s window (his 1.6 s leaves 21 mm of ZMP
    // error on the cart-table where the walk stops, 2.0 s 9 mm: tests/control/test_preview_control.cpp)
    double preview_s = 2.0, q_error = 1.0, r_jerk = 1e-6, sample_s = 0.005;
    // the stabilizer (control/walking_stabilizer.h; the scenario's stabilizer_gain,
    // stabilizer_time_s, stabilizer_com_gain, stabilizer_com_time_s); both gains 0 = open loop
    StabilizerGains stabilizer;
    /// Walking commands in place of `steps` and `step_length_m` (empty: those); the robot still
    /// starts and stops in place, its feet side by side.
    std::vector<WalkCommand> commands;
    FootstepMode footsteps = FootstepMode::Fixed;  ///< motion.footsteps
    AdaptiveStepSettings adaptive;                 ///< motion.adaptive (footsteps: adaptive)
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const GroundWalkingParams& p);

/// One swing: `left` foot moves from `from` to `to` over [lift_s, touchdown_s], and turns from
/// heading `from_yaw` to `to_yaw` (about +z, 0 facing +x).
struct Footstep {
    bool left = false;
    Eigen::Vector2d from = Eigen::Vector2d::Zero(), to = Eigen::Vector2d::Zero();
    double lift_s = 0, touchdown_s = 0;
    double from_yaw = 0, to_yaw = 0;  ///< [rad]
};

struct FootstepPlan {
    std::vector<Footstep> steps;
    Eigen::Vector2d left_start, right_start;  ///< ankles in plan at t = 0
    double left_start_yaw = 0, right_start_yaw = 0;  ///< their headings [rad]
    double end_s = 0;                          ///< the motion's end (standing again)
    double sole_center_x_m = 0;               ///< the sole centre ahead of the ankle, in the foot's heading
    /// Where the ZMP reference starts (the standing robot's mass centre in plan; planFootsteps
    /// sets it between the sole centres).
    Eigen::Vector2d zmp_start = Eigen::Vector2d::Zero();
};

/// The steps of the header for feet starting at `left_start`, `right_start` (ankles, in plan);
/// the lateral width is params.step_width_m or the start's. With params.commands, the footsteps
/// they give: step k of the commands lands its foot at P_k ± width/2 (left +), where the midline
/// P_k has moved by half the first step's (forward_m, sideways_m) and by each later step's whole;
/// the first foot is the left one if the first command moves left, else the right, and a last
/// step brings the other foot alongside. A command's turn turns the midline's heading ψ, and
/// its moves are taken in the heading halfway through each step's turn; a foot lands turned to
/// ψ_k with its sole centre at S_k ± R(ψ_k)·(0, width/2), S_k the soles' midline (P_k plus the
/// sole centre's offset ahead of the ankle at the start's heading: a turn in place turns about
/// the sole centres' midpoint). The first foot is the one on the side turned to, if the
/// first command turns. Throws std::invalid_argument if two feet would come closer sideways
/// (in the new foot's heading) than 0.08 m: a crossing.
FootstepPlan planFootsteps(const GroundWalkingParams& p, const Eigen::Vector2d& left_start,
                           const Eigen::Vector2d& right_start, double sole_center_x_m);

/// The ankle of one foot in plan and its height above its stance height at time t; the swing
/// moves in plan along a quintic smoothstep and lifts by foot_lift·64·s³(1 − s)³, so the foot
/// leaves and lands with zero velocity and acceleration.
Eigen::Vector3d footAt(const FootstepPlan& plan, bool left, double t, double foot_lift_m);

/// The foot's heading at time t [rad]: turned along the swing by the same quintic smoothstep.
double footYawAt(const FootstepPlan& plan, bool left, double t);

/// The pelvis's heading the plan asks at time t: the mean of the feet's [rad].
double pelvisYawAt(const FootstepPlan& plan, double t);

/// The sole centre of a foot whose ankle is at `ankle` (plan) with heading `yaw`.
Eigen::Vector2d soleCentre(const FootstepPlan& plan, const Eigen::Vector2d& ankle, double yaw);

/// Where the plan ends standing: the sole centres' midpoint and mean heading at plan.end_s.
WalkEnd planEnd(const FootstepPlan& plan);

/// Whether the plan has this foot on the ground at time t.
bool plannedContact(const FootstepPlan& plan, bool left, double t);

/// Each foot's share of the robot's weight the plan asks of it at time t ({left, right}, summing
/// to 1): all of it on the stance foot in single support; in double support the split that puts
/// the two sole centres' combined centre of pressure at the ZMP reference's projection onto the
/// line between them (clamped to [0, 1]). Continuous in t, as the ZMP reference is: at each
/// lift-off and touchdown the reference sits on the stance sole's centre.
std::array<double, 2> supportShares(const FootstepPlan& plan, double t);

/// The ZMP reference: from plan.zmp_start to the first stance sole over the initial double
/// support, at the stance sole's centre in single support, along a quintic smoothstep from one
/// stance sole to the next in double support, and to the middle of the final stance over the
/// first half of the final double support. C² in time.
Eigen::Vector2d zmpReference(const FootstepPlan& plan, double t);

}  // namespace hydroleg
