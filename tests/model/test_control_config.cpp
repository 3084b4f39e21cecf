// The model file's control settings land in ControlConfig, read back against the YAML as yaml-cpp
// parses it (not through our loader); and a bad gain is still refused with its file, line and key.
#include "hydroleg/model/control_config.h"

#include "test_files.h"

#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <fstream>
#include <regex>
#include <string>

using namespace hydroleg;

namespace {

const std::string kModel = std::string(HYDROLEG_SOURCE_DIR) + "/models/hydroleg_humanoid.yaml";

void checkRow(const GainRow& row, const YAML::Node& node) {
    REQUIRE(node.size() == 4);
    CHECK(row.k1 == node[0].as<double>());
    CHECK(row.k2 == node[1].as<double>());
    CHECK(row.k3 == node[2].as<double>());
    CHECK(row.k4 == node[3].as<double>());
}

void checkTable(const GainTable& t, const YAML::Node& node) {
    checkRow(t.low, node["low"]);
    checkRow(t.middle, node["middle"]);
    checkRow(t.high, node["high"]);
}

}  // namespace

TEST_CASE("the model file's gains, weights, Table II and controller blocks are the control config's, as written") {
    const ModelFile f = loadModelFile(kModel);
    const YAML::Node yaml = YAML::LoadFile(kModel);
    const YAML::Node groups = yaml["joint_groups"];
    REQUIRE(f.control.groups.size() == groups.size());
    for (const auto& g : groups) {
        const std::string name = g.first.as<std::string>();
        CAPTURE(name);
        REQUIRE(f.control.groups.count(name) == 1);
        const GroupGains& gg = f.control.groups.at(name);
        checkTable(gg.table, g.second["gains"]);
        CHECK(gg.source[0] == g.second["gains"]["source"]["low"].as<std::string>());
        CHECK(gg.source[1] == g.second["gains"]["source"]["middle"].as<std::string>());
        CHECK(gg.source[2] == g.second["gains"]["source"]["high"].as<std::string>());
        // the body's side of the group stays with the body
        CHECK(f.robot.groups.at(name).actuator_class == g.second["actuator"].as<std::string>());
    }
    // by joint: both sides share their group's rows
    CHECK(&f.control.gains("l_knee_pitch") == &f.control.groups.at("knee_pitch"));
    CHECK(&f.control.gains("r_knee_pitch") == &f.control.groups.at("knee_pitch"));
    CHECK_THROWS_AS(f.control.gains("l_elbow"), std::out_of_range);
    checkTable(f.control.paper_knee_gains, yaml["paper_table_ii_knee_gains"]);
    const YAML::Node q = yaml["lqr"]["Q_diag"];
    for (int i = 0; i < 3; ++i) CHECK(f.control.lqr.diagonal()[i] == q[i].as<double>());
    CHECK(f.control.lqr.Q(0, 1) == 0.0);
    CHECK(f.control.lqr.R == yaml["lqr"]["R"].as<double>());
    REQUIRE(f.control.controller_blocks.size() == yaml["controllers"].size());
    CHECK(f.control.controller_blocks.count("pid") == 1);
    // loadRobotModel keeps the same body
    const RobotModel body = loadRobotModel(kModel);
    CHECK(body.tree.totalMass() == f.robot.tree.totalMass());
    CHECK(body.groups.size() == f.robot.groups.size());
}

TEST_CASE("a bad gain row is refused with the model file, line and key") {
    const std::string text = hydroleg::test::slurp(kModel);
    const std::string row = "      low:    [1.73925e+06, 195.602, 344.131, -8527.49]";
    const auto at = text.find(row);
    REQUIRE(at != std::string::npos);
    std::string bad = text;
    bad.replace(at, row.size(), "      low:    [1.73925e+06, 195.602, 344.131]");
    const std::filesystem::path dir = hydroleg::test::scratchDir("control_config");
    // the model names its URDF and paper tables relative to itself: copy them beside it
    for (const char* f : {"hydroleg_humanoid.urdf", "paper_results.yaml"})
        std::filesystem::copy_file(std::string(HYDROLEG_SOURCE_DIR) + "/models/" + f, dir / f,
                                   std::filesystem::copy_options::overwrite_existing);
    const std::string path = (dir / "m.yaml").string();
    std::ofstream(path) << bad;
    std::string error;
    try {
        loadModelFile(path);
    } catch (const InputError& e) {
        error = e.what();
    }
    CAPTURE(error);
    CHECK(std::regex_search(error, std::regex("^" + path + ":9[0-9]:[0-9]+: joint_groups\\.hip_yaw\\.gains\\.low")));
    std::filesystem::remove_all(dir);
}
