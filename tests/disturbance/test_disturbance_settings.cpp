// The disturbances by type: the list's items each read by their type's entry into their kind's
// list, in the file's order, and the choices of `type` are the table's names.
#include "hydroleg/disturbance/disturbance_settings.h"

#include <doctest/doctest.h>
#include <yaml-cpp/yaml.h>

#include <string>

using namespace hydroleg;

namespace {

JointNames names() {
    JointNames n;
    for (int i = 0; i < kNumJoints; ++i) n[i] = "j" + std::to_string(i);
    n[3] = "l_knee_pitch";
    return n;
}

Disturbances read(const std::string& list, bool on_ground = true) {
    return readDisturbanceSettings(YamlField(YAML::Load(list), "s.yaml", "disturbances"), on_ground, names());
}

std::string errorOf(const std::string& list, bool on_ground = true) {
    try {
        read(list, on_ground);
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

TEST_CASE("the disturbance types are the table's names, each once") {
    CHECK(disturbanceNames() == std::vector<std::string>{"push", "valve_fault", "sensor_fault"});
    const std::string e = errorOf("[{type: earthquake}]");
    for (const std::string& n : disturbanceNames()) CHECK(e.find(n) != std::string::npos);
    CHECK(errorOf("{type: push}") == "s.yaml:1:1: disturbances: must be a list of disturbances, each with a type "
                                     "(push, valve_fault, sensor_fault)");
}

TEST_CASE("each item goes to its kind's list, in the file's order, with its own keys") {
    const Disturbances d = read("- {type: valve_fault, joint: l_knee_pitch, mode: offset, offset: 500, start_s: 1.2}\n"
                                "- {type: push, force_N: [0, 300, 0], start_s: 1.0, duration_s: 0.1}\n"
                                "- {type: push, force_N: [10, 0, 0], start_s: 2.0, duration_s: 0.2}\n"
                                "- {type: sensor_fault, reading: angle, joint: l_knee_pitch, mode: stuck, start_s: 3}\n");
    REQUIRE(d.pushes.size() == 2);
    CHECK(d.pushes[0].force_N.y() == 300);
    CHECK(d.pushes[1].start_s == 2.0);
    REQUIRE(d.valve_faults.size() == 1);
    CHECK(d.valve_faults[0].joint == 3);
    CHECK(d.valve_faults[0].offset == 500);
    REQUIRE(d.sensor_faults.size() == 1);
    CHECK(d.sensor_faults[0].index == 3);
    CHECK(d.sensor_faults[0].start_s == 3);
    CHECK_FALSE(d.empty());
    CHECK(read("[]").empty());
    // a key of another type is not this one's, with its line
    const std::string e = errorOf("- {type: push, force_N: [0, 300, 0], start_s: 1.0, duration_s: 0.1}\n"
                                  "- {type: push, force_N: [0, 300, 0], start_s: 1.0, duration_s: 0.1, joint: j1}\n");
    CHECK(e.find("s.yaml:2") == 0);
    CHECK(e.find("joint") != std::string::npos);
}
