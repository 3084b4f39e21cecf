#include "hydroleg/motion/ground_walking.h"

#include "hydroleg/motion/walk_plan.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace hydroleg {

namespace {
/// "left" if the left leg is out of reach, else "right" (the walk names the first it meets).
const char* firstUnreachableLeg(const JointTargets& q) { return q.left_reachable ? "right" : "left"; }
}  // namespace

GroundWalkingMotion::GroundWalkingMotion(const GroundWalkingParams& params, const LegGeometry& left,
                                         const LegGeometry& right, double sole_center_x,
                                         const Eigen::Vector3d& pelvis_start, double g,
                                         const MassCentreFn& mass_centre)
    : p_(params),
      left_(left),
      right_(right),
      pelvis_start_(pelvis_start),
      stabilizer_(params.stabilizer) {
    const Eigen::Vector2d l0 = (pelvis_start + left.hip_in_pelvis).head<2>();
    const Eigen::Vector2d r0 = (pelvis_start + right.hip_in_pelvis).head<2>();
    plan_ = planFootsteps(p_, l0, r0, sole_center_x);
    // the standing robot's mass centre: where the ZMP starts, and the cart-table's height
    const Eigen::Vector3d c0 = mass_centre(anglesFor(pelvis_start, 0.0), pelvis_start, pelvisYawAt(plan_, 0.0));
    plan_.zmp_start = c0.head<2>();
    com_height_ = c0.z();
    cart_ = cartTable(com_height_, g, p_.sample_s);
    const int preview = std::max(1, int(std::lround(p_.preview_s / p_.sample_s)));
    const PreviewGains gains = previewGains(cart_, p_.q_error, p_.r_jerk, preview);
    const int n = int(std::ceil(plan_.end_s / p_.sample_s)) + 2;
    std::vector<double> rx(n + preview), ry(n + preview);
    for (int k = 0; k < n + preview; ++k) {
        const Eigen::Vector2d r = zmpReference(plan_, k * p_.sample_s);
        rx[k] = r.x(), ry[k] = r.y();
    }
    auto run = [&](std::vector<double>& ref, std::vector<Eigen::Vector3d>& x, std::vector<double>& u) {
        x = planCartTable(cart_, gains, ref);
        x.resize(n + 1);
        u.assign(n, 0.0);
        for (int k = 0; k < n; ++k) {  // the jerk that took x_k to x_k+1 (B's last entry is T)
            u[k] = (x[k + 1](2) - x[k](2)) / p_.sample_s;
        }
    };
    run(rx, cx_, ux_);
    run(ry, cy_, uy_);
    // the pelvis that puts the multibody mass centre on the plan: P ← P + (c_plan − c(P))
    pelvis_xy_.resize(n + 1);
    Eigen::Vector2d offset = pelvis_start.head<2>() - c0.head<2>();
    for (int k = 0; k <= n; ++k) {
        const double t = k * p_.sample_s;
        const Eigen::Vector2d target(cx_[k](0), cy_[k](0));
        Eigen::Vector2d P = target + offset;
        for (int it = 0; it < 3; ++it) {
            const Eigen::Vector3d pel(P.x(), P.y(), pelvis_start.z());
            const JointTargets q = anglesFor(pel, t);
            if (!q.reachable()) {
                std::ostringstream msg;
                msg << "ground_walking: the " << firstUnreachableLeg(q) << " foot is out of reach at motion time " << t
                    << " s (pelvis at " << P.x() << ", " << P.y() << " m): shorten the steps or lower leg_height_m";
                throw std::invalid_argument(msg.str());
            }
            P += target - mass_centre(q, pel, pelvisYawAt(plan_, t)).head<2>();
        }
        offset = P - target;
        pelvis_xy_[k] = P;
    }
}

Eigen::Vector2d GroundWalkingMotion::comPlan(double t) const {
    const double T = p_.sample_s;
    const int n = int(ux_.size());
    const int k = std::clamp(int(std::floor(std::max(t, 0.0) / T)), 0, n - 1);
    const double s = std::clamp(t - k * T, 0.0, T);
    auto eval = [&](const Eigen::Vector3d& x, double u) {
        return x(0) + x(1) * s + x(2) * s * s / 2 + u * s * s * s / 6;  // the exact held-jerk arc
    };
    return {eval(cx_[k], ux_[k]), eval(cy_[k], uy_[k])};
}

Eigen::Vector3d GroundWalkingMotion::pelvisPlan(double t) const {
    const Eigen::Vector2d xy = hermiteThroughSamples(pelvis_xy_, p_.sample_s, t);
    return {xy.x(), xy.y(), pelvis_start_.z()};
}

JointTargets GroundWalkingMotion::anglesFor(const Eigen::Vector3d& pelvis, double t) const {
    return walkingLegAngles(left_, right_, p_.leg_height_m, pelvis, footAt(plan_, true, t, p_.foot_lift_m),
                            footAt(plan_, false, t, p_.foot_lift_m), 0.0, plannedHeadings(plan_, t));
}

JointTargets GroundWalkingMotion::anglesAt(double t, const Eigen::Vector2d& shift) const {
    Eigen::Vector3d P = pelvisPlan(t);
    P.head<2>() += shift;
    return anglesFor(P, t);
}

JointTargets GroundWalkingMotion::targets(double t) const {
    const Eigen::Vector2d shift = stabilizer_.shift();
    JointTargets out = anglesAt(std::max(t, 0.0), shift);
    if (!out.reachable()) {  // the flags are those of the angles at t itself
        std::ostringstream msg;
        msg << "ground_walking: the " << firstUnreachableLeg(out) << " foot is out of reach at motion time "
            << t << " s (the stabilizer's shift " << shift.x() << ", " << shift.y() << " m)";
        throw std::runtime_error(msg.str());
    }
    return out;
}

std::optional<PlannedMotion> GroundWalkingMotion::planned(double t, const JointTargets& now) const {
    // central differences of the plan over ±1 ms at the stabilizer's present shift (held: it is
    // low-passed; adding its rate moved the nominal walk's stance errors by under 3 %)
    const Eigen::Vector2d shift = stabilizer_.shift();
    return plannedByDifferences(t, now, supportShares(plan_, std::max(t, 0.0)),
                                [&](double u) { return anglesAt(u, shift); }, [&](double u) { return pelvisPlan(u); });
}

void GroundWalkingMotion::observe(double t, const MotionFeedback& in, MotionAnnotation& out) const {
    const Eigen::Vector2d ref = zmpRef(std::max(t, 0.0));
    out.zmp_ref_x = ref.x();
    out.zmp_ref_y = ref.y();
    if (t <= 0 || !stabilizer_.active()) return;
    const double dt = last_t_ > -1e8 ? t - last_t_ : 0.0;
    last_t_ = t;
    if (!in.zmp_valid || dt <= 0) return;
    // With the shipped negative ZMP gain the pelvis follows the measured ZMP where it runs past
    // the reference towards a sole's edge (the real robot's mass centre lags, then overshoots the
    // cart-table plan); found by trial, docs/walking.md
    stabilizer_.update(dt, ref - in.zmp_world, comPlan(t) - in.com_world);  // (t > 0 here: ref is zmpRef(t))
}

}  // namespace hydroleg
