// The studies behind docs/robustness.md's push-recovery tables, the README's robustness row and
// docs/sensors.md's sensing map as regression tests: each command of tests/published.yaml's `studies` run as a user runs it
// (`hydroleg COMMAND --out DIR` from the source folder), each figure of its output file
// held to the file's tolerance. A bisection's threshold is exact for a build, and its own step is
// 2 %: one 5 % off fails.
#include "test_files.h"
#include "published_figures.h"

#include <doctest/doctest.h>
#include <nlohmann/json.hpp>
#include <yaml-cpp/yaml.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <unistd.h>

namespace {

using hydroleg::test::kSource;

void checkStudy(const std::string& name, const std::string& published = "published.yaml") {
    namespace fs = std::filesystem;
    const YAML::Node file = YAML::LoadFile(kSource + "/tests/" + published);
    const double tol = file["tolerance"].as<double>();
    const YAML::Node study = file["studies"][name];
    REQUIRE_MESSAGE(study.IsMap(), name << " is not a study in tests/" << published << " (scripts/update-published.py)");
    const fs::path out = fs::temp_directory_path() / ("hydroleg_study_" + name + "_" + std::to_string(::getpid()));
    fs::remove_all(out);
    const std::string cmd = "cd '" + kSource + "' && '" + std::string(HYDROLEG_BINARY) + "' " +
                            study["command"].as<std::string>() + " --out '" + out.string() + "' > /dev/null 2>&1";
    INFO(cmd);
    REQUIRE(std::system(cmd.c_str()) == 0);
    std::ifstream in(out / study["file"].as<std::string>());
    REQUIRE(in.good());
    const nlohmann::json j = nlohmann::json::parse(in);
    REQUIRE(study["figures"].size() > 0);
    hydroleg::test::checkFigures(name, study["figures"], j, tol);
    fs::remove_all(out);
}

}  // namespace

#define HYDROLEG_STUDY(name) \
    TEST_CASE("published study " name ": its figures") { checkStudy(name); }
HYDROLEG_STUDY("standing_switching")
HYDROLEG_STUDY("standing_fixed")
HYDROLEG_STUDY("standing_mimo")
HYDROLEG_STUDY("side_to_side_switching")
HYDROLEG_STUDY("side_to_side_fixed")
HYDROLEG_STUDY("mimo_side_to_side_switching")
HYDROLEG_STUDY("walking_ground")
HYDROLEG_STUDY("walking_adaptive")
HYDROLEG_STUDY("walking_adaptive_tilt")
HYDROLEG_STUDY("sensing_map")
HYDROLEG_STUDY("realistic_force_bandwidth")
HYDROLEG_STUDY("local_loop_map")
HYDROLEG_STUDY("local_loop_variants")
HYDROLEG_STUDY("local_feedback")

// Studies of minutes (tests/published_long.yaml): `make test` leaves them out by name, `make
// test-long` runs them (docs/testing.md).
#define HYDROLEG_LONG_STUDY(name) \
    TEST_CASE("long study " name ": its figures") { checkStudy(name, "published_long.yaml"); }
HYDROLEG_LONG_STUDY("monte_carlo_realistic")
HYDROLEG_LONG_STUDY("monte_carlo_local_loops")
HYDROLEG_LONG_STUDY("monte_carlo_delay_as_read")

TEST_CASE("every study in tests/published.yaml is a test here") {
    CHECK(YAML::LoadFile(kSource + "/tests/published.yaml")["studies"].size() == 14);  // the HYDROLEG_STUDY list above
    CHECK(YAML::LoadFile(kSource + "/tests/published_long.yaml")["studies"].size() == 3);  // HYDROLEG_LONG_STUDY's
}
