// The floor the planner does not know: its height and plane under a point, checked against
// depths worked by hand, and the contact law pressing along that plane's normal.
#include "hydroleg/contact/ground_contact.h"
#include "hydroleg/contact/kelvin_voigt.h"
#include "hydroleg/contact/terrain.h"

#include "approx.h"

#include <cmath>
#include <stdexcept>

using namespace hydroleg;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
constexpr double kDeg = M_PI / 180;

/// A linear spring per point (1e5 N/m, no dashpot) and a stiff stick spring, friction μ.
ContactParams springContact(double mu) {
    ContactParams c;
    c.law = "kelvin_voigt";
    c.stiffness_N_per_m = 1e5;
    c.damping_Ns_per_m = 0;
    c.friction_coefficient = mu;
    c.tangential_stiffness_N_per_m = 1e4;
    c.tangential_damping_Ns_per_m = 0;
    return c;
}
}  // namespace

TEST_CASE("a floor step: the height jumps at x and the depth is measured from the new level") {
    Terrain t;
    t.steps.push_back({0.5, -0.01});  // 1 cm down from x = 0.5 m
    CHECK(t.height(0.49, 0.3) == 0.0);
    CHECK(t.height(0.5, -0.3) == -0.01);
    // a sole point 4 mm above the old floor, past the edge, is 14 mm above the new one
    const GroundPlane g = t.planeAt(0.6, 0);
    CHECK_ABS(heightAbove(g, Vector3d(0.6, 0, 0.004)), 0.014, 1e-15);
    t.steps.push_back({0.8, 0.02});  // then 2 cm up: net +1 cm
    CHECK_ABS(t.height(1.0, 0), 0.01, 1e-15);
    CHECK(t.planeAt(1.0, 0).normal == Vector3d::UnitZ());
}

TEST_CASE("a 2 degree slope from x = 0.4 m: height, normal and depth by hand") {
    Terrain t;
    t.slopes.push_back({2 * kDeg, 0, 0.4});
    const double h = std::tan(2 * kDeg) * 0.6;  // at x = 1.0 m: 20.952 mm
    CHECK_REL(t.height(1.0, 0.1), h, 1e-15);
    CHECK(t.height(0.3, 0.1) == 0.0);
    const GroundPlane g = t.planeAt(1.0, 0);
    CHECK_ABS(g.normal.x(), -std::sin(2 * kDeg), 1e-15);
    CHECK_ABS(g.normal.z(), std::cos(2 * kDeg), 1e-15);
    // a point at z = 0 above x = 1.0 is h·cos 2° deep along the normal
    CHECK_REL(heightAbove(g, Vector3d(1.0, 0, 0)), -h * std::cos(2 * kDeg), 1e-14);
    // a cross slope tilts y everywhere
    Terrain cross;
    cross.slopes.push_back({0, 3 * kDeg, 0});
    CHECK_REL(cross.height(-2.0, 0.2), 0.2 * std::tan(3 * kDeg), 1e-15);
}

TEST_CASE("contact on the slope pushes along its normal, the stick spring lies in its plane") {
    Terrain t;
    t.slopes.push_back({2 * kDeg, 0, 0.0});
    const ContactParams c = springContact(1.0);
    const KelvinVoigtContact law(c.stiffness_N_per_m, 0);
    const Vector3d p(1.0, 0, std::tan(2 * kDeg) * 1.0 - 0.002 / std::cos(2 * kDeg));  // 2 mm deep along the normal
    const GroundPlane g = t.planeAt(p.x(), p.y());
    // anchored at the point's foot on the plane (where an unloaded point re-seats): no stretch,
    // the force is 1e5 · 2 mm = 200 N along n
    const Vector2d foot = updatedAnchor(c, law, g, p + 0.01 * g.normal, Vector3d::Zero(), Vector2d(9, 9), 0);
    CHECK_ABS(foot.x(), p.x() + 0.002 * g.normal.x(), 1e-15);
    const Vector3d f = pointContactForce(c, law, g, p, Vector3d::Zero(), foot, 0);
    CHECK_REL(f.norm(), 200.0, 1e-9);
    CHECK_ABS(f.normalized().dot(g.normal), 1.0, 1e-12);
    // anchored 5 mm uphill in plan: the stretch along the slope is 5 mm / cos 2°
    const Vector3d f2 = pointContactForce(c, law, g, p, Vector3d::Zero(), foot + Vector2d(0.005, 0), 0);
    const Vector3d ft = f2 - f2.dot(g.normal) * g.normal;
    CHECK_REL(ft.norm(), 1e4 * 0.005 / std::cos(2 * kDeg), 1e-9);
    CHECK_REL(f2.dot(g.normal), 200.0, 1e-9);
    CHECK(ft.x() > 0);  // towards the anchor
    // flat ground through the general path: the flat law's numbers exactly
    const GroundPlane flat;
    const Vector3d q(0.2, 0.1, -0.001);
    const Vector3d v(0.03, -0.02, -0.05);
    const Vector2d a(0.199, 0.1005);
    CHECK((pointContactForce(c, law, flat, q, v, a, 0) - pointContactForce(c, law, q, v, a, 0)).norm() == 0);
    CHECK((updatedAnchor(c, law, flat, q, v, a, 0) - updatedAnchor(c, law, q, v, a, 0)).norm() == 0);
}

TEST_CASE("a slipping point on the slope: the new anchor sits at the cone's edge in the plane") {
    Terrain t;
    t.slopes.push_back({2 * kDeg, 0, 0.0});
    const ContactParams c = springContact(0.5);
    const KelvinVoigtContact law(c.stiffness_N_per_m, 0);
    const Vector3d p(1.0, 0, std::tan(2 * kDeg) - 0.002 / std::cos(2 * kDeg));  // f_n = 200 N, stretch ≤ 1 cm
    const GroundPlane g = t.planeAt(p.x(), p.y());
    const Vector2d next = updatedAnchor(c, law, g, p, Vector3d::Zero(), Vector2d(0.95, 0), 0);
    // the allowed stretch, 1 cm along the slope from the point's foot, is 1 cm · cos 2° in plan
    const double foot_x = p.x() + 0.002 * g.normal.x();
    CHECK_REL(foot_x - next.x(), 0.01 * std::cos(2 * kDeg), 1e-9);
}

TEST_CASE("a soft patch is found under a point, features out of range are refused") {
    Terrain t;
    t.patches.push_back({0.5, 1.0, -0.2, 0.2, 0.3});
    CHECK(t.planeAt(0.7, 0).patch == 0);
    CHECK(t.planeAt(0.7, 0.3).patch == -1);
    t.patches[0].stiffness_scale = 0;
    CHECK_THROWS_WITH_AS(validate(t), "terrain soft_patch stiffness_scale = 0: must be in (0, 10]",
                         std::invalid_argument);
}
