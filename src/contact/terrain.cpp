#include "hydroleg/contact/terrain.h"

#include "hydroleg/util/validation.h"

#include <cmath>

namespace hydroleg {

double Terrain::height(double x, double y) const { return planeAt(x, y).height_m; }

GroundPlane Terrain::planeAt(double x, double y) const {
    GroundPlane g;
    g.at = Eigen::Vector2d(x, y);
    for (const FloorStep& s : steps)
        if (x >= s.x_m) g.height_m += s.height_m;
    for (const FloorSlope& s : slopes) {
        const double gx = std::tan(s.grade_x_rad), gy = std::tan(s.grade_y_rad);
        if (x >= s.start_x_m) g.height_m += gx * (x - s.start_x_m), g.gradient.x() += gx;
        g.height_m += gy * y;
        g.gradient.y() += gy;
    }
    if (g.gradient.x() != 0 || g.gradient.y() != 0)
        g.normal = Eigen::Vector3d(-g.gradient.x(), -g.gradient.y(), 1).normalized();
    for (std::size_t k = 0; k < patches.size(); ++k) {
        const SoftPatch& p = patches[k];
        if (x >= p.x_min_m && x <= p.x_max_m && y >= p.y_min_m && y <= p.y_max_m) g.patch = static_cast<int>(k);
    }
    return g;
}

void validate(const Terrain& t) {
    for (const FloorStep& s : t.steps) {
        requireParam(std::isfinite(s.x_m), "terrain step", "x_m", s.x_m, "must be finite");
        requireParam(std::isfinite(s.height_m) && std::abs(s.height_m) <= 0.5, "terrain step", "height_m",
                     s.height_m, "must be within ±0.5 m");
    }
    for (const FloorSlope& s : t.slopes) {
        requireParam(std::isfinite(s.grade_x_rad) && std::abs(s.grade_x_rad) < 0.5, "terrain slope", "grade_x",
                     s.grade_x_rad, "must be within ±0.5 rad");
        requireParam(std::isfinite(s.grade_y_rad) && std::abs(s.grade_y_rad) < 0.5, "terrain slope", "grade_y",
                     s.grade_y_rad, "must be within ±0.5 rad");
        requireParam(std::isfinite(s.start_x_m), "terrain slope", "start_x_m", s.start_x_m, "must be finite");
    }
    for (const SoftPatch& p : t.patches) {
        requireParam(p.x_max_m > p.x_min_m, "terrain soft_patch", "x_max_m", p.x_max_m, "must exceed x_min_m");
        requireParam(p.y_max_m > p.y_min_m, "terrain soft_patch", "y_max_m", p.y_max_m, "must exceed y_min_m");
        requireParam(std::isfinite(p.stiffness_scale) && p.stiffness_scale > 0 && p.stiffness_scale <= 10,
                     "terrain soft_patch", "stiffness_scale", p.stiffness_scale, "must be in (0, 10]");
    }
}

double heightAbove(const GroundPlane& g, const Eigen::Vector3d& p) {
    // the plane through (at, h) with normal n: (p − (at, h))·n
    return (p - Eigen::Vector3d(g.at.x(), g.at.y(), g.height_m)).dot(g.normal);
}

}  // namespace hydroleg
