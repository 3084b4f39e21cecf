#include "hydroleg/motion/adaptive_walking.h"

#include "hydroleg/motion/step_adjustment.h"
#include "hydroleg/motion/walk_plan.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

namespace {

constexpr double kTouchdownMarginS = 0.03;  ///< a sensed touchdown this close to the plan's is on time

/// x with the band [−w, w] taken out, per axis.
Eigen::Vector2d deadBand(const Eigen::Vector2d& x, const Eigen::Vector2d& w) {
    Eigen::Vector2d out;
    for (int i = 0; i < 2; ++i) out[i] = std::copysign(std::max(std::abs(x[i]) - w[i], 0.0), x[i]);
    return out;
}

}  // namespace

AdaptiveWalkingMotion::AdaptiveWalkingMotion(const GroundWalkingParams& params, const LegGeometry& left,
                                             const LegGeometry& right, double sole_center_x,
                                             const Eigen::Vector3d& pelvis_start, double g,
                                             const MassCentreFn& mass_centre)
    : p_(params),
      left_(left),
      right_(right),
      pelvis_start_(pelvis_start),
      mass_centre_(mass_centre),
      stabilizer_(params.stabilizer) {
    const Eigen::Vector2d l0 = (pelvis_start + left.hip_in_pelvis).head<2>();
    const Eigen::Vector2d r0 = (pelvis_start + right.hip_in_pelvis).head<2>();
    plan_ = planFootsteps(p_, l0, r0, sole_center_x);
    steps_.resize(plan_.steps.size());
    for (std::size_t i = 0; i < plan_.steps.size(); ++i) track(int(i));
    const Eigen::Vector3d c0 = mass_centre(anglesFor(pelvis_start, 0.0), pelvis_start, headingsAt(0.0).pelvis);
    plan_.zmp_start = c0.head<2>();
    initial_ = plan_;
    com_height_ = c0.z();
    omega_ = std::sqrt(g / com_height_);
    // the leg's reach: hip to ankle at 97 % of the leg's length, at the stance's height; the
    // feet's distance is at most twice it (the pelvis between them)
    const double leg = 0.97 * (left.thigh_m + left.shank_m);
    reach_m_ = 2 * std::sqrt(std::max(leg * leg - p_.leg_height_m * p_.leg_height_m, 0.0));
    cart_ = cartTable(com_height_, g, p_.sample_s);
    const int preview = std::max(1, int(std::lround(p_.preview_s / p_.sample_s)));
    gains_ = previewGains(cart_, p_.q_error, p_.r_jerk, preview);
    nominalWalk(c0.head<2>());
    cx_ = {Eigen::Vector3d(c0.x(), 0, 0)};
    cy_ = {Eigen::Vector3d(c0.y(), 0, 0)};
    pelvis_offset_ = pelvis_start.head<2>() - c0.head<2>();
    pelvis_xy_.clear();
    pelvisSample(0);
    extendPlan(0);
}

void AdaptiveWalkingMotion::nominalWalk(const Eigen::Vector2d& c0) {
    // the walk as planned at the start, whole: the DCM the step QP measures the robot against
    const int preview = int(gains_.f.size());
    const int n = int(std::ceil(initial_.end_s / p_.sample_s)) + 2;
    std::vector<double> rx(n + preview), ry(n + preview);
    for (int k = 0; k < n + preview; ++k) {
        const Eigen::Vector2d r = zmpReference(initial_, k * p_.sample_s);
        rx[k] = r.x(), ry[k] = r.y();
    }
    rx[0] = c0.x(), ry[0] = c0.y();
    nominal_x_ = planCartTable(cart_, gains_, rx);
    nominal_y_ = planCartTable(cart_, gains_, ry);
    nominal_x_.resize(n + 1);
    nominal_y_.resize(n + 1);
}

