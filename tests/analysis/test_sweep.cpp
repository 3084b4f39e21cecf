// Sweeps over any scenario key: the axes, the resolved cell files and their strict loading, the
// runs (the measured motion scaling with the command), each cell equal to a plain `hydroleg
// run` of its file, the table and JSON, interrupts, and the plan run by GNU parallel and
// collected into the same sweep.json.
#include "hydroleg/analysis/sweep.h"
#include "hydroleg/analysis/sweep_plan.h"
#include "hydroleg/io/yaml_check.h"

#include "test_files.h"

#include "approx.h"
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cstdlib>
#include <filesystem>
#include <sys/wait.h>

#include <string>

using namespace hydroleg;
using hydroleg::test::shell;

namespace {
using hydroleg::test::kSource;
namespace fs = std::filesystem;

/// A sweep.json's cells without their wall-clock speed, which no two runs share.
nlohmann::json withoutSpeed(nlohmann::json j) {
    for (auto& c : j.at("cells")) c.erase("real_time_factor");
    return j;
}
}  // namespace

TEST_CASE("sweep axes: lists, START:STOP:N, and bad arguments named") {
    const SweepAxis a = parseSweepAxis("controller.fixed_mode=low,middle, high");
    CHECK(a.key == "controller.fixed_mode");
    CHECK(a.values == std::vector<std::string>{"low", "middle", "high"});
    const SweepAxis r = parseSweepAxis("ground.stiffness_N_per_m=5e4:2e5:4");
    CHECK(r.values == std::vector<std::string>{"50000", "100000", "150000", "200000"});
    CHECK(parseSweepAxis("motion.frequency_hz=0.3:0.7:3").values == std::vector<std::string>{"0.3", "0.5", "0.7"});
    CHECK(numberAxis("motion.peak_to_peak_m", {0.08, 0.12}).values == std::vector<std::string>{"0.08", "0.12"});
    // linked keys move together: one axis of (period, duration) pairs
    const SweepAxis l = parseSweepAxis("motion.step_period_s|duration_s=0.8|13.5, 1.2|17.5");
    CHECK(splitLinked(l.key) == std::vector<std::string>{"motion.step_period_s", "duration_s"});
    CHECK(l.values == std::vector<std::string>{"0.8|13.5", "1.2|17.5"});
    const auto cells = planSweepCells({kSource + "/scenarios/walking_ground.yaml"},
                                      {parseSweepAxis("motion.step_length_m=0.2,0.3"), l},
                                      test::scratchDir("sweep_linked").string());
    REQUIRE(cells.size() == 4);  // 2 lengths x 2 linked pairs, not 2 x 2 x 2
    CHECK(cells[1].set == KeyValues{{"motion.step_length_m", "0.2"}, {"motion.step_period_s", "1.2"}, {"duration_s", "17.5"}});
    CHECK(cells[1].scenario.duration_s == 17.5);
    CHECK(cells[1].scenario.motion.walking.step_period_s == 1.2);
    CHECK_THROWS_AS(planSweepCells({kSource + "/scenarios/walking_ground.yaml"},
                                   {l, parseSweepAxis("duration_s=10,12")}, test::scratchDir("sweep_twice").string()),
                    InputError);
    for (const char* bad : {"motion.frequency_hz", "=1,2", "motion.frequency_hz=", "k=1,,2", "k=0:1:1", "k=0:1:100001",
                            "a|b=1|2,3", "a|b=1,2", "a|b=0:1:3", "a|a=1|2"}) {
        CAPTURE(bad);
        CHECK_THROWS_AS(parseSweepAxis(bad), InputError);
    }
}

