// `hydroleg plot SWEEP_DIR`: robustness maps from a sweep's sweep.json, drawn by gnuplot.
//   two swept keys: fig_sweep_map.png, one heatmap per scenario side by side (one colour scale,
//     the worst joint's max |error| in mrad written in each cell; falls, divergences and cells
//     not run drawn grey and named);
//   one swept key: fig_sweep_line.png, the worst max and mean |error| against the value, one
//     line per scenario, falls marked.
// The script and its data stay in SWEEP_DIR/plots/.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hydroleg {

/// The keys of a sweep.json whose value differs between cells, in the cells' key order.
std::vector<std::string> sweptKeys(const nlohmann::json& sweep);

/// Writes the map or line figure; returns the PNG paths. InputError for a folder without a
/// readable sweep.json or with no (or more than two) swept keys.
std::vector<std::string> plotSweep(const std::string& sweep_dir);

/// `hydroleg push-recovery`'s polar figure from its push_recovery.json: the largest survived
/// impulse against the push's heading, one closed curve per push time. Returns the PNG path.
std::string plotPushRecovery(const std::string& dir, const nlohmann::json& result);

}  // namespace hydroleg
