// A box on the compliant ground: it carries its weight, rests at the predicted depth, holds a
// sideways push below the friction limit without creeping, and slides above it.
#include "hydroleg/sim/contact_force.h"

#include <Simbody.h>
#include "approx.h"
#include <doctest/doctest.h>

#include <Eigen/Eigenvalues>

#include <cmath>
#include <vector>

#include "simtk_names.h"

using namespace hydroleg;

namespace {

constexpr double kBlockMass = 10.0, kGravity = 9.81;

struct Box {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Free body;
    GroundContactForce* contact = nullptr;
    ContactParams params;

    explicit Box(double push_N, const ContactParams* pads = nullptr) {
        Force::Gravity(forces, matter, SimTK::UnitVec3(0, 0, -1), kGravity);
        body = MobilizedBody::Free(matter.Ground(), Transform(),
                                   Body::Rigid(MassProperties(kBlockMass, Vec3(0), Inertia::brick(0.15, 0.05, 0.025) * kBlockMass)),
                                   Transform());
        GroundContactForce::Patch patch{body, {}};
        for (double x : {-0.15, -0.05, 0.05, 0.15})
            for (double y : {-0.05, 0.05}) patch.points.push_back(Vec3(x, y, -0.025));
        params.stiffness_N_per_m = 1e5;
        params.dissipation_s_per_m = 2.0;
        params.friction_coefficient = 0.5;
        if (pads) params = *pads;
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

/// The positive peaks of samples x(t), each placed by the parabola through its three samples.
void positivePeaks(const std::vector<double>& t, const std::vector<double>& x, std::vector<double>& pt,
                   std::vector<double>& px) {
    for (std::size_t i = 1; i + 1 < x.size(); ++i)
        if (x[i] > x[i - 1] && x[i] >= x[i + 1] && x[i] > 0) {
            const double a = 0.5 * (x[i + 1] - 2 * x[i] + x[i - 1]), b = 0.5 * (x[i + 1] - x[i - 1]);
            const double d = -b / (2 * a);
            pt.push_back(t[i] + d * (t[i + 1] - t[i]));
            px.push_back(x[i] + b * d + a * d * d);
        }
}

}  // namespace

TEST_CASE("a box resting on the compliant ground carries its weight at the predicted depth") {
    Box box(0);
    const State s = box.run(1.0);
    CHECK_REL(box.contact->normalForce(s, 0), kBlockMass * kGravity, 1e-3);
    // Eight linear springs in parallel: depth = m·g / (8 k).
    const double depth = 0.025 - box.body.getBodyOriginLocation(s)[2];
    CHECK_REL(depth, kBlockMass * kGravity / (8 * box.params.stiffness_N_per_m), 1e-3);
    // The sensor at the box centre sees no moment of the symmetric load.
    const FootWrench w = box.contact->sensorWrench(s, 0, Vec3(0));
    CHECK(std::abs(w.moment.x()) < 1e-3);
    CHECK(std::abs(w.moment.y()) < 1e-3);
}

TEST_CASE("a push below mu*m*g holds the box still, above it the box slides") {
    Box held(0.4 * 0.5 * kBlockMass * kGravity);  // 40% of the friction limit
    // The landing lets it skid about 2 mm (the cone is small while the load builds); after that
    // it must not creep: the same run stopped at 0.5 s and at 1.0 s ends at the same place.
    const State a1 = held.run(0.5), a2 = held.run(1.0);
    const double x1 = held.body.getBodyOriginLocation(a1)[0], x2 = held.body.getBodyOriginLocation(a2)[0];
    CHECK(std::abs(x2) < 3e-3);
    CHECK(std::abs(x2 - x1) < 1e-6);
    CHECK(std::abs(held.body.getBodyOriginVelocity(a2)[0]) < 1e-5);

    Box pushed(1.5 * 0.5 * kBlockMass * kGravity);  // 150% of the limit: a = (1.5 − 1)·μ·g
    const State b = pushed.run(1.0);
    CHECK_REL(pushed.body.getBodyOriginVelocity(b)[0], 0.5 * 0.5 * kGravity * 1.0, 1e-5);  // observed 1.4e-6
}

TEST_CASE("a box set down on rubber pads rests at m·g/(8·k_r) and its bounce decays as the Zener solid predicts") {
    ContactParams rubber;
    rubber.stiffness_N_per_m = 2.5e5;
    rubber.loss_factor = 0.3;
    rubber.reference_frequency_hz = 70;  // near the bounce: √(8·k'/m) ≈ 450 rad/s
    rubber.relaxation_time_s = 0.002;
    rubber.dissipation_s_per_m = 0;      // the pads' loss alone
    rubber.friction_coefficient = 0.5;
    Box box(0, &rubber);
    const PadSprings p = padSprings(rubber);
    // set down touching the ground, at rest, pads relaxed: it sinks and rings about its rest depth
    State s = box.system.getDefaultState();
    box.body.setQToFitTranslation(s, Vec3(0, 0, 0.025));
    box.system.realize(s, SimTK::Stage::Velocity);
    box.contact->resetAnchors(s);
    box.contact->relaxPads(s);
    RungeKutta3Integrator integ(box.system);
    integ.setAccuracy(1e-7);
    integ.setMaximumStepSize(1e-4);
    TimeStepper ts(box.system, integ);
    ts.initialize(s);
    const double rest = kBlockMass * kGravity / (8 * p.relaxed_N_per_m);
    std::vector<double> t, x;  // time, deflection from the rest depth
    for (int i = 1; i <= 800; ++i) {  // 80 ms in 0.1 ms samples
        ts.stepTo(i * 1e-4);
        t.push_back(i * 1e-4);
        x.push_back(0.025 - box.body.getBodyOriginLocation(integ.getState())[2] - rest);
    }
    // the linear model of the box on 8 pads: [x, v, w − x_rest], its oscillatory eigenvalue
    Eigen::Matrix3d A;
    const double kr = 8 * p.relaxed_N_per_m, ka = 8 * p.arm_N_per_m, tau = p.relaxation_time_s;
    A << 0, 1, 0, -(kr + ka) / kBlockMass, 0, ka / kBlockMass, 1 / tau, 0, -1 / tau;
    double sigma = 0, omega = 0;
    for (const auto& l : Eigen::EigenSolver<Eigen::Matrix3d>(A).eigenvalues())
        if (l.imag() > 0) sigma = -l.real(), omega = l.imag();
    REQUIRE(omega > 0);
    // the measured decay: successive peaks of the deflection
    std::vector<double> pt, px;
    positivePeaks(t, x, pt, px);
    REQUIRE(pt.size() >= 4);  // from the second peak on: the creep mode has died out
    const double measured_sigma = std::log(px[1] / px[3]) / (pt[3] - pt[1]);
    const double measured_omega = 4 * M_PI / (pt[3] - pt[1]);
    CHECK_REL(measured_sigma, sigma, 0.005);  // observed 0.04 %
    CHECK_REL(measured_omega, omega, 1e-3);   // observed 0.006 %
    // and after a second it rests at the relaxed springs' depth, carrying its weight
    ts.stepTo(1.0);
    State end = integ.getState();
    box.system.realize(end, SimTK::Stage::Velocity);
    CHECK_REL(0.025 - box.body.getBodyOriginLocation(end)[2], rest, 1e-9);  // observed 1.6e-14
    CHECK_REL(box.contact->normalForce(end, 0), kBlockMass * kGravity, 1e-5);
}

TEST_CASE("contact.law kelvin_voigt: a box rests at m·g/(8·k) and bounces as a damped oscillator, the state unused") {
    ContactParams kv;
    kv.law = "kelvin_voigt";
    kv.stiffness_N_per_m = 2.5e5;
    kv.damping_Ns_per_m = 20;  // per point: ζ = 8d / (2·√(8k·m)) = 0.0894
    kv.friction_coefficient = 0.5;
    Box box(0, &kv);
    CHECK_FALSE(box.contact->law().hasState());
    CHECK(box.contact->law().heldStiffness() == kv.stiffness_N_per_m);
    // set down at 1.5 times its rest depth (0.049 mm), at rest: it rings down about the depth
    const double K = 8 * kv.stiffness_N_per_m, D = 8 * kv.damping_Ns_per_m, rest = kBlockMass * kGravity / K;
    State s = box.system.getDefaultState();
    box.body.setQToFitTranslation(s, Vec3(0, 0, 0.025 - 1.5 * rest));
    box.system.realize(s, SimTK::Stage::Velocity);
    box.contact->resetAnchors(s);
    RungeKutta3Integrator integ(box.system);
    integ.setAccuracy(1e-8);
    integ.setMaximumStepSize(1e-5);
    TimeStepper ts(box.system, integ);
    ts.initialize(s);
    std::vector<double> t, x;
    for (int i = 1; i <= 3000; ++i) {  // 60 ms in 20 µs samples: four periods
        ts.stepTo(i * 2e-5);
        t.push_back(i * 2e-5);
        x.push_back(0.025 - box.body.getBodyOriginLocation(integ.getState())[2] - rest);
    }
    // x'' + (D/m)·x' + (K/m)·x = 0 (half the rest depth never lifts it): decay σ = D / 2m,
    // frequency ω = √(K/m − σ²)
    const double sigma = D / (2 * kBlockMass), omega = std::sqrt(K / kBlockMass - sigma * sigma);
    std::vector<double> pt, px;
    positivePeaks(t, x, pt, px);
    REQUIRE(pt.size() >= 3);
    const double measured_sigma = std::log(px[0] / px[2]) / (pt[2] - pt[0]);
    const double measured_omega = 4 * M_PI / (pt[2] - pt[0]);
    CHECK_REL(measured_sigma, sigma, 2e-6);  // observed 1.9e-7
    CHECK_REL(measured_omega, omega, 2e-7);  // observed 1.4e-8
    ts.stepTo(2.0);  // e^(−σ·2 s) = 1e-7 of the start's offset left
    State end = integ.getState();
    box.system.realize(end, SimTK::Stage::Velocity);
    CHECK_REL(0.025 - box.body.getBodyOriginLocation(end)[2], rest, 1e-6);
    CHECK_REL(box.contact->normalForce(end, 0), kBlockMass * kGravity, 1e-6);
    CHECK(box.contact->padArm(end, 0) == 0);
}

TEST_CASE("contact.law hunt_crossley: a box dropped flat rebounds as the 1-D law predicts and rests at m·g/(8·k)") {
    ContactParams hc;
    hc.law = "hunt_crossley";
    hc.stiffness_N_per_m = 2.5e7;  // the contact lasts π·√(m/8k) = 0.7 ms
    hc.dissipation_s_per_m = 1.0;
    hc.friction_coefficient = 0.5;
    Box box(0, &hc);
    CHECK_FALSE(box.contact->law().hasState());
    const double v = 0.3, drop = 1e-4;  // released 0.1 mm above the ground at −0.3 m/s
    // the reference: flat, the 8 points act as one law 8k·δ·(1 + d·δ̇) on the box's height, with
    // gravity, integrated by RK4 at 0.1 µs until the box leaves the ground
    const double K = 8 * hc.stiffness_N_per_m, d = hc.dissipation_s_per_m;
    auto acc = [&](double z, double vz) {
        return -kGravity + (z < 0 ? K * -z * std::max(0.0, 1 - d * vz) / kBlockMass : 0.0);
    };
    double z = drop, vz = -v, t_off = 0;
    for (int i = 0; i < 1000000; ++i) {
        const double h = 1e-7;
        const double a1 = acc(z, vz), a2 = acc(z + 0.5 * h * vz, vz + 0.5 * h * a1);
        const double a3 = acc(z + 0.5 * h * (vz + 0.5 * h * a1), vz + 0.5 * h * a2);
        const double a4 = acc(z + h * (vz + 0.5 * h * a2), vz + h * a3);
        const double z_next = z + h * (vz + h / 6 * (a1 + a2 + a3));
        vz += h / 6 * (a1 + 2 * a2 + 2 * a3 + a4);
        const bool left = z < 0 && z_next >= 0;
        z = z_next;
        if (left) {
            t_off = (i + 1) * h;
            break;
        }
    }
    REQUIRE(t_off > 0);
    const double v_out = vz;
    CHECK(v_out < 0.9 * v);  // the loss is there: about (2/3)·d·v = 20 %
    CHECK(v_out > 0.6 * v);
    // Simbody's box, sampled 10 µs apart: its speed at the first sample after leaving, less
    // gravity's since, against the reference
    State s = box.system.getDefaultState();
    box.body.setQToFitTranslation(s, Vec3(0, 0, 0.025 + drop));
    box.body.setUToFitLinearVelocity(s, Vec3(0, 0, -v));
    box.system.realize(s, SimTK::Stage::Velocity);
    box.contact->resetAnchors(s);
    RungeKutta3Integrator integ(box.system);
    integ.setAccuracy(1e-9);
    integ.setMaximumStepSize(1e-6);
    TimeStepper ts(box.system, integ);
    ts.initialize(s);
    double after = std::nan("");
    for (int i = 1; i <= 1000; ++i) {
        const double t = i * 1e-5;
        ts.stepTo(t);
        if (t <= t_off) continue;
        after = box.body.getBodyOriginVelocity(integ.getState())[2] + kGravity * (t - t_off);
        break;
    }
    // observed 1.9e-9; the reference finds its lift-off to within its 0.1 µs step, g·0.1 µs = 1e-6 m/s
    CHECK_ABS(after, v_out, 2e-6);
    // set down at its rest depth, at rest, it carries its weight
    const double rest = kBlockMass * kGravity / K;
    State r = box.system.getDefaultState();
    box.body.setQToFitTranslation(r, Vec3(0, 0, 0.025 - rest));
    box.system.realize(r, SimTK::Stage::Velocity);
    box.contact->resetAnchors(r);
    CHECK_REL(box.contact->normalForce(r, 0), kBlockMass * kGravity, 1e-9);
}
