// Turns one control tick of a run into a Scene (scene.h): the robot's links from the geometry
// its Simbody bodies carry (humanoid.cpp decorates them from the URDF's visuals), each leg
// coloured by its gain mode (low blue, middle green, high red, blended), and the overlays of a
// ground trial drawn in 3-D — the measured ZMP on the ground, the support polygon of the sole
// points in contact, and each sole's ground reaction force as an arrow scaled by its size.
#pragma once

#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/render/scene.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/sim/scenario.h"

#include <Simbody.h>

#include <vector>

namespace hydroleg {

/// Length of a ground-reaction arrow per newton: the robot's weight draws 0.6 m.
double forceArrowScale(double robot_weight_N);

class RobotSceneBuilder {
public:
    /// The robot's system must be realized to Topology.
    RobotSceneBuilder(const Humanoid& robot, const CameraConfig& camera);

    /// The scene at a tick: `sample.state` realized to Position, overlays from the sample.
    Scene build(const TickSample& sample) const;

private:
    const Humanoid& robot_;
    CameraConfig camera_;
    SimTK::Array_<SimTK::DecorativeGeometry> geometry_;  ///< body-fixed, from the bodies
    std::vector<int> leg_of_body_;  ///< per mobilized body: 0 left leg, 1 right leg, -1 neither
    double weight_N_ = 0;
};

}  // namespace hydroleg
