// ZMP from known wrenches, and the ZMP frame.
#include "hydroleg/contact/zmp.h"

#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;
using Eigen::Vector2d;
using Eigen::Vector3d;

namespace {
// A foot pressed by a vertical load W at ground point c, seen by a sensor at `origin`.
FootWrench pressedAt(const Vector3d& origin, const Vector2d& c, double W, double ground_z = 0) {
    FootWrench w;
    w.origin = origin;
    w.force = Vector3d(0, 0, W);
    const Vector3d r = Vector3d(c.x(), c.y(), ground_z) - origin;  // from sensor to the load
    w.moment = r.cross(w.force);
    return w;
}
// A foot loaded by force f acting at the point c, seen by a sensor at `origin`.
FootWrench loadedAt(const Vector3d& origin, const Vector3d& c, const Vector3d& f) {
    FootWrench w;
    w.origin = origin;
    w.force = f;
    w.moment = (c - origin).cross(f);
    return w;
}
}  // namespace

TEST_CASE("single foot: the ZMP is where its load acts") {
    const FootWrench l = pressedAt(Vector3d(0.02, 0.09, 0.0), Vector2d(0.07, 0.11), 784.8);
    const FootWrench r;  // unloaded
    const auto p = zmpFromWrenches(l, r);
    REQUIRE(p);
    CHECK((*p - Vector2d(0.07, 0.11)).norm() < 1e-12);
}

TEST_CASE("both feet: the ZMP is the load-weighted mean of the two centres of pressure") {
    const FootWrench l = pressedAt(Vector3d(0, 0.089, 0), Vector2d(0.01, 0.10), 300);
    const FootWrench r = pressedAt(Vector3d(0, -0.089, 0), Vector2d(-0.02, -0.08), 500);
    const auto p = zmpFromWrenches(l, r);
    REQUIRE(p);
    CHECK(p->x() == doctest::Approx((300 * 0.01 + 500 * -0.02) / 800));
    CHECK(p->y() == doctest::Approx((300 * 0.10 + 500 * -0.08) / 800));
}

TEST_CASE("sensor above the sole: horizontal forces shift the ZMP by height × f_h / f_z") {
    // The load acts at ground point c with a horizontal component; the sensor sits 0.1 m up.
    const Vector3d c(0.03, 0.10, 0.0);
    const FootWrench l = loadedAt(Vector3d(0, 0.09, 0.1), c, Vector3d(80, -40, 800));
    const auto p = zmpFromWrenches(l, FootWrench{});
    REQUIRE(p);
    CHECK((*p - c.head<2>()).norm() < 1e-12);
    // Ignoring the height would misplace it by h·f_x/f_z = 0.01 m.
    FootWrench wrong = l;
    wrong.origin.z() = 0;
    CHECK((*zmpFromWrenches(wrong, FootWrench{}) - c.head<2>()).norm() > 0.005);
}

TEST_CASE("soles on floors of their own (a step): the ZMP on the load-weighted floor is each sole's centre of pressure") {
    // The left sole stands 3 cm up, on a step, pressed at c with a horizontal component; the right
    // is on the floor below. Alone, the left's ZMP on its own floor is c; on z = 0 it is off by
    // h·f_h/f_z (3 mm along x here).
    const Vector3d c(0.07, 0.10, 0.03);
    const FootWrench l = loadedAt(Vector3d(0.05, 0.09, 0.06), c, Vector3d(80, -40, 800));
    const FootWrench none;
    CHECK(loadWeightedFloor(l, none, 0.03, 0.0) == 0.03);
    const FramedZmp on_step = framedZmp(l, none, Vector3d(0, 0.09, 0.13), Vector3d(0, -0.09, 0.1), 20, 0.03);
    REQUIRE(on_step.valid);
    CHECK((on_step.world - c.head<2>()).norm() < 1e-12);
    const FramedZmp on_start = framedZmp(l, none, Vector3d(0, 0.09, 0.13), Vector3d(0, -0.09, 0.1), 20);
    CHECK(std::abs(on_start.world.x() - (c.x() - 0.03 * 80 / 800)) < 1e-12);  // the line of action, 3 cm lower
    // both loaded, each straight down at its own point: the loads weight the floors, and a
    // vertical load's centre of pressure does not depend on the plane, so the ZMP is their mean
    const FootWrench a = pressedAt(Vector3d(0, 0.089, 0.06), Vector2d(0.01, 0.10), 300, 0.03);
    const FootWrench b = pressedAt(Vector3d(0, -0.089, 0.03), Vector2d(-0.02, -0.08), 500, 0.0);
    CHECK(loadWeightedFloor(a, b, 0.03, 0.0) == doctest::Approx(300 * 0.03 / 800));
    const FramedZmp both = framedZmp(a, b, Vector3d(0, 0.089, 0.13), Vector3d(0, -0.089, 0.1), 20,
                                     loadWeightedFloor(a, b, 0.03, 0.0));
    CHECK(both.world.x() == doctest::Approx((300 * 0.01 + 500 * -0.02) / 800));
    // a sole pulled up (a negative reading) counts as unloaded; no load at all gives z = 0
    FootWrench pulled = b;
    pulled.force.z() = -50;
    CHECK(loadWeightedFloor(a, pulled, 0.03, -0.02) == 0.03);
    CHECK(loadWeightedFloor(none, none, 0.03, -0.02) == 0.0);
}

TEST_CASE("no load, no ZMP") {
    CHECK_FALSE(zmpFromWrenches(FootWrench{}, FootWrench{}).has_value());
    const FootWrench light = pressedAt(Vector3d::Zero(), Vector2d(0.1, 0.1), 0.5);
    CHECK_FALSE(zmpFromWrenches(light, FootWrench{}, 0.0, 1.0).has_value());
}

TEST_CASE("ZMP frame: origin between the ankles, y towards the left one, D half the span") {
    const ZmpFrame f = makeZmpFrame(Vector3d(0.1, 0.0889, 0.1), Vector3d(0.1, -0.0889, 0.1));
    CHECK(f.D == doctest::Approx(0.0889));
    CHECK((f.toFrame(Vector2d(0.1, 0.05)) - Vector2d(0, 0.05)).norm() < 1e-12);
    CHECK((f.toFrame(Vector2d(0.2, 0.0)) - Vector2d(0.1, 0)).norm() < 1e-12);
    // A turned stance: feet along x, left ankle ahead → the frame's y axis points along +x.
    const ZmpFrame g = makeZmpFrame(Vector3d(0.1, 0, 0), Vector3d(-0.1, 0, 0));
    CHECK(g.toFrame(Vector2d(0.05, 0)).y() == doctest::Approx(0.05));
    CHECK_THROWS_AS(makeZmpFrame(Vector3d(0, 0, 0), Vector3d(0, 0, 1)), std::invalid_argument);
}
