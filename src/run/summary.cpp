#include "hydroleg/run/summary.h"

#include "hydroleg/io/file_write.h"
#include "hydroleg/io/hdf5_file.h"
#include "hydroleg/io/yaml_check.h"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>

namespace hydroleg {

PaperTable loadPaperTable(const std::string& file, const std::string& table) {
    YamlMap top(YamlField(loadYamlFile(file), file, ""));
    if (!top.has(table)) throw InputError(file, "no table '" + table + "'");
    YamlMap t(top.required(table));
    PaperTable out;
    out.title = t.required("title").asString();
    YamlMap joints(t.required("joints"));
    for (const auto& j : joints.keys()) {
        YamlMap row(joints.required(j));
        out.joints[j] = {row.required("max").asDouble(0, 10), row.required("mean").asDouble(0, 10)};
        row.finish();
    }
    t.finish();
    return out;
}

namespace {
/// How far a walk ended from its commanded end: the soles' midpoint [m] and heading [deg, ±180].
struct EndError {
    double position_m, heading_deg;
};
EndError endError(const WalkingStats& w, const WalkEnd& e) {
    return {(w.end_feet_midpoint_m - e.feet_midpoint_m).norm(), std::remainder(w.end_heading_deg - e.heading_deg, 360.0)};
}

nlohmann::json footstepsJson(const FootstepStats& f) {
    return {{"qp_solves", f.qp_solves}, {"qp_failures", f.qp_failures}, {"adjustments", f.adjustments},
            {"rejected", f.rejected}, {"early_touchdowns", f.early_touchdowns},
            {"late_touchdowns", f.late_touchdowns}, {"reach_limits", f.reach_limits},
            {"max_step_shift_m", f.max_step_shift_m}, {"max_timing_shift_s", f.max_timing_shift_s}};
}

nlohmann::json walkingJson(const WalkingStats& w, const std::optional<WalkEnd>& end) {
    const auto [stance_max, stance_mean, swing_max] = w.worst();
    nlohmann::json out = {{"touchdowns", w.touchdowns},
                          {"bounces", w.bounces},
                          {"distance_m", w.distance_m},
                          {"end_feet_midpoint_m", {w.end_feet_midpoint_m.x(), w.end_feet_midpoint_m.y()}},
                          {"end_heading_deg", w.end_heading_deg},
                          {"min_zmp_margin_m", w.min_zmp_margin_m},
                          {"zmp_inside_share", w.zmp_inside_share},
                          {"single_support_ticks", w.single_support_ticks},
                          {"max_foot_slip_m", w.max_foot_slip_m},
                          {"peak_foot_fz_N", w.peak_foot_fz_N},
                          {"stance_max_abs_error_rad", stance_max},
                          {"stance_worst_mean_abs_error_rad", stance_mean},
                          {"swing_max_abs_error_rad", swing_max},
                          {"sole_length_m", w.sole_length_m},
                    {"sole_width_m", w.sole_width_m}};
    if (end) {  // where the footsteps were commanded to end, and how far from it the walk did
        const WalkEnd& e = *end;
        const EndError off = endError(w, e);
        out["commanded_end"] = {{"feet_midpoint_m", {e.feet_midpoint_m.x(), e.feet_midpoint_m.y()}},
                                {"heading_deg", e.heading_deg},
                                {"position_error_m", off.position_m},
                                {"heading_error_deg", off.heading_deg}};
    }
    return out;
}

nlohmann::json jointsJson(const RunSummary& s) {
    nlohmann::json joints = nlohmann::json::object();
    for (int i = 0; i < kNumJoints; ++i) {
        const JointStats& st = s.joints[i];
        joints[jointNames()[i]] = {{"max_abs_error_rad", st.max_abs_error},
                                   {"mean_abs_error_rad", st.meanAbsError()},
                                   {"desired_range_rad", {st.des_min, st.des_max}},
                                   {"valve_roughness", st.valveRoughness()}};
    }
    return joints;
}

nlohmann::json disturbancesJson(const RunSummary& s) {
    nlohmann::json d = nlohmann::json::array();
    for (const Push& p : s.disturbances.pushes) {
        const Eigen::Vector3d imp = pushImpulse(p);
        d.push_back({{"type", "push"}, {"body", p.body}, {"point_m", {p.point.x(), p.point.y(), p.point.z()}},
                     {"force_N", {p.force_N.x(), p.force_N.y(), p.force_N.z()}},
                     {"impulse_Ns", {imp.x(), imp.y(), imp.z()}}, {"start_s", p.start_s},
                     {"duration_s", p.duration_s}, {"period_s", p.period_s}, {"count", p.count}});
    }
    for (const ValveFault& f : s.disturbances.valve_faults) {
        nlohmann::json v = {{"type", "valve_fault"}, {"joint", jointNames()[f.joint]},
                            {"mode", f.mode == ValveFaultMode::Stuck ? "stuck" : "offset"},
                            {"start_s", f.start_s},
                            {"duration_s", std::isfinite(f.duration_s) ? nlohmann::json(f.duration_s)
                                                                       : nlohmann::json(nullptr)}};
        if (f.mode == ValveFaultMode::Offset) v["offset"] = f.offset;
        else v["command"] = f.command ? nlohmann::json(*f.command) : nlohmann::json("held");
        d.push_back(v);
    }
    for (const SensorFault& f : s.disturbances.sensor_faults) {
        nlohmann::json v = {{"type", "sensor_fault"}, {"reading", sensorChannelName(f.channel)},
                            {"mode", sensorFaultModeName(f.mode)}, {"start_s", f.start_s},
                            {"duration_s", std::isfinite(f.duration_s) ? nlohmann::json(f.duration_s)
                                                                       : nlohmann::json(nullptr)}};
        if (isJointReading(f.channel))
            v["joint"] = jointNames()[f.index];
        else
            v["axis"] = std::string(1, char('x' + f.axis));
        if (isSoleReading(f.channel))
            v["foot"] = f.index == 0 ? "left" : "right";
        if (f.mode != SensorFaultMode::Stuck) v["value"] = f.value;
        d.push_back(v);
    }
    return d;
}

nlohmann::json terrainJson(const Terrain& terrain) {
    nlohmann::json t = nlohmann::json::array();
    constexpr double deg = 180 / 3.14159265358979323846;
    for (const FloorStep& st : terrain.steps) t.push_back({{"type", "step"}, {"x_m", st.x_m}, {"height_m", st.height_m}});
    for (const FloorSlope& sl : terrain.slopes)
        t.push_back({{"type", "slope"}, {"grade_x_deg", sl.grade_x_rad * deg}, {"grade_y_deg", sl.grade_y_rad * deg},
                     {"start_x_m", sl.start_x_m}});
    for (const SoftPatch& sp : terrain.patches)
        t.push_back({{"type", "soft_patch"}, {"x_m", {sp.x_min_m, sp.x_max_m}}, {"y_m", {sp.y_min_m, sp.y_max_m}},
                     {"stiffness_scale", sp.stiffness_scale}});
    return t;
}

nlohmann::json paperJson(const PaperTable& paper) {
    nlohmann::json pj = nlohmann::json::object();
    for (const auto& [name, mm] : paper.joints)
        pj[name] = {{"max_abs_error_rad", mm.first}, {"mean_abs_error_rad", mm.second}};
    return {{"title", paper.title}, {"joints", pj}};
}
}  // namespace

nlohmann::json summaryJson(const RunSummary& s, const std::optional<PaperTable>& paper) {
    nlohmann::json j;
    j["scenario"] = s.scenario;
    j["duration_s"] = s.duration_s;
    j["fell"] = s.fell;
    j["fall_time_s"] = s.fall_time_s ? nlohmann::json(*s.fall_time_s) : nlohmann::json(nullptr);
    if (s.fell) j["fall_reason"] = s.fall_reason;
    j["wall_time_s"] = s.wall_time_s;
    j["real_time_factor"] = s.real_time_factor;
    j["simulation_real_time_factor"] = s.simulationRealTimeFactor();  // without drawing frames
    j["render_wall_time_s"] = s.render_wall_s;
    j["integrator"] = {{"type", s.integrator}, {"accuracy", s.accuracy}, {"error_states", s.error_states}, {"steps", s.steps}};
    j["control_ticks"] = s.ticks;
    j["csv_rows"] = s.rows;  // the trajectory's rows, in either format
    j["output_format"] = s.output_format;
    j["controller_error"] = s.controller_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.controller_error);
    j["zmp_y_range_m"] = s.zmp_seen ? nlohmann::json({s.zmp_y_min, s.zmp_y_max}) : nlohmann::json(nullptr);
    j["pelvis_range_m"] = {{"x", {s.pelvis_min[0], s.pelvis_max[0]}},
                           {"y", {s.pelvis_min[1], s.pelvis_max[1]}},
                           {"z", {s.pelvis_min[2], s.pelvis_max[2]}}};
    if (s.zmp_seen) j["foot_slip_m"] = {s.foot_slip_m[0], s.foot_slip_m[1]};
    if (s.footsteps) j["footsteps"] = footstepsJson(*s.footsteps);
    if (s.smoothness.ticks() >= 3) {
        const Smoothness& m = s.smoothness;
        j["smoothness"] = {{"max_target_step_rad", m.maxTargetStep()},
                           {"max_target_step_joint", jointNames()[m.maxTargetStepJoint()]},
                           {"max_target_step_at_s", m.maxTargetStepTime()},
                           {"valve_second_difference_rms", m.valveSecondDifferenceRms()}};
    }
    if (s.walking) j["walking"] = walkingJson(*s.walking, s.commanded_end);
    if (s.estimator)
        j["estimator"] = {{"position_rms_m", s.estimator->positionRms()},
                          {"velocity_rms_mps", s.estimator->velocityRms()},
                          {"tilt_rms_rad", s.estimator->tiltRms()}};
    j["interrupted"] = s.interrupted;
    j["diverged"] = s.diverged;
    j["diverge_time_s"] = s.diverged ? nlohmann::json(s.diverge_time_s) : nlohmann::json(nullptr);
    j["diverge_reason"] = s.diverge_reason;
    j["wall_limited"] = s.wall_limited;
    j["output_error"] = s.output_error.empty() ? nlohmann::json(nullptr) : nlohmann::json(s.output_error);
    j["blend_crossings"] = {{"left", s.blend_crossings[0].count()}, {"right", s.blend_crossings[1].count()}};
    j["joints"] = jointsJson(s);
    const WorstJoints w = s.worst();
    j["worst_max_abs_error_rad"] = w.max_rad;
    j["worst_mean_abs_error_rad"] = w.mean_rad;
    j["settle_s"] = s.settle_s;
    j["zmp_boundaries_m"] = s.zmp_seen ? nlohmann::json({-s.zmp_boundary_m, 0.0, s.zmp_boundary_m})
                                       : nlohmann::json(nullptr);
    j["frames"] = s.frames;
    if (!s.zmp_steps.empty()) {
        nlohmann::json steps = nlohmann::json::array();
        for (const ZmpStepStats& z : s.zmp_steps)
            steps.push_back({{"time_s", z.time_s}, {"from_m", z.from_m}, {"to_m", z.to_m},
                             {"mean_abs_error_last_1s_m", z.mean_abs_error_m},
                             {"bias_last_1s_m", z.bias_m}, {"peak_to_peak_last_1s_m", z.peak_to_peak_m},
                             {"opposite_swing_m", z.opposite_swing_m}});
        j["zmp_steps"] = steps;
    }
    if (!s.disturbances.empty()) j["disturbances"] = disturbancesJson(s);
    if (!s.terrain.flat()) j["terrain"] = terrainJson(s.terrain);
    if (s.plant.any()) {
        const PlantScaling& k = s.plant;
        j["plant"] = {{"mass_scale", k.mass}, {"link_mass_scale", k.link_mass}, {"actuator_a_scale", k.actuator_a},
                      {"actuator_b_scale", k.actuator_b}, {"actuator_c_scale", k.actuator_c},
                      {"pad_stiffness_scale", k.pad_stiffness}, {"pad_loss_scale", k.pad_loss}};
    }
    if (paper) j["paper"] = paperJson(*paper);
    return j;
}

