#include "hydroleg/motion/motion_settings.h"

#include "hydroleg/motion/motion_registry.h"

#include <complex>
#include <string>
#include <vector>

namespace hydroleg {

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
    read("swing_tilt_share", a.swing_tilt_share, 0, 1);
    read("swing_tilt_fade_s", a.swing_tilt_fade_s, 1e-3, 2);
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

}  // namespace

void readWalkingGaitKeys(YamlMap& block, MotionSettings& s) { readGait(block, s.gait); }

void readUpDownKeys(YamlMap& block, MotionSettings& s) {
    s.pelvis.type = PelvisMotionType::UpDown;
    readPelvisMotion(block, s.pelvis);
}

void readSideToSideKeys(YamlMap& block, MotionSettings& s) {
    s.pelvis.type = PelvisMotionType::SideToSide;
    readPelvisMotion(block, s.pelvis);
}

void readPelvisStepKeys(YamlMap& block, MotionSettings& s) {
    PelvisStepParams& p = s.pelvis_step;
    p.step_y_m = block.required("step_y_m").asDouble(-0.1, 0.1);
    if (auto f = block.optional("start_s")) p.start_s = f->asDouble(0, 3600);
    if (auto f = block.optional("transition_s")) p.transition_s = f->asDouble(1e-3, 10);
    if (auto f = block.optional("leg_height_m")) p.leg_height_m = f->asDouble(0.45, 0.75);
}

void readZmpControlKeys(YamlMap& block, MotionSettings& s) { readZmpControl(block, s.zmp); }

void readGroundWalkingKeys(YamlMap& block, MotionSettings& s) { readGroundWalking(block, s.walking); }

MotionSettings readMotionSettings(YamlMap& top, bool on_ground) {
    MotionSettings s;
    YamlMap motion(top.required("motion"));
    const YamlField type = motion.required("type");
    const MotionEntry& entry = motionEntry(type.asChoice(motionNames()));
    if (entry.in_air && on_ground)
        type.fail(entry.name + " is an in-air trial: it needs support: fixed_pelvis");
    if (!entry.in_air && !on_ground)
        type.fail(entry.name + " moves the pelvis over the feet: it needs support: ground");
    s.type = entry.name;
    s.kind = entry.kind;
    entry.read(motion, s);
    motion.finish();
    return s;
}

}  // namespace hydroleg
