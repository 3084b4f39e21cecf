// The walking stabilizer, a pure function of the errors it is fed: the pelvis shift that closes
// the loop of a ground walk on the measured robot (motion/ground_walking.h applies it).
//
//     shift = zmp_gain · LP_zmp(p_ref − p_measured) + com_gain · LP_com(c_plan − c_measured)
//
// each error low-passed by its own first-order filter, stepped exactly over the tick
// (x ← x + (1 − e^(−dt/T))·(e − x)). The ZMP term is the shipped empirical law (negative gain:
// the pelvis follows the measured ZMP where it runs past the reference, docs/walking.md); the
// mass-centre term pulls the robot's lateral and forward drift back onto the preview plan
// (positive gain), and is left out of the sum when its gain is 0, so a walk without it is
// computed exactly as before it existed.
#pragma once

#include <Eigen/Dense>

namespace hydroleg {

struct StabilizerGains {
    double zmp_gain = 0, zmp_time_s = 0.2;  ///< [m of shift per m of ZMP error], filter [s]
    double com_gain = 0, com_time_s = 0.5;  ///< [m per m of mass-centre error], filter [s]
};

class WalkingStabilizer {
public:
    explicit WalkingStabilizer(const StabilizerGains& gains = {});

    /// Feeds one tick's errors (world x, y) after `dt` seconds; dt ≤ 0 changes nothing.
    void update(double dt, const Eigen::Vector2d& zmp_error, const Eigen::Vector2d& com_error);
    /// The pelvis shift [m, world x, y] after the last update.
    Eigen::Vector2d shift() const { return shift_; }
    bool active() const { return gains_.zmp_gain != 0 || gains_.com_gain != 0; }

private:
    StabilizerGains gains_;
    Eigen::Vector2d zmp_filtered_ = Eigen::Vector2d::Zero(), com_filtered_ = Eigen::Vector2d::Zero();
    Eigen::Vector2d shift_ = Eigen::Vector2d::Zero();
};

}  // namespace hydroleg
