// Strict loading: each kind of bad input is an error naming file, line, column and key.
#include "test_files.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/io/yaml_check.h"

#include "approx.h"

#include <filesystem>
#include <fstream>
#include <regex>
#include <unistd.h>
#include <string>

using namespace hydroleg;
namespace fs = std::filesystem;

namespace {

using hydroleg::test::kSource;

// A valid scenario, written into a scratch folder beside a copy of the models.
std::string validScenarioText() {
    return "name: probe\n"
           "model: models/hydroleg_humanoid.yaml\n"
           "duration_s: 2.0\n"
           "settle_s: 0.5\n"
           "support: fixed_pelvis\n"
           "motion: {type: walking_gait, step_period_s: 1.0, step_length_m: 0.25}\n"
           "controller: {rate_hz: 1000, gain_switching: false, fixed_mode: low}\n"
           "output: {log_every: 1, render: {enabled: false}}\n";
}

struct Scratch {
    fs::path dir;
    Scratch() {
        dir = fs::temp_directory_path() / ("hydroleg_test_" + std::to_string(::getpid()));
        fs::create_directories(dir / "models");
        for (const char* f : {"hydroleg_humanoid.yaml", "hydroleg_humanoid.urdf", "paper_results.yaml", "sensor_presets.yaml"})
            fs::copy_file(fs::path(kSource) / "models" / f, dir / "models" / f,
                          fs::copy_options::overwrite_existing);
    }
    ~Scratch() { fs::remove_all(dir); }
    std::string write(const std::string& name, const std::string& text) const {
        const fs::path p = dir / name;
        std::ofstream(p) << text;
        return p.string();
    }
};

/// The InputError message `load()` throws, "" if it throws none.
template <class Load>
std::string inputErrorOf(const Load& load) {
    try {
        load();
    } catch (const InputError& e) {
        return e.what();
    }
    return "";
}

std::string errorOf(const std::string& path) {
    return inputErrorOf([&] { loadScenario(path); });
}

std::string replaceLine(std::string text, const std::string& from, const std::string& to) {
    const auto pos = text.find(from);
    REQUIRE(pos != std::string::npos);
    return text.replace(pos, from.size(), to);
}

/// The scratch copy of the model file, with `from` replaced by `to`; returns its path.
std::string editModel(const Scratch& sc, const std::string& from, const std::string& to) {
    const fs::path model = sc.dir / "models" / "hydroleg_humanoid.yaml";
    std::ifstream in(model);
    const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    in.close();
    std::ofstream(model) << replaceLine(text, from, to);
    return model.string();
}

/// The model loader's InputError message for `path`, "" if it loads.
std::string modelErrorOf(const std::string& path) {
    return inputErrorOf([&] { loadRobotModel(path); });
}

}  // namespace

TEST_CASE("the shipped scenario and model load") {
    const Scenario s = loadScenario(kSource + "/scenarios/in_air_walking.yaml");
    CHECK(s.name == "in_air_walking");
    CHECK(s.controller.rate_hz == 1000);
    CHECK(s.motion.gait.step_length_m == 0.25);
    const ModelFile m = loadModelFile(s.model_file);
    CHECK(m.robot.groups.size() == 7);
    CHECK(m.control.groups.size() == 7);
    CHECK(m.control.paper_knee_gains.high.k1 == doctest::Approx(1622522.69));
}

TEST_CASE("a valid minimal scenario loads with defaults") {
    Scratch sc;
    const Scenario s = loadScenario(sc.write("ok.yaml", validScenarioText()));
    CHECK(s.settle_s == 0.5);
    CHECK(s.controller.schedule.fixed_mode == GainMode::Low);
    CHECK(s.integrator.type == IntegratorType::RungeKuttaMerson);
}

TEST_CASE("unknown key: file, line, column and the key") {
    Scratch sc;
    const std::string p = sc.write("bad.yaml", validScenarioText() + "colour: red\n");
    CHECK(errorOf(p) == p + ":9:1: colour: unknown key 'colour'");
}

