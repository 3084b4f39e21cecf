// Walking that reacts (motion.footsteps: adaptive; issue 33). The walk of ground_walking.h, with
// its footsteps, its step timing, its mass-centre plan and its swing paths changed online from
// what the robot senses — the believed mass centre, the sole sensors' contacts and the believed
// feet — never from the simulator's truth.
//
// Each control cycle of a single support (motion.adaptive.cycle_s) the DCM ξ = c + ċ/ω is taken
// from the believed mass centre c and its low-passed rate ċ, and compared with the plan's, the
// stabilizer's pelvis shift included. What the ankles cannot hold (beyond a dead band per axis)
// goes to the QP of step_adjustment.h, which picks the swing foot's landing and the swing's
// remaining time within the leg's reach, a least step width and the timing bounds. An answer
// that moves the landing or the touchdown by more than the thresholds is applied:
//   - the swing foot is re-aimed and re-timed along its way (swing_path.h);
//   - every later footstep moves with it and every later time shifts;
//   - the ZMP reference follows from the new footsteps, and the preview controller is run again
//     from the believed mass centre's state; the pelvis joins the new plan over blend_s, its
//     position and velocity continuous.
// A swing foot whose sole senses contact past touchdown_phase lands there: its footstep is where
// it is, the ground is where the believed foot says, and the plan's later times shift to the
// sensed touchdown. A foot not in contact at its planned touchdown is lowered on at
// reach_down_mps, down to reach_down_m. The ground found under the new stance foot sets the
// pelvis's height over the next double support and swing.
//
// The plan's samples are computed ahead as they are needed (and again after a change), so the
// walk's cost is the fixed walk's plus a QP of five unknowns a cycle.
#pragma once

#include "hydroleg/control/preview_control.h"
#include "hydroleg/motion/ground_walking.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/motion/swing_path.h"
#include "hydroleg/motion/walk_plan.h"
#include "hydroleg/motion/walking_pattern.h"

#include <vector>

namespace hydroleg {


class AdaptiveWalkingMotion final : public Motion {
public:
    /// As GroundWalkingMotion; `params.footsteps` is Adaptive.
    AdaptiveWalkingMotion(const GroundWalkingParams& params, const LegGeometry& left, const LegGeometry& right,
                          double sole_center_x_m, const Eigen::Vector3d& pelvis_start, double gravity_mps2,
                          const MassCentreFn& mass_centre);

    JointTargets targets(double t) const override;
    void observe(double t, const MotionFeedback& in, MotionAnnotation& out) const override;
    bool openLoop() const override { return false; }
    bool readsMassCentre() const override { return true; }
    bool zmpOnFoundFloor() const override { return true; }
    std::optional<PlannedMotion> planned(double t, const JointTargets& now) const override;
    std::optional<FootstepStats> footstepStats() const override { return stats_; }
    std::optional<WalkEnd> commandedEnd() const override { return planEnd(initial_); }  ///< before any adaptation

    const FootstepPlan& plan() const { return plan_; }     ///< as adapted so far
    const FootstepPlan& initialPlan() const { return initial_; }
    Eigen::Vector2d comPlan(double t) const;
    Eigen::Vector3d pelvisPlan(double t) const;
    /// A foot's ankle in plan and its height above the floor the walk started on, at time t.
    Eigen::Vector3d footAt(bool left, double t) const;
    double omega() const { return omega_; }

private:
    struct StepState {
        SwingPath path;
        double ground_from = 0;  ///< the floor height it lifts from [m]
        bool landed = false;     ///< a sensed touchdown
        double land_t = 0, land_z = 0, ground = 0;
        double settle_s = 0;  ///< how long it takes from land_z onto ground [s]
        Eigen::Vector2d land_xy = Eigen::Vector2d::Zero();
        bool reaching = false, reach_limit = false;  ///< lowered on since reach_t; all the way
        double reach_t = 0, waited_t = 0;
        double contact_since = -1;  ///< an early contact's start, while it lasts
        double tilt_weight_at_land = 0;  ///< the swing's tilt weight sin(π·phase) when it landed
    };
    struct Blend {  ///< the pelvis's way onto a replanned path
        double t0 = -1e9;
        Eigen::Vector2d d = Eigen::Vector2d::Zero(), v = Eigen::Vector2d::Zero();
    };
    struct Rise {  ///< the pelvis height's move to a new stance's floor
        double t0 = 0, from = 0, to = 0, duration = 1;
    };

