// Zero Moment Point from the two 6-axis sole sensors, as pure functions (paper III.C).
//
// Each sensor reports the net ground wrench on its foot: force f and moment m about the sensor
// origin p, all in the world frame. The ZMP is the point P on the ground plane z = z_g where the
// horizontal moment of the total ground reaction vanishes (its centre of pressure):
//   P_x = Σ(p_x f_z − (p_z − z_g) f_x − m_y) / Σ f_z,
//   P_y = Σ(p_y f_z − (p_z − z_g) f_y + m_x) / Σ f_z.
// With (almost) no vertical load there is no ZMP; the functions say so instead of dividing by 0.
// The ZMP frame (docs/architecture.md) has its origin midway between the projected ankle joints and its y axis
// along the right-to-left ankle line; D is the lateral distance from that origin to an ankle.
#pragma once

#include <Eigen/Dense>

#include <optional>

namespace hydroleg {

/// One sole sensor's reading, world frame: force [N] and moment [N·m] about `origin` [m].
struct FootWrench {
    Eigen::Vector3d origin = Eigen::Vector3d::Zero();
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    Eigen::Vector3d moment = Eigen::Vector3d::Zero();
};

/// Centre of pressure of the total reaction on z = ground_z, or nullopt if Σ f_z < min_load_N.
std::optional<Eigen::Vector2d> zmpFromWrenches(const FootWrench& left, const FootWrench& right,
                                               double ground_z = 0.0, double min_load_N = 1.0);

/// A point of the ground expressed in the ZMP frame, and the frame's D.
struct ZmpFrame {
    Eigen::Vector2d origin = Eigen::Vector2d::Zero();  ///< midway between the projected ankles
    Eigen::Vector2d y_axis = Eigen::Vector2d::UnitY();  ///< unit, right ankle → left ankle
    double D = 0;                                        ///< origin to either ankle [m]
    /// World ground point → (x forward, y left) in this frame.
    Eigen::Vector2d toFrame(const Eigen::Vector2d& p) const;
};

/// The frame from the two ankle joint positions (world); throws if they coincide in plan.
ZmpFrame makeZmpFrame(const Eigen::Vector3d& left_ankle, const Eigen::Vector3d& right_ankle);

/// The plane two soles' ZMP is taken in, when each stands on its own floor (a step, a slope):
/// the floors' heights under the soles weighted by the soles' vertical loads (a negative load
/// counts as none). One loaded sole gives its own floor, so the ZMP is that sole's centre of
/// pressure; with no load, 0.
double loadWeightedFloor(const FootWrench& left, const FootWrench& right, double left_floor_z, double right_floor_z);

/// The ZMP of two sole wrenches on z = ground_z, in the world and in the frame of the feet's origins.
struct FramedZmp {
    bool valid = false;  ///< false with less than the minimum load
    double x = 0, y = 0, D = 0;  ///< in the ZMP frame, and the frame's D [m] (x, y NaN if not valid)
    Eigen::Vector2d world = Eigen::Vector2d::Zero();  ///< world x, y [m]
};
FramedZmp framedZmp(const FootWrench& left, const FootWrench& right, const Eigen::Vector3d& left_ankle,
                    const Eigen::Vector3d& right_ankle, double min_load_N, double ground_z = 0.0);

}  // namespace hydroleg