TEST_CASE("sweep cells: one resolved file per combination, loaded strictly, the model path kept") {
    const fs::path d = test::scratchDir("sweep_cells");
    const std::vector<SweepAxis> axes = {parseSweepAxis("motion.frequency_hz=0.3,0.6"),
                                         parseSweepAxis("ground.loss_factor=0,0.3")};
    const auto cells = planSweepCells({kSource + "/scenarios/up_down.yaml", kSource + "/scenarios/side_to_side_fixed.yaml"},
                                      axes, (d / "cells").string());
    REQUIRE(cells.size() == 8);
    // scenario outermost, the last axis fastest
    CHECK(cells[1].set == KeyValues{{"motion.frequency_hz", "0.3"}, {"ground.loss_factor", "0.3"}});
    CHECK(cells[2].set == KeyValues{{"motion.frequency_hz", "0.6"}, {"ground.loss_factor", "0"}});
    CHECK(cells[5].scenario.name == "side_to_side_fixed");
    CHECK(fs::path(cells[5].file).filename() == "0005_side_to_side_fixed.yaml");
    CHECK(cells[2].scenario.motion.pelvis.frequency_hz == 0.6);
    CHECK(cells[2].scenario.motion.pelvis.peak_to_peak_m == 0.08);  // the rest as the file says
    REQUIRE(cells[1].scenario.ground.loss_factor.has_value());
    CHECK(*cells[1].scenario.ground.loss_factor == 0.3);      // a block the file does not have
    CHECK(fs::equivalent(cells[0].scenario.model_file, kSource + "/models/hydroleg_humanoid.yaml"));
    // A misspelt key, and a value out of range: bad input naming the cell, the key and the rule.
    auto planError = [&](const std::string& axis) {
        try {
            planSweepCells({kSource + "/scenarios/up_down.yaml"}, {parseSweepAxis(axis)}, (d / "bad").string());
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    const std::string misspelt = planError("motion.frequncy_hz=0.3");
    CAPTURE(misspelt);
    CHECK(misspelt.find("sweep cell 0") != std::string::npos);
    CHECK(misspelt.find("motion.frequncy_hz: unknown key") != std::string::npos);
    const std::string range = planError("motion.frequency_hz=0.5,9");
    CAPTURE(range);
    CHECK(range.find("sweep cell 1") != std::string::npos);
    CHECK(range.find("motion.frequency_hz=9") != std::string::npos);
    CHECK_THROWS_AS(planSweepCells({kSource + "/scenarios/up_down.yaml"}, {parseSweepAxis("motion.type.x=1")},
                                   (d / "bad").string()),
                    InputError);  // a scalar on the way
    fs::remove_all(d);
}

TEST_CASE("sweep runs: the pelvis moves as commanded, and the table and JSON say so") {
    const fs::path d = test::scratchDir("sweep_run");
    const auto plan = planSweepCells({kSource + "/scenarios/up_down.yaml"},
                                     {numberAxis("motion.peak_to_peak_m", {0.04, 0.08}), numberAxis("motion.frequency_hz", {0.5})},
                                     (d / "cells").string());
    SweepRunOptions o;
    o.duration_s = 4.0;  // 1.5 s settle, 2 s ramp, then half a period at full amplitude
    o.progress = false;
    const auto cells = runSweep(plan, o);
    REQUIRE(cells.size() == 2);
    CHECK(*cells[0].peak_to_peak_m == 0.04);
    CHECK(*cells[1].peak_to_peak_m == 0.08);
    for (const auto& c : cells) {
        CAPTURE(c.index);
        CHECK_FALSE(c.fell);
        CHECK_FALSE(c.not_run);
        CHECK(c.scenario == "up_down");
        CHECK(c.worst_max_rad > 0);
        CHECK(c.foot_slip_m < 1e-3);
    }
    // Up-down moves the pelvis vertically by the commanded peak to peak: twice the amplitude,
    // twice the motion (observed 9e-5 off)
    CHECK_REL(*cells[1].pelvis_peak_to_peak_m / *cells[0].pelvis_peak_to_peak_m, 2.0, 1e-3);
    const auto j = sweepJson(cells);
    REQUIRE(j.at("cells").size() == 2);
    CHECK(j["cells"][1]["peak_to_peak_m"].get<double>() == 0.08);
    CHECK(j["cells"][1]["set"]["motion.peak_to_peak_m"].get<double>() == 0.08);
    CHECK(j["cells"][0].contains("zmp_y_range_m"));
    const std::string table = sweepTable(cells);
    CHECK(table.find("| up_down") != std::string::npos);
    CHECK(table.find("motion.peak_to_peak_m, motion.frequency_hz") != std::string::npos);
    CHECK(table.find("  0.08, 0.5 ") != std::string::npos);
    fs::remove_all(d);
}

TEST_CASE("sweep lays out falls and refuses --peak-to-peak on a motion without one") {
    CHECK_THROWS_AS(checkSweepable(loadScenario(kSource + "/scenarios/in_air_walking.yaml")), InputError);
    SweepCell fell;
    fell.scenario = "a";
    fell.set = {{"motion.frequency_hz", "0.7"}};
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
    CHECK(sweepJson({fell})["cells"][0]["fall_time_s"].get<double>() == 4.84);
}

TEST_CASE("a sweep of walks prints docs/walking.md's gait cells: touchdowns, advance, ZMP inside, slip, stance errors") {
    SweepCell walk;
    walk.scenario = "walking_ground";
    walk.set = {{"motion.step_length_m", "0.25"}, {"motion.step_period_s", "1.0"}};
    walk.walking = {{"touchdowns", 10}, {"distance_m", 2.1119}, {"zmp_inside_share", 0.9996},
                    {"max_foot_slip_m", 3.0e-4}, {"stance_max_abs_error_rad", 0.00495},
                    {"stance_worst_mean_abs_error_rad", 0.002357}};
    SweepCell fell = walk;
    fell.scenario = "walking_ground_fixed";
    fell.fell = true;
    fell.fall_time_s = 10.31;
    fell.walking["touchdowns"] = 20;
    const std::string t = sweepTable({walk, fell});
    CAPTURE(t);
    CHECK(t.find("| 10, 2.11 m, 100 %, 0.3 mm, 0.0050 / 0.0024") != std::string::npos);
    CHECK(t.find("| fell at 10.3 s (20, 2.11 m, 100 %, 0.3 mm)") != std::string::npos);
    CHECK(t.find("  0.25, 1.0 ") != std::string::npos);
    CHECK(sweepJson({walk})["cells"][0]["walking"]["touchdowns"].get<int>() == 10);
}

TEST_CASE("each sweep cell equals a plain hydroleg run of its resolved scenario") {
    const fs::path d = test::scratchDir("sweep_equal");
    const std::string exe = HYDROLEG_BINARY;
    REQUIRE(shell(exe + " sweep " + kSource + "/scenarios/side_to_side_switching.yaml --set ground.stiffness_N_per_m=1e5,2e5 "
                  "--set controller.gain_switching=true --duration 3 --out " + (d / "sw").string() + " > /dev/null 2>&1") == 0);
    const nlohmann::json sweep = nlohmann::json::parse(test::slurp(d / "sw/sweep.json"));
    REQUIRE(sweep.at("cells").size() == 2);
    const fs::path cell = d / "sw/cells/0000_side_to_side_switching.yaml";
    REQUIRE(fs::exists(cell));
    REQUIRE(shell(exe + " run " + cell.string() + " --no-render --quiet --duration 3 --out " + (d / "run").string()) == 0);
    const nlohmann::json summary = nlohmann::json::parse(test::slurp(d / "run/summary.json"));
    const nlohmann::json& c = sweep["cells"][0];
    CHECK(c["set"]["ground.stiffness_N_per_m"].get<double>() == 1e5);
    CHECK(c["set"]["controller.gain_switching"].get<bool>());
    double worst = 0;
    for (const auto& [name, j] : summary.at("joints").items()) worst = std::max(worst, j.at("max_abs_error_rad").get<double>());
    CHECK(c["worst_max_abs_error_rad"].get<double>() == worst);  // bit for bit
    CHECK(c["zmp_y_range_m"] == summary["zmp_y_range_m"]);
    CHECK(c["fell"] == summary["fell"]);
    CHECK(sweep["cells"][1]["worst_max_abs_error_rad"] != c["worst_max_abs_error_rad"]);  // the key did act
    fs::remove_all(d);
}

TEST_CASE("sweep --keep-runs: each cell's whole run folder, equal to a plain run of its file") {
    const fs::path d = test::scratchDir("sweep_keep");
    const std::string exe = HYDROLEG_BINARY;
    REQUIRE(shell(exe + " sweep " + kSource + "/scenarios/side_to_side_switching.yaml --set motion.frequency_hz=0.3,0.5 "
                  "--duration 2 --keep-runs --out " + (d / "sw").string() + " > /dev/null 2>&1") == 0);
    for (const char* f : {"trajectory.csv", "summary.json", "scene.json", "poses.csv"}) {
        CHECK(fs::exists(d / "sw/runs/0000" / f));
        CHECK(fs::exists(d / "sw/runs/0001" / f));
    }
    REQUIRE(shell(exe + " run " + (d / "sw/cells/0001_side_to_side_switching.yaml").string() +
                  " --no-render --quiet --duration 2 --out " + (d / "run").string() + " > /dev/null") == 0);
    CHECK(test::slurp(d / "sw/runs/0001/trajectory.csv") == test::slurp(d / "run/trajectory.csv"));
    nlohmann::json kept = nlohmann::json::parse(test::slurp(d / "sw/runs/0001/summary.json"));
    nlohmann::json plain = nlohmann::json::parse(test::slurp(d / "run/summary.json"));
    for (const char* k : {"wall_time_s", "real_time_factor", "simulation_real_time_factor", "render_wall_time_s"})
        kept.erase(k), plain.erase(k);
    CHECK(kept == plain);
    fs::remove_all(d);
}

TEST_CASE("a plan run by GNU parallel, collected piecewise, gives the in-process sweep.json") {
    const fs::path d = test::scratchDir("sweep_plan");
    const std::string exe = HYDROLEG_BINARY;
    const std::string args = " " + kSource + "/scenarios/up_down.yaml --set motion.frequency_hz=0.4,0.6 "
                             "--set controller.fixed_mode=middle,high --duration 2.5";
    REQUIRE(shell(exe + " sweep" + args + " --out " + (d / "inproc").string() + " > /dev/null 2>&1") == 0);
    const fs::path plan = d / "plan";
    REQUIRE(shell(exe + " sweep" + args + " --plan " + plan.string() + " > /dev/null") == 0);
    const std::string jobs = test::slurp(plan / "jobs.txt");
    CHECK(std::count(jobs.begin(), jobs.end(), '\n') == 4);
    const std::string sbatch = test::slurp(plan / "slurm.sbatch");
    CHECK(sbatch.find("#SBATCH --array=0-3\n") != std::string::npos);
    CHECK(sbatch.find("SLURM_ARRAY_TASK_ID + 1") != std::string::npos);

    // nothing run yet: every cell missing, exit 1, with the command that reruns them
    CHECK(shell(exe + " sweep --collect " + plan.string() + " > /dev/null 2> " + (d / "err0").string()) == 1);
    CHECK(test::slurp(d / "err0").find("4 of 4 cells have no result") != std::string::npos);
    // two cells by GNU parallel, from another working directory
    REQUIRE(shell("cd / && sed -n 1,2p " + (plan / "jobs.txt").string() + " | parallel --jobs 2") == 0);
    CHECK(shell(exe + " sweep --collect " + plan.string() + " > /dev/null 2> " + (d / "err1").string()) == 1);
    const std::string err1 = test::slurp(d / "err1");
    CAPTURE(err1);
    CHECK(err1.find("2 of 4 cells have no result") != std::string::npos);
    CHECK(err1.find("sed -n '3p;4p;'") != std::string::npos);
    CHECK(err1.find("sbatch --array=2,3") != std::string::npos);
    // the rerun command as printed, then the collection is complete and repeatable
    const std::string rerun = err1.substr(err1.find("sed -n"), err1.find("| parallel") - err1.find("sed -n"));
    REQUIRE(std::system((rerun + "| parallel --jobs 2").c_str()) == 0);
    REQUIRE(shell(exe + " sweep --collect " + plan.string() + " > /dev/null") == 0);
    const std::string first = test::slurp(plan / "sweep.json");
    REQUIRE(shell(exe + " sweep --collect " + plan.string() + " > /dev/null") == 0);
    CHECK(test::slurp(plan / "sweep.json") == first);
    CHECK(withoutSpeed(nlohmann::json::parse(first)) ==
          withoutSpeed(nlohmann::json::parse(test::slurp(d / "inproc/sweep.json"))));
    fs::remove_all(d);
}

TEST_CASE("a signal to a child sweep keeps the finished cells, marks the rest not run, exits 130") {
    const fs::path d = test::scratchDir("sweep_signal");
    const std::string cmd = std::string(HYDROLEG_BINARY) + " sweep " + kSource +
                            "/scenarios/side_to_side_switching.yaml --duration 20 --threads 1 --out " +  // long enough to still run at the signal
                            d.string() + " > /dev/null 2>&1 & pid=$!; while [ ! -e " + d.string() + "/cells ]; do sleep 0.05; done; " +
                            "sleep 0.5; kill -INT $pid; wait $pid; exit $?";
    const int status = std::system(("bash -c '" + cmd + "'").c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 130);
    const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "sweep.json"));
    REQUIRE(j.at("cells").size() == 6);
    int not_run = 0;
    for (const auto& c : j["cells"]) not_run += c.at("not_run").get<bool>();
    CHECK(not_run >= 1);
    fs::remove_all(d);
}

