// Whole runs: determinism, the settled hold, the fall rule, the in-air result against Table III,
// the writers, the tuner's file rewrite and the CLI's exit codes.
#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/csv_writer.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/summary.h"
#include "hydroleg/plot/plot.h"
#include "hydroleg/analysis/tune.h"
#include "hydroleg/io/yaml_check.h"

#include "test_files.h"

#include "approx.h"

#include <cstring>
#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <algorithm>

#include <csignal>
#include <cstdlib>
#include <limits>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <unistd.h>

using namespace hydroleg;
namespace fs = std::filesystem;

using test::slurp;

namespace {
using hydroleg::test::kSource;


struct Loaded {
    Scenario sc;
    ModelFile model;
};
Loaded inAir() {
    Loaded l{loadScenario(kSource + "/scenarios/in_air_walking.yaml"), {}};
    l.sc.output.render.enabled = false;  // frames have their own tests (test_render.cpp)
    l.model = loadModelFile(l.sc.model_file);
    return l;
}

/// Runs without progress output, for `duration` simulated seconds, writing into `out` if given.
RunSummary runQuiet(const Loaded& l, double duration, const fs::path& out = {}) {
    RunOptions o;
    o.progress = false;
    o.duration_override = duration;
    o.out_dir = out.string();
    return runScenario(l.sc, l.model, o);
}
}  // namespace

TEST_CASE("the same short run twice gives a byte-identical trajectory.csv") {
    const Loaded l = inAir();
    const fs::path a = test::scratchDir("sim_a"), b = test::scratchDir("sim_b");
    runQuiet(l, 1.3, a);
    runQuiet(l, 1.3, b);
    const std::string ca = slurp(a / "trajectory.csv");
    CHECK(ca.size() > 100000);
    CHECK(ca == slurp(b / "trajectory.csv"));
    fs::remove_all(a);
    fs::remove_all(b);
}

TEST_CASE("trajectory.csv: header, one row per tick, monotonic time") {
    const Loaded l = inAir();
    const fs::path d = test::scratchDir("sim_csv");
    const RunSummary s = runQuiet(l, 0.2, d);
    std::ifstream in(d / "trajectory.csv");
    std::string header;
    std::getline(in, header);
    CHECK(header.rfind("time,l_hip_yaw_des,l_hip_yaw_pos,l_hip_yaw_vel,l_hip_yaw_tau,l_hip_yaw_u,", 0) == 0);
    CHECK(header.find(",l_blend,r_blend,zmp_x,zmp_y,l_foot_fz,r_foot_fz,pelvis_x,pelvis_y,pelvis_z,l_foot_roll,r_foot_roll") !=
          std::string::npos);
    long rows = 0;
    double last = -1;
    for (std::string line; std::getline(in, line); ++rows) {
        const double t = std::stod(line.substr(0, line.find(',')));
        CHECK(t > last);
        last = t;
    }
    CHECK(rows == s.rows);
    CHECK(rows == 200);  // 1 kHz over 0.2 s, log_every 1
    fs::remove_all(d);
}

TEST_CASE("the trajectory in memory: the CSV's header and rows at full precision, the CSV their nine digits") {
    const Loaded l = inAir();
    const fs::path d = test::scratchDir("sim_table");
    TrajectoryTable table;
    RunOptions o;
    o.progress = false;
    o.duration_override = 0.2;
    o.out_dir = d.string();
    o.table = &table;
    runScenario(l.sc, l.model, o);
    std::ifstream in(d / "trajectory.csv");
    std::string line;
    std::getline(in, line);
    std::string header;
    for (const std::string& h : table.header) header += (header.empty() ? "" : ",") + h;
    CHECK(line == header);
    REQUIRE(table.columns.size() == table.header.size());
    std::size_t row = 0;
    bool same = true;
    for (; std::getline(in, line); ++row) {
        std::string text;
        for (std::size_t c = 0; c < table.columns.size(); ++c)
            text += (c ? "," : "") + CsvWriter::format(table.columns[c].at(row));
        same = same && text == line;
    }
    CHECK(same);
    CHECK(row == 200);
    CHECK(table.columns[0].size() == 200);
    // without a folder the table alone is filled
    TrajectoryTable alone;
    o.out_dir.clear();
    o.table = &alone;
    runScenario(l.sc, l.model, o);
    REQUIRE(alone.columns.size() == table.columns.size());
    bool equal = true;  // bit for bit, NaN (no ZMP in the air) equal to NaN
    for (std::size_t c = 0; c < table.columns.size(); ++c)
        equal = equal && alone.columns[c].size() == table.columns[c].size() &&
                std::memcmp(alone.columns[c].data(), table.columns[c].data(), table.columns[c].size() * sizeof(double)) == 0;
    CHECK(equal);
    fs::remove_all(d);
}

