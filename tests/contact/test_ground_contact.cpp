// The point contact law: hand values, continuity, the friction cone and the stick anchor.
#include "hydroleg/contact/ground_contact.h"

#include <doctest/doctest.h>

#include <stdexcept>

using namespace hydroleg;
using Eigen::Vector2d;
using Eigen::Vector3d;

TEST_CASE("normal force: Hunt–Crossley with a linear spring, zero above the ground") {
    ContactParams c;
    c.stiffness_N_per_m = 2e5;
    c.dissipation_s_per_m = 0.5;
    CHECK(pointContactForce(c, Vector3d(0, 0, 0.001), Vector3d::Zero(), Vector2d::Zero()).norm() == 0);
    // δ = 1 mm, sinking at 0.1 m/s: 2e5·0.001·(1 + 0.5·0.1) = 210 N
    const Vector3d f = pointContactForce(c, Vector3d(0, 0, -0.001), Vector3d(0, 0, -0.1), Vector2d::Zero());
    CHECK(f.z() == doctest::Approx(210.0));
    // Rising fast it never pulls.
    CHECK(pointContactForce(c, Vector3d(0, 0, -0.001), Vector3d(0, 0, 5), Vector2d::Zero()).z() == 0);
}

TEST_CASE("tangential spring towards the anchor, capped by the friction cone") {
    ContactParams c;
    c.stiffness_N_per_m = 1e5;
    c.dissipation_s_per_m = 0;
    c.friction_coefficient = 0.5;
    c.tangential_stiffness_N_per_m = 1e4;
    c.tangential_damping_Ns_per_m = 0;
    const Vector3d p(0.001, 0, -0.002);  // f_n = 200 N, cone 100 N
    const Vector3d f = pointContactForce(c, p, Vector3d::Zero(), Vector2d::Zero());
    CHECK(f.x() == doctest::Approx(-10.0));  // 1e4 · 1 mm, inside the cone
    const Vector3d g = pointContactForce(c, Vector3d(0.03, 0.04, -0.002), Vector3d::Zero(), Vector2d::Zero());
    CHECK(g.head<2>().norm() == doctest::Approx(100.0));  // on the cone, pointing back
    CHECK(g.x() / g.y() == doctest::Approx(0.75));
}

TEST_CASE("anchors: stick inside the cone, slip to its edge, re-seat when unloaded") {
    ContactParams c;
    c.stiffness_N_per_m = 1e5;
    c.dissipation_s_per_m = 0;
    c.friction_coefficient = 0.5;
    c.tangential_stiffness_N_per_m = 1e4;
    const Vector2d a(0, 0);
    CHECK((updatedAnchor(c, Vector3d(0.001, 0, -0.002), Vector3d::Zero(), a) - a).norm() == 0);
    const Vector2d slipped = updatedAnchor(c, Vector3d(0.05, 0, -0.002), Vector3d::Zero(), a);
    CHECK(slipped.x() == doctest::Approx(0.05 - 0.01));  // stretch μ f_n / k_t = 1 cm
    CHECK((updatedAnchor(c, Vector3d(0.3, 0.2, 0.01), Vector3d::Zero(), a) - Vector2d(0.3, 0.2)).norm() == 0);
}

TEST_CASE("contact parameters are validated") {
    ContactParams c;
    c.friction_coefficient = -1;
    CHECK_THROWS_WITH_AS(validate(c), "contact friction_coefficient = -1: must be >= 0",
                         std::invalid_argument);
}
