// The sensors together: ideal readings are the truth bit for bit; otherwise each joint's angle is
// its potentiometer's, its rate the differentiated potentiometer, and everything arrives
// delay_ticks late; the same seed gives the same readings.
#include "hydroleg/sensors/sensor_suite.h"

#include "approx.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace hydroleg;

namespace {

PlantTruth truthAt(int k) {
    PlantTruth t;
    for (int i = 0; i < kNumJoints; ++i) {
        t.angle[i] = 0.1 * std::sin(0.01 * k + i);
        t.rate[i] = std::cos(0.01 * k + i);
        t.torque[i] = 50.0 + k + i;
    }
    t.sole_force = {Eigen::Vector3d(1, 2, 400.0 + k), Eigen::Vector3d(-1, 0, 380)};
    t.sole_torque = {Eigen::Vector3d(3, 4, 0.5), Eigen::Vector3d(0, -2, 0)};
    return t;
}

}  // namespace

TEST_CASE("SensorSuite, ideal: the readings are the plant's values, bit for bit") {
    SensorSuite s(SensorConfig(), 1e-3);
    CHECK(s.ideal());
    SensorReadings r;
    for (int k = 0; k < 10; ++k) {
        const PlantTruth t = truthAt(k);
        s.read(t, r);
        CHECK(r.angle == t.angle);
        CHECK(r.rate == t.rate);
        CHECK(r.torque == t.torque);
        CHECK(r.sole_force[0] == t.sole_force[0]);
        CHECK(r.sole_torque[1] == t.sole_torque[1]);
    }
}

TEST_CASE("SensorSuite: the potentiometer's counts, their backward difference as the rate, and a two-tick delay") {
    SensorConfig c;
    c.ideal = false;
    c.potentiometer.resolution = 1e-3;
    c.delay_ticks = 2;
    SensorSuite s(c, 1e-3);
    std::vector<SensorReadings> out(12);
    for (int k = 0; k < 12; ++k) s.read(truthAt(k), out[k]);
    for (int k = 3; k < 12; ++k) {
        CAPTURE(k);
        const PlantTruth now = truthAt(k - 2), before = truthAt(k - 3);
        for (int i = 0; i < kNumJoints; ++i) {
            const double counts = quantize(now.angle[i], 1e-3);
            CHECK(out[k].angle[i] == counts);
            CHECK_ABS(out[k].rate[i], (counts - quantize(before.angle[i], 1e-3)) / 1e-3, 1e-9);
            CHECK(out[k].torque[i] == now.torque[i]);  // a perfect force sensor, late with the rest
        }
        CHECK(out[k].sole_force[0] == now.sole_force[0]);
    }
    CHECK(out[0].angle == out[2].angle);  // the line fills with the first reading
}

TEST_CASE("SensorSuite: one seed, the same noisy readings, another seed, others") {
    SensorConfig c;
    c.ideal = false;
    c.potentiometer.noise_sd = 1e-4;
    c.actuator_force.noise_sd = 0.5;
    c.sole.force.noise_sd = 0.5;
    SensorConfig other = c;
    other.seed = 2;
    SensorSuite a(c, 1e-3), b(c, 1e-3), d(other, 1e-3);
    SensorReadings ra, rb, rd;
    bool differ = false;
    for (int k = 0; k < 100; ++k) {
        a.read(truthAt(k), ra);
        b.read(truthAt(k), rb);
        d.read(truthAt(k), rd);
        CHECK(ra.angle == rb.angle);
        CHECK(ra.torque == rb.torque);
        CHECK(ra.sole_force[1] == rb.sole_force[1]);
        differ = differ || ra.angle != rd.angle;
    }
    CHECK(differ);
}