TEST_CASE("holding a posture: each joint settles at eq. (5)'s static error under its gravity load") {
    // At rest θ̇ = τ̇ = 0, so the valve holds u = b·τ/c and eq. (5) gives
    // k1·e = (b/c + k3)·τ − k4·θd  (e = θd − θ): the load term the gain modes exist for.
    // The start transient rings down slowly (the low rows leave the hip's ≈5 Hz oil-column
    // resonance at ζ ≈ 0.03), so e and τ are averaged over the last second of a 5 s hold.
    Loaded l = inAir();
    l.sc.settle_s = 4.99;  // the whole run is the settle phase
    const fs::path d = test::scratchDir("sim_hold");
    const RunSummary s = runQuiet(l, 5.0, d);
    CHECK_FALSE(s.fell);
    std::ifstream in(d / "trajectory.csv");
    std::string line;
    std::getline(in, line);
    std::array<double, kNumJoints> e{}, tau{}, des{};
    int n = 0;
    while (std::getline(in, line)) {
        std::vector<double> v;
        std::stringstream ss(line);
        for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
        if (v[0] < 4.0) continue;
        for (int i = 0; i < kNumJoints; ++i) {
            e[i] += v[1 + 5 * i] - v[2 + 5 * i];
            tau[i] += v[4 + 5 * i];
            des[i] = v[1 + 5 * i];
        }
        ++n;
    }
    REQUIRE(n > 900);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(jointNames()[i]);
        const ActuatorParams& a = l.model.robot.actuator(jointNames()[i]);
        const GainRow& k = l.model.control.gains(jointNames()[i]).table.low;
        const double predicted = ((a.b / a.c + k.k3) * tau[i] / n - k.k4 * des[i]) / k.k1;
        CHECK(e[i] / n == doctest::Approx(predicted).epsilon(0.03).scale(1e-5));
    }
    fs::remove_all(d);
}

TEST_CASE("zero gains cannot hold the legs: the fall rule ends the trial with a verdict") {
    Loaded l = inAir();
    for (auto& [name, g] : l.model.control.groups) g.table.low = GainRow{0, 0, 0, 0};
    l.sc.settle_s = 0.0;
    const RunSummary s = runQuiet(l, 3.0);
    CHECK(s.fell);
    REQUIRE(s.fall_time_s.has_value());
    CHECK(*s.fall_time_s < 3.0);
    CHECK_REL(s.duration_s, *s.fall_time_s, 1e-9);  // it stops at the falls tick
    CHECK(s.fall_reason.find("passed 0.3 rad") != std::string::npos);
}

TEST_CASE("in-air walking meets the paper's Table III on every joint (the headline result)") {
    const Loaded l = inAir();
    const RunSummary s = runQuiet(l, l.sc.duration_s);
    CHECK_FALSE(s.fell);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(jointNames()[i]);
        CHECK(s.joints[i].max_abs_error <= 0.0101);
        CHECK(s.joints[i].meanAbsError() <= 0.0026);
        CHECK_FALSE(s.joints[i].valveChatters());
    }
    // ... on a real gait: hip pitch spans ≥ 0.25 rad, knee ≥ 0.3 rad, at least four steps.
    CHECK(s.joints[2].des_max - s.joints[2].des_min >= 0.25);
    CHECK(s.joints[3].des_max - s.joints[3].des_min >= 0.3);
    CHECK(s.duration_s - l.sc.settle_s >= 4 * l.sc.motion.gait.step_period_s);
}

TEST_CASE("summary.json has the keys of docs/outputs.md") {
    RunSummary s;
    s.scenario = "x";
    s.duration_s = 2;
    s.fell = true;
    s.fall_time_s = 1.5;
    const nlohmann::json j = summaryJson(s);
    for (const char* k : {"scenario", "duration_s", "fell", "fall_time_s", "wall_time_s",
                          "real_time_factor", "joints", "zmp_y_range_m", "blend_crossings"})
        CHECK(j.contains(k));
    CHECK(j["blend_crossings"].contains("left"));
    CHECK(j["blend_crossings"].contains("right"));
    CHECK(j["fall_time_s"].get<double>() == 1.5);
    CHECK(j["joints"]["l_knee_pitch"].contains("max_abs_error_rad"));
    CHECK(j["joints"]["r_ankle_roll"].contains("mean_abs_error_rad"));
}

TEST_CASE("CSV writer formats nine significant digits and checks row width") {
    const fs::path d = test::scratchDir("sim_w");
    {
        CsvWriter w((d / "t.csv").string(), {"a", "b"});
        w.writeRow({0.1, 1.0 / 3.0});
        CHECK_THROWS_AS(w.writeRow({1.0}), std::invalid_argument);
    }
    CHECK(slurp(d / "t.csv") == "a,b\n0.1,0.333333333\n");
    CHECK(CsvWriter::format(-2.5e-7) == "-2.5e-07");
    CHECK_THROWS_AS(CsvWriter((d / "no/such/dir/t.csv").string(), {"a"}), std::runtime_error);
    fs::remove_all(d);
}

