#include "hydroleg/motion/walking_pattern.h"

#include "hydroleg/motion/motion.h"
#include "hydroleg/util/validation.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace hydroleg {

void validate(const GroundWalkingParams& p) {
    const auto require = [](bool ok, const char* field, double v, const char* rule) {
        requireParam(ok, "ground_walking", field, v, rule);
    };
    require(p.steps >= 1 && p.steps <= 1000, "steps", p.steps, "must be 1 … 1000");
    require(std::isfinite(p.step_length_m) && p.step_length_m >= 0 && p.step_length_m <= 0.6,
            "step_length_m", p.step_length_m, "must be 0 … 0.6");
    require(std::isfinite(p.step_period_s) && p.step_period_s >= 0.3 && p.step_period_s <= 10,
            "step_period_s", p.step_period_s, "must be 0.3 … 10");
    require(std::isfinite(p.double_support_fraction) && p.double_support_fraction > 0 &&
                p.double_support_fraction < 1,
            "double_support_fraction", p.double_support_fraction, "must be in (0, 1)");
    if (p.step_width_m)
        require(std::isfinite(*p.step_width_m) && *p.step_width_m >= 0.05 && *p.step_width_m <= 0.6,
                "step_width_m", *p.step_width_m, "must be 0.05 … 0.6");
    require(std::isfinite(p.foot_lift_m) && p.foot_lift_m >= 0 && p.foot_lift_m <= 0.2,
            "foot_lift_m", p.foot_lift_m, "must be 0 … 0.2");
    require(p.start_s >= 0.2 && p.end_s >= 0.2, "start_s", p.start_s, "start_s and end_s must be ≥ 0.2");
    require(p.preview_s > 0 && p.sample_s > 0 && p.sample_s <= 0.05 && p.q_error > 0 && p.r_jerk > 0,
            "preview_s", p.preview_s, "preview_s, sample_s (≤ 0.05), q_error and r_jerk must be > 0");
}

namespace {

/// The footsteps of walking commands (planFootsteps' header), feet at `plan`'s starts.
void commandedSteps(const GroundWalkingParams& p, double half_width, FootstepPlan& plan) {
    constexpr double kLeastWidth = 0.08;  // [m]: closer is a crossing
    Eigen::Vector2d at[2] = {plan.left_start, plan.right_start};  // 0 left, 1 right
    double yaw_at[2] = {plan.left_start_yaw, plan.right_start_yaw};
    Eigen::Vector2d mid = 0.5 * (plan.left_start + plan.right_start);
    const double heading0 = 0.5 * (plan.left_start_yaw + plan.right_start_yaw);
    double heading = heading0;
    const WalkCommand& first = p.commands.front();
    bool left = first.turn_deg != 0 ? first.turn_deg > 0 : first.sideways_m > 0;
    const double swing = (1 - p.double_support_fraction) * p.step_period_s;
    int k = 0;
    const auto lateral = [](double yaw, double d) { return Eigen::Vector2d(-std::sin(yaw) * d, std::cos(yaw) * d); };
    auto step = [&]() {
        Footstep s;
        s.left = left;
        const int f = left ? 0 : 1;
        s.from = at[f];
        s.from_yaw = yaw_at[f];
        // the midline is the soles' (a turn in place turns about the sole centres' midpoint)
        const Eigen::Vector2d toe = plan.sole_center_x_m * (Eigen::Vector2d(std::cos(heading0), std::sin(heading0)) -
                                                            Eigen::Vector2d(std::cos(heading), std::sin(heading)));
        s.to = mid + lateral(heading, left ? half_width : -half_width) + toe;
        s.to_yaw = heading;
        s.lift_s = p.start_s + k * p.step_period_s;
        s.touchdown_s = s.lift_s + swing;
        // the other foot seen across from the new one, in the new foot's heading
        const Eigen::Vector2d across = left ? s.to - at[1] : at[0] - s.to;
        const double width = -std::sin(heading) * across.x() + std::cos(heading) * across.y();
        if (width < kLeastWidth)
            throw std::invalid_argument("ground_walking: commands: step " + std::to_string(k + 1) +
                                        " would bring the feet within 0.08 m sideways (a crossing): smaller sideways_m or turn_deg");
        at[f] = s.to;
        yaw_at[f] = s.to_yaw;
        plan.steps.push_back(s);
        left = !left;
        ++k;
    };
    for (const WalkCommand& c : p.commands)
        for (int i = 0; i < c.steps; ++i) {
            const double share = k == 0 ? 0.5 : 1.0;
            const double turn = share * c.turn_deg * M_PI / 180;
            const double halfway = heading + 0.5 * turn;
            const Eigen::Vector2d move(c.forward_m, c.sideways_m);
            mid += share * Eigen::Vector2d(std::cos(halfway) * move.x() - std::sin(halfway) * move.y(),
                                           std::sin(halfway) * move.x() + std::cos(halfway) * move.y());
            heading += turn;
            step();
        }
    step();  // alongside, to stop
    plan.end_s = p.start_s + k * p.step_period_s + p.end_s;
}

}  // namespace