    struct NominalFrame {  ///< the nominal walk as the plan now stands: moved and delayed
        int step = -1;
        Eigen::Vector2d shift = Eigen::Vector2d::Zero();
        double delay_s = 0;
    };
    void nominalWalk(const Eigen::Vector2d& c0);
    Eigen::Vector2d nominalDcm(double t) const;  ///< the walk planned at the start
    NominalFrame nominalFrame(double t) const;
    Eigen::Vector2d nominalDcmNow(double t) const;
    JointTargets anglesFor(const Eigen::Vector3d& pelvis, double t) const;
    JointTargets anglesAt(double t, const Eigen::Vector2d& shift) const;
    int swingIndex(bool left, double t) const;  ///< the foot's latest step lifted by t, or −1
    double pelvisHeight(double t) const;
    /// How much of swing_tilt_share a step's leg takes at t: sin(π·phase) in its swing, and after
    /// an early landing what it had then, let go over swing_tilt_fade_s.
    double tiltWeight(const StepState& st, double t) const;
    /// The swinging legs' angles re-aimed under the believed tilt (swing_tilt_share), the pelvis at P
    void undoTilt(double t, const Eigen::Vector3d& P, JointTargets& q) const;
    double standingGround(bool left, double t) const;
    double footYaw(bool left, double t) const;  ///< the foot's heading: turned along its path's phase [rad]
    WalkHeadings headingsAt(double t) const;     ///< the feet's, and the pelvis's (their mean)  ///< the floor under a standing foot [m]
    /// The mass centre commanded: the cart's plan plus the blend onto it, and its rate.
    Eigen::Vector2d commandedCom(double t, Eigen::Vector2d* rate = nullptr) const;
    /// The mass centre's offset from the plan while it joins a replanned one, and its rate.
    Eigen::Vector2d blendOffset(double t, Eigen::Vector2d* rate) const;
    void extendPlan(int k) const;               ///< samples up to k + 3
    void addSample() const;
    void pelvisSample(int k) const;
    void comState(double t, Eigen::Vector2d& c, Eigen::Vector2d& v) const;
    void replan(double t) const;
    void adjust(double t) const;
    void sense(double t, const MotionFeedback& in) const;
    void land(int i, double t, const MotionFeedback& in) const;
    void moveLater(int i, const Eigen::Vector2d& delta, double dt) const;
    void track(int i) const;
    /// Whether the plan reaches every pose from t until `until` (sampled every 20 ms).
    bool reachable(double t, double until) const;
    struct Snapshot;
    Snapshot save() const;
    void restore(Snapshot&& s) const;

    GroundWalkingParams p_;
    LegGeometry left_, right_;
    Eigen::Vector3d pelvis_start_;
    MassCentreFn mass_centre_;
    double com_height_ = 0, omega_ = 0, reach_m_ = 0;
    CartTable cart_;
    PreviewGains gains_;
    FootstepPlan initial_;
    std::vector<Eigen::Vector3d> nominal_x_, nominal_y_;  ///< its cart states per sample

    mutable FootstepPlan plan_;
    mutable std::vector<StepState> steps_;
    mutable std::vector<Eigen::Vector3d> cx_, cy_;  ///< cart states per sample
    mutable std::vector<double> ux_, uy_;           ///< their jerks
    mutable std::vector<Eigen::Vector2d> ref_;      ///< the ZMP reference per sample
    mutable std::vector<Eigen::Vector2d> pelvis_xy_;  ///< the pelvis less the mass centre, per sample
    mutable Eigen::Vector2d pelvis_offset_ = Eigen::Vector2d::Zero();  ///< pelvis − mass centre, last sample
    mutable Blend blend_;
    mutable Rise rise_;
    mutable WalkingStabilizer stabilizer_;
    mutable double last_t_ = -1e9, last_qp_t_ = -1e9;
    mutable bool have_com_ = false;
    mutable Eigen::Matrix3d tilt_ = Eigen::Matrix3d::Identity();  ///< the believed pelvis's roll and pitch, shared (swing_tilt_share)
    mutable Eigen::Vector2d com_ = Eigen::Vector2d::Zero(), com_rate_ = Eigen::Vector2d::Zero();
    /// The believed mass centre's position and rate less the plan's (the stabilizer's shift
    /// counted in), and their slow parts (a low-pass over bias_s): the rest is the disturbance.
    mutable Eigen::Vector2d dev_c_ = Eigen::Vector2d::Zero(), dev_v_ = Eigen::Vector2d::Zero();
    mutable Eigen::Vector2d bias_c_ = Eigen::Vector2d::Zero(), bias_v_ = Eigen::Vector2d::Zero();
    /// The believed DCM less the nominal walk's, its slow part taken out (the step QP's input)
    mutable Eigen::Vector2d dcm_error_ = Eigen::Vector2d::Zero(), dcm_bias_ = Eigen::Vector2d::Zero();
    mutable std::array<double, 2> ankle_rest_z_{0, 0};  ///< the believed ankles' height standing
    mutable FootstepStats stats_;
};

}  // namespace hydroleg
