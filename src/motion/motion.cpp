#include "hydroleg/motion/motion.h"

#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydroleg {

void validate(const WalkingGaitParams& p) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "walking gait", field, v, rule);
    };
    require(std::isfinite(p.step_period_s) && p.step_period_s > 0, "step_period_s", p.step_period_s,
            "must be > 0");
    require(std::isfinite(p.step_length_m) && p.step_length_m >= 0 && p.step_length_m <= 0.6,
            "step_length_m", p.step_length_m, "must be in [0, 0.6]");
    require(std::isfinite(p.foot_lift_m) && p.foot_lift_m >= 0 && p.foot_lift_m <= 0.2,
            "foot_lift_m", p.foot_lift_m, "must be in [0, 0.2]");
    require(std::isfinite(p.double_support_fraction) && p.double_support_fraction >= 0 &&
                p.double_support_fraction < 0.9,
            "double_support_fraction", p.double_support_fraction, "must be in [0, 0.9)");
    require(std::isfinite(p.leg_height_m) && p.leg_height_m > 0.3 && p.leg_height_m < 0.76,
            "leg_height_m", p.leg_height_m, "must be in (0.3, 0.76)");
    require(std::isfinite(p.lateral_sway_m) && std::abs(p.lateral_sway_m) <= 0.1,
            "lateral_sway_m", p.lateral_sway_m, "must be in [-0.1, 0.1]");
    require(std::isfinite(p.pelvis_yaw_rad) && std::abs(p.pelvis_yaw_rad) <= 0.3,
            "pelvis_yaw_rad", p.pelvis_yaw_rad, "must be in [-0.3, 0.3]");
    require(std::isfinite(p.ramp_s) && p.ramp_s >= 0, "ramp_s", p.ramp_s, "must be >= 0");
    require(std::isfinite(p.ankle_yaw_share) && p.ankle_yaw_share >= 0 && p.ankle_yaw_share <= 1,
            "ankle_yaw_share", p.ankle_yaw_share, "must be in [0, 1]");
}

double rampedPhaseTime(double t, double ramp_s) {
    if (t <= 0) return 0.0;
    if (ramp_s <= 0) return t;
    if (t >= ramp_s) return t - 0.5 * ramp_s;
    // ∫ smoothstep5(x) dx over [0, x] = 2.5x⁴ − 3x⁵ + x⁶
    const double x = t / ramp_s;
    return ramp_s * x * x * x * x * (2.5 - 3.0 * x + x * x);
}

double quinticHermite(double s, double p0, double v0, double p1, double v1) {
    const double s2 = s * s, s3 = s2 * s, s4 = s3 * s, s5 = s4 * s;
    const double h0 = 1 - 10 * s3 + 15 * s4 - 6 * s5;
    const double h1 = s - 6 * s3 + 8 * s4 - 3 * s5;
    const double h4 = -4 * s3 + 7 * s4 - 3 * s5;
    const double h5 = 10 * s3 - 15 * s4 + 6 * s5;
    return h0 * p0 + h1 * v0 + h4 * v1 + h5 * p1;
}


WalkingGait::WalkingGait(const WalkingGaitParams& params, double hip_half_width_m)
    : p_(params), half_width_(hip_half_width_m) {
    validate(p_);
}

FootPose WalkingGait::footAt(double tau, bool left) const {
    const double T = p_.step_period_s, d = p_.double_support_fraction;
    const double v = p_.step_length_m / T;             // walking speed [m/s]
    const double X = 0.5 * p_.step_length_m * (1 + d);  // stance foot travels from +X to −X
    const double stance = T * (1 + d), swing = T * (1 - d);
    // Each foot's own phase: the left lands at τ = 0, the right one step later.
    double local = std::fmod(tau + (left ? 0.0 : T), 2 * T);
    if (local < 0) local += 2 * T;
    double x = 0, z = -p_.leg_height_m;
    if (local < stance) {
        x = X - v * local;
    } else {
        const double s = (local - stance) / swing;
        x = quinticHermite(s, -X, -v * swing, X, -v * swing);
        // Lift: 64 s³(1−s)³ peaks at 1 for s = ½ with zero rate and acceleration at both ends.
        const double b = s * (1 - s);
        z += p_.foot_lift_m * 64 * b * b * b;
    }
    // The pelvis sways over the single-support foot (the left's is centred at τ = T(1+d)/2) and
    // turns with the swinging leg; seen from the pelvis, the feet move the opposite way.
    const double sway = p_.lateral_sway_m * std::cos(M_PI * (tau - 0.5 * T * (1 + d)) / T);
    const double yaw = p_.pelvis_yaw_rad * std::sin(M_PI * tau / T);
    const Eigen::Vector3d p_ground(x, (left ? half_width_ : -half_width_) - sway, z);
    FootPose out;
    out.R = rotZ(-yaw);
    out.ankle = out.R * p_ground;
    return out;
}

FeetPoses WalkingGait::feet(double t) const {
    const double tau = rampedPhaseTime(t, p_.ramp_s);
    return {footAt(tau, true), footAt(tau, false)};
}

WalkingGaitMotion::WalkingGaitMotion(const WalkingGaitParams& params, const LegGeometry& left,
                                     const LegGeometry& right)
    : gait_(params, 0.5 * (left.hip_in_pelvis.y() - right.hip_in_pelvis.y())),
      left_(left),
      right_(right) {}