Eigen::Vector2d AdaptiveWalkingMotion::nominalDcm(double t) const {
    const double T = p_.sample_s;
    const int n = int(nominal_x_.size()) - 1;
    const int k = std::clamp(int(std::floor(std::max(t, 0.0) / T)), 0, n - 1);
    const double s = std::clamp(t - k * T, 0.0, T) / T;  // linear between the samples' states
    auto at = [&](const std::vector<Eigen::Vector3d>& x) {
        const Eigen::Vector3d y = (1 - s) * x[k] + s * x[k + 1];
        return y(0) + y(1) / omega_;
    };
    return {at(nominal_x_), at(nominal_y_)};
}

AdaptiveWalkingMotion::NominalFrame AdaptiveWalkingMotion::nominalFrame(double t) const {
    // the nominal walk moved with the stance foot and delayed with the current step
    NominalFrame f;
    int j = -1;
    for (std::size_t i = 0; i < plan_.steps.size(); ++i)
        if (plan_.steps[i].lift_s < t) j = int(i);
    if (j < 0) return f;
    f.step = j;
    f.delay_s = plan_.steps[j].lift_s - initial_.steps[j].lift_s;
    for (int k = j - 1; k >= 0; --k)
        if (plan_.steps[k].left != plan_.steps[j].left) {  // the stance foot's last step
            f.shift = plan_.steps[k].to - initial_.steps[k].to;
            break;
        }
    return f;
}

Eigen::Vector2d AdaptiveWalkingMotion::nominalDcmNow(double t) const {
    const NominalFrame f = nominalFrame(t);
    return nominalDcm(t - f.delay_s) + f.shift + stabilizer_.shift();
}

struct AdaptiveWalkingMotion::Snapshot {
    FootstepPlan plan;
    std::vector<StepState> steps;
    std::vector<Eigen::Vector3d> cx, cy;
    std::vector<double> ux, uy;
    std::vector<Eigen::Vector2d> ref, pelvis_xy;
    Eigen::Vector2d pelvis_offset;
    Blend blend;
};

AdaptiveWalkingMotion::Snapshot AdaptiveWalkingMotion::save() const {
    return Snapshot{plan_, steps_, cx_, cy_, ux_, uy_, ref_, pelvis_xy_, pelvis_offset_, blend_};
}

void AdaptiveWalkingMotion::restore(Snapshot&& s) const {
    plan_ = std::move(s.plan);
    steps_ = std::move(s.steps);
    cx_ = std::move(s.cx), cy_ = std::move(s.cy);
    ux_ = std::move(s.ux), uy_ = std::move(s.uy);
    ref_ = std::move(s.ref), pelvis_xy_ = std::move(s.pelvis_xy);
    pelvis_offset_ = s.pelvis_offset;
    blend_ = s.blend;
}

bool AdaptiveWalkingMotion::reachable(double t, double until) const {
    for (double u = t; u <= until; u += 0.02)
        if (!anglesAt(u, stabilizer_.shift()).reachable()) return false;
    return true;
}

void AdaptiveWalkingMotion::track(int i) const {
    const Footstep& s = plan_.steps[i];
    steps_[i].path = SwingPath(s.from, s.to, s.lift_s, s.touchdown_s);
}

// ---- the plan's samples ------------------------------------------------------------------------

void AdaptiveWalkingMotion::extendPlan(int k) const {
    constexpr int kChunk = 100;  // 0.5 s at the shipped 5 ms: one preview sum per new sample
    if (int(cx_.size()) > k + 3) return;
    const int until = k + 3 + kChunk;
    while (int(cx_.size()) <= until) addSample();
}

void AdaptiveWalkingMotion::addSample() const {
    const int k = int(cx_.size()) - 1;  // the last state; the jerk u_k takes it to x_k+1
    if (int(pelvis_xy_.size()) <= k) pelvisSample(k);
    const int n = int(gains_.f.size());
    while (int(ref_.size()) <= k + n) ref_.push_back(zmpReference(plan_, double(ref_.size()) * p_.sample_s));
    double sx = 0, sy = 0;
    for (int j = 1; j <= n; ++j) {
        sx += gains_.f[j - 1] * ref_[k + j].x();
        sy += gains_.f[j - 1] * ref_[k + j].y();
    }
    const double ux = -gains_.K.dot(cx_[k]) + sx, uy = -gains_.K.dot(cy_[k]) + sy;
    ux_.resize(k + 1);
    uy_.resize(k + 1);
    ux_[k] = ux;
    uy_[k] = uy;
    cx_.push_back(cart_.A * cx_[k] + cart_.B * ux);
    cy_.push_back(cart_.A * cy_[k] + cart_.B * uy);
    pelvisSample(k + 1);
}