TEST_CASE("the k4 fit cancels the steady error it was fitted to, and only in the mode that acted") {
    // e ≈ e0 − x·Δk4 (x = w·θd/k1): applying the least-squares Δk4 leaves a residual whose own
    // fit is small, unless the joint's motion breaks the quasi-static split.
    Loaded l = inAir();  // fixed low gains: the middle and high rows never act
    const RunSummary before = runQuiet(l, 3.0);
    int corrected = 0;
    for (const auto& [g, cfg] : l.model.control.groups) {
        CAPTURE(g);
        CHECK(k4Correction({before}, g, GainMode::Middle) == 0.0);
        CHECK(k4Correction({before}, g, GainMode::High) == 0.0);
        const double d = k4Correction({before}, g, GainMode::Low);
        if (std::abs(d) < 1e-4 * cfg.table.low.k1) continue;  // nothing worth fixing
        l.model.control.groups[g].table.low.k4 += d;
        ++corrected;
    }
    REQUIRE(corrected >= 2);
    const RunSummary after = runQuiet(l, 3.0);
    for (const auto& [g, cfg] : l.model.control.groups) {
        CAPTURE(g);
        const double d0 = k4Correction({before}, g, GainMode::Low);
        if (std::abs(d0) < 1e-4 * cfg.table.low.k1) continue;
        CHECK(std::abs(k4Correction({after}, g, GainMode::Low)) < 0.05 * std::abs(d0));
    }
}

TEST_CASE("tune --groups refines only the groups named, an unknown group is an input error") {
    Loaded l = inAir();
    TuneOptions o;
    o.progress = false;
    o.duration_s = 1.5;
    o.around_current = true;
    o.k1_scales = {1.0};
    o.k2_scales = {1.0};
    o.k3_scales = {1.0};
    o.only_groups = {"hip_pitch"};
    const TuneResult r = tuneGains({l.sc}, l.model, o);
    REQUIRE(r.groups.size() == 1);
    CHECK(r.groups.count("hip_pitch") == 1);
    o.only_groups = {"hip_pich"};
    CHECK_THROWS_AS(tuneGains({l.sc}, l.model, o), InputError);
    o.only_groups = {"hip_pitch"};
    o.k4_from = {"no_such_trial"};
    CHECK_THROWS_AS(tuneGains({l.sc}, l.model, o), InputError);
}

TEST_CASE("vibration measures: a command or a joint alternating tick to tick chatters, a smooth one not") {
    // Σ|Δ²x|/Σ|Δx| → 2 for x alternating at the tick rate, ≈ 0 for a smooth ramp.
    auto feed = [](JointStats& j, double u, double v) {
        ++j.samples;
        j.addRoughness(u, v);
    };
    JointStats rough_valve, rough_joint;
    for (int k = 0; k < 1000; ++k) {
        const double alt = (k % 2 ? 1.0 : -1.0);
        feed(rough_valve, 100 * alt, 0.01 * k);      // the valve alternates, the joint ramps
        feed(rough_joint, 0.5 * k, 0.01 * alt);     // the joint alternates by ±10 mrad/s
    }
    CHECK(rough_valve.valveChatters());
    CHECK_FALSE(rough_valve.motionChatters());
    CHECK_REL(rough_valve.valveRoughness(), 2.0, 0.01);  // observed 0.10 %
    CHECK(rough_joint.motionChatters());
    CHECK_FALSE(rough_joint.valveChatters());
}

TEST_CASE("tune --write rewrites only the mode's rows and sources, keeping comments") {
    const fs::path d = test::scratchDir("sim_tune");
    const fs::path model = d / "m.yaml";
    fs::copy_file(kSource + "/models/hydroleg_humanoid.yaml", model);
    const std::string before = slurp(model);
    writeGainRows(model.string(), GainMode::Middle, {{"knee_pitch", GainRow{1, 2, 3, 4}}}, "unit test");
    const std::string after = slurp(model);
    CHECK(after.find("      middle: [1, 2, 3, 4]") != std::string::npos);
    CHECK(after.find("        middle: \"unit test\"") != std::string::npos);
    // The paper's reference table is untouched, and so is every comment line.
    CHECK(after.find("  middle: [811261.346, 1882.937, 221.783, -8112.614]") != std::string::npos);
    std::istringstream a(before), b(after);
    int changed = 0;
    for (std::string la, lb; std::getline(a, la) && std::getline(b, lb);) changed += la != lb;
    CHECK(changed == 2);
    fs::remove_all(d);
}

TEST_CASE("CLI exit codes: 0 success, 2 bad input") {
    const std::string exe = HYDROLEG_BINARY;
    auto rc = [](const std::string& cmd) {
        const int status = std::system((cmd + " > /dev/null 2>&1").c_str());
        return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    };
    CHECK(rc(exe + " --help") == 0);
    CHECK(rc(exe + " run --help") == 0);
    CHECK(rc(exe + " lqr --json --model " + kSource + "/models/hydroleg_humanoid.yaml") == 0);
    CHECK(rc(exe + " gains --json --model " + kSource + "/models/hydroleg_humanoid.yaml") == 0);
    CHECK(rc(exe + " gains --rate 0") == 2);
    CHECK(rc(exe + " sweep " + kSource + "/scenarios/in_air_walking.yaml --out /tmp") == 2);  // no pelvis motion
    CHECK(rc(exe + " run /nonexistent.yaml") == 2);
    CHECK(rc(exe + " frobnicate") == 2);
    CHECK(rc(exe + " plot /nonexistent/run") == 2);
    CHECK(rc(exe + " run " + kSource + "/scenarios/in_air_walking.yaml --video --no-render") == 2);
    CHECK(rc(exe + " run " + kSource + "/scenarios/in_air_walking.yaml --duration -1") == 2);
    CHECK(rc(exe + " run " + kSource + "/scenarios/in_air_walking.yaml --out /proc/hydroleg") == 2);
    // not-a-number and infinite values are bad input too (CLI11's own range checks let NaN pass)
    CHECK(rc(exe + " run " + kSource + "/scenarios/in_air_walking.yaml --duration nan --no-render --out /tmp") == 2);
    CHECK(rc(exe + " gains --rate nan --model " + kSource + "/models/hydroleg_humanoid.yaml") == 2);
    CHECK(rc(exe + " bode --joint l_knee_pitch --rate nan") == 2);
    CHECK(rc(exe + " sweep " + kSource + "/scenarios/up_down.yaml --frequencies inf --out /tmp") == 2);
    CHECK(rc(exe + " tune " + kSource + "/scenarios/in_air_walking.yaml --min-damping nan") == 2);
    CHECK(rc(exe + " lqr --mimo --designs rigid --model " + kSource + "/models/hydroleg_humanoid.yaml") == 2);
    CHECK(rc(exe + " lqr --mimo --scenario /nonexistent.yaml") == 2);
}

