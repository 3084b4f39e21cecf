// Running the Debian programs hydroleg hands work to (ffmpeg for run.mp4, gnuplot for plots):
// find them on PATH, run them with an argument vector (no shell, so paths need no quoting),
// and report what happened.
#pragma once

#include <optional>
#include <string>
#include <vector>

namespace hydroleg {

/// Full path of an executable found on PATH, or nullopt.
std::optional<std::string> findExecutable(const std::string& name);

struct ToolResult {
    int exit_code = -1;   ///< the program's exit status; -1 if it could not start or was killed
    std::string output;   ///< what it wrote on stdout and stderr
};

/// Runs argv[0] (looked up on PATH) with the rest as arguments and waits for it.
ToolResult runTool(const std::vector<std::string>& argv);

/// Assembles out_dir/frame_%05d.png into out_dir/run.mp4 at `fps` with ffmpeg (H.264, yuv420p).
/// Throws std::runtime_error with a how-to when ffmpeg is missing or fails.
std::string assembleVideo(const std::string& out_dir, double fps);

}  // namespace hydroleg
