// A swing foot's path that can be re-aimed and re-timed while the foot is in the air, without
// a jump (motion.footsteps: adaptive; motion/adaptive_walking.h).
//
// The foot moves with a phase s from 0 (lift-off) to 1 (touchdown). In plan it follows the
// fixed walk's path, from + smoothstep5(s)·(to − from), plus one term per re-aim made at phase
// s_k: Δ_k·smoothstep5((s − s_k) / (1 − s_k)). Each term starts with zero value, slope and
// curvature in s, and at s = 1 the foot is at to + ΣΔ_k. Its height is the fixed walk's
// lift·64·s³(1 − s)³. The phase runs linearly over the planned swing; a re-timing at time t_r
// continues it as a cubic in time from its present value and rate to 1 at the new touchdown,
// arriving at the rate of a linear finish. The path's derivatives in s vanish at s = 1, so the
// foot still lands with zero velocity; the foot's position and velocity stay continuous through
// every change (its acceleration steps).
#pragma once

#include <Eigen/Core>

#include <vector>

namespace hydroleg {

class SwingPath {
public:
    SwingPath() = default;
    /// The planned swing: from `from` to `to` (ankles in plan) over [lift_s, touchdown_s].
    SwingPath(const Eigen::Vector2d& from, const Eigen::Vector2d& to, double lift_s, double touchdown_s);

    /// The phase at time t: 0 up to lift-off, 1 from touchdown on.
    double phase(double t) const;
    /// The foot in plan at phase s, and its height above the stance's for a clearance `lift`.
    Eigen::Vector2d xy(double s) const;
    static double height(double s, double lift);
    double touchdown() const { return segments_.back().t0 + segments_.back().duration; }
    double lift() const { return segments_.front().t0; }
    /// Where the foot lands: to + every re-aim.
    Eigen::Vector2d landing() const;

    /// From time t on, the landing moves by `delta` [m].
    void reaim(double t, const Eigen::Vector2d& delta);
    /// From time t on, the swing ends `remaining_s` later (> 0).
    void retime(double t, double remaining_s);

private:
    struct Segment {
        double t0 = 0, s0 = 0, v0 = 0, duration = 1;  ///< from t0: phase s0 at rate v0, ends at 1
    };
    struct Reaim {
        double s0 = 0;
        Eigen::Vector2d delta = Eigen::Vector2d::Zero();
    };
    const Segment& segmentAt(double t) const;
    static double phaseIn(const Segment& g, double t, double* rate);

    Eigen::Vector2d from_ = Eigen::Vector2d::Zero(), to_ = Eigen::Vector2d::Zero();
    std::vector<Segment> segments_{Segment{}};
    std::vector<Reaim> reaims_;
};

}  // namespace hydroleg
