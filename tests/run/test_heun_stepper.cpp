// Heun's method on Simbody systems with known answers: one step of a mass on a spring is the
// closed-form map I + hA + (hA)²/2, the global error falls as h², a tight accuracy halves
// steps and buys accuracy, a spinning free body keeps a unit quaternion and turns at its rate,
// periodic handlers are called at count·interval in the order added, and a handler's stop ends
// the integration at its event.
#include "hydroleg/run/heun_stepper.h"

#include <Simbody.h>
#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <utility>
#include <vector>

#include "simtk_names.h"

using namespace hydroleg;

namespace {

constexpr double kOscillatorMass = 2.0, kStiffness = 50.0;  // ω = 5 rad/s

// A mass on a slider with a linear spring to the origin: x'' = −(k/m)·x.
struct Oscillator {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Slider body;

    Oscillator() {
        body = MobilizedBody::Slider(matter.Ground(), Transform(), Body::Rigid(MassProperties(kOscillatorMass, Vec3(0), Inertia(1))),
                                     Transform());
        Force::MobilityLinearSpring(forces, body, SimTK::MobilizerQIndex(0), kStiffness, 0.0);
        system.realizeTopology();
    }
    State start(double x0, double v0) {
        State s = system.getDefaultState();
        body.setOneQ(s, SimTK::MobilizerQIndex(0), x0);
        body.setOneU(s, MobilizerUIndex(0), v0);
        return s;
    }
};

// Records the times it is called at, and asks to stop at `stop_at` (if ≥ 0).
struct Recorder : SimTK::PeriodicEventHandler {
    Recorder(double interval, int id, std::vector<std::pair<double, int>>& log, double stop_at = -1)
        : SimTK::PeriodicEventHandler(interval), id_(id), log_(log), stop_at_(stop_at) {}
    void handleEvent(State& s, SimTK::Real, bool& terminate) const override {
        log_.push_back({s.getTime(), id_});
        terminate = stop_at_ >= 0 && s.getTime() >= stop_at_;
    }
    int id_;
    std::vector<std::pair<double, int>>& log_;
    double stop_at_;
};

}  // namespace

TEST_CASE("Heun on a mass on a spring: one step is the closed-form map, and the error falls as h squared") {
    Oscillator osc;
    const double w2 = kStiffness / kOscillatorMass, x0 = 0.1, v0 = 0.3;
    SUBCASE("one step") {
        State s = osc.start(x0, v0);
        HeunStepper heun(osc.system, s, 1.0);  // loose: the step is accepted whole
        const double h = 0.01;
        heun.stepTo(s, h);
        // y1 = (I + hA + h²A²/2)·y0 with A = [[0, 1], [−ω², 0]], A² = −ω²·I
        const double x1 = x0 + h * v0 - 0.5 * h * h * w2 * x0;
        const double v1 = v0 - h * w2 * x0 - 0.5 * h * h * w2 * v0;
        CHECK(s.getTime() == h);
        CHECK_REL(osc.body.getOneQ(s, SimTK::MobilizerQIndex(0)), x1, 1e-13);
        CHECK_REL(osc.body.getOneU(s, MobilizerUIndex(0)), v1, 1e-13);
        CHECK(heun.steps() == 1);
        CHECK(heun.rejected() == 0);
    }
    SUBCASE("second order") {
        const double w = std::sqrt(w2), T = 1.0;
        const double exact = x0 * std::cos(w * T) + v0 / w * std::sin(w * T);
        double err[2];
        for (int k = 0; k < 2; ++k) {
            const int n = k == 0 ? 100 : 200;
            State s = osc.start(x0, v0);
            HeunStepper heun(osc.system, s, 1.0);
            for (int i = 1; i <= n; ++i) heun.stepTo(s, T * i / n);
            err[k] = std::abs(osc.body.getOneQ(s, SimTK::MobilizerQIndex(0)) - exact);
        }
        CHECK(err[0] < 1e-3);
        CHECK_REL(err[0] / err[1], 4.0, 0.05);  // halving h quarters the error
    }
}

