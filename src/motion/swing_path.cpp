#include "hydroleg/motion/swing_path.h"

#include "hydroleg/motion/motion.h"

#include <algorithm>
#include <stdexcept>

namespace hydroleg {

SwingPath::SwingPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double lift_s, double touchdown_s)
    : from_(from), to_(to) {
    if (!(touchdown_s > lift_s)) throw std::invalid_argument("SwingPath: the touchdown must come after the lift-off");
    const double d = touchdown_s - lift_s;
    segments_ = {Segment{lift_s, 0.0, 1.0 / d, d}};
}

double SwingPath::phaseIn(const Segment& g, double t, double* rate) {
    const double tau = t - g.t0;
    if (tau <= 0) {
        if (rate) *rate = g.v0;
        return g.s0;
    }
    if (tau >= g.duration) {
        if (rate) *rate = 0;
        return 1.0;
    }
    // cubic Hermite in σ = τ / R from (s0, v0) to (1, v1), v1 = (1 − s0) / R
    const double R = g.duration, x = tau / R, v1 = (1 - g.s0) / R;
    const double h00 = 2 * x * x * x - 3 * x * x + 1, h10 = x * x * x - 2 * x * x + x, h01 = -2 * x * x * x + 3 * x * x,
                 h11 = x * x * x - x * x;
    const double s = h00 * g.s0 + h10 * R * g.v0 + h01 + h11 * R * v1;
    if (rate) {
        const double d00 = 6 * x * x - 6 * x, d10 = 3 * x * x - 4 * x + 1, d01 = -d00, d11 = 3 * x * x - 2 * x;
        *rate = (d00 * g.s0 + d10 * R * g.v0 + d01 + d11 * R * v1) / R;
    }
    return std::clamp(s, g.s0, 1.0);
}

const SwingPath::Segment& SwingPath::segmentAt(double t) const {
    for (std::size_t i = segments_.size(); i-- > 1;)
        if (t >= segments_[i].t0) return segments_[i];
    return segments_.front();
}

double SwingPath::phase(double t) const {
    if (t <= lift()) return 0.0;
    return phaseIn(segmentAt(t), t, nullptr);
}

Eigen::Vector2d SwingPath::xy(double s) const {
    Eigen::Vector2d p = from_ + smoothstep5(s) * (to_ - from_);
    for (const Reaim& r : reaims_) p += smoothstep5((s - r.s0) / (1 - r.s0)) * r.delta;
    return p;
}

double SwingPath::height(double s, double lift) {
    const double u = std::clamp(s, 0.0, 1.0);
    return lift * 64 * u * u * u * (1 - u) * (1 - u) * (1 - u);
}

Eigen::Vector2d SwingPath::landing() const {
    Eigen::Vector2d p = to_;
    for (const Reaim& r : reaims_) p += r.delta;
    return p;
}

void SwingPath::reaim(double t, const Eigen::Vector2d& delta) {
    const double s = phase(t);
    if (s >= 1) throw std::logic_error("SwingPath: re-aimed after its touchdown");
    if (s <= 0) {  // not lifted yet: the path itself moves
        to_ += delta;
        return;
    }
    reaims_.push_back({s, delta});
}

void SwingPath::retime(double t, double remaining_s) {
    if (!(remaining_s > 0)) throw std::invalid_argument("SwingPath: the remaining time must be > 0");
    if (t <= lift()) {  // not lifted yet: the lift-off stays, the duration changes
        Segment& g = segments_.front();
        g.duration = t + remaining_s - g.t0;
        g.v0 = 1.0 / g.duration;
        segments_.resize(1);
        return;
    }
    double rate = 0;
    const double s = phaseIn(segmentAt(t), t, &rate);
    if (s >= 1) throw std::logic_error("SwingPath: re-timed after its touchdown");
    // drop segments that start later (a re-timing replaces them), then continue from (s, rate)
    while (segments_.size() > 1 && segments_.back().t0 >= t) segments_.pop_back();
    segments_.push_back(Segment{t, s, rate, remaining_s});
}

}  // namespace hydroleg
