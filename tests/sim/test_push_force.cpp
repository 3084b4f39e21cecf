// The push force element on a free body in empty space, in closed form: the momentum a push
// gives is F·duration (Heun's trapezoid at 1 ms steps, a push on step boundaries), and
// repeated pushes add theirs; a push off the mass centre also spins the body by r × F·T.
#include "hydroleg/sim/push_force.h"
#include "hydroleg/run/heun_stepper.h"

#include "approx.h"
#include "simtk_names.h"

#include <cmath>
#include <vector>

using namespace hydroleg;
using SimTK::SpatialVec;
using SimTK::Vec3;

namespace {

constexpr double kPushedMass = 80.0;

struct FreeBody {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Free body;
    const PushForce* push = nullptr;

    explicit FreeBody(const std::vector<Push>& pushes) {
        // a stiff spin (principal inertias 40 kg·m²) so an off-centre push turns it slowly
        body = MobilizedBody::Free(matter.Ground(), SimTK::Transform(),
                                   Body::Rigid(MassProperties(kPushedMass, Vec3(0), Inertia(40))), SimTK::Transform());
        std::vector<PushForce::Applied> applied;
        for (const Push& p : pushes) applied.push_back({body, p});
        auto* element = new PushForce(applied);
        Force::Custom(forces, element);
        push = element;
        system.realizeTopology();
    }
    /// Heun at 1 ms steps to t_end from rest; the body's spatial momentum there (angular about
    /// the mass centre, then linear).
    SpatialVec momentumAt(double t_end) {
        State s = system.getDefaultState();
        HeunIntegration heun(system, {}, 1e-3, 1e-2, s);
        heun.initialize(s);
        heun.advanceTo(s, t_end);
        system.realize(s, SimTK::Stage::Velocity);
        const Vec3 w = body.getBodyAngularVelocity(s), v = body.getBodyOriginVelocity(s);
        return SpatialVec(40.0 * w, kPushedMass * v);
    }
};

}  // namespace

TEST_CASE("a push through the mass centre gives the body F·duration of momentum") {
    Push p;
    p.body = "box";
    p.force_N = Eigen::Vector3d(300, -120, 50);
    p.start_s = 0.2;
    p.duration_s = 0.1;
    FreeBody b({p});
    const SpatialVec h = b.momentumAt(0.5);
    for (int k = 0; k < 3; ++k) CHECK_REL(h[1][k], p.force_N[k] * p.duration_s, 1e-12);
    CHECK_ABS(h[0].norm(), 0.0, 1e-12);
    // halfway through, half the impulse and the trapezoid's half step at the state's own
    // instant: 300 N · (0.05 + 0.0005) s (each edge is smeared over one step, symmetrically)
    FreeBody half({p});
    CHECK_REL(half.momentumAt(0.25)[1][0], 300 * 0.0505, 1e-12);
    CHECK_REL(b.push->totalForce(0.25).x(), 300.0, 1e-15);
    CHECK(b.push->totalForce(0.3).norm() == 0);
}

TEST_CASE("repeated pushes add their impulses, an off-centre push spins the body by r × F·T") {
    Push p;
    p.force_N = Eigen::Vector3d(0, 200, 0);
    p.point = Eigen::Vector3d(0.1, 0, 0);
    p.start_s = 0.1;
    p.duration_s = 0.05;
    p.period_s = 0.2;
    p.count = 3;
    FreeBody b({p});
    const SpatialVec h = b.momentumAt(1.0);
    CHECK_REL(h[1][1], 3 * 200 * 0.05, 1e-12);
    // r × F = 0.1 x̂ × 200 ŷ = 20 N·m about z, for 0.15 s: 3 N·m·s. The body turns 3/40 rad
    // by the end, the arm with it, which costs 1 − cos(turn) < 0.3 % of the moment: bound 1 %.
    CHECK_REL(h[0][2], 20.0 * 0.15, 1e-2);
}
