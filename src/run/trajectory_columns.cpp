#include "hydroleg/run/trajectory_columns.h"

#include "hydroleg/model/robot_model.h"

#include <limits>

namespace hydroleg {

namespace {

constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

std::vector<TrajectoryColumn> makeColumns() {
    using W = ColumnWhen;
    std::vector<TrajectoryColumn> c;
    auto add = [&](std::string name, W when, double (*value)(const TickSample&, int), int arg = 0) {
        c.push_back({std::move(name), when, value, arg});
    };
    add("time", W::Always, [](const TickSample& s, int) { return s.time; });
    for (int i = 0; i < kNumJoints; ++i) {
        const std::string& j = jointNames()[i];
        add(j + "_des", W::Always, [](const TickSample& s, int k) { return s.des[k]; }, i);
        add(j + "_pos", W::Always, [](const TickSample& s, int k) { return s.pos[k]; }, i);
        add(j + "_vel", W::Always, [](const TickSample& s, int k) { return s.vel[k]; }, i);
        add(j + "_tau", W::Always, [](const TickSample& s, int k) { return s.tau[k]; }, i);
        add(j + "_u", W::Always, [](const TickSample& s, int k) { return s.u[k]; }, i);
    }
    add("l_blend", W::Always, [](const TickSample& s, int) { return s.l_blend; });
    add("r_blend", W::Always, [](const TickSample& s, int) { return s.r_blend; });
    add("zmp_x", W::Always, [](const TickSample& s, int) { return s.zmp_x; });
    add("zmp_y", W::Always, [](const TickSample& s, int) { return s.zmp_y; });
    add("l_foot_fz", W::Always, [](const TickSample& s, int) { return s.l_foot_fz; });
    add("r_foot_fz", W::Always, [](const TickSample& s, int) { return s.r_foot_fz; });
    for (int k = 0; k < 3; ++k)
        add(std::string("pelvis_") + "xyz"[k], W::Always, [](const TickSample& s, int a) { return s.pelvis[a]; }, k);
    add("l_foot_roll", W::Always, [](const TickSample& s, int) { return s.foot_roll[0]; });
    add("r_foot_roll", W::Always, [](const TickSample& s, int) { return s.foot_roll[1]; });
    add("pelvis_cmd_y", W::Annotated, [](const TickSample& s, int) { return s.annotation.pelvis_cmd_y; });
    add("zmp_y_ref", W::Annotated, [](const TickSample& s, int) { return s.annotation.zmp_y_ref; });
    add("est_lean_rad", W::Annotated, [](const TickSample& s, int) { return s.annotation.est_lean; });
    add("est_lean_rate_radps", W::Annotated, [](const TickSample& s, int) { return s.annotation.est_lean_rate; });
    add("l_contact", W::Ground, [](const TickSample& s, int) { return s.contact[0] ? 1.0 : 0.0; });
    add("r_contact", W::Ground, [](const TickSample& s, int) { return s.contact[1] ? 1.0 : 0.0; });
    for (int f = 0; f < 2; ++f) {
        const std::string side = f == 0 ? "l" : "r";
        add(side + "_foot_x", W::Ground, [](const TickSample& s, int g) { return s.sole_centre[g].x(); }, f);
        add(side + "_foot_y", W::Ground, [](const TickSample& s, int g) { return s.sole_centre[g].y(); }, f);
    }
    add("com_x", W::Ground, [](const TickSample& s, int) { return s.com.x(); });
    add("com_y", W::Ground, [](const TickSample& s, int) { return s.com.y(); });
    add("zmp_world_x", W::Ground, [](const TickSample& s, int) { return s.zmp_valid ? s.zmp_world.x() : kNan; });
    add("zmp_world_y", W::Ground, [](const TickSample& s, int) { return s.zmp_valid ? s.zmp_world.y() : kNan; });
    add("zmp_ref_x", W::Ground, [](const TickSample& s, int) { return s.annotation.zmp_ref_x; });
    add("zmp_ref_y", W::Ground, [](const TickSample& s, int) { return s.annotation.zmp_ref_y; });
    // the ZMP the scheduler read (sensors and belief), beside the true one (zmp_x, zmp_y)
    add("sensed_zmp_x", W::Ground, [](const TickSample& s, int) { return s.sensed_zmp.valid ? s.sensed_zmp.x : kNan; });
    add("sensed_zmp_y", W::Ground, [](const TickSample& s, int) { return s.sensed_zmp.valid ? s.sensed_zmp.y : kNan; });
    for (int i = 0; i < kNumJoints; ++i)
        add(jointNames()[i] + "_tau_ff", W::Feedforward, [](const TickSample& s, int k) { return s.tau_plan[k]; }, i);
    for (int k = 0; k < 4; ++k)
        add(std::string("pelvis_q") + "wxyz"[k], W::GroundState, [](const TickSample& s, int a) { return s.pelvis_quat[a]; }, k);
    for (int k = 0; k < 3; ++k)
        add(std::string("pelvis_v") + "xyz"[k], W::GroundState, [](const TickSample& s, int a) { return s.pelvis_vel[a]; }, k);
    for (int k = 0; k < 3; ++k)
        add(std::string("pelvis_w") + "xyz"[k], W::GroundState, [](const TickSample& s, int a) { return s.pelvis_angvel[a]; }, k);
    for (int f = 0; f < 2; ++f) {
        const std::string side = f == 0 ? "l_sole_" : "r_sole_";
        for (int k = 0; k < 3; ++k)
            add(side + "f" + "xyz"[k], W::GroundState, [](const TickSample& s, int a) { return s.soles[a / 3].force[a % 3]; }, 3 * f + k);
        for (int k = 0; k < 3; ++k)
            add(side + "m" + "xyz"[k], W::GroundState, [](const TickSample& s, int a) { return s.soles[a / 3].moment[a % 3]; }, 3 * f + k);
    }
    // the base-state estimator's pelvis, beside the truth above (what the controller believes)
    for (int k = 0; k < 3; ++k)
        add(std::string("est_pelvis_") + "xyz"[k], W::GroundState, [](const TickSample& s, int a) { return s.estimate.position[a]; }, k);
    add("est_pelvis_qw", W::GroundState, [](const TickSample& s, int) { return s.estimate.orientation.w(); });
    add("est_pelvis_qx", W::GroundState, [](const TickSample& s, int) { return s.estimate.orientation.x(); });
    add("est_pelvis_qy", W::GroundState, [](const TickSample& s, int) { return s.estimate.orientation.y(); });
    add("est_pelvis_qz", W::GroundState, [](const TickSample& s, int) { return s.estimate.orientation.z(); });
    for (int k = 0; k < 3; ++k)
        add(std::string("est_pelvis_v") + "xyz"[k], W::GroundState, [](const TickSample& s, int a) { return s.estimate.velocity[a]; }, k);
    return c;
}

}  // namespace

const std::vector<TrajectoryColumn>& trajectoryColumns() {
    static const std::vector<TrajectoryColumn> columns = makeColumns();
    return columns;
}

std::vector<const TrajectoryColumn*> activeColumns(bool annotated, bool ground, bool feedforward) {
    std::vector<const TrajectoryColumn*> out;
    for (const TrajectoryColumn& c : trajectoryColumns()) {
        const bool on = c.when == ColumnWhen::Always || (c.when == ColumnWhen::Annotated && annotated) ||
                        ((c.when == ColumnWhen::Ground || c.when == ColumnWhen::GroundState) && ground) ||
                        (c.when == ColumnWhen::Feedforward && feedforward);
        if (on) out.push_back(&c);
    }
    return out;
}

std::vector<std::string> trajectoryHeader(bool annotated, bool ground, bool feedforward) {
    std::vector<std::string> h;
    for (const TrajectoryColumn* c : activeColumns(annotated, ground, feedforward)) h.push_back(c->name);
    return h;
}

}  // namespace hydroleg