TEST_CASE("hydroleg lqr --mimo --json: each leg's three modes with A, B, Q, R, K, poles, dt_s, and each closed on the standing plant") {
    const std::string out = (fs::temp_directory_path() / ("hydroleg_mimo_" + std::to_string(::getpid()) + ".json")).string();
    const std::string cmd = std::string(HYDROLEG_BINARY) + " lqr --mimo --json --scenario " + kSource +
                            "/scenarios/up_down.yaml > " + out;
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream in(out);
    const nlohmann::json j = nlohmann::json::parse(in);
    for (const char* leg : {"left", "right"})
        for (const char* mode : {"swing", "double_support", "stance"}) {
            CAPTURE(leg);
            CAPTURE(mode);
            const nlohmann::json& d = j.at(leg).at(mode);
            for (const char* key : {"A", "B", "Q", "R", "K", "poles", "dt_s"}) CHECK(d.contains(key));
            CHECK(d.at("K").size() == 7);
            CHECK(d.at("K").at(0).size() == 21);
            CHECK(d.at("dt_s").get<double>() == 1e-3);
        }
    // at up_down's start posture (leg height 0.70 m): the swing gains stable on the standing
    // plant, the anchored (the default --designs) not, at every height printed
    const nlohmann::json& loops = j.at("standing_closed_loop");
    CHECK_REL(loops.at("swing").at(0).at("leg_height_m").get<double>(), 0.70, 1e-9);
    for (const auto& l : loops.at("swing")) CHECK(l.at("radius").get<double>() < 1);
    for (const auto& l : loops.at("double_support")) CHECK(l.at("radius").get<double>() > 1);
    fs::remove(out);
}

namespace {
bool endsWith(const std::string& s, const std::string& tail) {
    return s.size() >= tail.size() && s.compare(s.size() - tail.size(), tail.size(), tail) == 0;
}

Loaded onGround(const std::string& file) {
    Loaded l{loadScenario(kSource + "/scenarios/" + file), {}};
    l.sc.output.render.enabled = false;
    l.model = loadModelFile(l.sc.model_file);
    return l;
}
}  // namespace

TEST_CASE("standing on the ground: the soles carry the weight evenly, the ZMP sits between them") {
    Loaded l = onGround("up_down.yaml");
    l.sc.settle_s = 2.9;  // stand still for the whole run
    const fs::path d = test::scratchDir("sim_stand");
    const RunSummary s = runQuiet(l, 3.0, d);
    CHECK_FALSE(s.fell);
    std::ifstream in(d / "trajectory.csv");
    std::string header, line, last;
    std::getline(in, header);
    while (std::getline(in, line)) last = line;
    std::vector<std::string> names;
    {
        std::stringstream hs(header);
        for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
    }
    std::vector<double> v;
    std::stringstream ss(last);
    for (std::string cell; std::getline(ss, cell, ',');) v.push_back(std::stod(cell));
    auto col = [&](const std::string& n) {
        for (std::size_t i = 0; i < names.size(); ++i)
            if (names[i] == n) return v[i];
        FAIL("no column " << n);
        return 0.0;
    };
    const double weight = l.model.robot.tree.totalMass() * l.model.robot.gravity_mps2;
    CHECK_REL(col("l_foot_fz") + col("r_foot_fz"), weight, 0.01);  // observed 0.11 % (still swaying)
    CHECK_REL(col("l_foot_fz"), col("r_foot_fz"), 1e-9);  // symmetric stance (observed equal)
    CHECK(std::abs(col("zmp_y")) < 1e-3);
}

