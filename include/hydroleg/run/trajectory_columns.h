// The columns of trajectory.csv as one table: each column's name, when a run has it, and how its
// value is read from a tick's sample, so that the header and the rows cannot drift apart
// (docs/outputs.md describes each column).
#pragma once

#include "hydroleg/io/row_sink.h"
#include "hydroleg/sim/controller_handler.h"

#include <string>
#include <vector>

namespace hydroleg {

/// Which runs have a column.
enum class ColumnWhen {
    Always,
    Annotated,    ///< feedback and identification motions (the motion annotates its ticks)
    Ground,       ///< support: ground
    Feedforward,  ///< controller.feedforward
    GroundState,  ///< support: ground: the floating base's full state and the sole wrenches
};

struct TrajectoryColumn {
    std::string name;
    ColumnWhen when = ColumnWhen::Always;
    double (*value)(const TickSample& s, int arg) = nullptr;
    int arg = 0;  ///< a joint or foot index, for the columns that need one
    std::string unit;     ///< "m", "rad", "1" for a pure number (trajectory.h5's attributes)
    std::string meaning;  ///< one line (docs/outputs.md says it in full)
};

/// A run's trajectory in memory: the CSV's header and, per column, its value at every logged
/// tick, at full precision (RunOptions::table; the Python module's arrays).
struct TrajectoryTable {
    std::vector<std::string> header;
    std::vector<std::vector<double>> columns;
};

/// Every column, in the order a run writes the ones it has.
const std::vector<TrajectoryColumn>& trajectoryColumns();

/// The columns a run has: time, per joint _des/_pos/_vel/_tau/_u, the blends, the ZMP (in the ZMP
/// frame; nan without ground load), the sole forces, the pelvis position and the feet's roll;
/// `annotated` adds the commanded pelvis offset, the reference ZMP and the ZMP observer's lean;
/// `ground` adds each sole's contact (0/1, force hysteresis) and centre in the world, the mass
/// centre, the ZMP in the world and the motion's reference ZMP, and, last, the pelvis's
/// orientation (quaternion w, x, y, z), linear and angular velocity in the world, and each sole
/// sensor's force and moment in the world, then the base-state estimator's pelvis position,
/// orientation and velocity; `feedforward` adds each joint's planned torque.
std::vector<const TrajectoryColumn*> activeColumns(bool annotated, bool ground, bool feedforward);

/// activeColumns' names, units and meanings, in order (trajectory.h5's datasets).
std::vector<ColumnInfo> trajectoryColumnInfo(bool annotated, bool ground, bool feedforward);

/// The names of activeColumns, in order.
std::vector<std::string> trajectoryHeader(bool annotated = false, bool ground = false, bool feedforward = false);

}  // namespace hydroleg
