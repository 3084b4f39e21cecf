// The ZMP gain scheduler (paper III.C, in the physical ordering of docs/architecture.md: the paper's text names the boundaries the other way round) as a pure function.
//
// With the ZMP's lateral coordinate y in the ZMP frame and D the origin-to-ankle distance,
// s = clamp(y / (b·D), −1, 1) with boundaries at ±b·D (b = 0.8) and 0. The left leg's blend is s
// and the right's −s: ZMP under the left foot → left leg high (it carries the robot), right leg
// low (it swings free); ZMP at the origin → both middle. blendGains() turns a blend into gains.
#pragma once

#include "hydroleg/model/gain_table.h"

namespace hydroleg {

struct LegBlends {
    double left = 0, right = 0;  ///< −1 low, 0 middle, +1 high
};

/// Throws std::invalid_argument unless D > 0 and boundary_fraction > 0.
LegBlends scheduleGains(double zmp_y, double D, double boundary_fraction = 0.8);

/// How a controller's scheduler chooses each leg's blend: one declaration for the scenario's
/// controller block, the plan and every controller that schedules (eq5, mimo_lqr).
struct ScheduleSettings {
    GainMode fixed_mode = GainMode::Low;  ///< the mode both legs hold without switching
    bool switching = false;               ///< blends from the ZMP (section III.C) instead
    double boundary_fraction = 0.8;       ///< boundaries at ±this·D
    /// First-order low-pass on the ZMP the scheduler reads (0: the raw ZMP) [s]; the CSV keeps
    /// the raw ZMP.
    double filter_s = 0;
};

/// The scheduler as a controller runs it, tick by tick: with switching, the ZMP through an
/// optional first-order low-pass (its exact step over one tick) and scheduleGains(), the last
/// blends held while there is no ZMP (the robot in the air); without, the fixed mode's.
class BlendSchedule {
public:
    BlendSchedule(const ScheduleSettings& settings, double tick_s);
    /// One tick's blends.
    LegBlends update(bool zmp_valid, double zmp_y, double D);

private:
    bool switching_;
    double boundary_fraction_, filter_s_, tick_s_;
    LegBlends blends_;
    double zmp_filtered_ = 0;  ///< [m]
};

/// Counts a leg's switches between its low and high sides: one crossing each time the blend,
/// having last been on one side of ±threshold (≤ −threshold or ≥ +threshold), reaches the other.
/// The band between is hysteresis: a blend that wanders inside it, or touches one side again
/// and again, does not count. A slow sway gives one crossing per half cycle.
class BlendCrossings {
public:
    BlendCrossings() = default;
    explicit BlendCrossings(double threshold) : threshold_(threshold) {}
    void add(double blend) {
        const int side = blend >= threshold_ ? 1 : blend <= -threshold_ ? -1 : 0;
        if (side == 0) return;
        if (side_ != 0 && side != side_) ++count_;
        side_ = side;
    }
    int count() const { return count_; }

private:
    double threshold_ = 0.5;
    int side_ = 0, count_ = 0;
};

}  // namespace hydroleg
