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

#include <string>
#include <vector>

namespace hydroleg {

/// Length of a ground-reaction arrow per newton: the robot's weight draws 0.6 m.
double forceArrowScale(double robot_weight_N);

/// One body's shapes in its own frame, for a replay that places them by the body's pose
/// (render/replay_recorder.h). `leg`: 0 left, 1 right (the replay tints them by the leg's blend,
/// the spheres a darker shade, as build() does), −1 neither.
struct BodyShapes {
    std::string link;
    int leg = -1;
    SceneLayer shapes;
};

class RobotSceneBuilder {
public:
    /// The robot's system must be realized to Topology.
    RobotSceneBuilder(const Humanoid& robot, const CameraConfig& camera);

    /// The scene at a tick: `sample.state` realized to Position, overlays from the sample.
    Scene build(const TickSample& sample) const;

    /// Every body that carries geometry, in body index order, its shapes in the body's frame
    /// with their own colours.
    std::vector<BodyShapes> bodyShapes() const;

    /// The floor where it is not the plane z = 0 (the scenario's terrain), as thin slabs over
    /// the square of half side `reach_m` about `centre`, as the frames draw it.
    static std::vector<SceneBox> terrainSlabs(const Terrain& t, const Eigen::Vector2d& centre, double reach_m);

private:
    const Humanoid& robot_;
    CameraConfig camera_;
    SimTK::Array_<SimTK::DecorativeGeometry> geometry_;  ///< body-fixed, from the bodies
    std::vector<int> leg_of_body_;  ///< per mobilized body: 0 left leg, 1 right leg, -1 neither
    double weight_N_ = 0;
};

}  // namespace hydroleg