FootstepPlan planFootsteps(const GroundWalkingParams& p, const Eigen::Vector2d& left_start,
                           const Eigen::Vector2d& right_start, double sole_center_x) {
    validate(p);
    FootstepPlan plan;
    plan.sole_center_x_m = sole_center_x;
    const Eigen::Vector2d mid = 0.5 * (left_start + right_start);
    const double half_width = p.step_width_m ? 0.5 * *p.step_width_m : 0.5 * (left_start - right_start).norm();
    plan.left_start = mid + Eigen::Vector2d(0, half_width);
    plan.right_start = mid - Eigen::Vector2d(0, half_width);
    if (!p.commands.empty()) {
        commandedSteps(p, half_width, plan);
        plan.zmp_start = mid + Eigen::Vector2d(sole_center_x, 0);
        return plan;
    }
    Eigen::Vector2d at[2] = {plan.left_start, plan.right_start};  // 0 left, 1 right
    const double swing = (1 - p.double_support_fraction) * p.step_period_s;
    double lead_x = mid.x();  // the foremost foot
    for (int i = 0; i < p.steps; ++i) {
        Footstep s;
        s.left = (i % 2) == 1;  // right foot first
        const int f = s.left ? 0 : 1;
        s.from = at[f];
        double x;
        if (p.steps == 1) x = lead_x;                                  // a step in place
        else if (i == 0) x = lead_x + 0.5 * p.step_length_m;          // half a step to start
        else if (i == p.steps - 1) x = lead_x;                         // alongside to stop
        else x = lead_x + p.step_length_m;
        s.to = Eigen::Vector2d(x, at[f].y());
        lead_x = std::max(lead_x, x);
        s.lift_s = p.start_s + i * p.step_period_s;
        s.touchdown_s = s.lift_s + swing;
        at[f] = s.to;
        plan.steps.push_back(s);
    }
    plan.end_s = p.start_s + p.steps * p.step_period_s + p.end_s;
    plan.zmp_start = 0.5 * (plan.left_start + plan.right_start) + Eigen::Vector2d(sole_center_x, 0);
    return plan;
}

namespace {

/// Where a foot stands at time t (its last touchdown at or before t), and the swing under way.
const Footstep* swingAt(const FootstepPlan& plan, bool left, double t) {
    for (const Footstep& s : plan.steps)
        if (s.left == left && t > s.lift_s && t < s.touchdown_s) return &s;
    return nullptr;
}

Eigen::Vector2d standingAt(const FootstepPlan& plan, bool left, double t) {
    Eigen::Vector2d p = left ? plan.left_start : plan.right_start;
    for (const Footstep& s : plan.steps)
        if (s.left == left && t >= s.touchdown_s) p = s.to;
    return p;
}

double standingYaw(const FootstepPlan& plan, bool left, double t) {
    double yaw = left ? plan.left_start_yaw : plan.right_start_yaw;
    for (const Footstep& s : plan.steps)
        if (s.left == left && t >= s.touchdown_s) yaw = s.to_yaw;
    return yaw;
}

/// The sole centre of a foot standing at time t.
Eigen::Vector2d standingSole(const FootstepPlan& plan, bool left, double t) {
    return soleCentre(plan, standingAt(plan, left, t), standingYaw(plan, left, t));
}

}  // namespace

