// Eq. (5) and the gain blend between modes.
#include "hydroleg/control/joint_controller.h"

#include <doctest/doctest.h>

#include <stdexcept>
#include <string>

using namespace hydroleg;

namespace {
GainTable tableII() {  // the paper's Table II knee gains
    GainTable t;
    t.low = {540840.897, 1882.937, 443.566, -5408.409};
    t.middle = {811261.346, 1882.937, 221.783, -8112.614};
    t.high = {1622522.69, 1882.937, 177.4264, -16225.227};
    return t;
}
}  // namespace

TEST_CASE("state feedback law of eq. (5), hand-worked") {
    const GainRow k{1000, 10, 2, -5};
    // 1000*(0.5-0.4) - 10*0.3 - 2*7 + (-5)*0.5 = 100 - 3 - 14 - 2.5 = 80.5
    CHECK(stateFeedback(k, 0.5, 0.4, 0.3, 7.0) == doctest::Approx(80.5));
}

TEST_CASE("eq. (5) equals its first form with k_ff = k1 + k4") {
    const GainRow k = tableII().middle;
    const double thd = 0.83, th = 0.8, w = -0.4, tau = 35;
    const double first_form = -k.k1 * th - k.k2 * w - k.k3 * tau + (k.k1 + k.k4) * thd;
    CHECK(stateFeedback(k, thd, th, w, tau) == doctest::Approx(first_form).epsilon(1e-12));
}

TEST_CASE("blend -1, 0, +1 returns the low, middle and high rows") {
    const GainTable t = tableII();
    CHECK(blendGains(t, -1).k1 == doctest::Approx(t.low.k1));
    CHECK(blendGains(t, 0).k3 == doctest::Approx(t.middle.k3));
    CHECK(blendGains(t, 1).k4 == doctest::Approx(t.high.k4));
}

TEST_CASE("blend interpolates every gain linearly and clamps outside [-1, 1]") {
    const GainTable t = tableII();
    const GainRow half = blendGains(t, 0.5);
    CHECK(half.k1 == doctest::Approx(0.5 * (t.middle.k1 + t.high.k1)));
    CHECK(half.k3 == doctest::Approx(0.5 * (t.middle.k3 + t.high.k3)));
    const GainRow quarter_low = blendGains(t, -0.25);
    CHECK(quarter_low.k4 == doctest::Approx(t.middle.k4 + 0.25 * (t.low.k4 - t.middle.k4)));
    CHECK(blendGains(t, 7).k1 == doctest::Approx(t.high.k1));
    CHECK(blendGains(t, -3).k1 == doctest::Approx(t.low.k1));
}

TEST_CASE("mode weights are the blend's shares: they sum to one and rebuild blendGains") {
    const GainTable t = tableII();
    CHECK(modeWeight(GainMode::Low, -1) == 1.0);
    CHECK(modeWeight(GainMode::Middle, 0) == 1.0);
    CHECK(modeWeight(GainMode::High, 0.25) == doctest::Approx(0.25));
    CHECK(modeWeight(GainMode::Middle, 0.25) == doctest::Approx(0.75));
    CHECK(modeWeight(GainMode::Low, 0.25) == 0.0);
    CHECK(modeWeight(GainMode::High, 4) == 1.0);  // clamped like the blend
    for (double s : {-1.0, -0.6, -0.1, 0.0, 0.3, 0.9}) {
        CAPTURE(s);
        double sum = 0, k2 = 0;
        for (GainMode m : {GainMode::Low, GainMode::Middle, GainMode::High}) {
            sum += modeWeight(m, s);
            k2 += modeWeight(m, s) * t.row(m).k3;
        }
        CHECK(sum == doctest::Approx(1.0));
        CHECK(k2 == doctest::Approx(blendGains(t, s).k3));
    }
}

TEST_CASE("gain modes parse by name and reject others") {
    CHECK(parseGainMode("middle") == GainMode::Middle);
    CHECK(blendOf(GainMode::Low) == -1.0);
    CHECK(std::string(gainModeName(GainMode::High)) == "high");
    CHECK_THROWS_WITH_AS(parseGainMode("medium"),
                         "unknown gain mode 'medium' (expected low, middle or high)",
                         std::invalid_argument);
}
