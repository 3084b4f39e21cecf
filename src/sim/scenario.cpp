#include "hydroleg/sim/scenario.h"

#include "hydroleg/contact/terrain_settings.h"
#include "hydroleg/disturbance/disturbance_settings.h"
#include "hydroleg/io/yaml_check.h"
#include "hydroleg/io/yaml_override.h"
#include "hydroleg/motion/motion_settings.h"
#include "hydroleg/sensors/sensor_settings.h"

#include <filesystem>

namespace hydroleg {

namespace fs = std::filesystem;

namespace {

/// The `plant:` block: factors on the simulated robot's figures.
void readPlant(YamlMap& m, PlantScaling& p) {
    const auto factor = [&](const char* key, double& out) {
        if (auto f = m.optional(key)) out = f->asDouble(1e-3, 100);
    };
    factor("mass_scale", p.mass);
    factor("actuator_a_scale", p.actuator_a);
    factor("actuator_b_scale", p.actuator_b);
    factor("actuator_c_scale", p.actuator_c);
    factor("pad_stiffness_scale", p.pad_stiffness);
    factor("pad_loss_scale", p.pad_loss);
    if (auto f = m.optional("link_mass_scale")) {
        YamlMap links(*f);
        for (const std::string& name : links.keys()) p.link_mass[name] = links.required(name).asDouble(1e-3, 100);
        links.finish();
    }
}

/// The ground block: the plant's contact figures changed for this scenario.
void readGround(YamlMap& top, Scenario& s) {
    if (auto g = top.optional("ground")) {
        if (s.support != Support::Ground) g->fail("a ground block needs support: ground");
        YamlMap m(*g);
        if (auto f = m.optional("stiffness_N_per_m")) s.ground.stiffness_N_per_m = f->asDouble(1, 1e10);
        if (auto f = m.optional("dissipation_s_per_m")) s.ground.dissipation_s_per_m = f->asDouble(0, 1e3);
        if (auto f = m.optional("friction_coefficient")) s.ground.friction_coefficient = f->asDouble(0, 10);
        if (auto f = m.optional("loss_factor")) s.ground.loss_factor = f->asDouble(0, 2);
        m.finish();
    }
}

/// The integrator block (optional: RK-Merson at the defaults without it).
void readIntegrator(YamlMap& top, Scenario& s) {
    if (auto integ = top.optional("integrator")) {
        YamlMap m(*integ);
        const std::string t = m.required("type").asChoice(
            {"heun", "runge_kutta_merson", "runge_kutta_3", "runge_kutta_2", "semi_explicit_euler_2", "verlet"});
        s.integrator.type = t == "heun"                ? IntegratorType::Heun
                            : t == "runge_kutta_merson"  ? IntegratorType::RungeKuttaMerson
                            : t == "runge_kutta_3"     ? IntegratorType::RungeKutta3
                            : t == "runge_kutta_2"     ? IntegratorType::RungeKutta2
                            : t == "semi_explicit_euler_2" ? IntegratorType::SemiExplicitEuler2
                                                           : IntegratorType::Verlet;
        s.integrator.accuracy = m.required("accuracy").asDouble(1e-12, 1e-1);
        if (auto ms = m.optional("max_step_s")) s.integrator.max_step_s = ms->asDouble(1e-7, 1e-1);
        if (auto es = m.optional("error_states")) {
            s.integrator.error_multibody_only = es->asChoice({"all", "multibody"}) == "multibody";
            if (s.integrator.error_multibody_only && s.integrator.type != IntegratorType::Heun)
                es->fail("multibody needs type heun (Simbody's integrators measure every state)");
        }
        m.finish();
    }
}

/// The output block: the CSV's decimation, the replay's rate and the frames.
void readOutput(YamlMap& top, Scenario& s) {
    YamlMap out(top.required("output"));
    if (auto f = out.optional("format"))
        s.output.format = f->asChoice({"csv", "hdf5"}) == "hdf5" ? OutputFormat::Hdf5 : OutputFormat::Csv;
    s.output.log_every = static_cast<int>(out.required("log_every").asInt(1, 1000000));
    if (auto f = out.optional("replay_hz")) {
        s.output.replay_hz = f->asDouble(0, 1000);
        if (s.output.replay_hz > s.controller.rate_hz)
            f->fail("must not exceed controller.rate_hz (poses are taken at control ticks)");
    }
    YamlMap render(out.required("render"));
    RenderConfig& r = s.output.render;
    r.enabled = render.required("enabled").asBool();
    if (auto f = render.optional("fps")) {
        r.fps = f->asDouble(0.1, 1000);
        if (r.fps > s.controller.rate_hz)
            f->fail("must not exceed controller.rate_hz (frames are drawn at control ticks)");
    }
    if (auto f = render.optional("width")) r.width = static_cast<int>(f->asInt(16, 4096));
    if (auto f = render.optional("height")) r.height = static_cast<int>(f->asInt(16, 4096));
    if (auto f = render.optional("supersample")) r.supersample = static_cast<int>(f->asInt(1, 4));
    if (auto cam = render.optional("camera")) {
        YamlMap c(*cam);
        if (auto f = c.optional("azimuth_deg")) r.camera.azimuth_deg = f->asDouble(-360, 360);
        if (auto f = c.optional("elevation_deg")) r.camera.elevation_deg = f->asDouble(-80, 85);
        if (auto f = c.optional("distance_m")) r.camera.distance_m = f->asDouble(0.3, 50);
        if (auto f = c.optional("fov_deg")) r.camera.fov_y_deg = f->asDouble(5, 120);
        if (auto f = c.optional("target_below_pelvis_m"))
            r.camera.target_below_pelvis_m = f->asDouble(-2, 2);
        c.finish();
    }
    render.finish();
    out.finish();
}

/// The plant block: the simulated robot scaled away from the model file's.
void readPlantBlock(YamlMap& top, Scenario& s) {
    if (auto p = top.optional("plant")) {
        YamlMap m(*p);
        readPlant(m, s.plant);
        m.finish();
        if ((s.plant.pad_stiffness != 1 || s.plant.pad_loss != 1) && s.support != Support::Ground)
            p->fail("pad_stiffness_scale and pad_loss_scale need support: ground");
    }
}

}  // namespace

Scenario loadScenario(const std::string& path) { return loadScenario(path, {}); }

void refuseScenarioKey(const Scenario& sc, const std::string& key, const std::string& message) {
    YamlMap root(YamlField(loadYamlFile(sc.file), sc.file, ""));
    if (const auto f = root.optional(key)) f->fail(message);
    throw InputError(sc.file, key + ": " + message);  // set by an override, not in the file
}

Scenario loadScenario(const std::string& path, const std::vector<std::pair<std::string, std::string>>& overrides) {
    Scenario s;
    s.file = path;
    YAML::Node root = loadYamlFile(path);
    if (!overrides.empty() && !root.IsMap()) throw InputError(path, "a scenario file is a block of keys");
    for (const auto& [key, value] : overrides) setYamlNode(root, key, overrideValue(key, value));
    s.yaml = yamlText(root);
    YamlMap top(YamlField(root, path, ""));
    s.name = top.required("name").asString();
    if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
        top.required("name").fail("must be a non-empty name without spaces or slashes");

    const YamlField model = top.required("model");
    s.model_file = (fs::path(path).parent_path() / model.asString()).lexically_normal().string();
    if (!isRegularFile(s.model_file)) model.fail("model file not found (or not a regular file): " + s.model_file);
    s.sensors = readSensorSettings(top, s.model_file);

    s.duration_s = top.required("duration_s").asDouble(1e-3, 3600);
    s.settle_s = top.required("settle_s").asDouble(0, 3600);
    if (s.settle_s >= s.duration_s)
        top.required("settle_s").fail("must be shorter than duration_s");

    const YamlField support = top.required("support");
    s.support = support.asChoice({"fixed_pelvis", "ground"}) == "ground" ? Support::Ground
                                                                         : Support::FixedPelvis;
    if (auto h = top.optional("pelvis_height_m")) s.pelvis_height_m = h->asDouble(0.2, 5);
    readGround(top, s);

    s.motion = readMotionSettings(top, s.support == Support::Ground);
    s.controller = readControllerSettings(top, s.support == Support::Ground, s.motion.kind == MotionKind::GroundWalking);
    readIntegrator(top, s);
    readOutput(top, s);
    if (auto c = top.optional("compare_with")) s.compare_with = c->asChoice({"table_iii", "table_iv", "up_down"});
    if (auto d = top.optional("disturbances"))
        s.disturbances = readDisturbanceSettings(*d, s.support == Support::Ground, jointNames());
    if (auto t = top.optional("terrain")) {
        if (s.support != Support::Ground) t->fail("terrain needs support: ground");
        s.terrain = readTerrainSettings(*t);
    }
    readPlantBlock(top, s);
    top.finish();
    return s;
}

}  // namespace hydroleg
