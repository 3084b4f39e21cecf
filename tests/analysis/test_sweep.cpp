// The amplitude × frequency sweep: every cell run, the measured motion scaling with the command,
// the table and JSON laid out as documented.
#include "hydroleg/analysis/sweep.h"
#include "hydroleg/io/yaml_check.h"

#include "test_files.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

#include <string>

using namespace hydroleg;

namespace {
const std::string kSource = HYDROLEG_SOURCE_DIR;
namespace fs = std::filesystem;
}

TEST_CASE("sweep: one cell per scenario × amplitude × frequency, the pelvis moving as commanded") {
    SweepOptions o;
    o.peak_to_peak_m = {0.04, 0.08};
    o.frequency_hz = {0.5};
    o.duration_s = 4.0;  // 1.5 s settle, 2 s ramp, then half a period at full amplitude
    o.progress = false;
    const Scenario up_down = loadScenario(kSource + "/scenarios/up_down.yaml");
    const auto cells = runSweep({up_down}, o);
    REQUIRE(cells.size() == 2);
    CHECK(cells[0].peak_to_peak_m == 0.04);
    CHECK(cells[1].peak_to_peak_m == 0.08);
    for (const auto& c : cells) {
        CAPTURE(c.peak_to_peak_m);
        CHECK_FALSE(c.fell);
        CHECK(c.scenario == "up_down");
        CHECK(c.worst_max_rad > 0);
        CHECK(c.foot_slip_m < 1e-3);
    }
    // Up-down moves the pelvis vertically by the commanded peak to peak, to within 15 % here
    // (the run ends after the ramp and half a period).
    CHECK(cells[1].pelvis_peak_to_peak_m / cells[0].pelvis_peak_to_peak_m == doctest::Approx(2.0).epsilon(0.15));
    const auto j = sweepJson(cells);
    CHECK(j.size() == 2);
    CHECK(j[1]["peak_to_peak_m"].get<double>() == 0.08);
    CHECK(j[0].contains("zmp_y_range_m"));
    const std::string table = sweepTable(cells);
    CHECK(table.find("| up_down") != std::string::npos);
    CHECK(table.find("0.08 m, 0.5 Hz") != std::string::npos);
}

TEST_CASE("sweep refuses a scenario without a pelvis motion, and lays out falls") {
    SweepOptions o;
    o.progress = false;
    CHECK_THROWS_AS(runSweep({loadScenario(kSource + "/scenarios/in_air_walking.yaml")}, o), InputError);
    SweepCell fell;
    fell.scenario = "a";
    fell.peak_to_peak_m = 0.12;
    fell.frequency_hz = 0.7;
    fell.fell = true;
    fell.fall_time_s = 4.84;
    SweepCell held = fell;
    held.scenario = "b";
    held.fell = false;
    held.fall_time_s.reset();
    held.worst_max_rad = 0.0078;
    held.worst_mean_rad = 0.0024;
    const std::string t = sweepTable({fell, held});
    CHECK(t.find("fell at 4.84 s") != std::string::npos);
    CHECK(t.find("0.0078 / 0.0024") != std::string::npos);
    CHECK(sweepJson({fell})[0]["fall_time_s"].get<double>() == 4.84);
}

TEST_CASE("a signal to a child sweep keeps the finished cells, marks the rest not run, exits 130") {
    const fs::path d = test::scratchDir("sweep_signal");
    const std::string cmd = std::string(HYDROLEG_BINARY) + " sweep " + kSource +
                            "/scenarios/side_to_side_switching.yaml --duration 4 --threads 1 --out " +
                            d.string() + " > /dev/null 2>&1 & pid=$!; while [ ! -e " + d.string() + "/sweep.json ]; do sleep 0.05; done; " +
                            "sleep 0.5; kill -INT $pid; wait $pid; exit $?";
    const int status = std::system(("bash -c '" + cmd + "'").c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    const nlohmann::json cells = nlohmann::json::parse(test::slurp(d / "sweep.json"));
    REQUIRE(cells.size() == 6);
    int not_run = 0;
    for (const auto& c : cells) not_run += c.at("not_run").get<bool>();
    CHECK(not_run >= 1);
    fs::remove_all(d);
}
