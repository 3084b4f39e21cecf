// Sensor faults on hand-made readings: a stuck reading holds the value of its first tick, a
// dropout reads its value, a spike adds it, each only inside its window and only on its channel.
#include "hydroleg/disturbance/sensor_fault.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <stdexcept>

using namespace hydroleg;

namespace {
/// Readings that change every tick: every channel k + its own offset.
SensorReadings readingsAt(int k) {
    SensorReadings r;
    for (int i = 0; i < kNumJoints; ++i) r.angle[i] = k + 0.01 * i, r.rate[i] = 2.0 * k + i, r.torque[i] = 3.0 * k - i;
    for (int f = 0; f < 2; ++f) r.sole_force[f] = Eigen::Vector3d(k, 2 * k, 400 + k + f), r.sole_torque[f] = Eigen::Vector3d(-k, k, 0.5 * k);
    r.gyro = Eigen::Vector3d(0.1 * k, 0.2 * k, 0.3 * k);
    r.specific_force = Eigen::Vector3d(0, 0, 9.81 + k);
    return r;
}
}  // namespace

TEST_CASE("sensor faults: stuck holds the first tick's value, dropout reads its value, spike adds it, only in their windows") {
    SensorFault stuck;  // l_knee_pitch's angle, ticks 10..14
    stuck.channel = SensorChannel::Angle;
    stuck.index = 3;
    stuck.start_s = 0.010;
    stuck.duration_s = 0.005;
    SensorFault drop;  // the left sole's vertical force, from tick 12 on
    drop.channel = SensorChannel::SoleForce;
    drop.index = 0;
    drop.axis = 2;
    drop.mode = SensorFaultMode::Dropout;
    drop.start_s = 0.012;
    SensorFault spike;  // the gyro's x, one tick
    spike.channel = SensorChannel::Gyro;
    spike.axis = 0;
    spike.mode = SensorFaultMode::Spike;
    spike.value = 0.5;
    spike.start_s = 0.011;
    spike.duration_s = 0.001;
    SensorFaults faults({stuck, drop, spike});
    for (int k = 0; k < 20; ++k) {
        CAPTURE(k);
        const SensorReadings clean = readingsAt(k);
        SensorReadings r = clean;
        faults.apply(k * 1e-3, r);
        CHECK(r.angle[3] == (k >= 10 && k < 15 ? readingsAt(10).angle[3] : clean.angle[3]));
        CHECK(r.sole_force[0].z() == (k >= 12 ? 0.0 : clean.sole_force[0].z()));
        CHECK(r.gyro.x() == (k == 11 ? clean.gyro.x() + 0.5 : clean.gyro.x()));
        // every other channel untouched
        CHECK(r.angle[10] == clean.angle[10]);
        CHECK(r.rate[3] == clean.rate[3]);
        CHECK(r.sole_force[0].x() == clean.sole_force[0].x());
        CHECK(r.sole_force[1].z() == clean.sole_force[1].z());
        CHECK(r.gyro.y() == clean.gyro.y());
        CHECK(r.specific_force == clean.specific_force);
    }
}

TEST_CASE("sensor faults: a channel out of range or a window of no length is refused") {
    SensorFault f;
    f.index = kNumJoints;
    CHECK_THROWS_WITH_AS(validate(f), doctest::Contains("joint index"), std::invalid_argument);
    f.index = 0;
    f.channel = SensorChannel::SoleTorque;
    f.index = 2;
    CHECK_THROWS_WITH_AS(validate(f), doctest::Contains("foot"), std::invalid_argument);
    f.index = 1;
    f.axis = 3;
    CHECK_THROWS_WITH_AS(validate(f), doctest::Contains("axis"), std::invalid_argument);
    f.axis = 1;
    f.duration_s = 0;
    CHECK_THROWS_WITH_AS(validate(f), doctest::Contains("duration_s"), std::invalid_argument);
    CHECK(std::string(sensorChannelName(SensorChannel::SpecificForce)) == "specific_force");
    CHECK(std::string(sensorFaultModeName(SensorFaultMode::Dropout)) == "dropout");
}
