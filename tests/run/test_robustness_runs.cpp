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

const std::string kSource = HYDROLEG_SOURCE_DIR;

struct Standing {
    Scenario sc = loadScenario(kSource + "/scenarios/up_down.yaml");
    RobotModel model = loadRobotModel(sc.model_file);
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

TEST_CASE("a plant 10 % heavier stands on soles carrying 1.1 m·g; summary.json lists the scaling") {
    Standing st;
    st.sc.plant.mass = 1.1;
    const fs::path d = test::scratchDir("rb_heavy");
    const auto [summary, csv] = st.run(d);
    CHECK_FALSE(summary["fell"].get<bool>());
    const double weight = 1.1 * st.model.tree.totalMass() * st.model.gravity_mps2;
    const double fz = csv.at("l_foot_fz").back() + csv.at("r_foot_fz").back();
    CHECK_REL(fz, weight, 0.01);  // the plant's weight, not the model's (10 % less)
    CHECK(summary["plant"]["mass_scale"] == 1.1);
    fs::remove_all(d);
}

TEST_CASE("a stuck valve holds the command it had over its window; the controller's next commands differ") {
    Standing st;
    ValveFault f;
    f.joint = 3;  // l_knee_pitch
    f.start_s = 1.0;
    f.duration_s = 0.5;
    st.sc.valve_faults = {f};
    st.sc.pelvis.peak_to_peak_m = 0.1;  // moving, so the commands change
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
    st.sc.pushes = {p};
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

TEST_CASE("a raised floor lifts the standing start by its height; a soft patch sinks the robot by W / (N·k_held)") {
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
    const Humanoid robot(st.model, Support::Ground, 1.0);
    const double k = robot.contact()->law().heldStiffness();
    const double W = st.model.tree.totalMass() * st.model.gravity_mps2;
    const double extra = W / (16 * k);
    MESSAGE("soft patch: sank " << 1e3 * (z_flat - z_soft) << " mm more, pads' closed form " << 1e3 * extra << " mm");
    CHECK_REL(z_flat - z_soft, extra, 0.05);
    for (const auto& d : {d0, d1, d2}) fs::remove_all(d);
}