TEST_CASE("the feet stay put under sideways load, and a slippery floor shows as foot slip") {
    // The double-support sway pushes each sole sideways with up to m·ÿ/2 ≈ 16 N against 390 N of
    // load: μ = 0.8 holds it (stick anchors; 0.2 mm is the foot's roll seen at its origin),
    // μ = 0.01 (4 N) cannot.
    Loaded l = onGround("side_to_side_double_support.yaml");
    l.sc.settle_s = 0.5;
    const fs::path d = test::scratchDir("sim_slip");
    const RunSummary held = runQuiet(l, 4.5, d);
    CHECK(held.foot_slip_m[0] < 5e-4);
    CHECK(held.foot_slip_m[1] < 5e-4);
    // The soles roll with the load: ZMP to the left presses both feet's left edges in (roll < 0),
    // by about M/K_roll — a few mrad for this sway on 4000 N·m/rad soles, not a tipping foot.
    const CsvTable csv = readCsv((d / "trajectory.csv").string());
    const auto& zmp = csv.at("zmp_y");
    for (const char* foot : {"l_foot_roll", "r_foot_roll"}) {
        CAPTURE(foot);
        const auto& roll = csv.at(foot);
        double zr = 0, peak = 0;
        for (std::size_t k = csv.at("time").size() / 2; k < roll.size(); ++k) {
            zr += zmp[k] * roll[k];
            peak = std::max(peak, std::abs(roll[k]));
        }
        CHECK(zr < 0);
        CHECK(peak > 2e-4);
        CHECK(peak < 5e-3);
    }
    fs::remove_all(d);
    l.model.robot.contact.friction_coefficient = 0.01;
    const RunSummary slid = runQuiet(l, 4.5);
    CHECK(slid.foot_slip_m[0] > 1e-2);  // 25 mm when written
    CHECK(slid.foot_slip_m[1] > 1e-2);
}

TEST_CASE("a robot with no gains on the ground falls, and the verdict says how") {
    Loaded l = onGround("up_down.yaml");
    for (auto& [name, g] : l.model.control.groups) g.table.middle = GainRow{0, 0, 0, 0};
    l.sc.settle_s = 0.5;
    const RunSummary s = runQuiet(l, 4.0);
    CHECK(s.fell);
    REQUIRE(s.fall_time_s.has_value());
    CHECK(*s.fall_time_s < 4.0);
    CHECK((s.fall_reason.find("pelvis dropped") != std::string::npos ||
           s.fall_reason.find("touched the ground") != std::string::npos ||
           s.fall_reason.find("passed 0.3 rad") != std::string::npos));
}

TEST_CASE("up-down on the ground meets the paper's bounds with the middle rows (IV.C)") {
    const Loaded l = onGround("up_down.yaml");
    const RunSummary s = runQuiet(l, l.sc.duration_s);
    CHECK_FALSE(s.fell);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(jointNames()[i]);
        CHECK(s.joints[i].max_abs_error <= 0.0069);
        CHECK(s.joints[i].meanAbsError() <= 0.0036);
    }
    CHECK(s.pelvis_max[2] - s.pelvis_min[2] >= 0.06);  // the measured pelvis really moves
}

TEST_CASE("side to side: switching meets Table IV, fixed middle gains track at least 3x worse (IV.C)") {
    const Loaded sw = onGround("side_to_side_switching.yaml");
    const RunSummary s = runQuiet(sw, sw.sc.duration_s);
    CHECK_FALSE(s.fell);
    for (int i = 0; i < kNumJoints; ++i) {
        CAPTURE(jointNames()[i]);
        CHECK(s.joints[i].max_abs_error <= 0.0069);
        CHECK(s.joints[i].meanAbsError() <= 0.00142);
    }
    CHECK(s.zmp_y_max - s.zmp_y_min >= 0.15);    // the load really moves from foot to foot
    CHECK(s.pelvis_max[1] - s.pelvis_min[1] >= 0.10);
    const Loaded fx = onGround("side_to_side_fixed.yaml");
    const RunSummary f = runQuiet(fx, fx.sc.duration_s);
    if (!f.fell) {  // the paper's verdict: fall, or track at least 3x worse
        CHECK(f.worst().max_rad >= 3 * s.worst().max_rad);
        CHECK(f.worst().mean_rad >= 3 * s.worst().mean_rad);
    }
}

TEST_CASE("side to side with switching: the blends cross about once per half cycle, and the shipped integrator has converged") {
    Loaded sw = onGround("side_to_side_switching.yaml");
    const double duration = sw.sc.settle_s + 4.0;  // 2 s ramp, 2 s at full swing
    const RunSummary shipped = runQuiet(sw, duration);
    // the full trial crosses 8 times per leg in its 8.5 s motion phase (the issue: ≤ 10)
    CHECK(shipped.blend_crossings[0].count() <= 5);
    CHECK(shipped.blend_crossings[1].count() <= 5);
    sw.sc.integrator.type = IntegratorType::RungeKuttaMerson;
    sw.sc.integrator.accuracy = 1e-6;
    const RunSummary reference = runQuiet(sw, duration);
    CHECK(reference.steps > shipped.steps);
    // within 0.05 % of Runge–Kutta–Merson at 1e-6 over these 4 s (observed 4.8e-5 and 2.0e-5; every
    // full trial within 1 %: tests/test_trials.cpp)
    CHECK_REL(shipped.worst().max_rad, reference.worst().max_rad, 5e-4);
    CHECK_REL(shipped.worst().mean_rad, reference.worst().mean_rad, 5e-4);
}

