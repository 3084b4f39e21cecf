// Walking on the ground: the footsteps and ZMP reference of walking_pattern.h, the mass centre
// planned from them by ZMP preview control on the cart-table model (preview_control.h), and the
// pelvis placed so that the whole robot's mass centre — legs included, from the multibody model
// through `MassCentreFn` — lies on the plan (a fixed-point iteration per sample). The feet follow
// their swing paths flat, turning to each footstep's heading, and the pelvis keeps the mean of
// the feet's headings (walking_pattern.h's pelvisYawAt); the leg IK gives the joints. A pose out of reach is an error naming the
// time and the leg, checked over the whole walk when the motion is built.
//
// Closed loop: observe() feeds the measured ZMP and mass centre to the stabilizer of
// control/walking_stabilizer.h, which shifts the pelvis (params.stabilizer_*; 0 = open loop).
#pragma once

#include "hydroleg/control/preview_control.h"
#include "hydroleg/motion/motion.h"
#include "hydroleg/motion/walking_pattern.h"

#include <functional>
#include <vector>

namespace hydroleg {

/// The whole robot's mass centre [m, world] for these joint angles with the pelvis origin at
/// `pelvis`, level and turned by `yaw` about +z (0: facing +x).
using MassCentreFn =
    std::function<Eigen::Vector3d(const JointTargets& q, const Eigen::Vector3d& pelvis, double yaw)>;

class GroundWalkingMotion final : public Motion {
public:
    /// `pelvis_start` the pelvis origin at t = 0 (world); `com_height_m` the cart-table height.
    GroundWalkingMotion(const GroundWalkingParams& params, const LegGeometry& left,
                        const LegGeometry& right, double sole_center_x_m,
                        const Eigen::Vector3d& pelvis_start, double gravity_mps2,
                        const MassCentreFn& mass_centre);

    JointTargets targets(double t) const override;
    void observe(double t, const MotionFeedback& in, MotionAnnotation& out) const override;
    bool annotates() const override { return false; }
    bool openLoop() const override { return false; }  // the stabilizer shifts the pelvis
    bool readsMassCentre() const override { return true; }  // the stabilizer's CoM error
    /// The plan's joint rates and accelerations (central differences over ±1 ms of the targets at
    /// the stabilizer's present shift, `now` their middle), the pelvis plan's acceleration and the
    /// feet's shares of the weight (supportShares).
    std::optional<PlannedMotion> planned(double t, const JointTargets& now) const override;
    std::optional<WalkEnd> commandedEnd() const override { return planEnd(plan_); }

    const FootstepPlan& plan() const { return plan_; }
    const GroundWalkingParams& params() const { return p_; }
    Eigen::Vector2d zmpRef(double t) const { return zmpReference(plan_, t); }
    Eigen::Vector2d comPlan(double t) const;       ///< the preview controller's mass centre
    Eigen::Vector3d pelvisPlan(double t) const;    ///< pelvis origin before the stabilizer
    double comHeight() const { return com_height_; }

private:
    JointTargets anglesAt(double t, const Eigen::Vector2d& shift) const;
    JointTargets anglesFor(const Eigen::Vector3d& pelvis, double t) const;

    GroundWalkingParams p_;
    LegGeometry left_, right_;
    Eigen::Vector3d pelvis_start_;
    FootstepPlan plan_;
    double com_height_ = 0;
    CartTable cart_;
    std::vector<Eigen::Vector3d> cx_, cy_;   ///< cart states per sample
    std::vector<double> ux_, uy_;            ///< their jerks
    std::vector<Eigen::Vector2d> pelvis_xy_; ///< pelvis per sample
    mutable WalkingStabilizer stabilizer_;
    mutable double last_t_ = -1e9;
};

}  // namespace hydroleg
