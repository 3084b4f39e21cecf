// The frequency-response estimator against closed forms, and the paper's Fig. 2 experiment on
// the left hip pitch against eq. (1).
#include "test_files.h"
#include "hydroleg/analysis/bode.h"
#include "hydroleg/analysis/frequency_response.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/io/yaml_check.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <cmath>

using namespace hydroleg;

namespace {
using hydroleg::test::kSource;

Eigen::Matrix3d hipA() {
    Eigen::Matrix3d A;
    A << 0, 1, 0, -14.2, -0.98, 0.22, 0, -4441.3, -14.14;
    return A;
}
const Eigen::Vector3d kHipB(0, 0, 1.97);
}  // namespace

TEST_CASE("sineComponent recovers amplitude and phase exactly, despite an offset and a drift") {
    const double f = 3.7, w = 2 * M_PI * f;
    std::vector<double> t, x;
    for (int k = 0; k < 2000; ++k) {
        t.push_back(0.4 + 1e-3 * k);
        x.push_back(0.3 + 0.1 * t.back() + 2.0 * std::cos(w * t.back() + 0.7));
    }
    const std::complex<double> X = sineComponent(t, x, f);
    CHECK_REL(std::abs(X), 2.0, 1e-10);
    CHECK_REL(std::arg(X), 0.7, 1e-10);
}

TEST_CASE("state-space response: a first-order lag and the hip model's limits") {
    // y' = -p y + p u: H = p / (jω + p).
    Eigen::MatrixXd A(1, 1), B(1, 1), C(1, 1);
    A << -20;
    B << 20;
    C << 1;
    const double f = 3.0;
    const std::complex<double> h = stateSpaceResponse(A, B.col(0), C.row(0), f);
    const std::complex<double> expect = 20.0 / std::complex<double>(20, 2 * M_PI * f);
    CHECK(std::abs(h - expect) < 1e-14);
    // Hip pitch τ/u: far above the resonance the torque integrates the valve: |H| → 1.97/ω.
    const std::complex<double> hi = stateSpaceResponse(hipA(), kHipB, Eigen::RowVector3d(0, 0, 1), 2000);
    CHECK_REL(std::abs(hi), 1.97 / (2 * M_PI * 2000), 1e-4);  // observed 5.6e-6
    CHECK_REL(std::arg(hi) * 180 / M_PI, -90, 7e-3);  // observed 0.07 %
}

TEST_CASE("held-sine estimator on a simulated linear system: the known transfer function") {
    // The hip model integrated finely (RK4, 50 substeps a tick) under a centred-hold sine at
    // 1 kHz, started on its steady-state orbit; the estimate must equal C (jωI − A)⁻¹ B.
    const Eigen::Matrix3d A = hipA();
    const double rate = 1000, amp = 40, T = 1 / rate;
    for (double f : {0.8, 2.0, 5.0, 20.0}) {
        CAPTURE(f);
        const std::complex<double> jw(0, 2 * M_PI * f);
        const Eigen::Vector3cd xs = amp * (jw * Eigen::Matrix3cd::Identity() - A.cast<std::complex<double>>())
                                              .partialPivLu().solve(kHipB.cast<std::complex<double>>());
        Eigen::Vector3d x(xs(0).imag(), xs(1).imag(), xs(2).imag());
        std::vector<double> t, y;
        const int ticks = static_cast<int>(std::round(rate * std::max(2.0, 4 / f)));
        for (int k = 0; k < ticks; ++k) {
            const double tk = k * T;
            t.push_back(tk);
            y.push_back(x(2));
            const double u = centredHoldSine(tk, f, amp, rate);
            const double h = T / 50;
            for (int i = 0; i < 50; ++i) {
                auto d = [&](const Eigen::Vector3d& z) { return Eigen::Vector3d(A * z + kHipB * u); };
                const Eigen::Vector3d k1 = d(x), k2 = d(x + 0.5 * h * k1), k3 = d(x + 0.5 * h * k2), k4 = d(x + h * k3);
                x += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
            }
        }
        const std::complex<double> est = heldSineResponse(t, y, f, amp, rate);
        const std::complex<double> exact = stateSpaceResponse(A, kHipB, Eigen::RowVector3d(0, 0, 1), f);
        CHECK(std::abs(est / exact - 1.0) < 2e-3);  // what remains is the hold's images, < 0.02 dB
    }
}

TEST_CASE("Bode arithmetic: unwrapped phase, wrapped differences, log spacing") {
    const std::vector<std::complex<double>> h = {std::polar(1.0, 3.0), std::polar(10.0, -3.0)};
    const Bode b = toBode(h);
    CHECK(b.magnitude_db[1] == doctest::Approx(20));
    CHECK(b.phase_deg[1] - b.phase_deg[0] == doctest::Approx((2 * M_PI - 6.0) * 180 / M_PI));
    CHECK(phaseDifferenceDeg(170, -170) == doctest::Approx(-20));
    const auto f = logSpace(1, 100, 3);
    CHECK(f[1] == doctest::Approx(10));
}

TEST_CASE("Fig. 2: l_hip_pitch torque response within 3 dB and 25 deg of eq. (1) from 1 to 50 Hz") {
    const ModelFile model = loadModelFile(kSource + "/models/hydroleg_humanoid.yaml");
    BodeOptions o;
    o.joint = "l_hip_pitch";
    o.frequencies_hz = {1.0, 2.0, 5.0, 12.0, 25.0, 50.0};
    const BodeResult r = runBode(model, o);
    const Bode m = toBode(r.measured), p = toBode(r.paper);
    for (size_t i = 0; i < r.frequency_hz.size(); ++i) {
        CAPTURE(r.frequency_hz[i]);
        CHECK(std::abs(m.magnitude_db[i] - p.magnitude_db[i]) < 3.0);
        CHECK(std::abs(phaseDifferenceDeg(m.phase_deg[i], p.phase_deg[i])) < 25.0);
        CHECK(r.excursion_rad[i] < 0.05);  // small-signal: the linear model applies
    }
    // The resonance near 5 Hz is really there: far above the response at 1 Hz and at 50 Hz.
    CHECK(m.magnitude_db[2] > m.magnitude_db[0] + 15);
    CHECK(m.magnitude_db[2] > m.magnitude_db[5] + 20);
    CHECK_THROWS_AS(runBode(model, BodeOptions{"l_hip_pich", {1.0}}), InputError);
}