TEST_CASE("a key given twice in one mapping: the second named, with the first's line") {
    Scratch sc;
    // at the top level, and nested (yaml-cpp keeps both and finds the first: the second was
    // silently read as nothing)
    const std::string top = sc.write("twice.yaml", validScenarioText() + "settle_s: 0.7\n");
    CHECK(errorOf(top) == top + ":9:1: settle_s: duplicate key 'settle_s' (first at line 4)");
    const std::string nested = sc.write(
        "twice_nested.yaml", replaceLine(validScenarioText(), "fixed_mode: low", "fixed_mode: low, rate_hz: 500"));
    CHECK(errorOf(nested) == nested + ":7:69: controller.rate_hz: duplicate key 'rate_hz' (first at line 7)");
}

TEST_CASE("misspelt nested key") {
    Scratch sc;
    const std::string p = sc.write(
        "bad.yaml", replaceLine(validScenarioText(), "fixed_mode: low", "fixed_mod: low"));
    CHECK(errorOf(p) == p + ":7:52: controller.fixed_mod: unknown key 'fixed_mod' (did you mean 'fixed_mode'?)");
}

TEST_CASE("wrong type") {
    Scratch sc;
    const std::string p =
        sc.write("bad.yaml", replaceLine(validScenarioText(), "duration_s: 2.0", "duration_s: long"));
    CHECK(errorOf(p) == p + ":3:13: duration_s: expected a number, got 'long'");
}

TEST_CASE("missing required key") {
    Scratch sc;
    const std::string p =
        sc.write("bad.yaml", replaceLine(validScenarioText(), "settle_s: 0.5\n", ""));
    CHECK(errorOf(p) == p + ":1:1: (top level): missing required key 'settle_s'");
}

TEST_CASE("non-finite value") {
    Scratch sc;
    const std::string p =
        sc.write("bad.yaml", replaceLine(validScenarioText(), "duration_s: 2.0", "duration_s: .nan"));
    CHECK(errorOf(p) == p + ":3:13: duration_s: must be finite, got '.nan'");
}

TEST_CASE("out-of-range value") {
    Scratch sc;
    const std::string p =
        sc.write("bad.yaml", replaceLine(validScenarioText(), "rate_hz: 1000", "rate_hz: -5"));
    CHECK(errorOf(p) == p + ":7:23: controller.rate_hz: value -5 out of range [10, 100000]");
}

TEST_CASE("unknown choice") {
    Scratch sc;
    const std::string p = sc.write(
        "bad.yaml", replaceLine(validScenarioText(), "support: fixed_pelvis", "support: floating"));
    CHECK(errorOf(p) ==
          p + ":5:10: support: unknown value 'floating' (expected one of: fixed_pelvis, ground)");
}

TEST_CASE("integrator.error_states: multibody for heun, refused, with file, line and key, for Simbody's integrators") {
    Scratch sc;
    const std::string heun = validScenarioText() + "integrator: {type: heun, accuracy: 1.0e-2, error_states: multibody}\n";
    CHECK(loadScenario(sc.write("heun.yaml", heun)).integrator.error_multibody_only);
    CHECK_FALSE(loadScenario(sc.write("all.yaml", validScenarioText() + "integrator: {type: heun, accuracy: 1.0e-2}\n"))
                    .integrator.error_multibody_only);
    const std::string p = sc.write("bad.yaml", validScenarioText() +
                                                   "integrator: {type: runge_kutta_merson, accuracy: 1.0e-6, error_states: multibody}\n");
    CHECK(errorOf(p) == p + ":9:72: integrator.error_states: multibody needs type heun (Simbody's integrators measure every state)");
}

TEST_CASE("controller.local_rate_hz and local_feedback load, and are refused with file, line and key") {
    Scratch sc;
    const auto with = [&](const std::string& name, const std::string& keys) {
        return sc.write(name, replaceLine(validScenarioText(), "rate_hz: 1000,", "rate_hz: 1000, " + keys + ","));
    };
    const Scenario on = loadScenario(with("on.yaml", "local_rate_hz: 5000"));
    CHECK(on.controller.local_rate_hz == 5000);
    CHECK(on.controller.local_feedback == LocalFeedback::State);  // eq. (5)'s whole feedback by default
    CHECK(loadScenario(with("t.yaml", "local_rate_hz: 5000, local_feedback: torque")).controller.local_feedback ==
          LocalFeedback::Torque);
    CHECK(loadScenario(sc.write("off.yaml", validScenarioText())).controller.local_rate_hz == 0);
    std::string p = with("frac.yaml", "local_rate_hz: 2500");
    CHECK(errorOf(p) == p + ":7:44: controller.local_rate_hz: must be a whole multiple of controller.rate_hz (the sub-controllers tick with the main computer)");
    p = with("low.yaml", "local_rate_hz: 500");
    CHECK(errorOf(p).find("controller.local_rate_hz: value 500 out of range [1000, 1e+06]") != std::string::npos);
    p = with("pid.yaml", "type: pid, local_rate_hz: 5000");
    CHECK(errorOf(p).find("controller.local_rate_hz: the sub-controllers close eq. (5)'s feedback: it needs controller.type eq5") !=
          std::string::npos);
    p = with("fb.yaml", "local_feedback: state");
    CHECK(errorOf(p).find("controller.local_feedback: a key of the sub-controllers: it needs controller.local_rate_hz above rate_hz") !=
          std::string::npos);
}

