// Desired motions: task-space trajectories of the feet relative to the pelvis, turned into
// desired joint angles by the leg IK.
//
// The walking gait (paper section IV.B) is written in the pelvis frame, as a pelvis-fixed
// in-air trial sees it: each stance foot slides backwards at the walking speed, each swing foot
// returns forwards along a quintic that matches the stance speed at lift-off and touch-down,
// and the feet sway laterally and turn about z as the pelvis would over the ground. Time runs
// through a smooth ramp (phase rate rising 0 → 1 as a quintic smoothstep over `ramp_s`), so the
// motion starts from rest with no velocity jump.
#pragma once

#include "hydroleg/motion/leg_ik.h"
#include "hydroleg/util/joints.h"

#include <array>
#include <limits>
#include <memory>
#include <optional>

namespace hydroleg {

/// Desired angles [rad] of all 14 joints (eq. 5 feeds back the angle error alone; desired
/// rates, two more IK solutions a tick, were 6 % of an in-air run and read by nothing).
struct JointTargets {
    std::array<double, kNumJoints> q{};
    bool left_reachable = true, right_reachable = true;  ///< false: that leg's IK clamped its knee

    bool reachable() const { return left_reachable && right_reachable; }
    /// "left leg", "right leg", "left and right legs", or "" when both reach.
    const char* unreachableLegs() const;
};

/// Left and right ankle-frame poses in the pelvis frame.
struct FeetPoses {
    FootPose left, right;
};

struct WalkingGaitParams {
    double step_period_s = 1.0;            ///< time per step [s] (paper: 1 s)
    double step_length_m = 0.25;           ///< step length [m] (paper: 0.25 m)
    double foot_lift_m = 0.04;             ///< swing-foot clearance at mid-swing [m]
    double double_support_fraction = 0.2;  ///< share of each step with both feet down [-]
    double leg_height_m = 0.70;            ///< hip-to-ankle height during stance [m]
    double lateral_sway_m = 0.03;          ///< amplitude of the pelvis sway over the feet [m]
    double pelvis_yaw_rad = 0.04;          ///< amplitude of the pelvis turn about z [rad]
    double ramp_s = 0.5;                   ///< duration of the start-up phase ramp [s]
    double ankle_yaw_share = 0.5;  ///< share of each foot's heading taken by the ankle yaw [-]
};

/// Throws std::invalid_argument naming the field if a parameter is out of range.
void validate(const WalkingGaitParams& p);

/// Phase time of a smooth start: τ(t) with τ'(0) = 0, τ'(t ≥ ramp) = 1, C² continuous.
double rampedPhaseTime(double t, double ramp_s);

/// Quintic Hermite on s ∈ [0, 1] from (p0, v0) to (p1, v1) with zero end accelerations;
/// velocities are per unit s.
double quinticHermite(double s, double p0, double v0, double p1, double v1);

class WalkingGait {
public:
    WalkingGait(const WalkingGaitParams& params, double hip_half_width_m);
    /// Feet relative to the pelvis at motion time t (t = 0 is the start of the motion).
    FeetPoses feet(double t) const;
    const WalkingGaitParams& params() const { return p_; }

private:
    FootPose footAt(double phase_time, bool left) const;
    WalkingGaitParams p_;
    double half_width_;
};

/// What a feedback motion sees of the robot at a tick: what the robot believes from its own
/// sensors and base-state estimate (stack/believed_state.h), never the simulator's truth.
struct MotionFeedback {
    bool zmp_valid = false;
    double zmp_y = 0;  ///< the sole sensors' ZMP y in the ZMP frame [m]
    Eigen::Vector2d zmp_world = Eigen::Vector2d::Zero();  ///< that ZMP in the estimated world x, y [m]
    /// The mass centre in the estimated world x, y [m] (only for a motion that readsMassCentre())
    Eigen::Vector2d com_world = Eigen::Vector2d::Zero();
    /// On the ground: each sole on the ground by its sensor (left, right), and each believed
    /// ankle's height in the estimated world [m].
    std::array<bool, 2> contact{false, false};
    std::array<double, 2> sole_load_N{0, 0};  ///< each sole sensor's normal load [N]
    std::array<double, 2> ankle_z{0, 0};
    /// The estimated pelvis orientation (pelvis → world; level without an estimate)
    Eigen::Matrix3d pelvis_orientation = Eigen::Matrix3d::Identity();
};

/// What the adaptation did over a walk (summary.json's "footsteps").
struct FootstepStats {
    int qp_solves = 0;         ///< QPs solved (one each control cycle of single support)
    int qp_failures = 0;       ///< QPs without an answer: the plan was kept
    int adjustments = 0;       ///< answers applied (landing or timing moved)
    int rejected = 0;          ///< answers not applied: the plan would have asked for a pose out of reach
    int early_touchdowns = 0;  ///< contacts sensed over 30 ms before the planned touchdown
    int late_touchdowns = 0;   ///< soles not loaded late_after_s after it (lowered on)
    int reach_limits = 0;      ///< feet lowered to reach_down_m without a contact
    double max_step_shift_m = 0;    ///< the largest move of a landing from its plan at the start
    double max_timing_shift_s = 0;  ///< the largest move of a touchdown from its plan at the start
};

/// Where a walk is commanded to end standing: its soles' midpoint and their mean heading.
struct WalkEnd {
    Eigen::Vector2d feet_midpoint_m = Eigen::Vector2d::Zero();  ///< the sole centres' midpoint [m]
    double heading_deg = 0;                                     ///< [deg]
};

/// What a feedback motion reports back for the log (NaN where it has nothing to say).
struct MotionAnnotation {
    double pelvis_cmd_y = std::numeric_limits<double>::quiet_NaN();   ///< commanded pelvis offset [m]
    double zmp_y_ref = std::numeric_limits<double>::quiet_NaN();      ///< reference ZMP y [m]
    double est_lean = std::numeric_limits<double>::quiet_NaN();       ///< observer's lean φ̂ [rad]
    double est_lean_rate = std::numeric_limits<double>::quiet_NaN();  ///< observer's φ̂̇ [rad/s]
    double zmp_ref_x = std::numeric_limits<double>::quiet_NaN();      ///< walking: reference ZMP, world [m]
    double zmp_ref_y = std::numeric_limits<double>::quiet_NaN();
};

/// A planned motion's rates, accelerations and ground support at one time, for the feed-forward
/// (controller.feedforward): the joints' planned rates and accelerations, the pelvis origin's
/// planned acceleration (world) and each foot's share of the robot's weight.
struct PlannedMotion {
    std::array<double, kNumJoints> rate{}, accel{};  ///< [rad/s], [rad/s²]
    Eigen::Vector3d pelvis_accel = Eigen::Vector3d::Zero();  ///< [m/s²]
    std::array<double, 2> share{0.5, 0.5};  ///< left, right; they sum to 1
};

/// Anything that gives desired joint targets over time.
class Motion {
public:
    virtual ~Motion() = default;
    /// Targets at motion time t (t ≤ 0 holds the start posture).
    virtual JointTargets targets(double t) const = 0;
    /// Called at every tick before targets(t) with what was measured; feedback motions (ZMP
    /// control) update their state here. The default motion is open loop.
    virtual void observe(double /*t*/, const MotionFeedback& /*in*/, MotionAnnotation& /*out*/) const {}
    /// Whether observe() annotates (the CSV then gains pelvis_cmd_y, zmp_y_ref, est_lean_*).
    virtual bool annotates() const { return false; }
    /// Whether targets(t) depends on time alone (then its poses can be checked before a run).
    virtual bool openLoop() const { return true; }
    /// Whether observe() reads MotionFeedback::com_world (evaluating it costs a realization of
    /// the controller's model a tick, so only a motion that reads it gets it).
    virtual bool readsMassCentre() const { return false; }
    /// Whether the ZMP it is fed is taken on the floor each sole was found on at its touchdown
    /// (a walk that meets steps and slopes), else on the start's floor, z = 0.
    virtual bool zmpOnFoundFloor() const { return false; }
    /// The plan's rates, accelerations and support at motion time t, for motions that plan them
    /// (walking); `now` is what targets(t) returned this tick.
    virtual std::optional<PlannedMotion> planned(double /*t*/, const JointTargets& /*now*/) const {
        return std::nullopt;
    }
    /// What an adapting walk changed of its plan (motion.footsteps: adaptive), else nothing.
    virtual std::optional<FootstepStats> footstepStats() const { return std::nullopt; }
    /// Where a walk's footsteps, as commanded before it starts, end (ground walking), else nothing.
    virtual std::optional<WalkEnd> commandedEnd() const { return std::nullopt; }
};

/// The first motion time in [0, duration_s], sampled every step_s (and at duration_s), at which
/// an open-loop motion asks for a pose out of the legs' reach; throws std::invalid_argument
/// naming the time and the leg. The caller turns it into bad input (exit 2) before the run.
void checkReachable(const Motion& motion, double duration_s, double step_s);

/// Joint angles that put the pelvis at `offset` from its start, level, over ankles
/// that stay `leg_height_m` below the hips' start positions.
JointTargets pelvisOffsetAngles(const LegGeometry& left, const LegGeometry& right,
                                double leg_height_m, const Eigen::Vector3d& offset);

/// A feet trajectory through the leg IK (t < 0 holds the start).
class WalkingGaitMotion final : public Motion {
public:
    WalkingGaitMotion(const WalkingGaitParams& params, const LegGeometry& left,
                      const LegGeometry& right);
    JointTargets targets(double t) const override;
    const WalkingGait& gait() const { return gait_; }

private:
    JointTargets anglesAt(double t) const;
    WalkingGait gait_;
    LegGeometry left_, right_;
};

/// Pelvis motions over feet that stay put (paper IV.C): the pelvis moves in task space, the
/// feet keep their place on the ground, the joints follow from the leg IK.
enum class PelvisMotionType { UpDown, SideToSide };

struct PelvisMotionParams {
    PelvisMotionType type = PelvisMotionType::UpDown;
    double peak_to_peak_m = 0.08;  ///< amplitude, peak to peak [m]
    double frequency_hz = 0.5;     ///< [Hz]
    double leg_height_m = 0.70;    ///< hip-to-ankle height of the stance [m]
    double ramp_s = 1.0;           ///< the amplitude rises 0 → 1 as a quintic smoothstep [s]
};

void validate(const PelvisMotionParams& p);

/// Quintic smoothstep 10x³ − 15x⁴ + 6x⁵ on [0, 1], 0 before and 1 after.
double smoothstep5(double x);

class PelvisMotion final : public Motion {
public:
    PelvisMotion(const PelvisMotionParams& params, const LegGeometry& left, const LegGeometry& right);
    /// Desired pelvis displacement from its start at motion time t [m].
    Eigen::Vector3d pelvisOffset(double t) const;
    JointTargets targets(double t) const override;
    const PelvisMotionParams& params() const { return p_; }

private:
    JointTargets anglesAt(double t) const;
    PelvisMotionParams p_;
    LegGeometry left_, right_;
};

}  // namespace hydroleg
