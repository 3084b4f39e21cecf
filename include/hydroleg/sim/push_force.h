// The Simbody force element of the scenario's pushes (disturbance/push.h): at every evaluation,
// each push that is on adds its world force at its point on its body, with the moment that
// point's offset from the body origin gives. The force depends on time alone, so the integrator
// sees it switch on and off at the push's instants; Heun's trapezoid at the 1 ms ticks then
// gives exactly F·duration when both ends fall on steps (tests/sim/test_push_force.cpp).
#pragma once

#include "hydroleg/disturbance/push.h"

#include <Simbody.h>

#include <vector>

namespace hydroleg {

class PushForce : public SimTK::Force::Custom::Implementation {
public:
    struct Applied {
        SimTK::MobilizedBody body;
        Push push;
    };
    explicit PushForce(std::vector<Applied> pushes);

    void calcForce(const SimTK::State& s, SimTK::Vector_<SimTK::SpatialVec>& bodyForces,
                   SimTK::Vector_<SimTK::Vec3>& particleForces, SimTK::Vector& mobilityForces) const override;
    SimTK::Real calcPotentialEnergy(const SimTK::State&) const override { return 0; }
    bool dependsOnlyOnPositions() const override { return false; }
    /// The total force the pushes apply at run time t (for the CSV and the frames) [N].
    Eigen::Vector3d totalForce(double t) const;
    const std::vector<Applied>& pushes() const { return pushes_; }

private:
    std::vector<Applied> pushes_;
};

}  // namespace hydroleg