void writeSummaryJson(const std::string& path, const RunSummary& summary,
                      const std::optional<PaperTable>& paper) {
    const std::string text = summaryJson(summary, paper).dump(2) + "\n";
    writeFileAtomic(path, text);
    // an HDF5 run keeps its summary beside its tables too (the file is closed by now)
    const std::string h5 = (std::filesystem::path(path).parent_path() / "trajectory.h5").string();
    if (summary.output_format == "hdf5" && summary.output_error.empty() && std::filesystem::exists(h5))
        writeHdf5Text(h5, "summary_json", text);
}

void printTrackingTable(std::ostream& out, const RunSummary& s,
                        const std::optional<PaperTable>& paper) {
    char line[512];
    if (!s.zmp_steps.empty()) {
        out << "\nZMP control: the measured ZMP against each reference step [m] (motion time)\n";
        std::snprintf(line, sizeof line, "  %7s %7s %7s  %14s %10s %10s %15s\n", "step s", "from", "to",
                      "mean |e| 1 s", "bias 1 s", "p-p 1 s", "opposite swing");
        out << line;
        for (const ZmpStepStats& z : s.zmp_steps) {
            std::snprintf(line, sizeof line, "  %7.2f %+7.3f %+7.3f  %14.4f %+10.4f %10.4f %15.4f\n", z.time_s,
                          z.from_m, z.to_m, z.mean_abs_error_m, z.bias_m, z.peak_to_peak_m, z.opposite_swing_m);
            out << line;
        }
    }
    out << "\nTracking error over the motion phase [rad]";
    if (paper) out << " — paper: " << paper->title;
    out << "\n";
    std::snprintf(line, sizeof line, "  %-15s %10s %10s %11s %11s\n", "joint", "max", "mean",
                  paper ? "paper max" : "", paper ? "paper mean" : "");
    out << line;
    for (int i = 0; i < kNumJoints; ++i) {
        const JointStats& st = s.joints[i];
        const std::string& name = jointNames()[i];
        std::string pmax, pmean;
        if (paper) {
            const auto it = paper->joints.find(name);
            if (it != paper->joints.end()) {
                char a[32], b[32];
                std::snprintf(a, sizeof a, "%.4f", it->second.first);
                std::snprintf(b, sizeof b, "%.4f", it->second.second);
                pmax = a;
                pmean = b;
            }
        }
        std::snprintf(line, sizeof line, "  %-15s %10.4f %10.4f %11s %11s\n", name.c_str(),
                      st.max_abs_error, st.meanAbsError(), pmax.c_str(), pmean.c_str());
        out << line;
    }
    std::snprintf(line, sizeof line,
                  "  simulated %.2f s in %.2f s wall: %.1fx real time (%s, accuracy %g, %ld steps)\n",
                  s.duration_s, s.wall_time_s, s.real_time_factor, s.integrator.c_str(), s.accuracy,
                  s.steps);
    out << line;
    if (s.frames > 0) {
        std::snprintf(line, sizeof line,
                      "  of which %.2f s drawing %d frames: the simulation alone ran at %.1fx real time\n",
                      s.render_wall_s, s.frames, s.simulationRealTimeFactor());
        out << line;
    }
    if (s.zmp_seen) {
        std::snprintf(line, sizeof line,
                      "  ZMP y in [%.4f, %.4f] m (%.4f p-p); pelvis moved %.4f m (y) / %.4f m (z) p-p; "
                      "feet slid %.1f / %.1f mm\n",
                      s.zmp_y_min, s.zmp_y_max, s.zmp_y_max - s.zmp_y_min,
                      s.pelvis_max[1] - s.pelvis_min[1], s.pelvis_max[2] - s.pelvis_min[2],
                      1e3 * s.foot_slip_m[0], 1e3 * s.foot_slip_m[1]);
        out << line;
    }
    if (s.zmp_seen) {
        std::snprintf(line, sizeof line, "  gain blends crossed between low and high (±0.5): left %d, right %d times\n",
                      s.blend_crossings[0].count(), s.blend_crossings[1].count());
        out << line;
    }
    if (s.walking) {
        const WalkingStats& w = *s.walking;
        const auto [stance_max, stance_mean, swing_max] = w.worst();
        std::snprintf(line, sizeof line,
                      "  walking: %d touchdowns (%d bounces apart), %.3f m advanced; ZMP inside the stance sole %.1f %% of single support "
                      "(least margin %+.1f mm); stance feet slipped ≤ %.1f mm; peak sole force %.0f N\n"
                      "  single support: stance legs max %.4f, worst mean %.4f rad; swing legs max %.4f rad\n",
                      w.touchdowns, w.bounces, w.distance_m, 100 * w.zmp_inside_share, 1e3 * w.min_zmp_margin_m,
                      1e3 * w.max_foot_slip_m, w.peak_foot_fz_N, stance_max, stance_mean, swing_max);
        out << line;
        if (s.commanded_end && (s.commanded_end->heading_deg != 0 || s.commanded_end->feet_midpoint_m.y() != 0)) {
            const WalkEnd& e = *s.commanded_end;
            const EndError off = endError(w, e);
            std::snprintf(line, sizeof line, "  ended %.1f mm and %+.1f° from the commanded end (%.3f, %.3f) m, %.1f°\n",
                          1e3 * off.position_m, off.heading_deg, e.feet_midpoint_m.x(), e.feet_midpoint_m.y(),
                          e.heading_deg);
            out << line;
        }
    }
    if (s.smoothness.ticks() >= 3) {
        const Smoothness& m = s.smoothness;
        std::snprintf(line, sizeof line, "  targets moved ≤ %.4f rad a tick (%s at %.3f s); the valves' second difference %.0f RMS a tick\n",
                      m.maxTargetStep(), jointNames()[m.maxTargetStepJoint()].c_str(), m.maxTargetStepTime(),
                      m.valveSecondDifferenceRms());
        out << line;
    }
    if (s.footsteps) {
        const FootstepStats& f = *s.footsteps;
        std::snprintf(line, sizeof line,
                      "  footsteps adapted %d times (%d QPs, %d without an answer, %d out of reach); touchdowns %d early, %d late, "
                      "%d at the reach limit; landings moved ≤ %.3f m, touchdowns ≤ %.3f s\n",
                      f.adjustments, f.qp_solves, f.qp_failures, f.rejected, f.early_touchdowns, f.late_touchdowns,
                      f.reach_limits, f.max_step_shift_m, f.max_timing_shift_s);
        out << line;
    }
    if (s.interrupted)
        out << "  INTERRUPTED by signal " << s.interrupt_signal << " at t = " << s.duration_s << " s\n";
    if (!s.output_error.empty()) out << "  OUTPUT FAILED at t = " << s.duration_s << " s: " << s.output_error << "\n";
    if (s.diverged) out << "  DIVERGED at t = " << s.diverge_time_s << " s: " << s.diverge_reason << "\n";
    if (s.fell) out << "  FELL at t = " << *s.fall_time_s << " s: " << s.fall_reason << "\n";
}

}  // namespace hydroleg
