// The columns of trajectory.csv, in groups that come and go together: each group says whose
// quantities it logs and which runs have it, each column its name, unit, meaning and how its value
// is read from a tick's sample, so that the header and the rows cannot drift apart
// (docs/outputs.md describes each column). A new group is one entry of trajectoryColumnGroups().
#pragma once

#include "hydroleg/io/row_sink.h"
#include "hydroleg/sim/controller_handler.h"

#include <string>
#include <vector>

namespace hydroleg {

/// What a run's trajectory holds: the conditions its column groups ask for, from its scenario
/// and motion (runShape in run/simulation.h).
struct RunShape {
    bool annotated = false;    ///< the motion annotates its ticks (feedback and identification motions)
    bool ground = false;       ///< support: ground
    bool feedforward = false;  ///< controller.feedforward
};

struct TrajectoryColumn {
    std::string name;
    double (*value)(const TickSample& s, int arg) = nullptr;
    int arg = 0;  ///< a joint or foot index, for the columns that need one
    std::string unit;     ///< "m", "rad", "1" for a pure number (trajectory.h5's attributes)
    std::string meaning;  ///< one line (docs/outputs.md says it in full)
};

/// Columns that come and go together: what they log, which runs have them, and the columns.
struct ColumnGroup {
    std::string what;                                ///< one line: whose quantities these are
    bool (*present)(const RunShape& run) = nullptr;  ///< the runs that have the group
    std::vector<TrajectoryColumn> columns;
};

/// A run's trajectory in memory: the CSV's header and, per column, its value at every logged
/// tick, at full precision (RunOptions::table; the Python module's arrays).
struct TrajectoryTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> columns;
};

/// Every group, in the order a run writes the ones it has.
const std::vector<ColumnGroup>& trajectoryColumnGroups();

/// The columns a run has, the groups' in order: time, per joint _des/_pos/_vel/_tau/_u, the
/// blends, the ZMP (in the ZMP frame; nan without ground load), the sole forces, the pelvis
/// position and the feet's roll; an annotated run adds the commanded pelvis offset, the reference
/// ZMP and the ZMP observer's lean; a ground run each sole's contact (0/1, force hysteresis) and
/// centre in the world, the mass centre, the ZMP in the world and the motion's reference ZMP;
/// feed-forward each joint's planned torque; and a ground run, last, the pelvis's orientation
/// (quaternion w, x, y, z), linear and angular velocity in the world, and each sole sensor's force
/// and moment in the world, then the base-state estimator's pelvis position, orientation and
/// velocity.
std::vector<const TrajectoryColumn*> activeColumns(const RunShape& run);

/// activeColumns' names, units and meanings, in order (trajectory.h5's datasets).
std::vector<ColumnInfo> trajectoryColumnInfo(const RunShape& run);

/// The names of activeColumns, in order.
std::vector<std::string> trajectoryHeader(const RunShape& run = {});

}  // namespace hydroleg
