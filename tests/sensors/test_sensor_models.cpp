// The sensor models against their parameters: noise variance and mean, bias, a step through the
// bandwidth and filtered noise's variance in closed form, the resolution's error, the rate
// filter on a ramp, the IMU's bias random walk, the delay in ticks, and seeds that reproduce bit
// for bit. Statistical bounds are about six standard errors of the estimate at the sample size.
#include "hydroleg/sensors/sensor_models.h"

#include "approx.h"

#include <doctest/doctest.h>

#include <cmath>
#include <vector>

using namespace hydroleg;

namespace {

constexpr double kDt = 1e-3;

struct Moments {
    double mean = 0, variance = 0;
};

Moments moments(const std::vector<double>& x) {
    Moments m;
    for (double v : x) m.mean += v;
    m.mean /= double(x.size());
    for (double v : x) m.variance += (v - m.mean) * (v - m.mean);
    m.variance /= double(x.size() - 1);
    return m;
}

}  // namespace

TEST_CASE("SensorNoise: a seed and stream give the same numbers, normals with mean 0 and variance 1") {
    SensorNoise a(42, 3), b(42, 3), c(42, 4), d(43, 3);
    bool differ_stream = false, differ_seed = false;
    for (int i = 0; i < 1000; ++i) {
        const double x = a.normal();
        CHECK(x == b.normal());  // bit for bit
        differ_stream = differ_stream || x != c.normal();
        differ_seed = differ_seed || x != d.normal();
    }
    CHECK(differ_stream);
    CHECK(differ_seed);
    SensorNoise n(7, 0);
    std::vector<double> x(200000);
    for (double& v : x) v = n.normal();
    const Moments m = moments(x);
    CHECK_ABS(m.mean, 0.0, 0.012);    // 5.4 standard errors of 1/√N
    CHECK_REL(m.variance, 1.0, 0.02); // 6 standard errors of √(2/N)
    for (int i = 0; i < 1000; ++i) {
        const double u = n.uniform();
        CHECK((u > 0 && u < 1));
    }
}

TEST_CASE("lag: a step reaches 1 − e^(−1) one time constant later, exactly, no cutoff, no lag") {
    const double tau = 32 * kDt, f = 1 / (2 * M_PI * tau);  // τ = 32 ticks exactly (f ≈ 4.97 Hz)
    CHECK_REL(lagStep(f, kDt), 1 - std::exp(-2 * M_PI * f * kDt), 1e-14);
    CHECK(lagStep(0, kDt) == 1.0);
    CHECK(lagStep(INFINITY, kDt) == 1.0);
    ScalarSensorParams p;
    p.bandwidth_hz = f;
    ScalarSensor s(p, kDt, SensorNoise(1, 0));
    CHECK(s.read(0.0) == 0.0);  // the lag starts at its first value
    double y = 0;
    // (1 − α)^k = exp(−k·dt/τ): half a time constant, then one
    for (long k = 1; k <= 16; ++k) y = s.read(1.0);
    CHECK_REL(y, 1 - std::exp(-0.5), 1e-12);
    for (long k = 17; k <= 32; ++k) y = s.read(1.0);
    CHECK_REL(y, 1 - std::exp(-1.0), 1e-12);  // 0.632: without the lag it would read 1
}

TEST_CASE("ScalarSensor: bias and noise as set, through the lag the noise's variance is σ²·α/(2 − α)") {
    ScalarSensorParams p;
    p.noise_sd = 0.3;
    p.bias = 1.5;
    ScalarSensor raw(p, kDt, SensorNoise(11, 0));
    std::vector<double> x(200000);
    for (double& v : x) v = raw.read(2.0);
    Moments m = moments(x);
    CHECK_ABS(m.mean, 3.5, 6 * 0.3 / std::sqrt(2e5));
    CHECK_REL(m.variance, 0.09, 0.02);
    p.bandwidth_hz = 20;
    ScalarSensor lagged(p, kDt, SensorNoise(11, 1));
    for (int i = 0; i < 2000; ++i) lagged.read(2.0);  // past the start-up transient (τ = 8 ms)
    for (double& v : x) v = lagged.read(2.0);
    m = moments(x);
    const double a = lagStep(20, kDt);
    // successive readings correlate (ρ = 1 − α = 0.88): the standard errors grow by
    // √((1 + ρ²)/(1 − ρ²)) = 2.8 for the variance and √((1 + ρ)/(1 − ρ)) = 4.0 for the mean; 6 of each
    CHECK_REL(m.variance, 0.09 * a / (2 - a), 0.055);
    CHECK_ABS(m.mean, 3.5, 0.004);
    p = {};
    p.noise_sd = -1;
    CHECK_THROWS_AS(ScalarSensor(p, kDt, SensorNoise(1, 0)), std::invalid_argument);
}

TEST_CASE("resolution: a reading within half a count of the truth, its error's variance q²/12 on a ramp") {
    const double q = 2 * M_PI / 4096;  // a 12-bit potentiometer over one turn
    ScalarSensorParams p;
    p.resolution = q;
    ScalarSensor pot(p, kDt, SensorNoise(3, 0));
    std::vector<double> err;
    for (int i = 0; i < 100000; ++i) {
        const double theta = -0.5 + 1e-5 * i * std::sqrt(2.0);  // irrational steps across counts
        const double r = pot.read(theta);
        CHECK(std::abs(r - theta) <= 0.5 * q * (1 + 1e-12));
        CHECK_ABS(std::remainder(r, q), 0.0, 1e-15);  // on a count
        err.push_back(r - theta);
    }
    CHECK_REL(moments(err).variance, q * q / 12, 0.02);
    CHECK(quantize(0.123, 0) == 0.123);
}