void AdaptiveWalkingMotion::pelvisSample(int k) const {
    // the pelvis that puts the multibody mass centre on the plan: P ← P + (c_plan − c(P))
    const double t = k * p_.sample_s;
    const Eigen::Vector2d target = Eigen::Vector2d(cx_[k](0), cy_[k](0)) + blendOffset(t, nullptr);
    Eigen::Vector2d P = target + pelvis_offset_;
    const double z = pelvis_start_.z() + pelvisHeight(t);
    for (int it = 0; it < 3; ++it) {
        const Eigen::Vector3d pel(P.x(), P.y(), z);
        P += target - mass_centre_(anglesFor(pel, t), pel, headingsAt(t).pelvis).head<2>();
    }
    pelvis_offset_ = P - target;
    pelvis_xy_.resize(k + 1);
    pelvis_xy_[k] = P;
}

void AdaptiveWalkingMotion::comState(double t, Eigen::Vector2d& c, Eigen::Vector2d& v) const {
    const double T = p_.sample_s;
    const int k = std::max(0, int(std::floor(std::max(t, 0.0) / T)));
    extendPlan(k);
    const double s = std::clamp(t - k * T, 0.0, T);
    auto pos = [&](const Eigen::Vector3d& x, double u) { return x(0) + x(1) * s + x(2) * s * s / 2 + u * s * s * s / 6; };
    auto vel = [&](const Eigen::Vector3d& x, double u) { return x(1) + x(2) * s + u * s * s / 2; };
    c = {pos(cx_[k], ux_[k]), pos(cy_[k], uy_[k])};
    v = {vel(cx_[k], ux_[k]), vel(cy_[k], uy_[k])};
}

Eigen::Vector2d AdaptiveWalkingMotion::comPlan(double t) const {
    Eigen::Vector2d c, v;
    comState(t, c, v);
    return c;
}

Eigen::Vector3d AdaptiveWalkingMotion::pelvisPlan(double t) const {
    extendPlan(int(std::floor(std::max(t, 0.0) / p_.sample_s)));
    const Eigen::Vector2d xy = hermiteThroughSamples(pelvis_xy_, p_.sample_s, t);
    return {xy.x(), xy.y(), pelvis_start_.z() + pelvisHeight(t)};
}

Eigen::Vector2d AdaptiveWalkingMotion::commandedCom(double t, Eigen::Vector2d* rate) const {
    Eigen::Vector2d c, v, blend_rate;
    comState(t, c, v);
    const Eigen::Vector2d blend = blendOffset(t, &blend_rate);
    if (rate) *rate = v + blend_rate;
    return c + blend;
}

Eigen::Vector2d AdaptiveWalkingMotion::blendOffset(double t, Eigen::Vector2d* rate) const {
    const double since = t - blend_.t0, B = p_.adaptive.blend_s;
    if (rate) rate->setZero();
    if (!(since >= 0 && since < B)) return Eigen::Vector2d::Zero();
    const double x = since / B, w = 1 - smoothstep5(x);
    const Eigen::Vector2d d = blend_.d + blend_.v * since;
    if (rate) *rate = blend_.v * w - d * (30 * x * x * (1 - x) * (1 - x) / B);  // d/dt of d·w
    return d * w;
}

double AdaptiveWalkingMotion::pelvisHeight(double t) const {
    return rise_.from + (rise_.to - rise_.from) * smoothstep5((t - rise_.t0) / rise_.duration);
}