TEST_CASE("missing files") {
    Scratch sc;
    CHECK(errorOf((sc.dir / "nope.yaml").string()) == (sc.dir / "nope.yaml").string() + ": cannot open file");
    const std::string p = sc.write(
        "bad.yaml", replaceLine(validScenarioText(), "models/hydroleg_humanoid.yaml", "models/x.yaml"));
    CHECK(errorOf(p) == p + ":2:8: model: model file not found (or not a regular file): " + (sc.dir / "models/x.yaml").string());
}

TEST_CASE("YAML syntax errors carry the position") {
    Scratch sc;
    const std::string p = sc.write("bad.yaml", "name: [unclosed\n");
    CHECK(errorOf(p).rfind(p + ":", 0) == 0);
    CHECK(errorOf(p).find("YAML syntax error") != std::string::npos);
}

TEST_CASE("settle must be shorter than the run") {
    Scratch sc;
    const std::string p =
        sc.write("bad.yaml", replaceLine(validScenarioText(), "settle_s: 0.5", "settle_s: 2.0"));
    CHECK(errorOf(p) == p + ":4:11: settle_s: must be shorter than duration_s");
}

TEST_CASE("model file: unknown key inside an actuator class is rejected") {
    Scratch sc;
    const std::string error = modelErrorOf(
        editModel(sc, "ankle: {a: 3078.9, b: 4.43, c: 1.44}", "ankle: {a: 3078.9, b: 4.43, c: 1.44, d: 2}"));
    CAPTURE(error);
    CHECK(std::regex_search(error, std::regex(":[0-9]+:[0-9]+: actuator_classes\\.ankle\\.d: unknown key 'd'$")));
}

namespace {
std::string groundScenario(const std::string& motion, const std::string& extra = "") {
    return "name: probe\n"
           "model: models/hydroleg_humanoid.yaml\n"
           "duration_s: 3.0\n"
           "settle_s: 1.0\n"
           "support: ground\n" + extra +
           "motion: " + motion + "\n"
           "controller: {rate_hz: 1000, gain_switching: true, fixed_mode: middle}\n"
           "output: {log_every: 1, render: {enabled: false}}\n";
}
}  // namespace

TEST_CASE("zmp_control, pelvis_step and ground blocks load strictly") {
    Scratch sc;
    const std::string ok =
        "{type: zmp_control, reference: [{time_s: 0.5, zmp_y_m: 0.03}, {time_s: 2.0, zmp_y_m: 0}],"
        " design: {method: pole_placement, poles: [[-4, 3], [-4, -3], [-6, 0], [-7, 0]]}}";
    const Scenario s = loadScenario(sc.write("z.yaml", groundScenario(ok, "ground: {stiffness_N_per_m: 9.0e4}\n")));
    CHECK(s.motion.kind == MotionKind::ZmpControl);
    CHECK(s.motion.zmp.reference.size() == 2);
    CHECK(s.motion.zmp.design.method == ZmpControllerDesign::Method::PolePlacement);
    CHECK(s.motion.zmp.design.poles[1] == std::complex<double>(-4, -3));
    REQUIRE(s.ground.stiffness_N_per_m.has_value());
    CHECK(*s.ground.stiffness_N_per_m == 9.0e4);
    // An unstable pole, steps out of order, a misspelt design key, a ground block in the air.
    CHECK(errorOf(sc.write("a.yaml", groundScenario(replaceLine(ok, "[-7, 0]", "[7, 0]")))).find("negative") !=
          std::string::npos);
    CHECK(errorOf(sc.write("b.yaml", groundScenario(replaceLine(ok, "time_s: 2.0", "time_s: 0.2")))).find("increasing") !=
          std::string::npos);
    CHECK(errorOf(sc.write("c.yaml", groundScenario(replaceLine(ok, "method: pole_placement, poles", "method: pole_placement, pols"))))
              .find("pols") != std::string::npos);
    CHECK(errorOf(sc.write("d.yaml", replaceLine(validScenarioText(), "support: fixed_pelvis\n",
                                                 "support: fixed_pelvis\nground: {stiffness_N_per_m: 1e5}\n")))
              .find("support: ground") != std::string::npos);
    const Scenario p = loadScenario(sc.write("p.yaml", groundScenario("{type: pelvis_step, step_y_m: 0.01}")));
    CHECK(p.motion.kind == MotionKind::PelvisStep);
    CHECK(errorOf(sc.write("q.yaml", groundScenario("{type: pelvis_step}"))).find("step_y_m") != std::string::npos);
}

