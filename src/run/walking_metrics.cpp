#include "hydroleg/run/walking_metrics.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace hydroleg {

std::array<double, 3> WalkingStats::worst() const {
    std::array<double, 3> w{0, 0, 0};
    for (int i = 0; i < kNumJoints; ++i)
        w = {std::max(w[0], stance_max[i]), std::max(w[1], stanceMean(i)), std::max(w[2], swing_max[i])};
    return w;
}

double soleMargin(const Eigen::Vector2d& zmp, const Eigen::Vector2d& centre, double yaw, double half_length,
                  double half_width) {
    const Eigen::Vector2d d = zmp - centre;
    const double c = std::cos(yaw), s = std::sin(yaw);
    const double along = std::abs(c * d.x() + s * d.y()), across = std::abs(-s * d.x() + c * d.y());
    const double out_x = along - half_length, out_y = across - half_width;
    if (out_x <= 0 && out_y <= 0) return std::min(-out_x, -out_y);
    return -std::hypot(std::max(out_x, 0.0), std::max(out_y, 0.0));
}

WalkingMetrics::WalkingMetrics(double sole_length_m, double sole_width_m, double debounce_s)
    : half_length_(0.5 * sole_length_m), half_width_(0.5 * sole_width_m), debounce_s_(debounce_s) {
    if (!(sole_length_m > 0) || !(sole_width_m > 0)) throw std::invalid_argument("walking metrics: sole size must be > 0");
    if (!(debounce_s >= 0)) throw std::invalid_argument("walking metrics: debounce must be >= 0");
    stats_.sole_length_m = sole_length_m;
    stats_.sole_width_m = sole_width_m;
}

// 50 ms past the last change, the tick exactly 50 ms later included (1e-9 s: the tick grid's rounding)
bool WalkingMetrics::settled(double t) const { return t - last_switch_t_ >= kSettleS - 1e-9; }

void WalkingMetrics::add(const WalkingTick& s) {
    WalkingStats& w = stats_;
    if (!started_) {
        started_ = true;
        x0_ = s.pelvis_x;
        prev_contact_ = s.contact;
    }
    w.distance_m = s.pelvis_x - x0_;
    w.end_feet_midpoint_m = 0.5 * (s.sole_centre[0] + s.sole_centre[1]);
    w.end_heading_deg = std::atan2(std::sin(s.sole_yaw[0]) + std::sin(s.sole_yaw[1]),
                                   std::cos(s.sole_yaw[0]) + std::cos(s.sole_yaw[1])) * 180 / M_PI;
    w.peak_foot_fz_N = std::max({w.peak_foot_fz_N, s.fz[0], s.fz[1]});
    for (int f = 0; f < 2; ++f) {
        if (s.contact[f] != prev_contact_[f]) {
            last_switch_t_ = s.time;
            if (s.contact[f]) {
                if (lifted_seen_[f] && s.time - lift_t_[f] < debounce_s_) ++w.bounces;
                else ++w.touchdowns;
                anchor_set_[f] = false;
            } else {
                lift_t_[f] = s.time;
                lifted_seen_[f] = true;
            }
        }
        if (s.contact[f] && settled(s.time)) {
            if (!anchor_set_[f]) anchor_[f] = s.sole_centre[f], anchor_set_[f] = true;
            w.max_foot_slip_m = std::max(w.max_foot_slip_m, (s.sole_centre[f] - anchor_[f]).norm());
        }
    }
    prev_contact_ = s.contact;
    if (s.contact[0] == s.contact[1] || !settled(s.time)) return;  // not single support
    const int stance = s.contact[0] ? 0 : 1;
    ++w.single_support_ticks;
    if (s.zmp_valid) {
        const double margin = soleMargin(s.zmp, s.sole_centre[stance], s.sole_yaw[stance], half_length_, half_width_);
        w.min_zmp_margin_m = margin_seen_ ? std::min(w.min_zmp_margin_m, margin) : margin;
        margin_seen_ = true;
        if (margin >= 0) ++inside_ticks_;
    }
    w.zmp_inside_share = double(inside_ticks_) / w.single_support_ticks;
    for (int i = 0; i < kNumJoints; ++i) {
        const double e = s.abs_error[i];
        if ((i < kJointsPerLeg) == (stance == 0)) {
            w.stance_max[i] = std::max(w.stance_max[i], e);
            w.stance_sum[i] += e;
            ++w.stance_ticks[i];
        } else {
            w.swing_max[i] = std::max(w.swing_max[i], e);
        }
    }
}

}  // namespace hydroleg