TEST_CASE("Heun's error estimate is h/2·(f1 − f0) in Simbody's weighted norm: a step 3 % inside the accuracy passes, 3 % outside is halved") {
    Oscillator osc;
    const double w2 = kStiffness / kOscillatorMass, x0 = 0.1, v0 = 0.3, h = 0.01;
    State probe = osc.start(x0, v0);
    osc.system.realize(probe, SimTK::Stage::Position);
    const double wu = probe.getUWeights()[0];
    // f0 = (v0, −ω²x0), f1 at the Euler predictor = (v0 − hω²x0, −ω²(x0 + h·v0)):
    // error = h/2·(f1 − f0) = (−h²ω²x0/2, −h²ω²v0/2); the q error weighed by w_u (N⁺ = 1 on a
    // slider), the u error by 1/max(|v0|, 1/w_u)
    const double e_q = 0.5 * h * h * w2 * x0, e_u = 0.5 * h * h * w2 * v0;
    const double norm = std::max(e_q * wu, e_u * (std::abs(v0) * wu > 1 ? 1 / std::abs(v0) : wu));
    for (const double margin : {1.03, 0.97}) {
        CAPTURE(margin);
        State s = osc.start(x0, v0);
        HeunStepper heun(osc.system, s, margin * norm);
        heun.stepTo(s, h);
        CHECK(s.getTime() == h);
        if (margin > 1) CHECK(heun.rejected() == 0);
        else CHECK(heun.rejected() >= 1);
    }
}

TEST_CASE("Heun's error control halves the steps a tight accuracy needs and is more accurate for it") {
    Oscillator osc;
    const double x0 = 0.1, v0 = 0.3, w = std::sqrt(kStiffness / kOscillatorMass);
    const double exact = x0 * std::cos(w) + v0 / w * std::sin(w);
    auto run = [&](double accuracy, long& rejected) {
        State s = osc.start(x0, v0);
        HeunStepper heun(osc.system, s, accuracy);
        for (int i = 1; i <= 20; ++i) heun.stepTo(s, 0.05 * i);  // 50 ms intervals
        rejected = heun.rejected();
        return std::abs(osc.body.getOneQ(s, SimTK::MobilizerQIndex(0)) - exact);
    };
    long loose_rejected = 0, tight_rejected = 0;
    const double loose = run(1.0, loose_rejected), tight = run(1e-5, tight_rejected);
    CHECK(loose_rejected == 0);
    CHECK(tight_rejected > 0);
    CHECK(tight < loose / 100);
}

TEST_CASE("Heun keeps a spinning free body's quaternion unit and turns it at its rate") {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    GeneralForceSubsystem forces(system);  // no gravity, no forces: torque-free spin
    MobilizedBody::Free body(matter.Ground(), Transform(),
                             Body::Rigid(MassProperties(1.0, Vec3(0), Inertia(0.1, 0.2, 0.3))), Transform());
    system.realizeTopology();
    State s = system.getDefaultState();
    const double rate = 3.0;  // rad/s about z, a principal axis: the spin stays steady
    body.setUToFitAngularVelocity(s, Vec3(0, 0, rate));
    HeunStepper heun(system, s, 1.0);
    for (int i = 1; i <= 1000; ++i) heun.stepTo(s, 1e-3 * i);
    const SimTK::Vector& q = s.getQ();
    CHECK_REL(std::sqrt(q[0] * q[0] + q[1] * q[1] + q[2] * q[2] + q[3] * q[3]), 1.0, 1e-14);
    system.realize(s, SimTK::Stage::Position);
    const SimTK::Rotation R = body.getBodyRotation(s);
    const double angle = std::atan2(R.asMat33()(1, 0), R.asMat33()(0, 0));  // about z
    CHECK_REL(angle, rate * 1.0, 1e-6);
}

