// Bisection of a survive/fall outcome on synthetic thresholds: bracketed to the tolerance, the
// threshold inside the bracket; no fall up to the maximum; a first probe already past it.
#include "hydroleg/analysis/push_recovery.h"

#include <doctest/doctest.h>

#include <algorithm>

using namespace hydroleg;

TEST_CASE("bisection brackets a threshold to 2 % of its upper end") {
    for (double threshold : {3.7, 37.3, 211.0}) {
        int calls = 0;
        const Bisection b = bisectSurvival([&](double x) { return ++calls, x < threshold; }, 20, 400, 0.02);
        CAPTURE(threshold);
        CHECK(b.bracketed);
        CHECK(b.survived < threshold);
        CHECK(b.fell >= threshold);
        CHECK(b.fell - b.survived <= std::max(0.02 * b.fell, 0.02 * 20));  // 2 %, or 2 % of the first probe
        CHECK(calls == int(b.probes.size()));
        CHECK(calls <= 14);  // doubling to the bracket, then log2(1/0.02) ≈ 6 halvings
    }
}

TEST_CASE("bisection: nothing falls up to the maximum; every probe is recorded with its outcome") {
    const Bisection b = bisectSurvival([](double) { return true; }, 20, 400, 0.02);
    CHECK_FALSE(b.bracketed);
    CHECK(b.survived == 400);
    REQUIRE(b.probes.size() == 6);  // 20, 40, 80, 160, 320, 400
    CHECK(b.probes.back().first == 400);
    // everything falls: halved towards 0 until the bracket is 2 % of the first probe, 0.4 N·s
    const Bisection none = bisectSurvival([](double) { return false; }, 20, 400, 0.02);
    CHECK(none.bracketed);
    CHECK(none.survived == 0);
    CHECK(none.fell <= 0.4);
    CHECK(none.probes.size() == 7);  // 20, 10, 5, 2.5, 1.25, 0.625, 0.3125
}

TEST_CASE("bisection stops when asked, keeping its bracket") {
    int calls = 0;
    const Bisection b = bisectSurvival([&](double x) { return ++calls, x < 100; }, 20, 400, 0.02,
                                       [&] { return calls >= 4; });
    CHECK(calls == 4);
    CHECK(b.bracketed);
    CHECK(b.survived == 80);
    CHECK(b.fell == 160);
}
