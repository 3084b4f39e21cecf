// The plant's linear model at a state, from Simbody itself: ẋ = A·δx + B·δu about the state, x
// the whole simulated state — one coordinate and one rate per degree of freedom (the joints'
// angles; on the ground also the pelvis's rotation vector about the world axes from its
// orientation at the state, and its position), the 14 actuator torques and, on the ground, the
// sole pads' states — and u the 14 valve commands. Each Jacobian column is a central difference
// of Simbody's derivatives (q̇, u̇, ż at Stage::Acceleration), with a step per state scaled to
// the state's size; the same column at half the step says how far the differences can be
// trusted (step_residual). The contact anchors are held: a linear model sees the stick springs.
#pragma once

#include "hydroleg/sim/humanoid.h"

#include <Simbody.h>

#include <Eigen/Dense>

#include <array>
#include <string>
#include <vector>

namespace hydroleg {

struct Linearization {
    /// names: q:<joint>, u:<joint>, tau:<joint>, q:pelvis_{rx,ry,rz,x,y,z}, u:pelvis_..., pad:<k>
    std::vector<std::string> states;
    Eigen::MatrixXd A, B;
    /// The largest change of an entry between the steps h and h/2, relative to its row's largest
    /// entry.
    double step_residual = 0;
    std::array<int, kNumJoints> angle{}, rate{}, torque{};  ///< each joint's θ, θ̇, τ rows
    Eigen::VectorXcd eigenvalues() const;
};

/// The linearization at `s` (realized to Model or later; its valve commands the operating
/// input). `s` is not changed.
Linearization linearize(const Humanoid& robot, const SimTK::State& s);

/// The state the plant holds the joints at q still: on the ground standing (makeStandingState),
/// else with the pelvis welded; each actuator at the torque that holds the posture and each valve
/// at the command that holds that torque (holdingValve), so ẋ ≈ 0.
SimTK::State holdingState(const Humanoid& robot, const std::array<double, kNumJoints>& q);

}  // namespace hydroleg
