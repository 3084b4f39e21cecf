// A box on the compliant ground: it carries its weight, rests at the predicted depth, holds a
// sideways push below the friction limit without creeping, and slides above it.
#include "hydroleg/contact/contact_force.h"

#include <Simbody.h>
#include <doctest/doctest.h>

#include <cmath>

#include "simtk_names.h"

using namespace hydroleg;

namespace {

constexpr double kMass = 10.0, kG = 9.81;

struct Box {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Free body;
    GroundContactForce* contact = nullptr;
    ContactParams params;

    explicit Box(double push_N) {
        Force::Gravity(forces, matter, SimTK::UnitVec3(0, 0, -1), kG);
        body = MobilizedBody::Free(matter.Ground(), Transform(),
                                   Body::Rigid(MassProperties(kMass, Vec3(0), Inertia::brick(0.15, 0.05, 0.025) * kMass)),
                                   Transform());
        GroundContactForce::Patch patch{body, {}};
        for (double x : {-0.15, -0.05, 0.05, 0.15})
            for (double y : {-0.05, 0.05}) patch.points.push_back(Vec3(x, y, -0.025));
        params.stiffness_N_per_m = 1e5;
        params.dissipation_s_per_m = 2.0;
        params.friction_coefficient = 0.5;
        contact = new GroundContactForce({patch}, params);
        Force::Custom(forces, contact);
        if (push_N != 0) Force::ConstantForce(forces, body, Vec3(0), Vec3(push_N, 0, 0));
        system.addEventHandler(new ContactAnchorHandler(*contact, 1e-3));
        system.realizeTopology();
    }

    State run(double seconds) {
        State s = system.getDefaultState();
        body.setQToFitTranslation(s, Vec3(0, 0, 0.025 + 0.002));  // 2 mm above the ground
        system.realize(s, SimTK::Stage::Velocity);
        contact->resetAnchors(s);
        RungeKutta3Integrator integ(system);
        integ.setAccuracy(1e-4);
        integ.setMaximumStepSize(1e-3);
        TimeStepper ts(system, integ);
        ts.initialize(s);
        ts.stepTo(seconds);
        State out = integ.getState();
        system.realize(out, SimTK::Stage::Velocity);
        return out;
    }
};

}  // namespace

TEST_CASE("a box resting on the compliant ground carries its weight at the predicted depth") {
    Box box(0);
    const State s = box.run(1.0);
    CHECK(box.contact->normalForce(s, 0) == doctest::Approx(kMass * kG).epsilon(1e-3));
    // Eight linear springs in parallel: depth = m·g / (8 k).
    const double depth = 0.025 - box.body.getBodyOriginLocation(s)[2];
    CHECK(depth == doctest::Approx(kMass * kG / (8 * box.params.stiffness_N_per_m)).epsilon(1e-3));
    // The sensor at the box centre sees no moment of the symmetric load.
    const FootWrench w = box.contact->sensorWrench(s, 0, Vec3(0));
    CHECK(std::abs(w.moment.x()) < 1e-3);
    CHECK(std::abs(w.moment.y()) < 1e-3);
}

TEST_CASE("a push below mu*m*g holds the box still; above it the box slides") {
    Box held(0.4 * 0.5 * kMass * kG);  // 40% of the friction limit
    // The landing lets it skid about 2 mm (the cone is small while the load builds); after that
    // it must not creep: the same run stopped at 0.5 s and at 1.0 s ends at the same place.
    const State a1 = held.run(0.5), a2 = held.run(1.0);
    const double x1 = held.body.getBodyOriginLocation(a1)[0], x2 = held.body.getBodyOriginLocation(a2)[0];
    CHECK(std::abs(x2) < 3e-3);
    CHECK(std::abs(x2 - x1) < 1e-6);
    CHECK(std::abs(held.body.getBodyOriginVelocity(a2)[0]) < 1e-5);

    Box pushed(1.5 * 0.5 * kMass * kG);  // 150% of the limit: a = (1.5 − 1)·μ·g
    const State b = pushed.run(1.0);
    CHECK(pushed.body.getBodyOriginVelocity(b)[0] ==
          doctest::Approx(0.5 * 0.5 * kG * 1.0).epsilon(0.05));
}