TEST_CASE("model file: a moment arm C(θ) that reaches zero inside a joint's range is rejected") {
    Scratch sc;
    // c0 = 1 with c1 = −2/rad: C = 0 at θ = 0.5 rad, inside the knee's range
    const std::string error = modelErrorOf(editModel(sc, "  c1_per_rad: 0.0", "  c1_per_rad: -2.0"));
    CAPTURE(error);
    CHECK(std::regex_search(error, std::regex(":16:[0-9]+: moment_arm\\.c1_per_rad: C\\(theta\\) = c0 \\+ c1\\*theta = -?[0-9.e+-]+ at .*must stay > 0")));
}

TEST_CASE("model file: the friction anchors' rate is a contact constant, at least 100 Hz") {
    Scratch sc;
    CHECK(loadRobotModel((sc.dir / "models" / "hydroleg_humanoid.yaml").string()).contact.anchor_update_hz == 1000.0);
    const std::string error = modelErrorOf(editModel(sc, "  anchor_update_hz: 1000.0", "  anchor_update_hz: 50.0"));
    CAPTURE(error);
    CHECK(std::regex_search(error, std::regex(":[0-9]+:[0-9]+: contact\\.anchor_update_hz: .*100")));
}

TEST_CASE("the feed-forward loads for a walk and is refused, with file, line and key, for a motion without a plan") {
    Scratch sc;
    const Scenario w = loadScenario(kSource + "/scenarios/walking_ground.yaml");
    CHECK(w.controller.feedforward);
    CHECK_FALSE(loadScenario(kSource + "/scenarios/walking_ground_eq5.yaml").controller.feedforward);
    const std::string p = sc.write("ff.yaml", replaceLine(validScenarioText(), "fixed_mode: low}",
                                                          "fixed_mode: low, feedforward: true}"));
    CHECK(errorOf(p) == p + ":7:82: controller.feedforward: the feed-forward needs a planned motion's rates "
                            "and support: it needs motion.type ground_walking");
}

TEST_CASE("controller.type: mimo_lqr loads in the air and on the ground, with gain switching") {
    Scratch sc;
    const std::string air = sc.write("m0.yaml", replaceLine(validScenarioText(), "controller: {rate_hz: 1000,",
                                                            "controller: {type: mimo_lqr, rate_hz: 1000,"));
    CHECK(loadScenario(air).controller.type == "mimo_lqr");
    std::string ground = replaceLine(validScenarioText(), "support: fixed_pelvis\n", "support: ground\n");
    ground = replaceLine(ground, "motion: {type: walking_gait, step_period_s: 1.0, step_length_m: 0.25}",
                         "motion: {type: side_to_side, frequency_hz: 0.5, peak_to_peak_m: 0.1}");
    ground = replaceLine(ground, "controller: {rate_hz: 1000, gain_switching: false",
                         "controller: {type: mimo_lqr, rate_hz: 1000, gain_switching: true");
    const Scenario g = loadScenario(sc.write("m1.yaml", ground));
    CHECK(g.controller.type == "mimo_lqr");
    CHECK(g.controller.schedule.switching);
    // every shipped MIMO trial loads
    for (const char* t : {"in_air_walking", "up_down", "side_to_side_switching", "zmp_control", "walking_ground"})
        CHECK(loadScenario(kSource + "/scenarios/mimo/" + t + ".yaml").controller.type == "mimo_lqr");
}