void AdaptiveWalkingMotion::replan(double t) const {
    // The cart restarts at the sample k at or before t, from the plan's state plus the
    // disturbance the robot senses (the believed mass centre's error, its slow part taken out).
    // The commanded mass centre joins the new plan over blend_s from there, its position and
    // velocity continuous, and the pelvis samples from k on are computed for it.
    const double T = p_.sample_s;
    const int k = std::max(0, int(std::floor(t / T)));
    const double tk = k * T;
    Eigen::Vector2d before_v;
    const Eigen::Vector2d before = commandedCom(tk, &before_v);
    Eigen::Vector2d c, v;
    comState(t, c, v);
    c += p_.adaptive.replan_gain * (dev_c_ - bias_c_);
    v += p_.adaptive.replan_gain * (dev_v_ - bias_v_);
    const double back = t - tk;
    const Eigen::Vector3d ax = cx_[k], ay = cy_[k];
    cx_.resize(k + 1);
    cy_.resize(k + 1);
    cx_[k] = Eigen::Vector3d(c.x() - v.x() * back, v.x(), ax(2));
    cy_[k] = Eigen::Vector3d(c.y() - v.y() * back, v.y(), ay(2));
    ux_.resize(k);
    uy_.resize(k);
    ref_.resize(std::min<std::size_t>(ref_.size(), k + 1));
    const Eigen::Vector2d after(cx_[k](0), cy_[k](0)), after_v(cx_[k](1), cy_[k](1));
    blend_ = Blend{tk, before - after, before_v - after_v};
    pelvis_offset_ = pelvis_xy_[k] - before;
    pelvis_xy_.resize(k);
    pelvisSample(k);
    extendPlan(k);
}

// ---- the feet ----------------------------------------------------------------------------------

int AdaptiveWalkingMotion::swingIndex(bool left, double t) const {
    int found = -1;
    for (std::size_t i = 0; i < plan_.steps.size(); ++i)
        if (plan_.steps[i].left == left && plan_.steps[i].lift_s < t) found = int(i);
    return found;
}

Eigen::Vector3d AdaptiveWalkingMotion::footAt(bool left, double t) const {
    const int i = swingIndex(left, t);
    if (i < 0) {
        const Eigen::Vector2d xy = left ? plan_.left_start : plan_.right_start;
        return {xy.x(), xy.y(), 0.0};
    }
    const StepState& st = steps_[i];
    if (st.landed && t >= st.land_t) {
        const double z = st.land_z + (st.ground - st.land_z) * smoothstep5((t - st.land_t) / st.settle_s);
        return {st.land_xy.x(), st.land_xy.y(), z};
    }
    const double td = st.path.touchdown();
    if (t < td) {
        const double s = st.path.phase(t);
        const Eigen::Vector2d xy = st.path.xy(s);
        return {xy.x(), xy.y(), st.ground_from + SwingPath::height(s, p_.foot_lift_m)};
    }
    // past the planned touchdown without a sensed contact (once sense() has found it late):
    // lowered on, to a limit; a time ahead is planned as if it lands
    const Eigen::Vector2d xy = st.path.landing();
    const double late = t - st.reach_t;
    const double down = st.reaching && late > 0 ? std::min(p_.adaptive.reach_down_mps * late, p_.adaptive.reach_down_m) : 0.0;
    return {xy.x(), xy.y(), st.ground_from - down};
}

double AdaptiveWalkingMotion::footYaw(bool left, double t) const {
    const int i = swingIndex(left, t);
    if (i < 0) return left ? plan_.left_start_yaw : plan_.right_start_yaw;
    const Footstep& s = plan_.steps[i];
    const StepState& st = steps_[i];
    if ((st.landed && t >= st.land_t) || t >= st.path.touchdown()) return s.to_yaw;
    return s.from_yaw + smoothstep5(st.path.phase(t)) * (s.to_yaw - s.from_yaw);  // along the path's phase
}

WalkHeadings AdaptiveWalkingMotion::headingsAt(double t) const { return feetHeadings(footYaw(true, t), footYaw(false, t)); }

double AdaptiveWalkingMotion::standingGround(bool left, double t) const {
    const int i = swingIndex(left, t);
    return i < 0 ? 0.0 : (steps_[i].landed ? steps_[i].ground : steps_[i].ground_from);
}

