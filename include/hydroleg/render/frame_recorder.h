// Rendered frames of a run: at output.render.fps, at the first control tick on or after each
// frame's time, the robot's scene (robot_scene.h) is drawn off-screen (offscreen_renderer.h)
// and written as frame_00001.png, frame_00002.png, … into the run's folder. On the ground it also
// remembers what a still frame cannot show: the footprints the soles left (each stance's sole
// outline, from the force-hysteresis contact) and the trail of the measured ZMP over the last
// 3 s. It only reads the state, so a run's trajectory is the same with frames or without.
#pragma once

#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/render/offscreen_renderer.h"
#include "hydroleg/render/robot_scene.h"
#include "hydroleg/sim/scenario.h"

#include <array>
#include <string>
#include <utility>
#include <vector>

namespace hydroleg {

class FrameRecorder final : public TickObserver {
public:
    FrameRecorder(const Humanoid& robot, const RenderConfig& config, std::string out_dir);
    bool onTick(const TickSample& sample) override;

    int frames() const { return frames_; }
    double renderSeconds() const { return render_s_; }  ///< wall time spent drawing and writing

    /// The file name of frame n (1-based): frame_00001.png.
    static std::string frameName(int n);
    /// Removes a previous run's frame_NNNNN.png and run.mp4 from `dir` (nothing else), so a
    /// folder never mixes two runs' frames.
    static void removeOldFrames(const std::string& dir);

private:
    /// Updates the footprints and the ZMP trail from every tick, drawn or not.
    void remember(const TickSample& sample);
    void drawMemory(Scene& scene) const;

    RobotSceneBuilder builder_;
    OffscreenRenderer renderer_;
    double fps_;
    std::string out_dir_;
    int frames_ = 0;
    double render_s_ = 0;
    std::array<bool, 2> was_on_{true, true};
    std::array<double, 2> landed_t_{0, 0};
    std::array<bool, 2> printed_{false, false};
    std::vector<Eigen::Vector2d> footprints_;               ///< sole centres of past stances
    std::vector<std::pair<double, Eigen::Vector2d>> trail_; ///< (time, measured ZMP), every 10 ms
    double sole_half_length_ = 0, sole_half_width_ = 0;
};

}  // namespace hydroleg