TEST_CASE("DifferentiatedRate: a ramp's rate exactly without a filter, and ω·(1 − (1 − α)^k) through it") {
    const double w = 0.8;
    DifferentiatedRate plain(0, kDt);
    CHECK(plain.read(0.1) == 0.0);
    for (int k = 1; k < 10; ++k) CHECK_REL(plain.read(0.1 + w * k * kDt), w, 1e-9);
    const double f = 50, a = lagStep(f, kDt);
    DifferentiatedRate filtered(f, kDt);
    filtered.read(0.0);
    for (int k = 1; k <= 40; ++k) CHECK_REL(filtered.read(w * k * kDt), w * (1 - std::pow(1 - a, k)), 1e-9);
}

TEST_CASE("WrenchSensor: six independent channels, bias per axis, the same seed the same readings") {
    WrenchSensorParams p;
    p.force.noise_sd = 2.0;
    p.force.bias = 5.0;
    p.torque.noise_sd = 0.1;
    WrenchSensor a(p, kDt, 9, 0), b(p, kDt, 9, 0), other_foot(p, kDt, 9, 1);
    std::vector<double> fx, fy, tz;
    Eigen::Vector3d f, t, f2, t2, f3, t3;
    bool feet_differ = false;
    for (int i = 0; i < 100000; ++i) {
        a.read(Eigen::Vector3d(10, 0, 400), Eigen::Vector3d(1, 2, 3), f, t);
        b.read(Eigen::Vector3d(10, 0, 400), Eigen::Vector3d(1, 2, 3), f2, t2);
        other_foot.read(Eigen::Vector3d(10, 0, 400), Eigen::Vector3d(1, 2, 3), f3, t3);
        CHECK((f == f2 && t == t2));
        feet_differ = feet_differ || f != f3;
        fx.push_back(f.x()), fy.push_back(f.y()), tz.push_back(t.z());
    }
    CHECK(feet_differ);
    CHECK_ABS(moments(fx).mean, 15.0, 6 * 2.0 / std::sqrt(1e5));
    CHECK_REL(moments(fy).variance, 4.0, 0.03);
    CHECK_REL(moments(tz).variance, 0.01, 0.03);
    double cov = 0;  // two channels uncorrelated
    const double mx = moments(fx).mean, my = moments(fy).mean;
    for (std::size_t i = 0; i < fx.size(); ++i) cov += (fx[i] - mx) * (fy[i] - my);
    CHECK_ABS(cov / (fx.size() - 1) / 4.0, 0.0, 6 / std::sqrt(1e5));
}

TEST_CASE("Imu: gyro noise and bias as set, the bias walks with variance σ_b²·t") {
    ImuParams p;
    p.gyro_noise_sd_radps = 0.01;
    p.gyro_bias_radps = 0.002;
    p.accel_noise_sd_mps2 = 0.05;
    Imu still(p, kDt, 5, 0);
    std::vector<double> gx, az;
    Eigen::Vector3d g, acc;
    for (int i = 0; i < 100000; ++i) {
        still.read(Eigen::Vector3d(0.3, 0, 0), Eigen::Vector3d(0, 0, 9.81), g, acc);
        gx.push_back(g.x()), az.push_back(acc.z());
    }
    CHECK_ABS(moments(gx).mean, 0.302, 6 * 0.01 / std::sqrt(1e5));
    CHECK_REL(moments(gx).variance, 1e-4, 0.03);
    CHECK_ABS(moments(az).mean, 9.81, 6 * 0.05 / std::sqrt(1e5));
    CHECK_REL(moments(az).variance, 0.0025, 0.03);
    // the walk: over 2000 IMUs, each axis's bias after 1 s has variance σ_b²·1 s
    ImuParams walk;
    walk.gyro_bias_walk_radps_per_rts = 0.004;
    std::vector<double> bias;
    for (int n = 0; n < 2000; ++n) {
        Imu imu(walk, kDt, 77, n);
        for (int k = 0; k < 1000; ++k) imu.read(Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), g, acc);
        for (int a = 0; a < 3; ++a) bias.push_back(imu.gyroBias()[a]);
    }
    CHECK_REL(moments(bias).variance, 0.004 * 0.004 * 1.0, 6 * std::sqrt(2.0 / 6000));
    walk.accel_noise_sd_mps2 = -1;
    CHECK_THROWS_AS(Imu(walk, kDt, 1, 0), std::invalid_argument);
}

TEST_CASE("TickDelay: the value from `ticks` ticks ago, the first repeated until the line fills") {
    TickDelay<double> d(3);
    std::vector<double> out;
    for (int k = 0; k < 8; ++k) out.push_back(d.push(10.0 + k));
    CHECK(out == std::vector<double>{10, 10, 10, 10, 11, 12, 13, 14});
    TickDelay<int> none(0);
    CHECK(none.push(5) == 5);
    CHECK(none.push(6) == 6);
    CHECK_THROWS_AS(TickDelay<int>(-1), std::invalid_argument);
}
