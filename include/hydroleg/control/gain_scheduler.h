// The ZMP gain scheduler (paper III.C, with DESIGN's physical ordering) as a pure function.
//
// With the ZMP's lateral coordinate y in the ZMP frame and D the origin-to-ankle distance,
// s = clamp(y / (b·D), −1, 1) with boundaries at ±b·D (b = 0.8) and 0. The left leg's blend is s
// and the right's −s: ZMP under the left foot → left leg high (it carries the robot), right leg
// low (it swings free); ZMP at the origin → both middle. blendGains() turns a blend into gains.
#pragma once

namespace hydroleg {

struct LegBlends {
    double left = 0, right = 0;  ///< −1 low, 0 middle, +1 high
};

/// Throws std::invalid_argument unless D > 0 and boundary_fraction > 0.
LegBlends scheduleGains(double zmp_y, double D, double boundary_fraction = 0.8);

}  // namespace hydroleg
