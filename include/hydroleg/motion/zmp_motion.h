// The motions of the ZMP experiments (paper IV.D), on the ground over feet that stay put:
//  - pelvis_step: a small smooth lateral pelvis step, open loop — the identification input for
//    the pendulum's spring (`hydroleg zmp-identify`);
//  - zmp_control: the pelvis's lateral offset comes from the ZMP controller (zmp_pendulum.h),
//    which reads the measured ZMP at every tick and follows a reference ZMP profile.
#pragma once

#include "hydroleg/motion/motion.h"
#include "hydroleg/control/zmp_pendulum.h"

#include <vector>

namespace hydroleg {

struct PelvisStepParams {
    double step_y_m = 0.01;      ///< lateral pelvis step [m], left +
    double start_s = 0.5;        ///< motion time the step begins [s]
    double transition_s = 0.05;  ///< quintic smoothstep length [s]
    double leg_height_m = 0.70;
};

class PelvisStepMotion final : public Motion {
public:
    PelvisStepMotion(const PelvisStepParams& p, const LegGeometry& left, const LegGeometry& right);
    double pelvisY(double t) const;
    JointTargets targets(double t) const override;
    void observe(double t, const MotionFeedback&, MotionAnnotation& out) const override {
        out.pelvis_cmd_y = pelvisY(t);
    }
    bool annotates() const override { return true; }

private:
    PelvisStepParams p_;
    LegGeometry left_, right_;
};

struct ZmpReferenceStep {
    double time_s = 0;   ///< motion time the reference starts moving to the new value [s]
    double zmp_y_m = 0;  ///< the new reference ZMP y, ZMP frame [m]
};

struct ZmpControlParams {
    double leg_height_m = 0.70;
    std::vector<ZmpReferenceStep> reference;  ///< in time order; the reference starts at 0
    double transition_s = 0;                  ///< 0: steps; > 0: quintic shifts of this length
    double max_pelvis_offset_m = 0.08;        ///< the command is clamped here
    ZmpControllerDesign design;
};

/// The reference ZMP y at motion time t.
double zmpReference(const ZmpControlParams& p, double t);

/// How the measured ZMP followed one reference step (paper Fig. 10's measures).
struct ZmpStepStats {
    double time_s = 0;        ///< motion time of the step [s]
    double from_m = 0, to_m = 0;
    double mean_abs_error_m = 0;  ///< mean |p − p_ref| over the last second before the next step
    double bias_m = 0;            ///< mean (p − p_ref) over that second
    double peak_to_peak_m = 0;    ///< of p over that second
    double opposite_swing_m = 0;  ///< largest move of p away from the new reference, first 0.5 s
    int samples = 0;
};

/// Per reference step, from the ZMP samples (motion time t, measured p, NaN skipped); a step's
/// window ends at the next step or at `end_s`.
std::vector<ZmpStepStats> zmpStepReport(const ZmpControlParams& p, const std::vector<double>& t,
                                        const std::vector<double>& zmp, double end_s);

class ZmpControlMotion final : public Motion {
public:
    ZmpControlMotion(const ZmpControlParams& p, const PendulumParams& plant, double tick_s,
                     const LegGeometry& left, const LegGeometry& right);
    void observe(double t, const MotionFeedback& in, MotionAnnotation& out) const override;
    bool annotates() const override { return true; }
    bool openLoop() const override { return false; }  // the pelvis follows the measured ZMP
    JointTargets targets(double t) const override;
    const ZmpController& controller() const { return ctl_; }

private:
    ZmpControlParams p_;
    LegGeometry left_, right_;
    mutable ZmpController ctl_;
    mutable double y_ = 0;  ///< commanded pelvis offset until the next tick
};

}  // namespace hydroleg
