// What a rendered frame shows, as plain data in world coordinates (z up, metres): shaded solids,
// lines, a translucent polygon, and the camera that looks at them. Nothing here knows Simbody or
// OpenGL: robot_scene.h fills a Scene from a Simbody state, offscreen_renderer.h draws one, and
// the camera maths (view, projection, world → pixel) is shared by both and by the tests, so a
// point's pixel in the test is the pixel OpenGL draws it at.
#pragma once

#include <Eigen/Geometry>

#include <vector>

namespace hydroleg {

struct Rgb {
    float r = 0.7f, g = 0.7f, b = 0.7f;
};

/// Linear mix a + t·(b − a), t in [0, 1].
Rgb mix(const Rgb& a, const Rgb& b, double t);

/// Colour of a leg's gain blend: −1 low (blue) … 0 middle (green) … +1 high (red).
Rgb gainModeColor(double blend);

struct SceneBox {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();  ///< box centre and axes
    Eigen::Vector3d half = Eigen::Vector3d::Constant(0.05);  ///< half side lengths [m]
    Rgb color;
};

/// A cylinder along its pose's local z axis, centred on the pose origin.
struct SceneCylinder {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    double radius = 0.05, half_length = 0.1;
    Rgb color;
};

struct SceneSphere {
    Eigen::Vector3d center = Eigen::Vector3d::Zero();
    double radius = 0.05;
    Rgb color;
};

/// A solid arrow from `tail` to `head` (shaft and cone).
struct SceneArrow {
    Eigen::Vector3d tail = Eigen::Vector3d::Zero(), head = Eigen::Vector3d::UnitZ();
    double radius = 0.012;
    Rgb color;
};

struct SceneLine {
    Eigen::Vector3d a = Eigen::Vector3d::Zero(), b = Eigen::Vector3d::UnitX();
    Rgb color;
};

/// A flat convex polygon drawn translucent, with its outline.
struct ScenePolygon {
    std::vector<Eigen::Vector3d> points;
    Rgb color;
    float opacity = 0.35f;
};

/// Orbit camera looking at `target` from `distance_m` away: the eye sits at
/// target + d·(cos e·cos a, cos e·sin a, sin e) for azimuth a and elevation e — azimuth 0 is in
/// front of a robot facing +x, 90 on its left (+y) — with vertical field of view `fov_y_deg`.
struct Camera {
    Eigen::Vector3d target = Eigen::Vector3d(0, 0, 0.5);
    double azimuth_deg = -60, elevation_deg = 15, distance_m = 3.0, fov_y_deg = 40;
    double near_m = 0.05, far_m = 50;

    Eigen::Vector3d eye() const;
    /// World → camera (OpenGL convention: camera looks down its −z, y up).
    Eigen::Matrix4d view() const;
    /// Camera → clip space for a width/height aspect ratio (OpenGL's glFrustum matrix).
    Eigen::Matrix4d projection(double aspect) const;
};

/// Where a world point lands in a width × height image: x right, y down, in pixels from the
/// image's top-left corner (pixel (i, j) covers [i, i+1) × [j, j+1)); `in_front` is false for
/// points behind the camera.
struct PixelPoint {
    Eigen::Vector2d xy = Eigen::Vector2d::Zero();
    bool in_front = false;
};
PixelPoint projectToPixel(const Camera& camera, int width, int height, const Eigen::Vector3d& p);

/// Things drawn together: `Scene::world` with depth testing, `Scene::overlay` after it on top
/// (markers that must stay visible through the links).
struct SceneLayer {
    std::vector<SceneBox> boxes;
    std::vector<SceneCylinder> cylinders;
    std::vector<SceneSphere> spheres;
    std::vector<SceneArrow> arrows;
    std::vector<SceneLine> lines;
    std::vector<ScenePolygon> polygons;
};

struct Scene {
    Camera camera;
    Rgb background{0.86f, 0.90f, 0.95f};
    bool ground = true;                   ///< the plane z = 0 with a grid
    Eigen::Vector2d ground_center = Eigen::Vector2d::Zero();
    double ground_half_size_m = 2.0, grid_spacing_m = 0.1;
    SceneLayer world, overlay;
};

/// Convex hull of plan points (x, y), counter-clockwise, collinear points dropped.
std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points);

}  // namespace hydroleg
