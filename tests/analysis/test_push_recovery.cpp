// Bisection of a survive/fall outcome on synthetic thresholds: bracketed to the tolerance, the
// threshold inside the bracket; no fall up to the maximum; a first probe already past it; where a
// probe ends.
#include "hydroleg/analysis/push_recovery.h"

#include "approx.h"
#include <doctest/doctest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>
#include <string>
#include <unistd.h>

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

TEST_CASE("bisection: nothing falls up to the maximum, every probe is recorded with its outcome") {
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

TEST_CASE("push-recovery --plan writes one probe per heading, time and impulse, --collect reads the threshold back") {
    namespace fs = std::filesystem;
    const fs::path d = fs::temp_directory_path() / ("hydroleg_pr_plan_" + std::to_string(::getpid()));
    fs::remove_all(d);
    const std::string exe = HYDROLEG_BINARY, src = HYDROLEG_SOURCE_DIR;
    const std::string plan = (d / "plan").string();
    REQUIRE(std::system((exe + " push-recovery " + src + "/scenarios/robustness/standing_switching.yaml --directions 2 "
                         "--at 2.0 --horizon 0.5 --grid 3 --max 150 --plan " + plan + " > /dev/null").c_str()) == 0);
    std::ifstream jobs(plan + "/jobs.txt");
    int lines = 0;
    for (std::string l; std::getline(jobs, l);) ++lines;
    CHECK(lines == 6);  // 2 headings × 3 impulses (50, 100, 150 N·s)
    // nothing run yet: the collection says so and exits 1
    CHECK(std::system((exe + " push-recovery --collect " + plan + " --no-plot > /dev/null 2>&1").c_str()) != 0);
    REQUIRE(std::system(("parallel --jobs 2 < " + plan + "/jobs.txt").c_str()) == 0);
    REQUIRE(std::system((exe + " push-recovery --collect " + plan + " --no-plot > /dev/null").c_str()) == 0);
    std::ifstream in(plan + "/push_recovery.json");
    const nlohmann::json j = nlohmann::json::parse(in);
    REQUIRE(j.at("points").size() == 2);
    for (const auto& p : j.at("points")) {
        // standing survives ~46-49 N·s forward and back (docs/robustness.md): 50 falls within 0.5 s
        // or not, 150 surely does; the threshold is a grid value below the first fall
        CHECK(p.at("probes").size() == 3);
        CHECK(p.at("smallest_fell_Ns").get<double>() <= 150);
        CHECK(p.at("largest_survived_Ns").get<double>() < p.at("smallest_fell_Ns").get<double>());
    }
    fs::remove_all(d);
}

TEST_CASE("push-recovery's probes run to the scenario's end unless --horizon cuts them") {
    PushRecoveryOptions o;  // the default: to the end (a walk can fall seconds after it caught a push)
    CHECK(probeEnd(15.5, 5.94, o) == 15.5);
    o.horizon_s = 3;  // the push's 0.1 s, then 3 s
    CHECK_REL(probeEnd(15.5, 5.94, o), 9.04, 1e-12);
    o.horizon_s = 20;  // never past the scenario's end
    CHECK(probeEnd(15.5, 5.94, o) == 15.5);
}
