#include "hydroleg/render/frame_recorder.h"

#include <chrono>
#include <cstdio>
#include <filesystem>

namespace hydroleg {

FrameRecorder::FrameRecorder(const Humanoid& robot, const RenderConfig& config, std::string out_dir)
    : builder_(robot, config.camera),
      renderer_(config.width, config.height, config.supersample),
      fps_(config.fps),
      out_dir_(std::move(out_dir)) {}

std::string FrameRecorder::frameName(int n) {
    char name[32];
    std::snprintf(name, sizeof name, "frame_%05d.png", n);
    return name;
}

void FrameRecorder::removeOldFrames(const std::string& dir) {
    namespace fs = std::filesystem;
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(dir, ec)) {
        const std::string name = entry.path().filename().string();
        const bool frame = name.size() == 15 && name.rfind("frame_", 0) == 0 &&
                           name.compare(11, 4, ".png") == 0 &&
                           name.find_first_not_of("0123456789", 6) == 11;
        if (frame || name == "run.mp4") fs::remove(entry.path(), ec);
    }
}

bool FrameRecorder::onTick(const TickSample& sample) {
    // Frame k (0-based) belongs to time k / fps; the tick that reaches it draws it.
    if (!sample.state || sample.time < frames_ / fps_ - 1e-9) return true;
    const auto start = std::chrono::steady_clock::now();
    const RgbImage image = renderer_.render(builder_.build(sample));
    ++frames_;
    writePng((std::filesystem::path(out_dir_) / frameName(frames_)).string(), image);
    render_s_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return true;
}

}  // namespace hydroleg
