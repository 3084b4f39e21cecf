// The replay's record of a run (render/replay_recorder.h): poses.csv's bodies against what the
// run's own trajectory.csv says of the same instants (a second path out of Simbody), the soles'
// forces against the robot's weight, and a trajectory untouched by recording.
#include "hydroleg/render/replay_recorder.h"

#include "hydroleg/io/csv_table.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/run/simulation.h"

#include "approx.h"
#include "test_files.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>

using namespace hydroleg;
namespace fs = std::filesystem;

namespace {
using hydroleg::test::kSource;

/// The row of `t` whose time is `time` (to 1e-9), or -1.
long rowAt(const CsvTable& t, double time) {
    const auto& c = t.columns[0];
    for (std::size_t r = 0; r < c.size(); ++r)
        if (std::abs(c[r] - time) < 1e-9) return long(r);
    return -1;
}
}  // namespace

TEST_CASE("replay record: poses at replay_hz, where trajectory.csv has the pelvis and soles, the CSV unchanged") {
    Scenario sc = loadScenario(kSource + "/scenarios/side_to_side_switching.yaml");
    const ModelFile model = loadModelFile(sc.model_file);
    RunOptions o;
    o.progress = false;
    o.duration_override = 0.3;
    const fs::path on = test::scratchDir("replay_on"), off = test::scratchDir("replay_off");
    o.out_dir = on.string();
    runScenario(sc, model, o);
    sc.output.replay_hz = 0;
    o.out_dir = off.string();
    runScenario(sc, model, o);
    CHECK(test::slurp(on / "trajectory.csv") == test::slurp(off / "trajectory.csv"));
    CHECK_FALSE(fs::exists(off / "poses.csv"));
    CHECK_FALSE(fs::exists(off / "scene.json"));

    const CsvTable poses = readCsv((on / "poses.csv").string()), traj = readCsv((on / "trajectory.csv").string());
    REQUIRE(poses.rows() == 30);  // t = 0, 0.01, …, 0.29 at 100 Hz (the last tick is t = 0.299)
    for (std::size_t r = 0; r < poses.rows(); ++r) CHECK_ABS(poses.columns[0][r], 0.01 * double(r), 1e-9);

    const nlohmann::json scene = nlohmann::json::parse(test::slurp(on / "scene.json"));
    std::size_t visuals = 0;
    for (const UrdfLink& l : model.robot.tree.links) visuals += l.has_box;
    std::size_t boxes = 0;
    for (const auto& b : scene["bodies"]) boxes += b["boxes"].size();
    CHECK(boxes == visuals);
    CHECK(poses.header.size() == 1 + 7 * scene["bodies"].size() + 14 + 7);  // no pushes here

    // at each pose row, the CSV's truth of the same tick: pelvis origin and orientation, soles
    const Eigen::Vector3d centre = model.robot.soleCentre();
    double worst = 0;
    for (std::size_t r = 0; r < poses.rows(); r += 7) {
        const long k = rowAt(traj, poses.columns[0][r]);
        REQUIRE(k >= 0);
        for (const char* c : {"x", "y", "z"})
            worst = std::max(worst, std::abs(poses.at(std::string("pelvis_") + c)[r] - traj.at(std::string("pelvis_") + c)[k]));
        for (const char* c : {"qw", "qx", "qy", "qz"})
            worst = std::max(worst, std::abs(poses.at(std::string("pelvis_") + c)[r] - traj.at(std::string("pelvis_") + c)[k]));
        for (const char* side : {"l", "r"}) {
            const std::string foot = std::string(side) + "_foot";
            const Eigen::Quaterniond q(poses.at(foot + "_qw")[r], poses.at(foot + "_qx")[r], poses.at(foot + "_qy")[r],
                                       poses.at(foot + "_qz")[r]);
            const Eigen::Vector3d p(poses.at(foot + "_x")[r], poses.at(foot + "_y")[r], poses.at(foot + "_z")[r]);
            const Eigen::Vector3d sole = p + q.normalized() * centre;
            worst = std::max(worst, std::abs(sole.x() - traj.at(foot + "_x")[k]));
            worst = std::max(worst, std::abs(sole.y() - traj.at(foot + "_y")[k]));
            CHECK_ABS(poses.at(std::string(side) + "_force_z")[r], traj.at(foot + "_fz")[k], 1e-4);
        }
        // standing: every sole point presses on the floor, and the soles carry the robot
        CHECK(poses.at("l_touch")[r] == double((1 << model.robot.solePoints().size()) - 1));
        CHECK(poses.at("r_touch")[r] == double((1 << model.robot.solePoints().size()) - 1));
    }
    CHECK(worst < 5e-10);  // nine significant digits on both sides (observed 5.0e-11)
    const long last = long(poses.rows()) - 1;
    CHECK_REL(poses.at("l_force_z")[last] + poses.at("r_force_z")[last], model.robot.tree.totalMass() * model.robot.gravity_mps2, 0.01);
    CHECK(std::isfinite(poses.at("zmp_x")[last]));
    CHECK_ABS(poses.at("zmp_frame_yaw")[last], 0.0, 1e-3);  // the feet side by side along y
    fs::remove_all(on);
    fs::remove_all(off);
}

TEST_CASE("replay record: output.replay_hz is checked against the controller's rate") {
    const fs::path d = test::scratchDir("replay_hz");
    const std::string text = test::slurp(kSource + "/scenarios/side_to_side_switching.yaml");
    const std::string at = "  log_every:";
    REQUIRE(text.find(at) != std::string::npos);
    std::string bad = text;
    bad.insert(bad.find(at), "  replay_hz: 5000\n");
    const fs::path file = d / "bad.yaml";
    std::ofstream(file) << bad;
    std::string what;
    try {
        loadScenario(file.string());
    } catch (const InputError& e) {
        what = e.what();
    }
    CHECK(what.find("replay_hz") != std::string::npos);
    CHECK(what.find("bad.yaml:") != std::string::npos);
    fs::remove_all(d);
}
