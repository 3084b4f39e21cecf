// The CSV's column table: for every combination of conditions the header and the row come from
// the same list, the names are unique, and each value lands in the column that names it.
#include "hydroleg/run/trajectory_columns.h"

#include "approx.h"

#include <doctest/doctest.h>

#include <set>
#include <string>

using namespace hydroleg;

namespace {

double valueOf(const std::vector<const TrajectoryColumn*>& cols, const std::string& name, const TickSample& s) {
    for (const TrajectoryColumn* c : cols)
        if (c->name == name) return c->value(s, c->arg);
    FAIL("no column " << name);
    return 0;
}

}  // namespace

TEST_CASE("trajectory columns: header and row from one table under every condition, values where they are named") {
    TickSample s;
    s.time = 1.25;
    for (int i = 0; i < kNumJoints; ++i) s.des[i] = 0.01 * i, s.pos[i] = 0.02 * i, s.tau_plan[i] = 3.0 * i;
    s.pelvis = SimTK::Vec3(0.1, 0.2, 0.3);
    s.contact = {true, false};
    s.sole_centre = {Eigen::Vector2d(1, 2), Eigen::Vector2d(3, 4)};
    s.pelvis_quat = {0.5, 0.5, -0.5, 0.5};
    s.pelvis_vel = Eigen::Vector3d(7, 8, 9);
    s.pelvis_angvel = Eigen::Vector3d(-1, -2, -3);
    s.soles[1].force = Eigen::Vector3d(10, 11, 12);
    s.soles[1].moment = Eigen::Vector3d(13, 14, 15);
    s.annotation.zmp_y_ref = 0.04;
    s.zmp_valid = true, s.zmp_x = 0.011, s.zmp_y = -0.022;  // the true ZMP
    s.sensed_zmp.valid = true, s.sensed_zmp.x = 0.013, s.sensed_zmp.y = -0.017;  // the one the stack read
    s.estimate.position = Eigen::Vector3d(0.11, 0.21, 0.31);
    s.estimate.orientation = Eigen::Quaterniond(0.5, -0.5, 0.5, 0.5);
    s.estimate.velocity = Eigen::Vector3d(7.5, 8.5, 9.5);
    for (int bits = 0; bits < 8; ++bits) {
        const bool annotated = bits & 1, ground = bits & 2, ff = bits & 4;
        CAPTURE(bits);
        const RunShape run{annotated, ground, ff};
        const auto cols = activeColumns(run);
        const auto header = trajectoryHeader(run);
        REQUIRE(cols.size() == header.size());
        std::set<std::string> names(header.begin(), header.end());
        CHECK(names.size() == header.size());
        CHECK(header.front() == "time");
        CHECK(header[1] == "l_hip_yaw_des");
        CHECK(header.size() == 1 + 5 * kNumJoints + 11 + (annotated ? 4 : 0) + (ground ? 12 + 22 + 10 + 2 : 0) +
                                   (ff ? kNumJoints : 0));
        CHECK(valueOf(cols, "time", s) == 1.25);
        CHECK(valueOf(cols, "l_knee_pitch_des", s) == 0.03);
        CHECK(valueOf(cols, "r_ankle_roll_pos", s) == 0.02 * 13);
        CHECK(valueOf(cols, "pelvis_z", s) == 0.3);
        CHECK(names.count("zmp_y_ref") == annotated);
        if (annotated) CHECK(valueOf(cols, "zmp_y_ref", s) == 0.04);
        CHECK(names.count("pelvis_qw") == ground);
        if (ground) {
            CHECK(valueOf(cols, "l_contact", s) == 1.0);
            CHECK(valueOf(cols, "r_foot_y", s) == 4.0);
            CHECK(valueOf(cols, "pelvis_qy", s) == -0.5);
            CHECK(valueOf(cols, "pelvis_vz", s) == 9.0);
            CHECK(valueOf(cols, "pelvis_wx", s) == -1.0);
            CHECK(valueOf(cols, "r_sole_fy", s) == 11.0);
            CHECK(valueOf(cols, "r_sole_mz", s) == 15.0);
            CHECK(valueOf(cols, "est_pelvis_y", s) == 0.21);
            CHECK(valueOf(cols, "est_pelvis_qw", s) == 0.5);
            CHECK(valueOf(cols, "est_pelvis_qx", s) == -0.5);
            CHECK(valueOf(cols, "est_pelvis_vz", s) == 9.5);
            CHECK(valueOf(cols, "zmp_y", s) == -0.022);  // the truth, and beside it what was read
            CHECK(valueOf(cols, "sensed_zmp_x", s) == 0.013);
            CHECK(valueOf(cols, "sensed_zmp_y", s) == -0.017);
            // the full state, then the estimate, come last, after every column that existed before
            CHECK(header[header.size() - 11] == "r_sole_mz");
            CHECK(header.back() == "est_pelvis_vz");
        }
        CHECK(names.count("l_knee_pitch_tau_ff") == ff);
        if (ff) CHECK(valueOf(cols, "l_knee_pitch_tau_ff", s) == 9.0);
    }
}

TEST_CASE("trajectory column groups: each says whose columns it holds, and each condition turns on its own") {
    const auto& groups = trajectoryColumnGroups();
    REQUIRE(groups.size() == 5);
    for (const ColumnGroup& g : groups) {
        CAPTURE(g.what);
        CHECK(g.what.size() > 20);
        CHECK_FALSE(g.columns.empty());
    }
    auto on = [&](const RunShape& r) {
        std::vector<int> out;
        for (int i = 0; i < int(groups.size()); ++i)
            if (groups[i].present(r)) out.push_back(i);
        return out;
    };
    CHECK(on({}) == std::vector<int>{0});
    CHECK(on({true, false, false}) == std::vector<int>{0, 1});
    CHECK(on({false, true, false}) == std::vector<int>{0, 2, 4});
    CHECK(on({false, false, true}) == std::vector<int>{0, 3});
    CHECK(activeColumns({true, true, true}).size() == [&] {
        std::size_t n = 0;
        for (const ColumnGroup& g : groups) n += g.columns.size();
        return n;
    }());
}
