// Whole runs with what the controller is not told of: a heavier plant stands on soles carrying
// its own weight, a stuck valve holds its command over its window, a push is listed and moves the
// pelvis its way, a raised floor lifts the start and a soft patch sinks the robot by the depth the
// pads' held stiffness gives.
#include "hydroleg/io/csv_table.h"
#include "hydroleg/run/simulation.h"
#include "hydroleg/run/summary.h"
#include "hydroleg/sim/humanoid.h"

#include "test_files.h"

#include "approx.h"
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>

using namespace hydroleg;
namespace fs = std::filesystem;

namespace {

using hydroleg::test::kSource;

struct Standing {
    Scenario sc = loadScenario(kSource + "/scenarios/up_down.yaml");
    ModelFile model = loadModelFile(sc.model_file);
    Standing() {
        sc.output.render.enabled = false;
        sc.settle_s = 2.9;  // stand still throughout
    }
    /// The run to `duration` s into `dir`: its summary and its CSV.
    std::pair<nlohmann::json, CsvTable> run(const fs::path& dir, double duration = 3.0) const {
        RunOptions o;
        o.progress = false;
        o.duration_override = duration;
        o.out_dir = dir.string();
        const RunSummary s = runScenario(sc, model, o);
        return {summaryJson(s), readCsv((dir / "trajectory.csv").string())};
    }
};

}  // namespace

TEST_CASE("a plant 10 % heavier stands on soles carrying 1.1 m·g, summary.json lists the scaling") {
    Standing st;
    st.sc.plant.mass = 1.1;
    const fs::path d = test::scratchDir("rb_heavy");
    const auto [summary, csv] = st.run(d);
    CHECK_FALSE(summary["fell"].get<bool>());
    const double weight = 1.1 * st.model.robot.tree.totalMass() * st.model.robot.gravity_mps2;
    const double fz = csv.at("l_foot_fz").back() + csv.at("r_foot_fz").back();
    CHECK_REL(fz, weight, 0.01);  // the plant's weight, not the model's (10 % less)
    CHECK(summary["plant"]["mass_scale"] == 1.1);
    fs::remove_all(d);
}

TEST_CASE("a stuck valve holds the command it had over its window, the controller's next commands differ") {
    Standing st;
    ValveFault f;
    f.joint = 3;  // l_knee_pitch
    f.start_s = 1.0;
    f.duration_s = 0.5;
    st.sc.disturbances.valve_faults = {f};
    st.sc.motion.pelvis.peak_to_peak_m = 0.1;  // moving, so the commands change
    st.sc.settle_s = 0.5;
    const fs::path d = test::scratchDir("rb_valve");
    const auto [summary, csv] = st.run(d, 2.0);
    const auto& t = csv.at("time");
    const auto& u = csv.at("l_knee_pitch_u");
    const std::size_t k0 = std::find_if(t.begin(), t.end(), [](double x) { return x >= 1.0 - 1e-9; }) - t.begin();
    const std::size_t k1 = std::find_if(t.begin(), t.end(), [](double x) { return x >= 1.5 - 1e-9; }) - t.begin();
    REQUIRE(k1 == k0 + 500);
    for (std::size_t k = k0; k < k1; ++k) CHECK(u[k] == u[k0 - 1]);
    CHECK(u[k1 + 5] != u[k0 - 1]);  // let go
    CHECK(summary["disturbances"][0]["mode"] == "stuck");
    CHECK(summary["disturbances"][0]["joint"] == "l_knee_pitch");
    fs::remove_all(d);
}

TEST_CASE("a lateral push on the standing robot: listed with its impulse, the pelvis moves its way") {
    Standing st;
    Push p;
    p.force_N = Eigen::Vector3d(0, 200, 0);
    p.start_s = 1.0;
    p.duration_s = 0.1;
    st.sc.disturbances.pushes = {p};
    const fs::path d = test::scratchDir("rb_push");
    const auto [summary, csv] = st.run(d, 2.0);
    CHECK_FALSE(summary["fell"].get<bool>());
    CHECK_REL(summary["disturbances"][0]["impulse_Ns"][1].get<double>(), 20.0, 1e-12);
    const auto& y = csv.at("pelvis_y");
    const double before = y[999], peak = *std::max_element(y.begin() + 1000, y.end());
    MESSAGE("pelvis y before " << before << " m, peak after " << peak << " m");
    CHECK(peak - before > 1e-3);  // a 20 N·s push moves the 80 kg robot's pelvis millimetres
    fs::remove_all(d);
}

