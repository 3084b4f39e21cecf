// How a walk on the ground went, from the sequence of control ticks alone: plain functions of
// what the ticks report (each sole's contact, centre and yaw, the ZMP, the joints' errors), no
// Simbody, so every figure is unit-tested on hand-made tick sequences (tests/run/test_walking_metrics.cpp).
//
// - A landing is a sole's contact rising after a lift of at least the debounce (the model's
//   contact.debounce_s); a lift shorter than that and the landing that ends it are one bounce,
//   counted apart. The first contact of a sole that starts in the air is a landing.
// - Single support: exactly one sole on the ground, and 50 ms past any contact change (a
//   bounce's too), so a landing's transient is not scored.
// - The ZMP's margin in the stance sole: in the sole's own frame (its yaw taken out), the
//   distance to the nearest edge inside, minus the distance to the rectangle outside (past a
//   corner, the distance to the corner).
// - Slip: a stance foot's horizontal drift from where it stood 50 ms after its last contact rise.
#pragma once

#include "hydroleg/motion/motion.h"

#include <Eigen/Core>

#include <array>

namespace hydroleg {

/// The walk's figures (summary.json's "walking" block).
struct WalkingStats {
    int touchdowns = 0;                 ///< landings after the motion starts (bounces not counted)
    int bounces = 0;                    ///< lifts shorter than the debounce, each with its re-landing
    double distance_m = 0;              ///< pelvis advance along x over the motion
    Eigen::Vector2d end_feet_midpoint_m = Eigen::Vector2d::Zero();  ///< the sole centres' midpoint at the last tick [m]
    double end_heading_deg = 0;         ///< the soles' mean heading at the last tick (their unit vectors' sum) [deg]
    double min_zmp_margin_m = 0;        ///< least margin of the ZMP in the stance sole (− outside)
    double zmp_inside_share = 0;        ///< share of single-support ticks with the ZMP inside the stance sole
    int single_support_ticks = 0;
    double max_foot_slip_m = 0;         ///< a stance foot's horizontal drift from 50 ms after its landing
    double peak_foot_fz_N = 0;
    double sole_length_m = 0, sole_width_m = 0;  ///< the soles' size (for the footprints)
    std::array<double, kNumJoints> stance_max{}, stance_sum{}, swing_max{};  ///< over single support
    std::array<int, kNumJoints> stance_ticks{};
    double stanceMean(int i) const { return stance_ticks[i] ? stance_sum[i] / stance_ticks[i] : 0.0; }
    /// The worst joint's stance max, stance mean and swing max [rad].
    std::array<double, 3> worst() const;
};

/// What one motion-phase tick tells the walking metrics.
struct WalkingTick {
    double time = 0;
    double pelvis_x = 0;
    std::array<bool, 2> contact{false, false};              ///< left, right (force hysteresis)
    std::array<Eigen::Vector2d, 2> sole_centre{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    std::array<double, 2> sole_yaw{0, 0};                   ///< each sole's heading about z [rad]
    std::array<double, 2> fz{0, 0};                         ///< vertical sole forces [N]
    bool zmp_valid = false;
    Eigen::Vector2d zmp = Eigen::Vector2d::Zero();          ///< in world x, y [m]
    std::array<double, kNumJoints> abs_error{};             ///< |θd − θ| per joint [rad]
};

/// The ZMP's margin in a sole of the given size centred at `centre` and turned by `yaw`: + the
/// distance to the nearest edge inside, − the distance to the sole outside [m].
double soleMargin(const Eigen::Vector2d& zmp, const Eigen::Vector2d& centre, double yaw, double half_length,
                  double half_width);

class WalkingMetrics {
public:
    /// Throws std::invalid_argument for a non-positive sole or a negative debounce.
    WalkingMetrics(double sole_length_m, double sole_width_m, double debounce_s);
    /// One motion-phase tick, in time order.
    void add(const WalkingTick& tick);
    const WalkingStats& stats() const { return stats_; }

    static constexpr double kSettleS = 0.05;  ///< excluded after any contact change [s]

private:
    bool settled(double t) const;

    WalkingStats stats_;
    double half_length_, half_width_, debounce_s_;
    bool started_ = false;
    double x0_ = 0, last_switch_t_ = -1;
    std::array<bool, 2> prev_contact_{false, false}, anchor_set_{false, false};
    std::array<double, 2> lift_t_{0, 0};
    std::array<bool, 2> lifted_seen_{false, false};  ///< a lift-off was seen (else a landing is the first)
    std::array<Eigen::Vector2d, 2> anchor_{Eigen::Vector2d::Zero(), Eigen::Vector2d::Zero()};
    int inside_ticks_ = 0;
    bool margin_seen_ = false;
};

}  // namespace hydroleg
