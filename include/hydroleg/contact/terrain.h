// Ground the planner does not know (scenario `terrain:`): the floor as a height field
// h(x, y) = Σ steps + a slope, and patches where the soles' pads press on softer ground. The
// contact (contact_force.h) presses each point against the plane tangent to the floor under it:
// its depth along that plane's normal, its friction in that plane. With no features the floor
// is the plane z = 0 and the contact takes its flat path, unchanged.
//
// A step is a vertical edge: a point that slides into the edge while below the upper level
// finds itself suddenly deep (a height field has no side faces). The walks' feet lift over it.
#pragma once

#include <Eigen/Dense>

#include <limits>
#include <vector>

namespace hydroleg {

/// The floor rises by height_m (negative: drops) for x ≥ x_m, across its whole width.
struct FloorStep {
    double x_m = 0, height_m = 0;
};

/// The floor tilts: rising tan(grade_x)·(x − start_x_m) for x ≥ start_x_m, and tan(grade_y)·y
/// everywhere (a cross slope) [rad].
struct FloorSlope {
    double grade_x_rad = 0, grade_y_rad = 0;
    double start_x_m = 0;
};

/// Over x in [x_min, x_max], y in [y_min, y_max] the pads press on ground this much softer:
/// the contact law's stiffness scaled by stiffness_scale.
struct SoftPatch {
    double x_min_m = 0, x_max_m = 0, y_min_m = 0, y_max_m = 0;
    double stiffness_scale = 1;
};

/// The floor's plane under a point: where it was taken (x, y) and its height there, its unit
/// normal (up), and the soft patch it lies in (−1: none).
struct GroundPlane {
    Eigen::Vector2d at = Eigen::Vector2d::Zero();
    double height_m = 0;
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();
    Eigen::Vector2d gradient = Eigen::Vector2d::Zero();  ///< ∂h/∂x, ∂h/∂y
    int patch = -1;
};

struct Terrain {
    std::vector<FloorStep> steps;
    std::vector<FloorSlope> slopes;
    std::vector<SoftPatch> patches;
    bool flat() const { return steps.empty() && slopes.empty() && patches.empty(); }
    /// The floor's height at (x, y) [m].
    double height(double x, double y) const;
    /// The plane under (x, y).
    GroundPlane planeAt(double x, double y) const;
};

/// Throws std::invalid_argument naming the field when a feature is out of range.
void validate(const Terrain& t);

/// A point p's height above the plane g, along its normal (negative: its depth).
double heightAbove(const GroundPlane& g, const Eigen::Vector3d& p);

}  // namespace hydroleg