JointTargets WalkingGaitMotion::anglesAt(double t) const {
    const FeetPoses f = gait_.feet(t);
    // The gait's feet are relative to the pelvis centre; the IK's hip sits where the model puts it.
    FootPose l = f.left, r = f.right;
    l.ankle += Eigen::Vector3d(left_.hip_in_pelvis.x(), 0, left_.hip_in_pelvis.z());
    r.ankle += Eigen::Vector3d(right_.hip_in_pelvis.x(), 0, right_.hip_in_pelvis.z());
    // The foot's heading relative to the pelvis is shared between ankle and hip yaw.
    const double share = gait_.params().ankle_yaw_share;
    const auto heading = [](const FootPose& f) { return std::atan2(f.R(1, 0), f.R(0, 0)); };
    const LegIkResult ql = legInverseKinematics(left_, l, share * heading(l));
    const LegIkResult qr = legInverseKinematics(right_, r, share * heading(r));
    JointTargets out;
    for (int i = 0; i < kJointsPerLeg; ++i) {
        out.q[i] = ql.q[i];
        out.q[kJointsPerLeg + i] = qr.q[i];
    }
    out.left_reachable = ql.reachable;
    out.right_reachable = qr.reachable;
    return out;
}

const char* JointTargets::unreachableLegs() const {
    if (!left_reachable && !right_reachable) return "left and right legs";
    if (!left_reachable) return "left leg";
    if (!right_reachable) return "right leg";
    return "";
}

void checkReachable(const Motion& motion, double duration_s, double step_s) {
    const long n = static_cast<long>(std::ceil(duration_s / step_s - 1e-9));
    for (long k = 0; k <= n; ++k) {
        const double t = std::min(k * step_s, duration_s);
        const JointTargets q = motion.targets(t);
        if (!q.reachable()) {
            std::ostringstream msg;
            msg << "the pose at motion time " << t << " s is out of reach of the " << q.unreachableLegs()
                << " (the IK would straighten or fold the knee): lower leg_height_m or the motion's amplitude";
            throw std::invalid_argument(msg.str());
        }
    }
}

JointTargets WalkingGaitMotion::targets(double t) const { return anglesAt(std::max(t, 0.0)); }

void validate(const PelvisMotionParams& p) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "pelvis motion", field, v, rule);
    };
    require(std::isfinite(p.peak_to_peak_m) && p.peak_to_peak_m >= 0 && p.peak_to_peak_m <= 0.3,
            "peak_to_peak_m", p.peak_to_peak_m, "must be in [0, 0.3]");
    require(std::isfinite(p.frequency_hz) && p.frequency_hz > 0 && p.frequency_hz <= 5,
            "frequency_hz", p.frequency_hz, "must be in (0, 5]");
    require(std::isfinite(p.leg_height_m) && p.leg_height_m > 0.4 && p.leg_height_m < 0.76,
            "leg_height_m", p.leg_height_m, "must be in (0.4, 0.76)");
    require(std::isfinite(p.ramp_s) && p.ramp_s >= 0, "ramp_s", p.ramp_s, "must be >= 0");
}

double smoothstep5(double x) {
    if (x <= 0) return 0.0;
    if (x >= 1) return 1.0;
    return x * x * x * (10 - 15 * x + 6 * x * x);
}

PelvisMotion::PelvisMotion(const PelvisMotionParams& params, const LegGeometry& left,
                           const LegGeometry& right)
    : p_(params), left_(left), right_(right) {
    validate(p_);
}

Eigen::Vector3d PelvisMotion::pelvisOffset(double t) const {
    if (t <= 0) return Eigen::Vector3d::Zero();
    const double envelope = p_.ramp_s > 0 ? smoothstep5(t / p_.ramp_s) : 1.0;
    const double a = envelope * 0.5 * p_.peak_to_peak_m * std::sin(2 * M_PI * p_.frequency_hz * t);
    return p_.type == PelvisMotionType::UpDown ? Eigen::Vector3d(0, 0, a) : Eigen::Vector3d(0, a, 0);
}

JointTargets pelvisOffsetAngles(const LegGeometry& left, const LegGeometry& right,
                                double leg_height_m, const Eigen::Vector3d& offset) {
    // Each ankle stays below its hip's start position, leg_height_m down; the pelvis keeps its
    // orientation, so seen from the pelvis the feet move by −offset.
    JointTargets out;
    int base = 0;
    for (const LegGeometry* g : {&left, &right}) {
        FootPose f;
        f.ankle = g->hip_in_pelvis + Eigen::Vector3d(0, 0, -leg_height_m) - offset;
        const LegIkResult ik = legInverseKinematics(*g, f);
        for (int i = 0; i < kJointsPerLeg; ++i) out.q[base + i] = ik.q[i];
        (g == &left ? out.left_reachable : out.right_reachable) = ik.reachable;
        base += kJointsPerLeg;
    }
    return out;
}

JointTargets PelvisMotion::anglesAt(double t) const {
    return pelvisOffsetAngles(left_, right_, p_.leg_height_m, pelvisOffset(t));
}

JointTargets PelvisMotion::targets(double t) const { return anglesAt(std::max(t, 0.0)); }

}  // namespace hydroleg