TEST_CASE("walking on the ground: two steps, the load moving from leg to leg, and standing at the end") {
    Loaded w = onGround("walking_ground.yaml");
    w.sc.motion.walking.steps = 2;  // half a step with the right foot, then the left alongside
    const double duration = w.sc.settle_s + w.sc.motion.walking.start_s + 2 * w.sc.motion.walking.step_period_s +
                            w.sc.motion.walking.end_s + 0.5;
    const fs::path d = test::scratchDir("walk2");
    const RunSummary s = runQuiet(w, duration, d);
    CHECK_FALSE(s.fell);
    REQUIRE(s.walking.has_value());
    CHECK(s.walking->touchdowns == 2);  // the plan's two landings
    CHECK(s.walking->bounces <= 2);
    CHECK(s.walking->zmp_inside_share >= 0.95);
    CHECK(s.walking->max_foot_slip_m <= 0.005);
    CHECK(s.blend_crossings[0].count() >= 1);  // the stance leg went high, the swing leg low
    const CsvTable csv = readCsv((d / "trajectory.csv").string());
    for (const char* c : {"l_contact", "r_contact", "l_foot_x", "r_foot_y", "com_x", "com_y", "zmp_world_x",
                          "zmp_ref_y", "l_ankle_pitch_tau_ff"})
        CHECK(csv.column(c) >= 0);
    // the distance is the pelvis's advance over the motion, read independently off the CSV
    // (observed 0.1403 m: the pelvis ends 15 mm ahead of the feet's 0.125 m)
    const auto& t = csv.at("time");
    const auto& px = csv.at("pelvis_x");
    const std::size_t first = std::lower_bound(t.begin(), t.end(), w.sc.settle_s - 1e-9) - t.begin();
    CHECK_ABS(s.walking->distance_m, px.back() - px[first], 1e-8);  // 9 digits in the CSV
    CHECK_REL(s.walking->distance_m, 0.1403, 3e-3);
    // both feet end 0.125 m ahead of where they stood (the plan's two half steps), to the millimetre
    for (const char* foot : {"l_foot_x", "r_foot_x"})
        CHECK_ABS(csv.at(foot).back() - csv.at(foot)[first], 0.125, 1e-3);
    // The feed-forward carries the stance leg's load: Table III's class in single support
    // (observed 0.0017 / 0.0010 rad), where eq. (5) alone sags under it (0.0080 / 0.0040)
    CHECK(s.walking->worst()[0] <= 0.01);
    CHECK(s.walking->worst()[1] <= 0.003);
    Loaded eq5 = onGround("walking_ground_eq5.yaml");
    eq5.sc.motion.walking.steps = 2;
    const RunSummary e = runQuiet(eq5, duration);
    CHECK_FALSE(e.fell);
    REQUIRE(e.walking.has_value());
    CHECK(e.walking->worst()[0] >= 3 * s.walking->worst()[0]);
    CHECK(e.walking->worst()[1] >= 3 * s.walking->worst()[1]);
    CHECK(csv.at("l_contact").back() == 1);  // standing on both feet at the end
    CHECK(csv.at("r_contact").back() == 1);
    double lifted = 1;
    for (double c : csv.at("r_contact")) lifted = std::min(lifted, c);
    CHECK(lifted == 0);  // the right foot really left the ground
    bool figure = false;  // hydroleg plot draws the walking figure from this CSV
    for (const std::string& png : plotRun(d.string())) figure = figure || endsWith(png, "fig_walking.png");
    CHECK(figure);
    CHECK(fs::file_size(d / "fig_walking.png") > 10000);
    fs::remove_all(d);
}

TEST_CASE("a signal to a child hydroleg run: complete rows, summary.json says interrupted, exit 130 / 143") {
    for (const auto& [sig, code] : std::vector<std::pair<int, int>>{{SIGINT, 130}, {SIGTERM, 143}}) {
        CAPTURE(sig);
        const fs::path d = test::scratchDir("signal" + std::to_string(sig));
        const std::string cmd = std::string(HYDROLEG_BINARY) + " run " + kSource +
                                "/scenarios/in_air_walking.yaml --quiet --out " + d.string() +
                                " > /dev/null 2>&1 & pid=$!; while [ ! -s " + d.string() + "/trajectory.csv ]; do sleep 0.05; done; " +
                                "sleep 0.3; kill -" + std::to_string(sig) + " $pid; wait $pid; exit $?";
        const int status = std::system(("bash -c '" + cmd + "'").c_str());
        REQUIRE(WIFEXITED(status));
        CHECK(WEXITSTATUS(status) == code);
        const nlohmann::json j = nlohmann::json::parse(test::slurp(d / "summary.json"));
        CHECK(j.at("interrupted").get<bool>());
        CHECK(j.at("duration_s").get<double>() > 0);
        CHECK(j.at("duration_s").get<double>() < 8.0);
        const CsvTable csv = readCsv((d / "trajectory.csv").string());  // every row complete
        CHECK(csv.rows() == j.at("csv_rows").get<std::size_t>());
        for (const auto& e : fs::directory_iterator(d)) CHECK(e.path().extension() != ".part");
        fs::remove_all(d);
    }
}