JointTargets AdaptiveWalkingMotion::anglesFor(const Eigen::Vector3d& pelvis, double t) const {
    return walkingLegAngles(left_, right_, p_.leg_height_m, pelvis, footAt(true, t), footAt(false, t),
                            pelvis.z() - pelvis_start_.z(), headingsAt(t));
}

JointTargets AdaptiveWalkingMotion::anglesAt(double t, const Eigen::Vector2d& shift) const {
    Eigen::Vector3d P = pelvisPlan(t);
    P.head<2>() += shift;
    return anglesFor(P, t);
}

JointTargets AdaptiveWalkingMotion::targets(double t) const {
    if (!(p_.adaptive.swing_tilt_share > 0)) return anglesAt(std::max(t, 0.0), stabilizer_.shift());
    t = std::max(t, 0.0);
    Eigen::Vector3d P = pelvisPlan(t);  // anglesAt's pelvis, kept for the swing legs' second look
    P.head<2>() += stabilizer_.shift();
    JointTargets q = anglesFor(P, t);
    undoTilt(t, P, q);
    return q;
}

double AdaptiveWalkingMotion::tiltWeight(const StepState& st, double t) const {
    if (st.landed) {  // what it had at an early landing, let go of smoothly
        const double f = (t - st.land_t) / p_.adaptive.swing_tilt_fade_s;
        return f >= 1 ? 0.0 : st.tilt_weight_at_land * (1 - smoothstep5(std::max(f, 0.0)));
    }
    // all of the share at mid-swing, none at lift-off and touchdown: the targets stay continuous
    if (t < st.path.lift() || t >= st.path.touchdown()) return 0.0;
    return std::sin(M_PI * st.path.phase(t));
}

void AdaptiveWalkingMotion::undoTilt(double t, const Eigen::Vector3d& P, JointTargets& q) const {
    const WalkHeadings h = headingsAt(t);
    for (const bool left : {true, false}) {
        const int i = swingIndex(left, t);
        if (i < 0) continue;
        const double weight = tiltWeight(steps_[i], t);
        if (!(weight > 0)) continue;
        const Eigen::Matrix3d tilt = tiltOf(tilt_, p_.adaptive.swing_tilt_share * weight);
        const LegIkResult ik = walkingLegAngle(left ? left_ : right_, p_.leg_height_m, P, footAt(left, t),
                                               P.z() - pelvis_start_.z(), h.pelvis, left ? h.left : h.right, &tilt);
        if (!ik.reachable) continue;  // the level pelvis's angles stand
        for (int j = 0; j < kJointsPerLeg; ++j) q.q[(left ? 0 : kJointsPerLeg) + j] = ik.q[j];
    }
}

std::optional<PlannedMotion> AdaptiveWalkingMotion::planned(double t, const JointTargets& now) const {
    const Eigen::Vector2d shift = stabilizer_.shift();
    // the feed-forward is the plan's: its differences are taken about the plan's own angles, not
    // the tilt-corrected targets (a tick's correction over ±1 ms would read as an acceleration)
    const JointTargets own = p_.adaptive.swing_tilt_share > 0 ? anglesAt(std::max(t, 0.0), shift) : now;
    return plannedByDifferences(t, own, supportShares(plan_, std::max(t, 0.0)),
                                [&](double u) { return anglesAt(u, shift); }, [&](double u) { return pelvisPlan(u); });
}

// ---- what the robot senses ---------------------------------------------------------------------

