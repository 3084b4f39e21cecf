// What a browser replay of a run needs (hydroleg view, docs/replay.md), recorded while the run
// goes, so the page places what Simbody computed rather than re-deriving the kinematics:
//   - scene.json, once at the start: every body's shapes in its own frame (the URDF's visuals,
//     as the frames draw them), which leg it belongs to, the sole points, the terrain's slabs, the
//     pushes and the camera;
//   - poses.csv, at output.replay_hz (the first control tick on or after each sample's time, as
//     frames are taken): each body's pose in the world (position, unit quaternion w x y z), each
//     sole's centre of pressure and ground reaction, the measured ZMP on the floor, which sole
//     points touch the floor (a bit mask), and each push's point and force while it acts.
// It only reads the state, so the trajectory is the same with it or without (tested).
#pragma once

#include "hydroleg/io/csv_writer.h"
#include "hydroleg/render/robot_scene.h"
#include "hydroleg/sim/controller_handler.h"
#include "hydroleg/sim/humanoid.h"
#include "hydroleg/sim/scenario.h"

#include <nlohmann/json.hpp>

#include <memory>
#include <string>
#include <vector>

namespace hydroleg {

class ReplayRecorder final : public TickObserver {
public:
    /// Writes `out_dir`/scene.json and opens `out_dir`/poses.csv; throws WriteError.
    ReplayRecorder(const Humanoid& robot, const Scenario& scenario, const std::string& out_dir);
    /// False when a row could not be written (the error is kept: error()).
    bool onTick(const TickSample& sample) override;
    /// Closes poses.csv; throws WriteError.
    void close();

    long rows() const { return rows_; }

    /// scene.json's content (docs/replay.md).
    static nlohmann::json sceneJson(const Humanoid& robot, const Scenario& scenario,
                                    const std::vector<BodyShapes>& bodies);
    /// poses.csv's header for these bodies and pushes.
    static std::vector<std::string> header(const std::vector<BodyShapes>& bodies, std::size_t pushes);

private:
    const Humanoid& robot_;
    std::vector<BodyShapes> bodies_;
    std::vector<const SimTK::MobilizedBody*> mobilized_;
    std::unique_ptr<CsvWriter> csv_;
    double hz_;
    long rows_ = 0;
    std::vector<double> row_;
};

}  // namespace hydroleg
