#include "hydroleg/contact/zmp.h"

#include <algorithm>
#include <limits>

#include <stdexcept>

namespace hydroleg {

std::optional<Eigen::Vector2d> zmpFromWrenches(const FootWrench& left, const FootWrench& right,
                                               double ground_z, double min_load_N) {
    double fz = 0, nx = 0, ny = 0;
    for (const FootWrench* w : {&left, &right}) {
        const Eigen::Vector3d& p = w->origin;
        const Eigen::Vector3d& f = w->force;
        const Eigen::Vector3d& m = w->moment;
        const double h = p.z() - ground_z;  // sensor height above the ground plane
        fz += f.z();
        nx += p.x() * f.z() - h * f.x() - m.y();
        ny += p.y() * f.z() - h * f.y() + m.x();
    }
    if (!(fz >= min_load_N)) return std::nullopt;
    return Eigen::Vector2d(nx / fz, ny / fz);
}

Eigen::Vector2d ZmpFrame::toFrame(const Eigen::Vector2d& p) const {
    const Eigen::Vector2d d = p - origin;
    const Eigen::Vector2d x_axis(y_axis.y(), -y_axis.x());  // y rotated by −90°: forward
    return {d.dot(x_axis), d.dot(y_axis)};
}

ZmpFrame makeZmpFrame(const Eigen::Vector3d& left_ankle, const Eigen::Vector3d& right_ankle) {
    const Eigen::Vector2d l = left_ankle.head<2>(), r = right_ankle.head<2>();
    const Eigen::Vector2d span = l - r;
    if (span.norm() < 1e-6) throw std::invalid_argument("ZMP frame: the ankles coincide in plan");
    ZmpFrame f;
    f.origin = 0.5 * (l + r);
    f.y_axis = span.normalized();
    f.D = 0.5 * span.norm();
    return f;
}

double loadWeightedFloor(const FootWrench& left, const FootWrench& right, double left_floor_z, double right_floor_z) {
    const double l = std::max(left.force.z(), 0.0), r = std::max(right.force.z(), 0.0);
    return l + r > 0 ? (l * left_floor_z + r * right_floor_z) / (l + r) : 0.0;
}

FramedZmp framedZmp(const FootWrench& left, const FootWrench& right, const Eigen::Vector3d& left_ankle,
                    const Eigen::Vector3d& right_ankle, double min_load_N, double ground_z) {
    FramedZmp out;
    out.x = out.y = std::numeric_limits<double>::quiet_NaN();
    const auto zmp = zmpFromWrenches(left, right, ground_z, min_load_N);
    if (!zmp) return out;
    const ZmpFrame frame = makeZmpFrame(left_ankle, right_ankle);
    const Eigen::Vector2d p = frame.toFrame(*zmp);
    out.valid = true;
    out.x = p.x();
    out.y = p.y();
    out.D = frame.D;
    out.world = *zmp;
    return out;
}

}  // namespace hydroleg
