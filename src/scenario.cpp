#include "hydroleg/scenario.h"

#include "hydroleg/yaml_check.h"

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

}  // namespace

Scenario loadScenario(const std::string& path) {
    Scenario s;
    s.file = path;
    YamlMap top(YamlField(loadYamlFile(path), path, ""));
    s.name = top.required("name").asString();
    if (s.name.empty() || s.name.find_first_of("/\\ ") != std::string::npos)
        top.required("name").fail("must be a non-empty name without spaces or slashes");

    const YamlField model = top.required("model");
    s.model_file = (fs::path(path).parent_path() / model.asString()).lexically_normal().string();
    if (!fs::exists(s.model_file)) model.fail("model file not found: " + s.model_file);

    s.duration_s = top.required("duration_s").asDouble(1e-3, 3600);
    s.settle_s = top.required("settle_s").asDouble(0, 3600);
    if (s.settle_s >= s.duration_s)
        top.required("settle_s").fail("must be shorter than duration_s");

    const YamlField support = top.required("support");
    s.support = support.asChoice({"fixed_pelvis", "ground"}) == "ground" ? Support::Ground
                                                                         : Support::FixedPelvis;
    if (auto h = top.optional("pelvis_height_m")) s.pelvis_height_m = h->asDouble(0.2, 5);

    {
        YamlMap motion(top.required("motion"));
        const YamlField type = motion.required("type");
        const std::string t = type.asChoice({"walking_gait", "up_down", "side_to_side"});
        if (t == "walking_gait") {
            if (s.support != Support::FixedPelvis)
                type.fail("walking_gait is an in-air trial: it needs support: fixed_pelvis");
            s.motion = MotionKind::WalkingGait;
            readGait(motion, s.gait);
        } else {
            if (s.support != Support::Ground)
                type.fail(t + " moves the pelvis over the feet: it needs support: ground");
            s.motion = MotionKind::PelvisMotion;
            s.pelvis.type = t == "up_down" ? PelvisMotionType::UpDown : PelvisMotionType::SideToSide;
            readPelvisMotion(motion, s.pelvis);
        }
        motion.finish();
    }
    {
        YamlMap c(top.required("controller"));
        s.controller.rate_hz = c.required("rate_hz").asDouble(10, 100000);
        const YamlField sw = c.required("gain_switching");
        s.controller.gain_switching = sw.asBool();
        if (s.controller.gain_switching && s.support != Support::Ground)
            sw.fail("gain switching needs the ZMP of a robot on the ground (support: ground)");
        s.controller.fixed_mode =
            parseGainMode(c.required("fixed_mode").asChoice({"low", "middle", "high"}));
        if (auto k = c.optional("knee_gains"))
            s.controller.paper_knee_gains = k->asChoice({"model", "paper_table_ii"}) == "paper_table_ii";
        c.finish();
    }
    if (auto integ = top.optional("integrator")) {
        YamlMap m(*integ);
        const std::string t = m.required("type").asChoice(
            {"runge_kutta_merson", "runge_kutta_3", "semi_explicit_euler_2", "verlet"});
        s.integrator.type = t == "runge_kutta_merson"  ? IntegratorType::RungeKuttaMerson
                            : t == "runge_kutta_3"     ? IntegratorType::RungeKutta3
                            : t == "semi_explicit_euler_2" ? IntegratorType::SemiExplicitEuler2
                                                           : IntegratorType::Verlet;
        s.integrator.accuracy = m.required("accuracy").asDouble(1e-12, 1e-1);
        if (auto ms = m.optional("max_step_s")) s.integrator.max_step_s = ms->asDouble(1e-7, 1e-1);
        m.finish();
    }
    {
        YamlMap out(top.required("output"));
        s.output.log_every = static_cast<int>(out.required("log_every").asInt(1, 1000000));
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
    if (auto c = top.optional("compare_with")) s.compare_with = c->asChoice({"table_iii", "table_iv", "up_down"});
    top.finish();
    return s;
}

}  // namespace hydroleg