TEST_CASE("controller.type: eq5 (the default) loads, anything else is refused with file, line and key") {
    Scratch sc;
    CHECK(loadScenario(sc.write("t0.yaml", validScenarioText())).controller.type == "eq5");
    const std::string ok = sc.write("t1.yaml", replaceLine(validScenarioText(), "controller: {rate_hz: 1000,",
                                                           "controller: {type: eq5, rate_hz: 1000,"));
    CHECK(loadScenario(ok).controller.type == "eq5");
    const std::string bad = sc.write("t2.yaml", replaceLine(validScenarioText(), "controller: {rate_hz: 1000,",
                                                            "controller: {type: mimo, rate_hz: 1000,"));
    const std::string e = errorOf(bad);
    CAPTURE(e);
    CHECK(e.rfind(bad + ":7:", 0) == 0);
    CHECK(e.find("controller.type") != std::string::npos);
    CHECK(e.find("eq5, mimo_lqr") != std::string::npos);
}

TEST_CASE("sensors: ideal without a block, a preset from models/sensor_presets.yaml, a figure on top of ideal, bad keys named") {
    Scratch sc;
    const Scenario plain = loadScenario(sc.write("s0.yaml", validScenarioText()));
    CHECK(plain.sensors.ideal);
    const Scenario real = loadScenario(sc.write("s1.yaml", validScenarioText() + "sensors: {preset: realistic}\n"));
    CHECK_FALSE(real.sensors.ideal);
    CHECK(real.sensors.potentiometer.resolution == 9.587e-5);  // the preset file's figures
    CHECK(real.sensors.delay_ticks == 1);
    CHECK(real.sensors.sole.torque.bandwidth_hz == real.sensors.sole.force.bandwidth_hz);
    const Scenario on_top = loadScenario(sc.write("s2.yaml", validScenarioText() +
                                                             "sensors: {preset: realistic, delay_ticks: 0, seed: 7}\n"));
    CHECK(on_top.sensors.delay_ticks == 0);
    CHECK(on_top.sensors.seed == 7);
    CHECK(on_top.sensors.actuator_force.noise_sd == 0.5);
    const Scenario one = loadScenario(sc.write("s3.yaml", validScenarioText() + "sensors: {delay_ticks: 2}\n"));
    CHECK_FALSE(one.sensors.ideal);
    CHECK(one.sensors.delay_ticks == 2);
    CHECK(one.sensors.potentiometer.noise_sd == 0);
    const std::string bad = sc.write("s4.yaml", validScenarioText() + "sensors: {potentiometer: {noise: 1}}\n");
    CHECK(errorOf(bad).find(bad + ":9:") == 0);
    CHECK(errorOf(bad).find("sensors.potentiometer") != std::string::npos);
    const std::string preset = sc.write("s5.yaml", validScenarioText() + "sensors: {preset: perfect}\n");
    CHECK(errorOf(preset).find("sensors.preset") != std::string::npos);
}

TEST_CASE("model file: contact.law picks the normal law, each with its own figures only") {
    {
        Scratch sc;
        CHECK(loadRobotModel((sc.dir / "models" / "hydroleg_humanoid.yaml").string()).contact.law ==
              "zener_pad");  // the default, without the key
        const std::string error = modelErrorOf(editModel(sc, "contact:\n", "contact:\n  law: hertz\n"));
        CAPTURE(error);
        CHECK(std::regex_search(error, std::regex(":[0-9]+:[0-9]+: contact\\.law: .*zener_pad.*kelvin_voigt.*hunt_crossley")));
    }
    {
        Scratch sc;
        // kelvin_voigt with the pad's figures still there: the first of them is named
        const std::string error = modelErrorOf(editModel(sc, "contact:\n", "contact:\n  law: kelvin_voigt\n  damping_Ns_per_m: 50\n"));
        CAPTURE(error);
        CHECK(std::regex_search(error, std::regex(":[0-9]+:[0-9]+: .*loss_factor")));
    }
    {
        Scratch sc;
        // hunt_crossley reads the stiffness and the dissipation: the pad's other figures are refused
        const std::string error = modelErrorOf(editModel(sc, "contact:\n", "contact:\n  law: hunt_crossley\n"));
        CAPTURE(error);
        CHECK(std::regex_search(error, std::regex(":[0-9]+:[0-9]+: .*loss_factor")));
    }
    {
        Scratch sc;
        const std::string error = modelErrorOf(editModel(sc, "contact:\n", "contact:\n  damping_Ns_per_m: 50\n"));
        CAPTURE(error);  // a dashpot figure under the pad law
        CHECK(std::regex_search(error, std::regex(":[0-9]+:[0-9]+: .*damping_Ns_per_m")));
    }
}

