// The control stack's NominalDynamics (stack/nominal_dynamics.h) answered by the nominal model's
// tree alone (model/tree_dynamics.h): plain Eigen, no multibody engine. It gives what
// sim/simbody_dynamics.h gives from the nominal model's own Simbody system, the feed-forward's
// inverse dynamics with the ground's push shared between the feet, at about a tenth of the
// instructions (docs/performance.md); tests/sim/test_believed_state.cpp holds the two equal.
#pragma once

#include "hydroleg/model/robot_model.h"
#include "hydroleg/model/tree_dynamics.h"
#include "hydroleg/stack/nominal_dynamics.h"

namespace hydroleg {

class TreeNominalDynamics final : public NominalDynamics {
public:
    /// `ground`: the pelvis is free and the ground's push goes to the feet; else it is welded at
    /// `welded`, where the configurations that are not floating put it.
    TreeNominalDynamics(const RobotModel& nominal, bool ground, const PelvisPose& welded);

    PelvisPose weldedPelvis() const override { return welded_; }
    std::array<double, kNumJoints> supportTorques(const BelievedConfiguration& at, const std::array<double, 2>& share,
                                                  const Eigen::Vector3d& pelvis_accel,
                                                  const std::array<double, kNumJoints>& joint_accel) const override;

private:
    mutable TreeDynamics tree_;  ///< scratch: overwritten by every call
    bool ground_;
    PelvisPose welded_;
    std::array<int, 2> foot_;  ///< the feet's links: left, right
    Eigen::Vector3d sole_;     ///< the sole's centre in the foot's frame
};

}  // namespace hydroleg
