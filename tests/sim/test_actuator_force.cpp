// Single-joint Simbody checks: a pendulum's period, and a pendulum driven by the hydraulic
// actuator force element against the paper's linear model (1) solved independently
// (matrix exponential of the 3-state model).
#include "hydroleg/sim/actuator_force.h"
#include "hydroleg/actuation/joint_stop.h"

#include <Simbody.h>
#include "approx.h"
#include <doctest/doctest.h>
#include <unsupported/Eigen/MatrixFunctions>

#include <cmath>

#include "simtk_names.h"

using namespace hydroleg;

namespace {

// A point-like bob of mass m a distance l below a y-axis pin, plus inertia Ic about its COM.
struct Pendulum {
    MultibodySystem system;
    SimbodyMatterSubsystem matter{system};
    GeneralForceSubsystem forces{system};
    MobilizedBody::Pin pin;
    Pendulum(double m, double l, double Ic, double g, double damping) {
        Force::Gravity(forces, matter, UnitVec3(0, 0, -1), g);
        const Vec3 com(0, 0, -l);
        Body::Rigid body(MassProperties(m, com, Inertia(Ic).shiftFromMassCenter(com, m)));
        const Rotation R(UnitVec3(0, 1, 0), ZAxis);  // pin about +y
        pin = MobilizedBody::Pin(matter.Ground(), Transform(R), body, Transform(R));
        if (damping > 0) Force::MobilityLinearDamper(forces, pin, MobilizerUIndex(0), damping);
    }
};

double periodOf(Pendulum& p, double theta0) {
    p.system.realizeTopology();
    State s = p.system.getDefaultState();
    p.pin.setOneQ(s, 0, theta0);
    RungeKuttaMersonIntegrator integ(p.system);
    integ.setAccuracy(1e-10);
    TimeStepper ts(p.system, integ);
    ts.initialize(s);
    // Consecutive downward zero crossings of θ are one period apart (linear interpolation
    // inside 0.1 ms output intervals; the error is far below the tolerance).
    double prev_t = 0, prev_q = theta0, first = -1;
    for (int k = 1; k < 40000; ++k) {
        ts.stepTo(k * 1e-4);
        const double q = p.pin.getOneQ(integ.getState(), 0), t = integ.getTime();
        if (prev_q > 0 && q <= 0) {
            const double tc = prev_t + (t - prev_t) * prev_q / (prev_q - q);
            if (first >= 0) return tc - first;
            first = tc;
        }
        prev_t = t;
        prev_q = q;
    }
    return -1;
}

}  // namespace

TEST_CASE("pendulum period matches 2*pi*sqrt(I/(m*g*l)) at small amplitude (1e-5)") {
    const double m = 2.0, l = 0.5, Ic = 0.01, g = 9.81;
    Pendulum p(m, l, Ic, g, 0);
    const double T = periodOf(p, 1e-3);
    const double I = Ic + m * l * l;
    CHECK_REL(T, 2 * M_PI * std::sqrt(I / (m * g * l)), 1e-5);
}

TEST_CASE("Simbody pendulum + actuator force follows the paper's linear model (1)") {
    // Hip pitch/roll model, eq. (1): 1/I = 0.22, m·g·l/I = 14.2, c/I = 0.98.
    const double I = 1 / 0.22, K = 14.2 * I, c = 0.98 * I, g = 9.81;
    const double l = 0.4, m = K / (g * l), Ic = I - m * l * l;
    REQUIRE(Ic > 0);
    Pendulum p(m, l, Ic, g, c);
    ActuatorParams act;
    act.a = 4441.3;
    act.b = 14.14;
    act.c = 1.97;
    auto* element = new ActuatedJointsForce(p.matter, {{p.pin, act, JointPassive{}}});
    Force::Custom(p.forces, element);
    p.system.realizeTopology();
    State s = p.system.getDefaultState();
    const double u = 20.0;  // small: θ stays ≈ 0.03 rad, so sin θ ≈ θ to 2e-4
    const ActuatedJoint* force = &element->joint(0);
    force->setValve(s, u);
    RungeKuttaMersonIntegrator integ(p.system);
    integ.setAccuracy(1e-9);
    TimeStepper ts(p.system, integ);
    ts.initialize(s);

    Eigen::Matrix3d A;
    A << 0, 1, 0, -K / I, -c / I, 1 / I, 0, -act.a, -act.b;
    const Eigen::Vector3d B(0, 0, act.c);
    const Eigen::Vector3d x_inf = -A.inverse() * B * u;  // the linear model's steady state
    double worst_theta = 0, worst_tau = 0;
    for (double t = 0.05; t <= 2.0 + 1e-12; t += 0.05) {
        ts.stepTo(t);
        const Eigen::Vector3d x = x_inf - (A * t).exp() * x_inf;  // from rest: x(0) = 0
        worst_theta = std::max(worst_theta, std::abs(force->getAngle(integ.getState()) - x(0)));
        worst_tau = std::max(worst_tau, std::abs(force->getTorque(integ.getState()) - x(2)));
    }
    // Tolerance: the sin θ ≈ θ linearisation, (θ²/6) ≈ 2e-4 of θ, well above integration error.
    CHECK(worst_theta < 5e-4 * std::abs(x_inf(0)) + 1e-9);
    CHECK(worst_tau < 5e-4 * std::abs(x_inf(2)) + 1e-6);
    CHECK_REL(x_inf(0), act.c * u / (act.b * K), 1e-9);
}