namespace {
std::string groundScenarioText() {
    return "name: probe\n"
           "model: models/hydroleg_humanoid.yaml\n"
           "duration_s: 2.0\n"
           "settle_s: 0.5\n"
           "support: ground\n"
           "motion: {type: side_to_side, peak_to_peak_m: 0.1, frequency_hz: 0.5}\n"
           "controller: {rate_hz: 1000, gain_switching: true, fixed_mode: middle}\n"
           "output: {log_every: 1, render: {enabled: false}}\n";
}
}  // namespace

TEST_CASE("disturbances, terrain and plant blocks load") {
    Scratch sc;
    const Scenario s = loadScenario(sc.write(
        "ok.yaml", groundScenarioText() +
                       "disturbances:\n"
                       "  - {type: push, force_N: [0, 300, 0], start_s: 1.0, duration_s: 0.1}\n"
                       "  - {type: push, body: l_foot, point_m: [0.1, 0, 0], force_N: [10, 0, 0], start_s: 0.5,\n"
                       "     duration_s: 0.05, period_s: 0.5}\n"
                       "  - {type: valve_fault, joint: r_knee_pitch, mode: offset, offset: 500, start_s: 1.2}\n"
                       "terrain:\n"
                       "  - {type: step, x_m: 0.8, height_m: -0.01}\n"
                       "  - {type: slope, grade_x_deg: 2, start_x_m: 0.4}\n"
                       "  - {type: soft_patch, x_m: [0.5, 1.0], y_m: [-0.3, 0.3], stiffness_scale: 0.3}\n"
                       "plant: {mass_scale: 1.1, actuator_c_scale: 0.8, link_mass_scale: {pelvis: 1.2}}\n"));
    REQUIRE(s.disturbances.pushes.size() == 2);
    CHECK(s.disturbances.pushes[0].body == "pelvis");
    CHECK(s.disturbances.pushes[0].force_N.y() == 300);
    CHECK(s.disturbances.pushes[1].count == 0);  // a period without a count: until the run ends
    REQUIRE(s.disturbances.valve_faults.size() == 1);
    CHECK(jointNames()[s.disturbances.valve_faults[0].joint] == "r_knee_pitch");
    CHECK(s.disturbances.valve_faults[0].mode == ValveFaultMode::Offset);
    CHECK(s.terrain.steps.size() == 1);
    CHECK_REL(s.terrain.slopes[0].grade_x_rad, 2 * M_PI / 180, 1e-15);
    CHECK(s.terrain.patches[0].stiffness_scale == 0.3);
    CHECK(s.plant.mass == 1.1);
    CHECK(s.plant.link_mass.at("pelvis") == 1.2);
}

TEST_CASE("bad disturbances and terrain: file, line and key") {
    Scratch sc;
    std::string p = sc.write("bad.yaml", groundScenarioText() +
                                             "disturbances:\n  - {type: valve_fault, joint: knee, mode: stuck, start_s: 1}\n");
    CHECK(errorOf(p) == p + ":10:32: disturbances[0].joint: not an actuated joint (e.g. l_knee_pitch)");
    p = sc.write("bad.yaml", groundScenarioText() +
                                 "disturbances:\n  - {type: push, force_N: [0, 1], start_s: 1, duration_s: 0.1}\n");
    CHECK(errorOf(p).find(p + ":10:27: disturbances[0].force_N: expected 3 numbers, got 2") == 0);
    p = sc.write("bad.yaml", groundScenarioText() +
                                 "disturbances:\n  - {type: push, force_N: [0, 1, 0], start_s: 1, duration_s: 0.5, "
                                 "period_s: 0.2}\n");
    CHECK(errorOf(p) == p + ":10:5: disturbances[0]: push period_s = 0.2: must be at least duration_s (pushes do not overlap)");
    p = sc.write("bad.yaml", replaceLine(validScenarioText(), "output:", "terrain: []\noutput:"));
    CHECK(errorOf(p) == p + ":8:10: terrain: terrain needs support: ground");
    p = sc.write("bad.yaml", groundScenarioText() + "plant: {mass: 1.1}\n");
    CHECK(errorOf(p).find("plant.mass: unknown key 'mass'") != std::string::npos);
}