void AdaptiveWalkingMotion::observe(double t, const MotionFeedback& in, MotionAnnotation& out) const {
    tilt_ = in.pelvis_orientation;
    const Eigen::Vector2d ref = zmpReference(plan_, std::max(t, 0.0));
    out.zmp_ref_x = ref.x();
    out.zmp_ref_y = ref.y();
    const double dt = last_t_ > -1e8 ? t - last_t_ : 0.0;
    last_t_ = t;
    // the believed mass centre's rate, a first-order low-pass of its difference
    if (have_com_ && dt > 0) {
        const double a = 1 - std::exp(-dt / p_.adaptive.rate_filter_s);
        com_rate_ += a * ((in.com_world - com_) / dt - com_rate_);
    }
    com_ = in.com_world;
    have_com_ = true;
    if (t <= 0) {  // standing: the ankles' height over the floor they stand on
        ankle_rest_z_ = in.ankle_z;
        return;
    }
    Eigen::Vector2d c, v;
    comState(t, c, v);
    if (stabilizer_.active() && in.zmp_valid && dt > 0) stabilizer_.update(dt, ref - in.zmp_world, c - in.com_world);
    // the error from the plan, not from the blend onto it: a replan takes it in once
    dev_c_ = com_ - (c + stabilizer_.shift());
    dev_v_ = com_rate_ - v;
    const Eigen::Vector2d dcm_error = com_ + com_rate_ / omega_ - nominalDcmNow(t);
    if (dt > 0) {
        const double b = 1 - std::exp(-dt / p_.adaptive.bias_s);
        bias_c_ += b * (dev_c_ - bias_c_);
        bias_v_ += b * (dev_v_ - bias_v_);
        dcm_bias_ += b * (dcm_error - dcm_bias_);
    }
    dcm_error_ = dcm_error - dcm_bias_;
    sense(t, in);
    if (t - last_qp_t_ >= p_.adaptive.cycle_s - 1e-9) {
        last_qp_t_ = t;
        adjust(t);
    }
}

void AdaptiveWalkingMotion::sense(double t, const MotionFeedback& in) const {
    for (bool left : {true, false}) {
        const int i = swingIndex(left, t);
        if (i < 0) continue;
        StepState& st = steps_[i];
        if (st.landed) continue;
        const double td = st.path.touchdown();
        if (t < td && st.path.phase(t) < p_.adaptive.touchdown_phase) continue;
        // a contact with the foot still meant to be clear of the floor is an early touchdown;
        // one in the last few millimetres waits for the plan's; from then on a loaded sole lands
        const int f = left ? 0 : 1;
        const bool high = t < td && footAt(left, t).z() - st.ground_from > p_.adaptive.early_clearance_m;
        if (!(high && in.contact[f])) st.contact_since = -1;  // a bounce, or none
        else if (st.contact_since < 0) st.contact_since = t;
        const bool early = high && in.contact[f] && t - st.contact_since >= p_.adaptive.early_confirm_s - 1e-9;
        if (early || (t >= td && in.sole_load_N[f] > p_.adaptive.touch_N)) {
            land(i, t, in);
        } else if (t >= td + p_.adaptive.late_after_s && !st.reaching) {
            st.reaching = true;  // late: lowered on from here, and the plan waits for it
            st.reach_t = st.waited_t = t;
            ++stats_.late_touchdowns;
        } else if (st.reaching && !st.reach_limit) {
            if (p_.adaptive.reach_down_mps * (t - st.reach_t) >= p_.adaptive.reach_down_m) {
                st.reach_limit = true;  // lowered all the way: it stays there, and the walk goes on
                ++stats_.reach_limits;
            } else if (t - st.waited_t >= p_.adaptive.cycle_s - 1e-9) {
                const double wait = t - st.waited_t;  // the later steps, the end and this touchdown
                st.waited_t = t;
                moveLater(i, Eigen::Vector2d::Zero(), wait);
                plan_.steps[i].touchdown_s += wait;
                replan(t);
            }
        }
    }
}

