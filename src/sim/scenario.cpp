#include "hydroleg/sim/scenario.h"

#include "hydroleg/control/controller_registry.h"

#include "hydroleg/io/yaml_override.h"

#include "hydroleg/io/yaml_check.h"
#include "hydroleg/disturbance/disturbance_settings.h"
#include "hydroleg/sensors/sensor_settings.h"

#include <algorithm>
#include <complex>
#include <filesystem>

namespace hydroleg {

namespace fs = std::filesystem;

namespace {

void readGait(YamlMap& m, WalkingGaitParams& g) {
    g.step_period_s = m.required("step_period_s").asDouble(0.2, 10);
    g.step_length_m = m.required("step_length_m").asDouble(0, 0.6);
    if (auto f = m.optional("foot_lift_m")) g.foot_lift_m = f->asDouble(0, 0.2);
    if (auto f = m.optional("double_support_fraction")) g.double_support_fraction = f->asDouble(0, 0.8);
    if (auto f = m.optional("leg_height_m")) g.leg_height_m = f->asDouble(0.4, 0.75);
    if (auto f = m.optional("lateral_sway_m")) g.lateral_sway_m = f->asDouble(-0.1, 0.1);
    if (auto f = m.optional("pelvis_yaw_rad")) g.pelvis_yaw_rad = f->asDouble(-0.3, 0.3);
    if (auto f = m.optional("ramp_s")) g.ramp_s = f->asDouble(0, 10);
    if (auto f = m.optional("ankle_yaw_share")) g.ankle_yaw_share = f->asDouble(0, 1);
}

void readPelvisMotion(YamlMap& m, PelvisMotionParams& p) {
    p.peak_to_peak_m = m.required("peak_to_peak_m").asDouble(0, 0.3);
    p.frequency_hz = m.required("frequency_hz").asDouble(0.01, 5);
    if (auto f = m.optional("leg_height_m")) p.leg_height_m = f->asDouble(0.45, 0.75);
    if (auto f = m.optional("ramp_s")) p.ramp_s = f->asDouble(0, 10);
}

std::complex<double> readPole(const YamlField& f) {
    const std::vector<double> v = f.asDoubles(2);
    if (v[0] >= 0) f.fail("a pole's real part must be negative (a stable design)");
    return {v[0], v[1]};
}

std::vector<std::complex<double>> readPoles(const YamlField& f, std::size_t n) {
    if (!f.isSequence() || f.size() != n)
        f.fail("must be a list of " + std::to_string(n) + " poles, each [real, imaginary]");
    std::vector<std::complex<double>> out;
    for (std::size_t i = 0; i < n; ++i) out.push_back(readPole(f.at(i)));
    return out;
}

void readAdaptiveSteps(const YamlField& f, AdaptiveStepSettings& a) {
    YamlMap m(f);
    auto read = [&](const char* key, double& v, double lo, double hi) {
        if (auto x = m.optional(key)) v = x->asDouble(lo, hi);
    };
    read("cycle_s", a.cycle_s, 1e-3, 0.1);
    if (auto x = m.optional("dcm_deadband_m")) {
        const std::vector<double> v = x->asDoubles(2);
        for (double b : v)
            if (!(b >= 0 && b <= 0.3)) x->fail("each of [x, y] must be 0 … 0.3 m");
        a.dcm_deadband_m = Eigen::Vector2d(v[0], v[1]);
    }
    read("bias_s", a.bias_s, 0.01, 100);
    read("horizon_s", a.horizon_s, 0.01, 10);
    read("min_width_m", a.min_width_m, 0.05, 0.5);
    read("max_width_m", a.max_width_m, 0.1, 0.8);
    read("max_forward_m", a.max_forward_m, 0, 0.8);
    read("max_backward_m", a.max_backward_m, 0, 0.8);
    read("min_swing_s", a.min_swing_s, 0.1, 5);
    read("max_swing_s", a.max_swing_s, 0.1, 10);
    read("min_remaining_s", a.min_remaining_s, 0.02, 2);
    read("freeze_phase", a.freeze_phase, 0.1, 0.95);
    read("step_threshold_m", a.step_threshold_m, 0, 0.1);
    read("timing_threshold_s", a.timing_threshold_s, 0, 0.5);
    read("blend_s", a.blend_s, 0.01, 2);
    read("replan_gain", a.replan_gain, 0, 1);
    read("rate_filter_s", a.rate_filter_s, 1e-3, 0.5);
    read("touchdown_phase", a.touchdown_phase, 0.1, 1);
    read("early_clearance_m", a.early_clearance_m, 0, 0.1);
    read("touch_N", a.touch_N, 0, 1e4);
    read("late_after_s", a.late_after_s, 0, 1);
    read("floor_band_m", a.floor_band_m, 0, 0.2);
    read("early_confirm_s", a.early_confirm_s, 0, 0.2);
    if (auto x = m.optional("follow_floor")) a.follow_floor = x->asBool();
    read("reach_down_mps", a.reach_down_mps, 0.01, 2);
    read("reach_down_m", a.reach_down_m, 0, 0.15);
    read("settle_s", a.settle_s, 1e-3, 2);
    read("settle_mps", a.settle_mps, 1e-3, 10);
    read("step_weight", a.weights.step, 1e-6, 1e6);
    read("timing_weight", a.weights.timing, 1e-6, 1e6);
    read("offset_weight", a.weights.offset, 1e-6, 1e6);
    if (a.min_width_m >= a.max_width_m) f.fail("min_width_m must be below max_width_m");
    if (a.min_swing_s >= a.max_swing_s) f.fail("min_swing_s must be below max_swing_s");
    m.finish();
}

void readWalkCommands(const YamlField& f, GroundWalkingParams& w) {
    if (!f.isSequence() || f.size() == 0) f.fail("must be a list of {steps, forward_m, sideways_m, turn_deg}");
    int total = 0;
    for (std::size_t i = 0; i < f.size(); ++i) {
        YamlMap c(f.at(i));
        WalkCommand cmd;
        cmd.steps = static_cast<int>(c.required("steps").asInt(1, 1000));
        if (auto x = c.optional("forward_m")) cmd.forward_m = x->asDouble(-0.3, 0.6);
        if (auto x = c.optional("sideways_m")) cmd.sideways_m = x->asDouble(-0.15, 0.15);
        // a foot's heading relative to the pelvis is half a step's turn, on the hip yaw
        if (auto x = c.optional("turn_deg")) cmd.turn_deg = x->asDouble(-30, 30);
        c.finish();
        total += cmd.steps;
        w.commands.push_back(cmd);
    }
    if (total > 999) f.fail("at most 999 steps in all");
    w.steps = total + 1;  // and the last, alongside
}

void readGroundWalking(YamlMap& m, GroundWalkingParams& w) {
    if (auto c = m.optional("commands")) {
        readWalkCommands(*c, w);
        for (const char* key : {"steps", "step_length_m"})
            if (auto f = m.optional(key)) f->fail("the walk is given by motion.commands: no steps or step_length_m");
    } else {
        w.steps = static_cast<int>(m.required("steps").asInt(1, 1000));
        w.step_length_m = m.required("step_length_m").asDouble(0, 0.6);
    }
    w.step_period_s = m.required("step_period_s").asDouble(0.3, 10);
    w.double_support_fraction = m.required("double_support_fraction").asDouble(0.01, 0.99);
    if (auto f = m.optional("step_width_m")) w.step_width_m = f->asDouble(0.05, 0.6);
    if (auto f = m.optional("foot_lift_m")) w.foot_lift_m = f->asDouble(0, 0.2);
    if (auto f = m.optional("leg_height_m")) w.leg_height_m = f->asDouble(0.45, 0.75);
    if (auto f = m.optional("start_s")) w.start_s = f->asDouble(0.2, 60);
    if (auto f = m.optional("end_s")) w.end_s = f->asDouble(0.2, 60);
    if (auto f = m.optional("preview_s")) w.preview_s = f->asDouble(0.05, 10);
    if (auto f = m.optional("q_error")) w.q_error = f->asDouble(1e-9, 1e9);
    if (auto f = m.optional("r_jerk")) w.r_jerk = f->asDouble(1e-12, 1e3);
    if (auto f = m.optional("stabilizer_gain")) w.stabilizer.zmp_gain = f->asDouble(-10, 10);
    if (auto f = m.optional("stabilizer_time_s")) w.stabilizer.zmp_time_s = f->asDouble(1e-3, 10);
    if (auto f = m.optional("stabilizer_com_gain")) w.stabilizer.com_gain = f->asDouble(-10, 10);
    if (auto f = m.optional("stabilizer_com_time_s")) w.stabilizer.com_time_s = f->asDouble(1e-3, 10);
    if (auto f = m.optional("footsteps"))
        w.footsteps = f->asChoice({"fixed", "adaptive"}) == "adaptive" ? FootstepMode::Adaptive : FootstepMode::Fixed;
    if (auto f = m.optional("adaptive")) {
        if (w.footsteps != FootstepMode::Adaptive) f->fail("is read only with footsteps: adaptive");
        readAdaptiveSteps(*f, w.adaptive);
    }
}

void readZmpControl(YamlMap& m, ZmpControlParams& z) {
    if (auto f = m.optional("leg_height_m")) z.leg_height_m = f->asDouble(0.45, 0.75);
    if (auto f = m.optional("transition_s")) z.transition_s = f->asDouble(0, 10);
    if (auto f = m.optional("max_pelvis_offset_m")) z.max_pelvis_offset_m = f->asDouble(0.005, 0.15);
    const YamlField ref = m.required("reference");
    if (!ref.isSequence() || ref.size() == 0) ref.fail("must be a list of {time_s, zmp_y_m}");
    double last = -1;
    for (std::size_t i = 0; i < ref.size(); ++i) {
        YamlMap step(ref.at(i));
        ZmpReferenceStep s;
        const YamlField t = step.required("time_s");
        s.time_s = t.asDouble(0, 3600);
        if (s.time_s <= last) t.fail("reference steps must be in increasing time order");
        last = s.time_s;
        s.zmp_y_m = step.required("zmp_y_m").asDouble(-0.12, 0.12);
        step.finish();
        z.reference.push_back(s);
    }
    YamlMap d(m.required("design"));
    const std::string method = d.required("method").asChoice({"lqr", "pole_placement"});
    if (method == "lqr") {
        z.design.method = ZmpControllerDesign::Method::Lqr;
        if (auto f = d.optional("q_zmp")) z.design.q_zmp = f->asDouble(0, 1e12);
        if (auto f = d.optional("q_pelvis")) z.design.q_pelvis = f->asDouble(1e-9, 1e12);
        if (auto f = d.optional("q_integral")) z.design.q_integral = f->asDouble(1e-9, 1e12);
        if (auto f = d.optional("r_velocity")) z.design.r_velocity = f->asDouble(1e-9, 1e12);
        if (auto f = d.optional("q_lean_rate")) z.design.q_lean_rate = f->asDouble(0, 1e12);
    } else {
        z.design.method = ZmpControllerDesign::Method::PolePlacement;
        z.design.poles = readPoles(d.required("poles"), 4);
    }
    if (auto f = d.optional("observer_poles")) z.design.observer_poles = readPoles(*f, 2);
    d.finish();
}

/// The `terrain:` list: floor steps, slopes and soft patches.
void readTerrain(const YamlField& list, Terrain& t) {
    if (!list.isSequence()) list.fail("must be a list of features, each with a type (step, slope, soft_patch)");
    constexpr double deg = 3.14159265358979323846 / 180;
    for (std::size_t i = 0; i < list.size(); ++i) {
        YamlMap m(list.at(i));
        const std::string type = m.required("type").asChoice({"step", "slope", "soft_patch"});
        if (type == "step") {
            FloorStep st;
            st.x_m = m.required("x_m").asDouble(-100, 100);
            st.height_m = m.required("height_m").asDouble(-0.2, 0.2);
            t.steps.push_back(st);
        } else if (type == "slope") {
            FloorSlope sl;
            if (auto f = m.optional("grade_x_deg")) sl.grade_x_rad = f->asDouble(-20, 20) * deg;
            if (auto f = m.optional("grade_y_deg")) sl.grade_y_rad = f->asDouble(-20, 20) * deg;
            if (auto f = m.optional("start_x_m")) sl.start_x_m = f->asDouble(-100, 100);
            t.slopes.push_back(sl);
        } else {
            SoftPatch sp;
            const YamlField x = m.required("x_m"), y = m.required("y_m");
            const std::vector<double> xs = x.asDoubles(2), ys = y.asDoubles(2);
            if (!(xs[1] > xs[0])) x.fail("must be [min, max] with max > min");
            if (!(ys[1] > ys[0])) y.fail("must be [min, max] with max > min");
            sp.x_min_m = xs[0], sp.x_max_m = xs[1], sp.y_min_m = ys[0], sp.y_max_m = ys[1];
            sp.stiffness_scale = m.required("stiffness_scale").asDouble(1e-3, 10);
            t.patches.push_back(sp);
        }
        m.finish();
    }
}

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

/// The motion block: its type and that motion's own keys.
void readMotion(YamlMap& top, Scenario& s) {
    YamlMap motion(top.required("motion"));
    const YamlField type = motion.required("type");
    const std::string t =
        type.asChoice({"walking_gait", "up_down", "side_to_side", "pelvis_step", "zmp_control", "ground_walking"});
    if (t != "walking_gait" && s.support != Support::Ground)
        type.fail(t + " moves the pelvis over the feet: it needs support: ground");
    if (t == "ground_walking") {
        s.motion = MotionKind::GroundWalking;
        readGroundWalking(motion, s.walking);
    } else if (t == "pelvis_step") {
        s.motion = MotionKind::PelvisStep;
        PelvisStepParams& p = s.pelvis_step;
        p.step_y_m = motion.required("step_y_m").asDouble(-0.1, 0.1);
        if (auto f = motion.optional("start_s")) p.start_s = f->asDouble(0, 3600);
        if (auto f = motion.optional("transition_s")) p.transition_s = f->asDouble(1e-3, 10);
        if (auto f = motion.optional("leg_height_m")) p.leg_height_m = f->asDouble(0.45, 0.75);
    } else if (t == "zmp_control") {
        s.motion = MotionKind::ZmpControl;
        readZmpControl(motion, s.zmp);
    } else if (t == "walking_gait") {
        if (s.support != Support::FixedPelvis)
            type.fail("walking_gait is an in-air trial: it needs support: fixed_pelvis");
        s.motion = MotionKind::WalkingGait;
        readGait(motion, s.gait);
    } else {
        s.motion = MotionKind::PelvisMotion;
        s.pelvis.type = t == "up_down" ? PelvisMotionType::UpDown : PelvisMotionType::SideToSide;
        readPelvisMotion(motion, s.pelvis);
    }
    motion.finish();
}

/// The controller block.
void readController(YamlMap& top, Scenario& s) {
    YamlMap c(top.required("controller"));
    if (auto t = c.optional("type")) s.controller.type = t->asChoice(controllerNames());
    s.controller.rate_hz = c.required("rate_hz").asDouble(10, 100000);
    if (auto f = c.optional("local_rate_hz")) {
        const double r = f->asDouble(s.controller.rate_hz, 1e6);
        const double ratio = r / s.controller.rate_hz;
        if (std::abs(ratio - std::round(ratio)) > 1e-9 * ratio)
            f->fail("must be a whole multiple of controller.rate_hz (the sub-controllers tick with the main computer)");
        if (r > s.controller.rate_hz && s.controller.type != "eq5")
            f->fail("the sub-controllers close eq. (5)'s feedback: it needs controller.type eq5");
        s.controller.local_rate_hz = r;
    }
    if (auto f = c.optional("local_feedback")) {
        if (!(s.controller.local_rate_hz > s.controller.rate_hz))
            f->fail("a key of the sub-controllers: it needs controller.local_rate_hz above rate_hz");
        s.controller.local_feedback = f->asChoice({"state", "torque"}) == "torque" ? LocalFeedback::Torque : LocalFeedback::State;
    }
    const YamlField sw = c.required("gain_switching");
    s.controller.schedule.switching = sw.asBool();
    if (s.controller.schedule.switching && s.support != Support::Ground)
        sw.fail("gain switching needs the ZMP of a robot on the ground (support: ground)");
    s.controller.schedule.fixed_mode =
        parseGainMode(c.required("fixed_mode").asChoice({"low", "middle", "high"}));
    if (auto k = c.optional("knee_gains"))
        s.controller.paper_knee_gains = k->asChoice({"model", "paper_table_ii"}) == "paper_table_ii";
    if (auto f = c.optional("scheduler_filter_s")) s.controller.schedule.filter_s = f->asDouble(0, 10);
    if (auto f = c.optional("mimo_designs")) {
        if (s.controller.type != "mimo_lqr") f->fail("mimo_designs is a key of controller.type: mimo_lqr");
        const std::string k = f->asChoice({"swing", "anchored", "standing"});
        s.controller.mimo_designs = k == "anchored"   ? MimoDesignKind::Anchored
                                    : k == "standing" ? MimoDesignKind::Standing
                                                      : MimoDesignKind::Swing;
    }
    if (auto f = c.optional("feedforward")) {
        s.controller.feedforward = f->asBool();
        if (s.controller.feedforward && s.motion != MotionKind::GroundWalking)
            f->fail("the feed-forward needs a planned motion's rates and support: it needs motion.type ground_walking");
    }
    c.finish();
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

    readMotion(top, s);
    readController(top, s);
    readIntegrator(top, s);
    readOutput(top, s);
    if (auto c = top.optional("compare_with")) s.compare_with = c->asChoice({"table_iii", "table_iv", "up_down"});
    if (auto d = top.optional("disturbances"))
        readDisturbanceSettings(*d, s.support == Support::Ground, jointNames(), s.pushes, s.valve_faults,
                                s.sensor_faults);
    if (auto t = top.optional("terrain")) {
        if (s.support != Support::Ground) t->fail("terrain needs support: ground");
        readTerrain(*t, s.terrain);
    }
    readPlantBlock(top, s);
    top.finish();
    return s;
}

}  // namespace hydroleg
