#include "hydroleg/motion/zmp_motion.h"

#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

PelvisStepMotion::PelvisStepMotion(const PelvisStepParams& p, const LegGeometry& left,
                                   const LegGeometry& right)
    : p_(p), left_(left), right_(right) {
    requireParam(std::isfinite(p.step_y_m) && std::abs(p.step_y_m) <= 0.1, "pelvis step", "step_y_m", p.step_y_m, "must be within ±0.1 m");
    requireParam(p.transition_s > 0, "pelvis step", "transition_s", p.transition_s, "must be > 0");
}

double PelvisStepMotion::pelvisY(double t) const {
    return p_.step_y_m * smoothstep5((t - p_.start_s) / p_.transition_s);
}

JointTargets PelvisStepMotion::targets(double t) const {
    return pelvisOffsetAngles(left_, right_, p_.leg_height_m, {0, pelvisY(std::max(t, 0.0)), 0});
}

double zmpReference(const ZmpControlParams& p, double t) {
    double ref = 0;
    for (const ZmpReferenceStep& s : p.reference) {
        if (t < s.time_s) break;
        const double x = p.transition_s > 0 ? smoothstep5((t - s.time_s) / p.transition_s) : 1.0;
        ref = ref + x * (s.zmp_y_m - ref);
        if (x < 1) break;  // still moving towards this step's value
    }
    return ref;
}

std::vector<ZmpStepStats> zmpStepReport(const ZmpControlParams& p, const std::vector<double>& t,
                                        const std::vector<double>& zmp, double end_s) {
    std::vector<ZmpStepStats> out;
    double from = 0;
    for (size_t i = 0; i < p.reference.size(); ++i) {
        ZmpStepStats st;
        st.time_s = p.reference[i].time_s;
        st.from_m = from;
        st.to_m = p.reference[i].zmp_y_m;
        const double t_end = i + 1 < p.reference.size() ? p.reference[i + 1].time_s : end_s;
        const double sign = st.to_m >= st.from_m ? 1.0 : -1.0;
        double lo = 1e9, hi = -1e9, sum_abs = 0, sum = 0;
        for (size_t k = 0; k < t.size(); ++k) {
            if (!std::isfinite(zmp[k])) continue;
            if (t[k] >= st.time_s && t[k] < st.time_s + 0.5)
                st.opposite_swing_m = std::max(st.opposite_swing_m, -sign * (zmp[k] - st.from_m));
            if (t[k] >= t_end - 1.0 && t[k] < t_end && t[k] >= st.time_s) {
                const double e = zmp[k] - zmpReference(p, t[k]);
                sum_abs += std::abs(e);
                sum += e;
                lo = std::min(lo, zmp[k]);
                hi = std::max(hi, zmp[k]);
                ++st.samples;
            }
        }
        if (st.samples) {
            st.mean_abs_error_m = sum_abs / st.samples;
            st.bias_m = sum / st.samples;
            st.peak_to_peak_m = hi - lo;
        }
        out.push_back(st);
        from = st.to_m;
    }
    return out;
}

ZmpControlMotion::ZmpControlMotion(const ZmpControlParams& p, const PendulumParams& plant,
                                   double tick_s, const LegGeometry& left, const LegGeometry& right)
    : p_(p), left_(left), right_(right), ctl_(plant, p.design, tick_s) {}

void ZmpControlMotion::observe(double t, const MotionFeedback& in, MotionAnnotation& out) const {
    if (t >= 0 && in.zmp_valid) {
        const double y = ctl_.update(in.zmp_y, zmpReference(p_, t));
        y_ = std::clamp(y, -p_.max_pelvis_offset_m, p_.max_pelvis_offset_m);
    }
    out.pelvis_cmd_y = y_;
    out.zmp_y_ref = zmpReference(p_, std::max(t, 0.0));
    out.est_lean = ctl_.estimate()(0);
    out.est_lean_rate = ctl_.estimate()(1);
}

JointTargets ZmpControlMotion::targets(double) const {
    return pelvisOffsetAngles(left_, right_, p_.leg_height_m, {0, y_, 0});  // the commanded offset
}

}  // namespace hydroleg
