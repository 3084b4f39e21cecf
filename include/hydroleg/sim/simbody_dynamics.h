// The control stack's NominalDynamics (stack/nominal_dynamics.h) answered by the nominal model's
// own Simbody system: the believed configuration written into a state of that system (never the
// plant's) and Humanoid::supportTorques evaluated there. Runs use the tree's own Newton-Euler
// (stack/tree_nominal_dynamics.h), about a tenth of the instructions; this one is its reference,
// the two held equal on random states by tests/sim/test_believed_state.cpp.
#pragma once

#include "hydroleg/sim/humanoid.h"
#include "hydroleg/stack/nominal_dynamics.h"

#include <Simbody.h>

namespace hydroleg {

/// Where the model's system holds its pelvis when it is welded (its default state's pelvis).
PelvisPose weldedPelvisPose(const Humanoid& robot);

class SimbodyNominalDynamics final : public NominalDynamics {
public:
    /// `nominal`: the controller's model as a system of its own (outlives this object).
    explicit SimbodyNominalDynamics(const NominalHumanoid& nominal);

    PelvisPose weldedPelvis() const override { return welded_; }
    std::array<double, kNumJoints> supportTorques(const BelievedConfiguration& at, const std::array<double, 2>& share,
                                                  const Eigen::Vector3d& pelvis_accel,
                                                  const std::array<double, kNumJoints>& joint_accel) const override;
    /// The nominal system put in `at`, realized to `stage` (Position or Velocity).
    const SimTK::State& state(const BelievedConfiguration& at, SimTK::Stage stage) const;

private:
    const Humanoid& nominal_;
    PelvisPose welded_;
    mutable SimTK::State s_;  ///< scratch: overwritten by every call
};

}  // namespace hydroleg
