// Setting a YAML key by its dotted path: nested blocks created, values parsed as YAML, a scalar
// on the way refused, and the document read back as it was written.
#include "hydroleg/io/yaml_override.h"
#include "hydroleg/io/yaml_check.h"

#include <doctest/doctest.h>

using namespace hydroleg;

TEST_CASE("setYamlKey writes nested keys, creating the blocks a file leaves out") {
    YAML::Node root = YAML::Load("name: a\nmotion: {type: up_down, frequency_hz: 0.5}\n");
    setYamlKey(root, "motion.frequency_hz", "0.7");
    setYamlKey(root, "ground.loss_factor", "0.25");
    setYamlKey(root, "controller.gain_switching", "true");
    setYamlKey(root, "motion.poles", "[[-4, 3], [-4, -3]]");
    const YAML::Node back = YAML::Load(yamlText(root));
    CHECK(back["name"].as<std::string>() == "a");
    CHECK(back["motion"]["type"].as<std::string>() == "up_down");
    CHECK(back["motion"]["frequency_hz"].as<double>() == 0.7);
    CHECK(back["ground"]["loss_factor"].as<double>() == 0.25);
    CHECK(back["controller"]["gain_switching"].as<bool>());
    CHECK(back["motion"]["poles"][1][1].as<double>() == -3);
    CHECK(back.size() == 4);
    CHECK_THROWS_AS(setYamlKey(root, "motion.type.x", "1"), InputError);  // a scalar on the way
    CHECK_THROWS_AS(setYamlKey(root, "motion..x", "1"), InputError);
    CHECK_THROWS_AS(setYamlKey(root, "motion.x", "[1, 2"), InputError);  // not YAML
}
