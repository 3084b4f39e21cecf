// contact.law hunt_crossley: f = k·δ·(1 + d·δ̇). A point mass hitting it is integrated here by
// RK4 and its rebound checked against the law's exact first integral: m·w/(1 + d·w) dw = −k·δ dδ
// gives (m/d)·(w − ln(1 + d·w)/d) + k·δ²/2 constant, so the speeds in (v) and out (u) satisfy
// v − ln(1 + d·v)/d = −u − ln(1 − d·u)/d, whatever k and m. For small d·v, u/v → 1 − (2/3)·d·v.
#include "hydroleg/contact/hunt_crossley.h"

#include "hydroleg/contact/contact_laws.h"
#include "hydroleg/contact/ground_contact.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>
#include <stdexcept>

using namespace hydroleg;

namespace {

/// The exit speed the first integral gives for entry speed v (bisection on (0, v)).
double exactExitSpeed(double v, double d) {
    const double target = v - std::log1p(d * v) / d;
    auto f = [&](double u) { return -u - std::log1p(-d * u) / d - target; };  // increasing in u
    double lo = 0, hi = std::min(v, 0.999999 / d);
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        (f(mid) < 0 ? lo : hi) = mid;
    }
    return 0.5 * (lo + hi);
}

/// A mass m meeting the law at speed v (no gravity), integrated by RK4 until it leaves: its speed then.
double simulatedExitSpeed(const ContactLaw& law, double m, double v, double dt) {
    double z = 0, zdot = -v;
    auto acc = [&](double zz, double vv) { return zz < 0 ? law.normalForce(zz, vv, 0) / m : 0.0; };
    z += zdot * 1e-12;  // just inside
    for (int i = 0; i < 10000000 && z < 0; ++i) {
        const double k1v = acc(z, zdot), k1z = zdot;
        const double k2v = acc(z + 0.5 * dt * k1z, zdot + 0.5 * dt * k1v), k2z = zdot + 0.5 * dt * k1v;
        const double k3v = acc(z + 0.5 * dt * k2z, zdot + 0.5 * dt * k2v), k3z = zdot + 0.5 * dt * k2v;
        const double k4v = acc(z + dt * k3z, zdot + dt * k3v), k4z = zdot + dt * k3v;
        z += dt / 6 * (k1z + 2 * k2z + 2 * k3z + k4z);
        zdot += dt / 6 * (k1v + 2 * k2v + 2 * k3v + k4v);
    }
    return zdot;
}

}  // namespace

TEST_CASE("hunt_crossley: a point mass rebounds at the speed of the law's first integral") {
    const double m = 2.0, k = 2.0e4;  // contact lasts about π·√(m/k) = 31 ms
    for (const double d : {0.05, 0.5, 1.5}) {
        const HuntCrossleyContact law(k, d);
        const double v = 0.4;
        const double u = simulatedExitSpeed(law, m, v, 1e-6);
        const double exact = exactExitSpeed(v, d);
        CAPTURE(d);
        CHECK_REL(u, exact, 3e-9);  // observed ≤ 2.4e-10
    }
    // slow impacts are almost elastic, the loss linear in the speed: u/v = 1 − (2/3)·d·v + O((d·v)²)
    const HuntCrossleyContact law(k, 0.05);
    const double v = 0.05;  // d·v = 0.0025
    // observed 2.8e-6, the (d·v)² term; d 5 % off moves the linear term by 8e-5
    CHECK_ABS(simulatedExitSpeed(law, m, v, 1e-6) / v, 1 - 2.0 / 3 * 0.05 * v, 1e-5);
}

TEST_CASE("hunt_crossley: no jump at touch-down, a held load at k·δ, and never a pull") {
    const HuntCrossleyContact law(1e5, 2.0);
    CHECK(law.normalForce(1e-6, -1.0, 0) == 0);           // above the ground
    CHECK_ABS(law.normalForce(-1e-9, -1.0, 0), 0, 1e-3);  // 1e5·1e-9·3 N: nothing like a dashpot's d·v
    CHECK_REL(law.normalForce(-2e-3, 0, 0), 200.0, 1e-12);  // at rest: the spring alone
    CHECK_REL(law.normalForce(-2e-3, -0.1, 0), 200.0 * 1.2, 1e-12);  // sinking at 0.1 m/s: ×(1 + 0.2)
    CHECK(law.normalForce(-2e-3, 1.0, 0) == 0);  // leaving faster than 1/d: no pull
    CHECK(law.heldStiffness() == 1e5);
    CHECK_FALSE(law.hasState());
    CHECK_THROWS_AS(HuntCrossleyContact(0, 1), std::invalid_argument);
    CHECK_THROWS_AS(HuntCrossleyContact(1e5, -1), std::invalid_argument);
}

TEST_CASE("the contact laws by name: each makes its own law, and an unknown name is refused") {
    CHECK(contactLawNames() == std::vector<std::string>{"zener_pad", "kelvin_voigt", "hunt_crossley"});
    ContactParams p;
    p.law = "hunt_crossley";
    p.stiffness_N_per_m = 3e4;
    p.dissipation_s_per_m = 0.5;
    const auto law = makeContactLaw(p);
    CHECK_REL(law->normalForce(-0.01, -0.2, 0), 3e4 * 0.01 * 1.1, 1e-12);
    p.stiffness_N_per_m = -1;
    CHECK_THROWS_WITH_AS(validate(p), doctest::Contains("stiffness_N_per_m"), std::invalid_argument);
    p.law = "hertz";
    CHECK_THROWS_AS(makeContactLaw(p), std::invalid_argument);
}