TEST_CASE("a signal to a child hydroleg tune: it stops, says so, writes nothing, exit 143") {
    const fs::path d = test::scratchDir("tune_signal");
    fs::copy(kSource + "/models", d / "models", fs::copy_options::recursive);
    fs::create_directories(d / "scenarios");
    fs::copy_file(kSource + "/scenarios/in_air_walking.yaml", d / "scenarios/in_air_walking.yaml");
    const std::string before = test::slurp(d / "models/hydroleg_humanoid.yaml");
    // --write is asked for: an interrupted search must still leave the model as it was
    const std::string cmd = std::string(HYDROLEG_BINARY) + " tune " + (d / "scenarios/in_air_walking.yaml").string() +
                            " --duration 1.5 --threads 1 --write > " + (d / "out.txt").string() + " 2> " +
                            (d / "err.txt").string() + " & pid=$!; sleep 2; kill -TERM $pid; wait $pid; exit $?";
    const int status = std::system(("bash -c '" + cmd + "'").c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 143);
    CHECK(test::slurp(d / "out.txt").find("INTERRUPTED by signal 15") != std::string::npos);
    CHECK(test::slurp(d / "err.txt").find("tune interrupted by signal 15") != std::string::npos);
    CHECK(test::slurp(d / "models/hydroleg_humanoid.yaml") == before);
    fs::remove_all(d);
}

TEST_CASE("a failed step ends the run with diverged, its time and reason, and the rows before it") {
    Loaded l = inAir();
    // a model built to fail: an infinite joint damping makes the joint forces ∞·0 = NaN, and
    // Simbody cannot take the first step
    l.model.robot.joint_damping = std::numeric_limits<double>::infinity();
    const fs::path d = test::scratchDir("diverge");
    const RunSummary s = runQuiet(l, 3.0, d);
    CHECK(s.diverged);
    CHECK(s.diverge_time_s < 0.01);
    CHECK_FALSE(s.diverge_reason.empty());
    CHECK(readCsv((d / "trajectory.csv").string()).rows() >= 1);  // the rows before it are kept
    const nlohmann::json j = summaryJson(s);
    CHECK(j.at("diverged").get<bool>());
    CHECK(j.at("diverge_time_s").get<double>() == doctest::Approx(s.diverge_time_s));
    fs::remove_all(d);
}

TEST_CASE("sweep: a bad amplitude is bad input (exit 2), naming the value") {
    const std::string out = test::scratchDir("sweep_bad").string();
    const std::string cmd = std::string(HYDROLEG_BINARY) + " sweep " + kSource +
                            "/scenarios/up_down.yaml --peak-to-peak 0.9 --out " + out + " > " + out + "/err.txt 2>&1";
    const int status = std::system(cmd.c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    CHECK(test::slurp(fs::path(out) / "err.txt").find("motion.peak_to_peak_m: value 0.9 out of range") != std::string::npos);
    fs::remove_all(out);
}

TEST_CASE("two runs into one --out folder: the second refuses with exit 2 and names the holder") {
    const fs::path d = test::scratchDir("lock");
    const std::string run = std::string(HYDROLEG_BINARY) + " run " + kSource +
                            "/scenarios/in_air_walking.yaml --no-render --quiet --out " + d.string();
    // the first runs far longer than the 0.3 s head start (it is stopped once the second has tried)
    const std::string cmd = run + " --duration 600 > /dev/null 2>&1 & first=$!; sleep 0.3; " + run + " > " + d.string() +
                            "/second.txt 2>&1; rc=$?; kill -TERM $first; wait $first; echo $first > " +
                            d.string() + "/first_pid.txt; exit $rc";
    const int status = std::system(("bash -c '" + cmd + "'").c_str());
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 2);
    const std::string msg = test::slurp(d / "second.txt");
    std::string first_pid = test::slurp(d / "first_pid.txt");
    first_pid = first_pid.substr(0, first_pid.find('\n'));
    CHECK(msg.find("another hydroleg run") != std::string::npos);
    CHECK(msg.find("process " + first_pid) != std::string::npos);
    fs::remove_all(d);
}

TEST_CASE("a pose out of reach is bad input before the run starts, naming the file, the time and the legs") {
    Loaded l = onGround("up_down.yaml");
    l.sc.motion.pelvis.peak_to_peak_m = 0.2;  // ±0.1 m over 0.70 m legs that reach 0.7625 m
    const fs::path d = fs::temp_directory_path() / "hydroleg_out_of_reach";
    fs::remove_all(d);
    fs::create_directories(d);
    RunOptions o;
    o.out_dir = d.string();
    try {
        runScenario(l.sc, l.model, o);
        FAIL("expected an InputError");
    } catch (const InputError& e) {
        const std::string what = e.what();
        CAPTURE(what);
        CHECK(what.rfind(l.sc.file + ": motion: the pose at motion time ", 0) == 0);
        CHECK(what.find("out of reach of the left and right legs") != std::string::npos);
    }
    CHECK_FALSE(fs::exists(d / "trajectory.csv"));  // refused before anything was written
    fs::remove_all(d);
}