void AdaptiveWalkingMotion::land(int i, double t, const MotionFeedback& in) const {
    StepState& st = steps_[i];
    const Footstep& s = plan_.steps[i];
    const int foot = s.left ? 0 : 1;
    const Eigen::Vector3d where = footAt(s.left, t);
    st.tilt_weight_at_land = tiltWeight(st, t);  // before it counts as landed
    st.landed = true;
    st.land_t = t;
    st.land_xy = where.head<2>();
    st.land_z = where.z();
    // the floor under the believed foot, from the stance foot's by the legs' kinematics (the
    // believed heights drift; their difference does not)
    const int other = 1 - foot;
    st.ground = standingGround(!s.left, t) + (in.ankle_z[foot] - in.ankle_z[other]) -
                (ankle_rest_z_[foot] - ankle_rest_z_[other]);
    if (!p_.adaptive.follow_floor || std::abs(st.ground - st.ground_from) < p_.adaptive.floor_band_m)
        st.ground = st.ground_from;  // the same floor
    // pressed onto the floor found (or kept) no faster than settle_mps, in settle_s at least
    st.settle_s = std::max(p_.adaptive.settle_s, std::abs(st.ground - st.land_z) / p_.adaptive.settle_mps);
    // a new floor found (follow_floor) above where the sole was sent: the sole is up against it,
    // and its target rises with the pelvis, over the pelvis's rise below. Raised in settle_s
    // alone, the new stance leg was shortened by the floor's height in 50 ms, and on the 2° slope
    // the robot rolled onto the stance sole's outer edge and fell (docs/robustness.md)
    const double ds = p_.double_support_fraction * p_.step_period_s;
    const double rise_s = ds + 0.5 * (p_.step_period_s - ds);
    if (p_.adaptive.follow_floor && st.ground != st.ground_from && st.ground > st.land_z)
        st.settle_s = std::max(st.settle_s, rise_s);
    const double early = s.touchdown_s - t;  // > 0 early; late only past late_after_s
    const Eigen::Vector2d moved = st.land_xy - s.to;
    // on time, where planned, on the floor it left: the plan stands. Not for a late foot: the
    // plan's pelvis was computed for it lowered on further, and is computed again from here
    if (early <= kTouchdownMarginS && moved.norm() < p_.adaptive.step_threshold_m &&
        st.ground == st.ground_from && !st.reaching)
        return;
    // early: the double support starts now and lasts until the next lift-off as planned (a
    // late foot's plan has waited for it already); the later footsteps move with this one
    if (early > kTouchdownMarginS) {
        ++stats_.early_touchdowns;
        plan_.steps[i].touchdown_s = t;
    }
    plan_.steps[i].to = st.land_xy;
    moveLater(i, moved, 0.0);
    // the next stance's pelvis height: the floor found, over the double support and half a swing
    const double now = pelvisHeight(t);
    rise_ = Rise{t, now, st.ground, rise_s};
    for (std::size_t j = i + 1; j < steps_.size(); ++j)
        if (plan_.steps[j].left == s.left) {
            steps_[j].ground_from = st.ground;
            break;
        }
    replan(t);
}

void AdaptiveWalkingMotion::moveLater(int i, const Eigen::Vector2d& delta, double dt) const {
    // Every later landing moves by delta, and so does every later step's start but the other
    // foot's first: that foot lifts from where it stands, and lands where it is planned to.
    const bool left = plan_.steps[i].left;
    bool other_lifted = false;  // the other foot's first later step is behind
    for (std::size_t j = i + 1; j < plan_.steps.size(); ++j) {
        Footstep& s = plan_.steps[j];
        s.to += delta;
        if (s.left == left || other_lifted) s.from += delta;
        if (s.left != left) other_lifted = true;
        s.lift_s += dt;
        s.touchdown_s += dt;
        track(int(j));
    }
    plan_.end_s += dt;
}