TEST_CASE("overrides: a key set by dotted path, checked as strictly as the file, named without a line") {
    Scratch sc;
    const std::string p = sc.write("ok.yaml", validScenarioText());
    const Scenario s = loadScenario(p, {{"settle_s", "0.25"}, {"controller.fixed_mode", "high"}});
    CHECK(s.settle_s == 0.25);
    CHECK(s.controller.schedule.fixed_mode == GainMode::High);
    const auto overrideError = [&](const std::string& key, const std::string& value) {
        try {
            loadScenario(p, {{key, value}});
        } catch (const InputError& e) {
            return std::string(e.what());
        }
        return std::string();
    };
    // a value in no file has no line: the file, then the key
    CHECK(overrideError("settle_s", "fast") == p + ": settle_s: expected a number, got 'fast'");
    CHECK(overrideError("controller.fixed_mode", "loud").rfind(p + ": controller.fixed_mode: ", 0) == 0);
    CHECK(overrideError("controller.fixed_mod", "low").find("unknown key 'fixed_mod'") != std::string::npos);
    CHECK(overrideError("settle_s.x", "1").find("'settle_s' is not a block of keys") != std::string::npos);
}

TEST_CASE("ground_walking's footsteps, adaptive block and commands load, and are refused with file, line and key") {
    Scratch sc;
    const Scenario a = loadScenario(kSource + "/scenarios/walking_adaptive.yaml");
    CHECK(a.motion.walking.footsteps == FootstepMode::Adaptive);
    CHECK(loadScenario(kSource + "/scenarios/walking_ground.yaml").motion.walking.footsteps == FootstepMode::Fixed);
    const Scenario side = loadScenario(kSource + "/scenarios/walking_sidestep.yaml");
    REQUIRE(side.motion.walking.commands.size() == 2);
    CHECK(side.motion.walking.commands[0].steps == 10);
    CHECK(side.motion.walking.steps == 12);  // 10 + 1 commanded, and the last alongside
    const Scenario turn = loadScenario(kSource + "/scenarios/walking_turn.yaml");
    REQUIRE(turn.motion.walking.commands.size() == 2);
    CHECK(turn.motion.walking.commands[0].turn_deg == 10.0);
    CHECK(turn.motion.walking.commands[1].turn_deg == 5.0);
    std::ifstream in(kSource + "/scenarios/walking_ground.yaml");
    const std::string walk((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    auto fix = [&](std::string text) {  // the copy's model path from its new folder
        return replaceLine(text, "model: ../models/hydroleg_humanoid.yaml", "model: " + kSource + "/models/hydroleg_humanoid.yaml");
    };
    const std::string block = sc.write("b.yaml", fix(replaceLine(walk, "  steps: 10\n", "  steps: 10\n  adaptive: {cycle_s: 0.02}\n")));
    CHECK(std::regex_search(errorOf(block), std::regex(":[0-9]+:[0-9]+: motion\\.adaptive: is read only with footsteps: adaptive")));
    const std::string both = sc.write("c.yaml", fix(replaceLine(walk, "  steps: 10\n", "  steps: 10\n  commands: [{steps: 3, forward_m: 0.2}]\n")));
    CHECK(std::regex_search(errorOf(both), std::regex(":[0-9]+:[0-9]+: motion\\.steps: the walk is given by motion\\.commands")));
    const std::string band = sc.write("d.yaml", fix(replaceLine(walk, "  steps: 10\n", "  steps: 10\n  footsteps: adaptive\n  adaptive: {dcm_deadband_m: [0.05]}\n")));
    CHECK(std::regex_search(errorOf(band), std::regex(":[0-9]+:[0-9]+: motion\\.adaptive\\.dcm_deadband_m: ")));
    std::ifstream tin(kSource + "/scenarios/walking_turn.yaml");
    const std::string turning((std::istreambuf_iterator<char>(tin)), std::istreambuf_iterator<char>());
    const std::string sharp = sc.write("e.yaml", fix(replaceLine(turning, "{steps: 9, turn_deg: 10}", "{steps: 9, turn_deg: 35}")));
    CHECK(std::regex_search(errorOf(sharp), std::regex(":[0-9]+:[0-9]+: motion\\.commands\\[0\\]\\.turn_deg: ")));
}