TEST_CASE("HeunIntegration calls periodic handlers at count times interval, in the order added, and stops when asked") {
    Oscillator osc;
    std::vector<std::pair<double, int>> log;
    auto* a = new Recorder(0.002, 1, log);
    auto* b = new Recorder(0.005, 2, log, 0.02);  // asks to stop at t = 0.02
    osc.system.addEventHandler(a);
    osc.system.addEventHandler(b);
    osc.system.realizeTopology();
    State s = osc.start(0.1, 0);
    HeunIntegration integ(osc.system, {a, b}, 0.001, 1.0, s);
    CHECK(integ.initialize(s));  // both fire at t = 0
    CHECK(integ.advanceTo(s, 0.01));  // the events at 0.01 wait for the next call
    CHECK(s.getTime() == 0.01);
    CHECK(log.back().first == 0.008);
    CHECK_FALSE(integ.advanceTo(s, 1.0));  // b stops it at 0.02
    CHECK_REL(s.getTime(), 0.02, 1e-15);
    // the expected calls from the rule: each handler at count·interval, a before b at a tie
    std::vector<std::pair<double, int>> expected;
    for (int ms = 0; ms <= 20; ++ms) {
        if (ms % 2 == 0) expected.push_back({(ms / 2) * 0.002, 1});
        if (ms % 5 == 0) expected.push_back({(ms / 5) * 0.005, 2});
    }
    REQUIRE(log.size() == expected.size());
    for (std::size_t i = 0; i < log.size(); ++i) {
        CHECK(log[i].first == expected[i].first);  // exactly count·interval
        CHECK(log[i].second == expected[i].second);
    }
    // steps of at most 1 ms landing on 0.002·k and 0.005·k: 20 steps over 20 ms
    CHECK(integ.steps() == 20);
}

TEST_CASE("Heun with error_states multibody: an auxiliary state's error does not set the step, with all it does") {
    // the oscillator plus a z that integrates a 330 Hz sinusoid and drives nothing: with all
    // states measured it halves the steps; measuring the q's and u's only, the steps and the
    // oscillator's path are bit for bit those of the oscillator without the z
    const double x0 = 0.1, v0 = 0.3;
    auto run = [&](bool with_z, ErrorStates es, long& rejected) {
        Oscillator osc;
        if (with_z) {
            SimTK::Measure::Integrate fast(osc.forces, SimTK::Measure::Sinusoid(osc.forces, 10.0, 2 * SimTK::Pi * 330, 0.5),
                                           SimTK::Measure::Constant(osc.forces, 0.0));
            osc.system.realizeTopology();
        }
        State s = osc.start(x0, v0);
        REQUIRE(s.getNZ() == (with_z ? 1 : 0));
        HeunStepper heun(osc.system, s, 1e-3, es);
        for (int i = 1; i <= 20; ++i) heun.stepTo(s, 0.005 * i);
        rejected = heun.rejected();
        return osc.body.getOneQ(s, SimTK::MobilizerQIndex(0));
    };
    long plain = 0, all = 0, multibody = 0;
    const double x_plain = run(false, ErrorStates::All, plain);
    const double x_all = run(true, ErrorStates::All, all);
    const double x_multibody = run(true, ErrorStates::Multibody, multibody);
    CHECK(plain == 0);
    CHECK(all > 20);  // the z's error halves every interval's step, some more than once
    CHECK(multibody == 0);
    CHECK(test::sameBits(x_multibody, x_plain));
    CHECK(x_all != x_plain);  // its shorter steps moved the oscillator too
}

TEST_CASE("HeunStepper refuses a system with constraints") {
    MultibodySystem system;
    SimbodyMatterSubsystem matter(system);
    MobilizedBody::Free a(matter.Ground(), Transform(), Body::Rigid(MassProperties(1, Vec3(0), Inertia(1))), Transform());
    SimTK::Constraint::Rod(matter.Ground(), Vec3(0), a, Vec3(0), 1.0);
    system.realizeTopology();
    const State s = system.getDefaultState();
    CHECK_THROWS_AS(HeunStepper(system, s, 1e-3), std::invalid_argument);
}