TEST_CASE("the stop law: zero inside the range, -k*x*(1 +/- d*qdot) past a limit, never pulling") {
    JointPassive p;
    p.lower = -0.5;
    p.upper = 0.8;
    p.stop_stiffness = 1000;
    p.stop_dissipation = 2;
    CHECK(stopTorque(p, 0.3, 5.0) == 0);
    CHECK(stopTorque(p, 0.9, 0.0) == doctest::Approx(-100));             // -k*0.1
    CHECK(stopTorque(p, 0.9, 0.25) == doctest::Approx(-100 * 1.5));      // moving further in
    CHECK(stopTorque(p, 0.9, -1.0) == 0);                                // leaving fast: no pull
    CHECK(stopTorque(p, -0.6, 0.0) == doctest::Approx(100));
    CHECK(stopTorque(p, -0.6, -0.25) == doctest::Approx(100 * 1.5));
    CHECK(stopTorque(p, -0.6, 1.0) == 0);
    CHECK(stopEnergy(p, 0.9) == doctest::Approx(0.5 * 1000 * 0.01));
    CHECK(stopEnergy(p, 0.0) == 0);
    p.stop_stiffness = 0;
    CHECK(stopTorque(p, 2.0, 1.0) == 0);
}

TEST_CASE("the joint element's damping and stop equal Simbody's own damper and stop elements") {
    // Two copies of one pendulum: one with Force::MobilityLinearDamper + MobilityLinearStop,
    // one with the ActuatedJointsForce carrying the same damping and stop (torque state 0).
    // Their generalized accelerations must agree to rounding at states inside and past the
    // limits, moving either way.
    const double m = 2.0, l = 0.5, Ic = 0.01, g = 9.81, c = 3.0;
    JointPassive passive;
    passive.damping = c;
    passive.lower = -0.3;
    passive.upper = 0.4;
    passive.stop_stiffness = 500;
    passive.stop_dissipation = 1.5;
    Pendulum ref(m, l, Ic, g, c);
    Force::MobilityLinearStop(ref.forces, ref.pin, SimTK::MobilizerQIndex(0), passive.stop_stiffness,
                              passive.stop_dissipation, passive.lower, passive.upper);
    ref.system.realizeTopology();
    Pendulum ours(m, l, Ic, g, 0);
    ActuatorParams act;
    act.a = 1;
    act.b = 1;
    act.c = 1;
    Force::Custom(ours.forces, new ActuatedJointsForce(ours.matter, {{ours.pin, act, passive}}));
    ours.system.realizeTopology();
    int compared = 0;
    for (double q : {0.1, 0.45, -0.35})
        for (double u : {-2.0, 0.0, 2.0}) {
            State a = ref.system.getDefaultState(), b = ours.system.getDefaultState();
            ref.pin.setOneQ(a, 0, q);
            ref.pin.setOneU(a, 0, u);
            ours.pin.setOneQ(b, 0, q);
            ours.pin.setOneU(b, 0, u);
            ref.system.realize(a, SimTK::Stage::Acceleration);
            ours.system.realize(b, SimTK::Stage::Acceleration);
            const double ua = ref.pin.getOneUDot(a, 0), ub = ours.pin.getOneUDot(b, 0);
            CHECK_REL(ub, ua, 1e-12);
            ++compared;
        }
    CHECK(compared == 9);
}
