// `hydroleg view`: one self-contained HTML file that replays a run in the browser (docs/replay.md).
// The C++ side only gathers data and writes the shell; the page's code is web/ (bundled by
// `make web` into build/web/replay.js and replay.css, found beside the executable).
//   - a run folder: scene.json and poses.csv (render/replay_recorder.h), trajectory.csv and
//     summary.json, packed as base64 float arrays into RUN_DIR/replay.html;
//   - a sweep folder: index.html, the robustness map, each cell linking to runs/NNNN/replay.html
//     when the cell kept its run (`sweep --keep-runs`, or a plan's runs/), whose replays it writes.
// Bad input (no run, a CSV cut mid-row, a run recorded without poses) is InputError naming the
// file; nothing is written then.
#pragma once

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace hydroleg {

struct ViewOptions {
    double plot_hz = 200;  ///< trajectory.csv's rows kept for the plots (every k-th row, k ≥ 1) [Hz]
    std::string web_dir;   ///< the bundle's folder; "" finds it (replayBundleDir)
};

/// Where replay.js and replay.css are: $HYDROLEG_WEB_DIR, else web/ beside the executable.
/// Throws std::runtime_error saying how to build them when neither has them.
std::string replayBundleDir();

/// The page's data for a run folder (the JSON the page reads, docs/replay.md). InputError for a
/// folder with no run, a malformed or cut CSV, or a run without its replay record.
nlohmann::json runPageData(const std::string& run_dir, const ViewOptions& opts);

/// The page's data for a sweep folder; `replays` gets, per cell that kept its run, its folder.
nlohmann::json sweepPageData(const std::string& sweep_dir, std::vector<std::string>& replays);

/// The HTML shell around the data and the bundle.
std::string replayHtml(const nlohmann::json& data, const std::string& title, const std::string& web_dir);

/// A JSON file; InputError "FILE: cannot open" or "FILE:LINE: not JSON (...)".
nlohmann::json readJsonFile(const std::string& path);

/// Little-endian bytes of the numbers as float32 (or float64), base64 (RFC 4648, padded).
std::string base64Floats(const std::vector<double>& v, bool float64 = false);
std::string base64(const std::string& bytes);

/// Writes `out` (default RUN_DIR/replay.html) and returns its path.
std::string writeRunReplay(const std::string& run_dir, const std::string& out, const ViewOptions& opts);
/// Writes each kept cell's replay and `out` (default SWEEP_DIR/index.html); returns the paths.
std::vector<std::string> writeSweepIndex(const std::string& sweep_dir, const std::string& out, const ViewOptions& opts);

}  // namespace hydroleg