TEST_CASE("a raised floor lifts the standing start by its height, a soft patch sinks the robot by W / (N·k_held)") {
    Standing st;
    const fs::path d0 = test::scratchDir("rb_flat");
    const double z_flat = st.run(d0).second.at("pelvis_z").back();
    Standing raised;
    raised.sc.terrain.steps.push_back({-10.0, 0.01});  // the whole floor 1 cm up
    const fs::path d1 = test::scratchDir("rb_raised");
    const auto [s1, c1] = raised.run(d1);
    CHECK_ABS(c1.at("pelvis_z").front() - 0.01, st.run(d0).second.at("pelvis_z").front(), 1e-12);
    CHECK_ABS(c1.at("pelvis_z").back() - 0.01, z_flat, 1e-6);
    CHECK(s1["terrain"][0]["type"] == "step");
    Standing soft;
    soft.sc.terrain.patches.push_back({-1, 1, -1, 1, 0.5});  // both feet on pads half as stiff
    const fs::path d2 = test::scratchDir("rb_soft");
    const double z_soft = soft.run(d2).second.at("pelvis_z").back();
    // 16 points carry W; each sinks W/(16 k) on the pads, twice that at half the stiffness
    const Humanoid robot(st.model.robot, Support::Ground, 1.0);
    const double k = robot.contact()->law().heldStiffness();
    const double W = st.model.robot.tree.totalMass() * st.model.robot.gravity_mps2;
    const double extra = W / (16 * k);
    MESSAGE("soft patch: sank " << 1e3 * (z_flat - z_soft) << " mm more, pads' closed form " << 1e3 * extra << " mm");
    CHECK_REL(z_flat - z_soft, extra, 0.05);
    for (const auto& d : {d0, d1, d2}) fs::remove_all(d);
}

TEST_CASE("a dead left sole sensor: the scheduler reads the right foot's centre of pressure and blends left low, right high, the truth is unchanged") {
    Scenario sc = loadScenario(kSource + "/scenarios/robustness/standing_switching.yaml");
    sc.output.render.enabled = false;
    const ModelFile model = loadModelFile(sc.model_file);
    RunOptions o;
    o.progress = false;
    o.duration_override = 2.5;
    const fs::path clean_dir = test::scratchDir("rb_sensor_clean"), fault_dir = test::scratchDir("rb_sensor_fault");
    o.out_dir = clean_dir.string();
    runScenario(sc, model, o);
    for (const SensorChannel c : {SensorChannel::SoleForce, SensorChannel::SoleTorque})
        for (int axis = 0; axis < 3; ++axis) {  // all six of the left sole's channels read 0 over [2.0, 2.2) s
            SensorFault f;
            f.channel = c;
            f.index = 0;
            f.axis = axis;
            f.mode = SensorFaultMode::Dropout;
            f.start_s = 2.0;
            f.duration_s = 0.2;
            sc.disturbances.sensor_faults.push_back(f);
        }
    o.out_dir = fault_dir.string();
    const nlohmann::json summary = summaryJson(runScenario(sc, model, o));
    const CsvTable clean = readCsv((clean_dir / "trajectory.csv").string());
    const CsvTable fault = readCsv((fault_dir / "trajectory.csv").string());
    const auto& t = fault.at("time");
    const std::size_t k0 = std::find_if(t.begin(), t.end(), [](double x) { return x >= 2.0 - 1e-9; }) - t.begin();
    REQUIRE(k0 > 100);
    REQUIRE(t.size() > k0 + 250);
    // before the window every column is the clean run's, to the last digit
    for (const std::string& col : {"l_knee_pitch_pos", "zmp_y", "l_blend", "r_blend", "pelvis_y", "l_hip_roll_u"})
        for (std::size_t k = 0; k < k0; ++k) REQUIRE(fault.at(col)[k] == clean.at(col)[k]);
    // in it the scheduler's ZMP is the right foot's own centre of pressure, inside that sole: y at
    // most −(D − w/2) = −(0.0889 − 0.05) m, past −0.547 of the 0.8·D boundary. Standing, it starts
    // under the right ankle (y = −D, beyond the boundary: left low and right high exactly)
    const double D = 0.17780 / 2, bound = -(D - model.robot.feet.sole_width_m / 2) / (0.8 * D);
    for (std::size_t k = k0; k < k0 + 200; ++k) {
        CHECK(fault.at("l_blend")[k] <= bound + 0.01);
        CHECK(fault.at("r_blend")[k] == -fault.at("l_blend")[k]);
    }
    for (std::size_t k = k0; k < k0 + 10; ++k) CHECK(fault.at("l_blend")[k] == -1.0);
    // the truth at the window's first tick is the clean run's: only the commands from then on change
    CHECK(fault.at("zmp_y")[k0] == clean.at("zmp_y")[k0]);
    CHECK(std::abs(fault.at("zmp_y")[k0]) < 0.005);  // standing: the true ZMP is between the feet
    CHECK(std::abs(clean.at("l_blend")[k0 + 100]) < 0.1);  // the clean run stays near middle
    CHECK(summary["disturbances"].size() == 6);
    CHECK(summary["disturbances"][0]["type"] == "sensor_fault");
    CHECK(summary["disturbances"][0]["reading"] == "sole_force");
    CHECK(summary["disturbances"][0]["foot"] == "left");
    CHECK(summary["disturbances"][0]["axis"] == "x");
    CHECK(summary["disturbances"][0]["mode"] == "dropout");
    fs::remove_all(clean_dir);
    fs::remove_all(fault_dir);
}
