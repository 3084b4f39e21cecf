// The commands that read a scenario to learn about the model — linearize, zmp-identify, tune
// --write — against a scenario's plant: and ground: blocks: linearize linearizes the plant the
// scenario simulates (a heavier plant's joints answer a torque by exactly its inverse mass); the
// two that write the model file refuse a mismatched plant, naming the file, line and key (exit 2).
#include "hydroleg/io/external_tool.h"

#include "approx.h"
#include "test_files.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>

#include <filesystem>
#include <regex>
#include <string>

namespace fs = std::filesystem;
using namespace hydroleg;

namespace {

using hydroleg::test::kSource;

/// The shipped scenario `name` copied into `dir` with `extra` appended, its model path absolute.
fs::path withBlock(const fs::path& dir, const std::string& name, const std::string& extra) {
    std::string text = test::slurp(fs::path(kSource) / "scenarios" / name);
    text = std::regex_replace(text, std::regex("model: \\.\\./models/"), "model: " + kSource + "/models/");
    const fs::path out = dir / name;
    test::writeText(out, text + extra);
    return out;
}

nlohmann::json linearizeJson(const fs::path& scenario) {
    const ToolResult r = runTool({HYDROLEG_BINARY, "linearize", scenario.string(), "--json"});
    INFO(r.output);
    REQUIRE(r.exit_code == 0);
    return nlohmann::json::parse(r.output.substr(r.output.find('{')));
}

}  // namespace

TEST_CASE("linearize: the scenario's plant, its plant: and ground: blocks applied") {
    const fs::path d = test::scratchDir("cli_linearize");
    const nlohmann::json nominal = linearizeJson(fs::path(kSource) / "scenarios" / "in_air_walking.yaml");
    const nlohmann::json heavy = linearizeJson(withBlock(d, "in_air_walking.yaml", "plant:\n  mass_scale: 1.25\n"));
    CHECK_FALSE(nominal.at("plant_scaled").get<bool>());
    CHECK(heavy.at("plant_scaled").get<bool>());
    // every link 1.25 × as dense: each joint's dθ̈/dτ is the nominal's / 1.25 (observed to 1e-7;
    // the linearization's central differences), and eq. (1)'s actuator row is not the mass's
    for (const auto& [joint, row] : nominal.at("joints").items()) {
        CAPTURE(joint);
        const double n = row.at("linearized").at("dqdd_dtau").get<double>();
        const double h = heavy.at("joints").at(joint).at("linearized").at("dqdd_dtau").get<double>();
        CHECK_REL(h, n / 1.25, 1e-5);
        CHECK_REL(heavy.at("joints").at(joint).at("linearized").at("dtaud_du").get<double>(),
                  row.at("linearized").at("dtaud_du").get<double>(), 1e-9);
    }
    // on the ground a softer floor changes the plant: the open-loop eigenvalues move
    const nlohmann::json hard = linearizeJson(fs::path(kSource) / "scenarios" / "up_down.yaml");
    const nlohmann::json soft = linearizeJson(withBlock(d, "up_down.yaml", "ground:\n  stiffness_N_per_m: 30000\n"));
    CHECK(soft.at("ground_override").get<bool>());
    CHECK(hard.at("A") != soft.at("A"));
    fs::remove_all(d);
}

TEST_CASE("zmp-identify and tune --write refuse a scenario with a plant: block, naming its line (exit 2)") {
    const fs::path d = test::scratchDir("cli_refuse_plant");
    const fs::path step = withBlock(d, "zmp_identify.yaml", "plant:\n  mass_scale: 1.1\n");
    const ToolResult id = runTool({HYDROLEG_BINARY, "zmp-identify", step.string()});
    INFO(id.output);
    CHECK(id.exit_code == 2);
    CHECK(std::regex_search(id.output, std::regex(std::regex_replace(step.string(), std::regex("[.]"), "\\.") +
                                                  ":[0-9]+:[0-9]+: plant: zmp-identify fits the nominal model's pendulum")));
    const fs::path tuned = withBlock(d, "in_air_walking.yaml", "plant:\n  mass_scale: 1.1\n");
    const ToolResult tw = runTool({HYDROLEG_BINARY, "tune", tuned.string(), "--write"});
    INFO(tw.output);
    CHECK(tw.exit_code == 2);
    CHECK(std::regex_search(tw.output, std::regex(":[0-9]+:[0-9]+: plant: tune --write keeps its gains in the model file")));
    fs::remove_all(d);
}