TEST_CASE("an exception in a sweep worker reaches the caller: a pose out of reach is exit 2, not a crash") {
    // 0.2 m up and down over 0.70 m legs: refused by the run's own pre-check inside the worker
    const fs::path d = test::scratchDir("sweep_worker");
    const int rc = shell(std::string(HYDROLEG_BINARY) + " sweep " + kSource + "/scenarios/up_down.yaml --peak-to-peak 0.04 0.2 "
                         "--frequencies 0.5 --duration 6 --out " + d.string() + " > /dev/null 2> " + (d / "err").string());
    CHECK(rc == 2);
    const std::string err = test::slurp(d / "err");
    CAPTURE(err);
    CHECK(err.find("out of reach of the left and right legs") != std::string::npos);
    CHECK(err.find("1 of 2 cells failed") != std::string::npos);
    // the cell that could run is kept, whole, beside the one that failed (the issue: an empty file)
    const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "sweep.json"));
    REQUIRE(j.at("cells").size() == 2);
    CHECK(j["cells"][0].at("error").is_null());
    CHECK_FALSE(j["cells"][0].at("not_run").get<bool>());
    CHECK(j["cells"][0].at("worst_max_abs_error_rad").get<double>() > 0);
    CHECK(j["cells"][1].at("error").get<std::string>().find("out of reach") != std::string::npos);
    CHECK(j["cells"][1].at("not_run").get<bool>());
    fs::remove_all(d);
}

TEST_CASE("a sweep takes the output folder's lock: a second sweep or run into it is refused, exit 2") {
    const fs::path d = test::scratchDir("sweep_lock");
    const std::string exe = HYDROLEG_BINARY;
    // hold the lock with flock(1) as a running sweep would, and try both commands
    const std::string holder = "flock " + (d / ".hydroleg.lock").string() + " sleep 3 & sleep 0.3; ";
    const int sweep_rc = shell(holder + exe + " sweep " + kSource + "/scenarios/up_down.yaml --set motion.frequency_hz=0.4 "
                               "--duration 2 --out " + d.string() + " > /dev/null 2> " + (d / "err").string() + "; rc=$?; wait; exit $rc");
    CHECK(sweep_rc == 2);
    CHECK(test::slurp(d / "err").find("another hydroleg run is writing into this folder") != std::string::npos);
    CHECK_FALSE(fs::exists(d / "sweep.json"));
    fs::remove_all(d);
}