void AdaptiveWalkingMotion::adjust(double t) const {
    int i = -1;
    for (bool left : {true, false}) {
        const int j = swingIndex(left, t);
        if (j >= 0 && !steps_[j].landed && t < steps_[j].path.touchdown()) i = j;
    }
    if (i < 0) return;  // double support
    StepState& st = steps_[i];
    Footstep& s = plan_.steps[i];
    if (st.path.phase(t) >= p_.adaptive.freeze_phase) return;
    const AdaptiveStepSettings& a = p_.adaptive;
    // The QP is taken in the stance foot's heading (its box is the foot's), about the plan's
    // origin: its cost is isotropic, so the turn changes nothing but the box; unturned, the
    // rotation is exactly the identity.
    const double heading = footYaw(!s.left, t);
    const Eigen::Matrix2d R = Eigen::Rotation2Dd(heading).toRotationMatrix();
    const auto local = [&](const Eigen::Vector2d& x) -> Eigen::Vector2d { return R.transpose() * x; };
    const Eigen::Vector2d sole = R * Eigen::Vector2d(plan_.sole_center_x_m, 0);
    const Eigen::Vector3d stance_ankle = footAt(!s.left, t);
    const Eigen::Vector2d p = stance_ankle.head<2>() + sole;
    // against the nominal walk, moved with the stance foot and delayed with this step: its
    // landing, its touchdown and its DCM, and what the robot's DCM does beyond the dead band
    // (the band in the stance foot's axes)
    const NominalFrame f = nominalFrame(t);
    const Eigen::Vector2d xi_ref = nominalDcm(t - f.delay_s) + f.shift + stabilizer_.shift();
    const double remaining = initial_.steps[i].touchdown_s + f.delay_s - t;
    if (remaining <= 0) return;
    const double damp = std::exp(omega_ * (std::min(remaining, a.horizon_s) - remaining));  // e^(ω·min(T, h)) / e^(ωT)
    const Eigen::Vector2d excess = deadBand(local(dcm_error_), a.dcm_deadband_m);
    StepAdjustmentInput q;
    q.omega = omega_;
    q.dcm = local(xi_ref) + damp * excess;
    q.stance = local(p);
    q.step_nominal = local(initial_.steps[i].to + f.shift + sole);
    q.remaining_nominal_s = remaining;
    q.offset_nominal = q.stance + (local(xi_ref) - q.stance) * std::exp(omega_ * remaining) - q.step_nominal;
    const double side = s.left ? 1 : -1;
    const double fwd = std::min(a.max_forward_m, reach_m_), back = std::min(a.max_backward_m, reach_m_);
    // the least width, or the plan's own where it steps closer (a side step's inner foot)
    const Eigen::Vector2d& ps = q.stance;
    const double w_lo = std::min(a.min_width_m, std::abs(q.step_nominal.y() - ps.y())), w_hi = std::min(a.max_width_m, reach_m_ + std::abs(left_.hip_in_pelvis.y() - right_.hip_in_pelvis.y()));
    q.step_lo = Eigen::Vector2d(ps.x() - back, side > 0 ? ps.y() + w_lo : ps.y() - w_hi);
    q.step_hi = Eigen::Vector2d(ps.x() + fwd, side > 0 ? ps.y() + w_hi : ps.y() - w_lo);
    q.remaining_min_s = std::max(a.min_remaining_s, s.lift_s + a.min_swing_s - t);
    q.remaining_max_s = std::max(q.remaining_min_s, s.lift_s + a.max_swing_s - t);
    q.weights = a.weights;
    StepAdjustment r = adjustStep(q);
    r.step = R * r.step;  // back in plan
    ++stats_.qp_solves;
    if (r.status != QpStatus::Solved) {  // the stated fall-back: the plan as it was
        ++stats_.qp_failures;
        return;
    }
    const Eigen::Vector2d du = r.step - (st.path.landing() + sole);  // from the plan as it stands
    const double dT = r.remaining_s - (st.path.touchdown() - t);
    if (du.lpNorm<Eigen::Infinity>() < a.step_threshold_m && std::abs(dT) < a.timing_threshold_s) return;
    Snapshot before = save();
    st.path.reaim(t, du);
    st.path.retime(t, r.remaining_s);
    s.to = st.path.landing();
    s.touchdown_s = st.path.touchdown();
    moveLater(i, du, dT);
    replan(t);
    // the stated fall-back for an answer the legs cannot follow: the plan as it was
    const double next_lift = std::size_t(i + 1) < plan_.steps.size() ? plan_.steps[i + 1].lift_s : plan_.end_s;
    if (!reachable(t, next_lift + 0.3)) {
        restore(std::move(before));
        ++stats_.rejected;
        return;
    }
    ++stats_.adjustments;
    const Footstep& first = initial_.steps[i];
    stats_.max_step_shift_m = std::max(stats_.max_step_shift_m, (s.to - first.to).norm());
    stats_.max_timing_shift_s = std::max(stats_.max_timing_shift_s, std::abs(s.touchdown_s - first.touchdown_s));
}

}  // namespace hydroleg
