#include "hydroleg/render/scene.h"

#include <algorithm>
#include <cmath>

namespace hydroleg {

namespace {
constexpr double kDegToRad = M_PI / 180.0;

double cross2(const Eigen::Vector2d& o, const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
    return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}
}  // namespace

Rgb mix(const Rgb& a, const Rgb& b, double t) {
    const float s = static_cast<float>(std::clamp(t, 0.0, 1.0));
    return {a.r + s * (b.r - a.r), a.g + s * (b.g - a.g), a.b + s * (b.b - a.b)};
}

Rgb gainModeColor(double blend) {
    const Rgb low{0.22f, 0.42f, 0.88f}, middle{0.30f, 0.72f, 0.36f}, high{0.88f, 0.30f, 0.22f};
    return blend < 0 ? mix(middle, low, -blend) : mix(middle, high, blend);
}

Eigen::Vector3d Camera::eye() const {
    const double a = azimuth_deg * kDegToRad, e = elevation_deg * kDegToRad;
    return target + distance_m * Eigen::Vector3d(std::cos(e) * std::cos(a),
                                                 std::cos(e) * std::sin(a), std::sin(e));
}

Eigen::Matrix4d Camera::view() const {
    const Eigen::Vector3d eye_w = eye();
    const Eigen::Vector3d f = (target - eye_w).normalized();
    const Eigen::Vector3d s = f.cross(Eigen::Vector3d::UnitZ()).normalized();
    const Eigen::Vector3d u = s.cross(f);
    Eigen::Matrix4d V = Eigen::Matrix4d::Identity();
    V.block<1, 3>(0, 0) = s.transpose();
    V.block<1, 3>(1, 0) = u.transpose();
    V.block<1, 3>(2, 0) = -f.transpose();
    V.block<3, 1>(0, 3) = -V.block<3, 3>(0, 0) * eye_w;
    return V;
}

Eigen::Matrix4d Camera::projection(double aspect) const {
    const double n = near_m, f = far_m;
    const double top = n * std::tan(0.5 * fov_y_deg * kDegToRad), right = top * aspect;
    Eigen::Matrix4d P = Eigen::Matrix4d::Zero();
    P(0, 0) = n / right;
    P(1, 1) = n / top;
    P(2, 2) = -(f + n) / (f - n);
    P(2, 3) = -2 * f * n / (f - n);
    P(3, 2) = -1;
    return P;
}

PixelPoint projectToPixel(const Camera& camera, int width, int height, const Eigen::Vector3d& p) {
    const Eigen::Vector4d clip = camera.projection(double(width) / height) * camera.view() *
                                 Eigen::Vector4d(p.x(), p.y(), p.z(), 1.0);
    PixelPoint out;
    out.in_front = clip.w() > 0;
    if (clip.w() == 0) return out;
    const double nx = clip.x() / clip.w(), ny = clip.y() / clip.w();
    out.xy = Eigen::Vector2d(0.5 * (nx + 1) * width, 0.5 * (1 - ny) * height);
    return out;
}

std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> pts) {
    std::sort(pts.begin(), pts.end(), [](const Eigen::Vector2d& a, const Eigen::Vector2d& b) {
        return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
    });
    pts.erase(std::unique(pts.begin(), pts.end()), pts.end());
    if (pts.size() < 3) return pts;
    std::vector<Eigen::Vector2d> hull(2 * pts.size());
    size_t k = 0;
    for (const auto& p : pts) {  // lower hull
        while (k >= 2 && cross2(hull[k - 2], hull[k - 1], p) <= 0) --k;
        hull[k++] = p;
    }
    for (size_t i = pts.size() - 1, lower = k + 1; i-- > 0;) {  // upper hull
        while (k >= lower && cross2(hull[k - 2], hull[k - 1], pts[i]) <= 0) --k;
        hull[k++] = pts[i];
    }
    hull.resize(k - 1);  // the last point repeats the first
    return hull;
}

}  // namespace hydroleg