TEST_CASE("realistic sensors: a seed reruns bit for bit, another seed runs otherwise, and the recorded angles stay the plant's") {
    Loaded l = inAir();
    l.sc.sensors = loadScenario(kSource + "/scenarios/realistic/in_air_walking.yaml").sensors;
    REQUIRE_FALSE(l.sc.sensors.ideal);
    const fs::path a = test::scratchDir("real_a"), b = test::scratchDir("real_b"), c = test::scratchDir("real_c");
    runQuiet(l, 1.3, a);
    runQuiet(l, 1.3, b);
    l.sc.sensors.seed = 99;
    runQuiet(l, 1.3, c);
    const std::string ca = slurp(a / "trajectory.csv");
    CHECK(ca == slurp(b / "trajectory.csv"));
    CHECK(ca != slurp(c / "trajectory.csv"));
    // the CSV's angles are the plant's, not the potentiometers': not on the 2π/65536 grid
    const CsvTable t = readCsv((a / "trajectory.csv").string());
    int off_grid = 0;
    for (double q : t.at("l_knee_pitch_pos")) off_grid += std::abs(std::remainder(q, 9.587e-5)) > 1e-9;
    CHECK(off_grid > 1000);
    for (const fs::path& d : {a, b, c}) fs::remove_all(d);
}

TEST_CASE("the ground CSV's full base state: a unit quaternion, and velocities the positions' own derivatives") {
    Loaded l = onGround("side_to_side_switching.yaml");
    const fs::path d = test::scratchDir("base_state");
    const RunSummary s = runQuiet(l, 2.0, d);
    // the base-state estimator beside it, from the IMU, the joint readings and the soles:
    // observed 0.039 mm, 0.049 mm/s and 0.036 mrad over these 2 s' motion phase (0.46 mm,
    // 1.1 mm/s and 0.26 mrad over the full trial)
    REQUIRE(s.estimator.has_value());
    CHECK(s.estimator->samples > 400);
    CHECK(s.estimator->positionRms() < 4e-4);
    CHECK(s.estimator->velocityRms() < 5e-4);
    CHECK(s.estimator->tiltRms() < 4e-4);
    const CsvTable t = readCsv((d / "trajectory.csv").string());
    const auto& time = t.at("time");
    const auto &qw = t.at("pelvis_qw"), &qx = t.at("pelvis_qx"), &qy = t.at("pelvis_qy"), &qz = t.at("pelvis_qz");
    for (std::size_t k = 0; k < time.size(); k += 97)
        CHECK_ABS(qw[k] * qw[k] + qx[k] * qx[k] + qy[k] * qy[k] + qz[k] * qz[k], 1.0, 1e-8);  // observed 1.0e-9 (9 digits each)
    // central differences of the recorded position over ±1 ms against the recorded velocity:
    // observed 5.7e-6 m/s (z, at the sole's ringing) while the pelvis sways at 0.036 m/s
    const auto &y = t.at("pelvis_y"), &vy = t.at("pelvis_vy"), &z = t.at("pelvis_z"), &vz = t.at("pelvis_vz");
    double worst = 0, peak = 0;
    for (std::size_t k = 1; k + 1 < time.size(); ++k) {
        worst = std::max({worst, std::abs((y[k + 1] - y[k - 1]) / (time[k + 1] - time[k - 1]) - vy[k]),
                          std::abs((z[k + 1] - z[k - 1]) / (time[k + 1] - time[k - 1]) - vz[k])});
        peak = std::max(peak, std::abs(vy[k]));
    }
    CHECK(peak > 0.01);
    CHECK(worst < 6e-5);
    fs::remove_all(d);
}

TEST_CASE("sensed_zmp_*: the ZMP the stack read, beside the true one, ideal sensors read it to 0.5 mm, realistic ones do not") {
    // side to side for 3 s (the sway under way): ideal sensors and the believed feet give the true
    // ZMP to 26 µm at most (observed; the belief's feet against the plant's); the realistic preset's
    // force sensors (1 kHz since issue 35; 200 Hz before, 0.088 m off), a tick late and noisy, read
    // it 6.8 mm off at the worst (observed 2026-12-24)
    double worst[2] = {0, 0};
    int k = 0;
    for (const char* file : {"side_to_side_switching.yaml", "realistic/side_to_side_switching.yaml"}) {
        CAPTURE(file);
        const Loaded l = onGround(file);
        const fs::path d = test::scratchDir(std::string("sim_sensed_zmp_") + std::to_string(k));
        runQuiet(l, 3.0, d);
        const CsvTable csv = readCsv((d / "trajectory.csv").string());
        const auto &t = csv.at("time"), &truth = csv.at("zmp_y"), &sensed = csv.at("sensed_zmp_y");
        int both = 0;
        for (std::size_t i = 0; i < t.size(); ++i)
            if (t[i] > 2.0 && std::isfinite(truth[i]) && std::isfinite(sensed[i]))
                worst[k] = std::max(worst[k], std::abs(truth[i] - sensed[i])), ++both;
        CHECK(both > 900);
        fs::remove_all(d);
        ++k;
    }
    MESSAGE("largest |sensed − true| ZMP y, ideal " << worst[0] << " m, realistic " << worst[1] << " m");
    CHECK(worst[0] > 0);       // two computations, not one column twice
    CHECK(worst[0] < 5e-4);
    CHECK(worst[1] > 3e-3);
}
