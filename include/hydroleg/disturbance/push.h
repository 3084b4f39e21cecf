// Scripted pushes on the robot (scenario `disturbances:`, type push): a force fixed in the world,
// applied at a point fixed on a body, on for `duration_s` from `start_s` and, with a period, again
// every `period_s` (MuJoCo's xfrc_applied, scripted). Pure timing and impulse here; the Simbody
// force element that applies them is sim/push_force.h.
#pragma once

#include <Eigen/Dense>

#include <string>
#include <vector>

namespace hydroleg {

struct Push {
    std::string body = "pelvis";                       ///< the URDF link pushed
    Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< where on it, in the link's frame [m]
    Eigen::Vector3d force_N = Eigen::Vector3d::Zero(); ///< the force, in the world [N]
    double start_s = 0;     ///< run time of the first push (the CSV's t, settle included) [s]
    double duration_s = 0;  ///< how long each push lasts [s]
    double period_s = 0;    ///< > 0: pushed again every period_s [s]
    int count = 1;          ///< how many pushes (with a period; 0: until the run ends)
};

/// Throws std::invalid_argument naming the field when a push is not well formed: a duration
/// ≤ 0, a period shorter than the duration, a count < 0, a non-finite number.
void validate(const Push& p);

/// Whether the push is on at run time t: t in [start + k·period, start + k·period + duration)
/// for a k < count (k = 0 only without a period), instants within 1 ns of an edge taken for it.
bool pushActive(const Push& p, double t);

/// The impulse of one push, F·duration [N·s].
Eigen::Vector3d pushImpulse(const Push& p);

/// The force of a push that gives the pelvis `impulse_Ns` in direction `heading_rad` (from world
/// +x towards +y, horizontal) over `duration_s`: what `hydroleg push-recovery` probes.
Push horizontalPush(double impulse_Ns, double heading_rad, double start_s, double duration_s);

}  // namespace hydroleg