Eigen::Vector2d soleCentre(const FootstepPlan& plan, const Eigen::Vector2d& ankle, double yaw) {
    return ankle + plan.sole_center_x_m * Eigen::Vector2d(std::cos(yaw), std::sin(yaw));
}

double footYawAt(const FootstepPlan& plan, bool left, double t) {
    if (const Footstep* s = swingAt(plan, left, t)) {
        const double u = (t - s->lift_s) / (s->touchdown_s - s->lift_s);
        return s->from_yaw + smoothstep5(u) * (s->to_yaw - s->from_yaw);
    }
    return standingYaw(plan, left, t);
}

WalkEnd planEnd(const FootstepPlan& plan) {
    WalkEnd e;
    const Eigen::Vector2d l = standingSole(plan, true, plan.end_s), r = standingSole(plan, false, plan.end_s);
    e.feet_midpoint_m = 0.5 * (l + r);
    e.heading_deg = 0.5 * (standingYaw(plan, true, plan.end_s) + standingYaw(plan, false, plan.end_s)) * 180 / M_PI;
    return e;
}

double pelvisYawAt(const FootstepPlan& plan, double t) {
    return 0.5 * (footYawAt(plan, true, t) + footYawAt(plan, false, t));
}

bool plannedContact(const FootstepPlan& plan, bool left, double t) { return !swingAt(plan, left, t); }

Eigen::Vector3d footAt(const FootstepPlan& plan, bool left, double t, double lift) {
    if (const Footstep* s = swingAt(plan, left, t)) {
        const double u = (t - s->lift_s) / (s->touchdown_s - s->lift_s);
        const Eigen::Vector2d xy = s->from + smoothstep5(u) * (s->to - s->from);
        const double z = lift * 64 * u * u * u * (1 - u) * (1 - u) * (1 - u);
        return {xy.x(), xy.y(), z};
    }
    const Eigen::Vector2d xy = standingAt(plan, left, t);
    return {xy.x(), xy.y(), 0.0};
}

Eigen::Vector2d zmpReference(const FootstepPlan& plan, double t) {
    const Eigen::Vector2d mid0 = plan.zmp_start;
    // the ZMP's way points: the start between the feet, each swing's stance sole, the end between
    auto stanceSole = [&](const Footstep& s) { return standingSole(plan, !s.left, s.lift_s); };
    const auto endSoles = [&] {  // the sole centre of a foot between the final two
        return soleCentre(plan, 0.5 * (standingAt(plan, true, plan.end_s) + standingAt(plan, false, plan.end_s)),
                          0.5 * (standingYaw(plan, true, plan.end_s) + standingYaw(plan, false, plan.end_s)));
    };
    if (plan.steps.empty()) return mid0;
    const Footstep& first = plan.steps.front();
    if (t <= first.lift_s) {
        return mid0 + smoothstep5(t / first.lift_s) * (stanceSole(first) - mid0);
    }
    for (std::size_t i = 0; i < plan.steps.size(); ++i) {
        const Footstep& s = plan.steps[i];
        if (t <= s.touchdown_s) return stanceSole(s);
        const bool last = i + 1 == plan.steps.size();
        const double next_t = last ? plan.end_s - 0.5 * (plan.end_s - s.touchdown_s) : plan.steps[i + 1].lift_s;
        if (t <= next_t) {
            const Eigen::Vector2d to = last ? endSoles() : stanceSole(plan.steps[i + 1]);
            return stanceSole(s) + smoothstep5((t - s.touchdown_s) / (next_t - s.touchdown_s)) * (to - stanceSole(s));
        }
    }
    return endSoles();
}

std::array<double, 2> supportShares(const FootstepPlan& plan, double t) {
    if (swingAt(plan, true, t)) return {0.0, 1.0};
    if (swingAt(plan, false, t)) return {1.0, 0.0};
    const Eigen::Vector2d l = standingSole(plan, true, t);
    const Eigen::Vector2d r = standingSole(plan, false, t);
    const Eigen::Vector2d rl = l - r;
    const double alpha = std::clamp((zmpReference(plan, t) - r).dot(rl) / rl.squaredNorm(), 0.0, 1.0);
    return {alpha, 1.0 - alpha};
}

}  // namespace hydroleg
