#include "hydroleg/run/trajectory_columns.h"

#include "hydroleg/model/robot_model.h"

#include <limits>

namespace hydroleg {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::vector<ColumnGroup> makeGroups() {
    std::vector<ColumnGroup> g;
    auto group = [&](const char* what, bool (*present)(const RunShape&)) { g.push_back({what, present, {}}); };
    auto add = [&](std::string name, const char* unit, const char* meaning, double (*value)(const TickSample&, int),
                   int arg = 0) { g.back().columns.push_back({std::move(name), value, arg, unit, meaning}); };
    group("every run: the joints' targets, truth and commands, the blends, the true ZMP and sole loads, the pelvis",
          [](const RunShape&) { return true; });
    add("time", "s", "simulated time", [](const TickSample& s, int) { return s.time; });
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& j = jointNames()[i];
        add(j + "_des", "rad", "the desired joint angle", [](const TickSample& s, int k) { return s.des[k]; }, i);
        add(j + "_pos", "rad", "the plant's joint angle", [](const TickSample& s, int k) { return s.pos[k]; }, i);
        add(j + "_vel", "rad/s", "the plant's joint rate", [](const TickSample& s, int k) { return s.vel[k]; }, i);
        add(j + "_tau", "N m", "the joint's actuator torque", [](const TickSample& s, int k) { return s.tau[k]; }, i);
        add(j + "_u", "D/A", "the valve command held from this tick", [](const TickSample& s, int k) { return s.u[k]; }, i);
    }
    add("l_blend", "1", "the left leg's gain blend: -1 low, 0 middle, +1 high", [](const TickSample& s, int) { return s.l_blend; });
    add("r_blend", "1", "the right leg's gain blend: -1 low, 0 middle, +1 high", [](const TickSample& s, int) { return s.r_blend; });
    add("zmp_x", "m", "the plant's true ZMP in the ZMP frame, x (nan without sole load)", [](const TickSample& s, int) { return s.zmp_x; });
    add("zmp_y", "m", "the plant's true ZMP in the ZMP frame, y (nan without sole load)", [](const TickSample& s, int) { return s.zmp_y; });
    add("l_foot_fz", "N", "the true vertical ground force on the left sole", [](const TickSample& s, int) { return s.l_foot_fz; });
    add("r_foot_fz", "N", "the true vertical ground force on the right sole", [](const TickSample& s, int) { return s.r_foot_fz; });
    for (int k = 0; k < 3; ++k)
        add(std::string("pelvis_") + "xyz"[k], "m", "the pelvis origin in the world", [](const TickSample& s, int a) { return s.pelvis[a]; }, k);
    add("l_foot_roll", "rad", "the left foot's roll", [](const TickSample& s, int) { return s.foot_roll[0]; });
    add("r_foot_roll", "rad", "the right foot's roll", [](const TickSample& s, int) { return s.foot_roll[1]; });
    group("the motion's annotation: its commanded pelvis offset, reference ZMP and observer (feedback motions)",
          [](const RunShape& r) { return r.annotated; });
    add("pelvis_cmd_y", "m", "the commanded pelvis offset", [](const TickSample& s, int) { return s.annotation.pelvis_cmd_y; });
    add("zmp_y_ref", "m", "the reference ZMP", [](const TickSample& s, int) { return s.annotation.zmp_y_ref; });
    add("est_lean_rad", "rad", "the ZMP observer's lean", [](const TickSample& s, int) { return s.annotation.est_lean; });
    add("est_lean_rate_radps", "rad/s", "the ZMP observer's lean rate", [](const TickSample& s, int) { return s.annotation.est_lean_rate; });
    group("on the ground: the soles' contacts and centres, the mass centre, the ZMPs true, planned and sensed",
          [](const RunShape& r) { return r.ground; });
    add("l_contact", "1", "the left sole on the ground (1) or not (0), from its true force with hysteresis", [](const TickSample& s, int) { return s.contact[0] ? 1.0 : 0.0; });
    add("r_contact", "1", "the right sole on the ground (1) or not (0), from its true force with hysteresis", [](const TickSample& s, int) { return s.contact[1] ? 1.0 : 0.0; });
    for (int f = 0; f < 2; ++f) {
        const std::string side = f == 0 ? "l" : "r";
        add(side + "_foot_x", "m", "the sole's centre in the world, x", [](const TickSample& s, int g) { return s.sole_centre[g].x(); }, f);
        add(side + "_foot_y", "m", "the sole's centre in the world, y", [](const TickSample& s, int g) { return s.sole_centre[g].y(); }, f);
    }
    add("com_x", "m", "the whole robot's mass centre, x", [](const TickSample& s, int) { return s.com.x(); });
    add("com_y", "m", "the whole robot's mass centre, y", [](const TickSample& s, int) { return s.com.y(); });
    add("zmp_world_x", "m", "the true ZMP in the world, x (nan without load)", [](const TickSample& s, int) { return s.zmp_valid ? s.zmp_world.x() : kNan; });
    add("zmp_world_y", "m", "the true ZMP in the world, y (nan without load)", [](const TickSample& s, int) { return s.zmp_valid ? s.zmp_world.y() : kNan; });
    add("zmp_ref_x", "m", "the walk's reference ZMP, x (nan for other motions)", [](const TickSample& s, int) { return s.annotation.zmp_ref_x; });
    add("zmp_ref_y", "m", "the walk's reference ZMP, y (nan for other motions)", [](const TickSample& s, int) { return s.annotation.zmp_ref_y; });
    // the ZMP the scheduler read (sensors and belief), beside the true one (zmp_x, zmp_y)
    add("sensed_zmp_x", "m", "the ZMP the control stack read, in the ZMP frame, x (nan below the load)", [](const TickSample& s, int) { return s.sensed_zmp.valid ? s.sensed_zmp.x : kNan; });
    add("sensed_zmp_y", "m", "the ZMP the control stack read, in the ZMP frame, y (nan below the load)", [](const TickSample& s, int) { return s.sensed_zmp.valid ? s.sensed_zmp.y : kNan; });
    group("the feed-forward: each joint's planned torque (controller.feedforward)",
          [](const RunShape& r) { return r.feedforward; });
    for (int i = 0; i < kNumJoints; ++i)
        add(jointNames()[i] + "_tau_ff", "N m", "the feed-forward's planned joint torque", [](const TickSample& s, int k) { return s.tau_plan[k]; }, i);
    group("on the ground: the floating base's true state and sole wrenches, and the base estimator's",
          [](const RunShape& r) { return r.ground; });
    for (int k = 0; k < 4; ++k)
        add(std::string("pelvis_q") + "wxyz"[k], "1", "the pelvis's orientation in the world, unit quaternion", [](const TickSample& s, int a) { return s.pelvis_quat[a]; }, k);
    for (int k = 0; k < 3; ++k)
        add(std::string("pelvis_v") + "xyz"[k], "m/s", "the pelvis origin's velocity in the world", [](const TickSample& s, int a) { return s.pelvis_vel[a]; }, k);
    for (int k = 0; k < 3; ++k)
        add(std::string("pelvis_w") + "xyz"[k], "rad/s", "the pelvis's angular velocity in the world", [](const TickSample& s, int a) { return s.pelvis_angvel[a]; }, k);
    for (int f = 0; f < 2; ++f) {
        const std::string side = f == 0 ? "l_sole_" : "r_sole_";
        for (int k = 0; k < 3; ++k)
            add(side + "f" + "xyz"[k], "N", "the sole sensor's true force, world axes", [](const TickSample& s, int a) { return s.soles[a / 3].force[a % 3]; }, 3 * f + k);
        for (int k = 0; k < 3; ++k)
            add(side + "m" + "xyz"[k], "N m", "the sole sensor's true moment about its origin, world axes", [](const TickSample& s, int a) { return s.soles[a / 3].moment[a % 3]; }, 3 * f + k);
    }
    // the base-state estimator's pelvis, beside the truth above (what the controller believes)
    for (int k = 0; k < 3; ++k)
        add(std::string("est_pelvis_") + "xyz"[k], "m", "the base estimator's pelvis position in the world", [](const TickSample& s, int a) { return s.estimate.position[a]; }, k);
    add("est_pelvis_qw", "1", "the base estimator's pelvis orientation, unit quaternion w", [](const TickSample& s, int) { return s.estimate.orientation.w(); });
    add("est_pelvis_qx", "1", "the base estimator's pelvis orientation, unit quaternion x", [](const TickSample& s, int) { return s.estimate.orientation.x(); });
    add("est_pelvis_qy", "1", "the base estimator's pelvis orientation, unit quaternion y", [](const TickSample& s, int) { return s.estimate.orientation.y(); });
    add("est_pelvis_qz", "1", "the base estimator's pelvis orientation, unit quaternion z", [](const TickSample& s, int) { return s.estimate.orientation.z(); });
    for (int k = 0; k < 3; ++k)
        add(std::string("est_pelvis_v") + "xyz"[k], "m/s", "the base estimator's pelvis velocity in the world", [](const TickSample& s, int a) { return s.estimate.velocity[a]; }, k);
    return g;
}

}  // namespace

const std::vector<ColumnGroup>& trajectoryColumnGroups() {
    static const std::vector<ColumnGroup> groups = makeGroups();
    return groups;
}

std::vector<const TrajectoryColumn*> activeColumns(const RunShape& run) {
    std::vector<const TrajectoryColumn*> out;
    for (const ColumnGroup& g : trajectoryColumnGroups())
        if (g.present(run))
            for (const TrajectoryColumn& c : g.columns) out.push_back(&c);
    return out;
}

std::vector<ColumnInfo> trajectoryColumnInfo(const RunShape& run) {
    std::vector<ColumnInfo> out;
    for (const TrajectoryColumn* c : activeColumns(run)) out.push_back({c->name, c->unit, c->meaning});
    return out;
}

std::vector<std::string> trajectoryHeader(const RunShape& run) {
    std::vector<std::string> h;
    for (const TrajectoryColumn* c : activeColumns(run)) h.push_back(c->name);
    return h;
}

}  // namespace hydroleg
