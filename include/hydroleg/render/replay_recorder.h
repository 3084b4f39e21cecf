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

#include "hydroleg/io/run_files.h"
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
    /// Writes `out_dir`/scene.json and opens the run's table `poses` in `files` (poses.csv, or
    /// trajectory.h5's group), which closes it; throws WriteError.
    ReplayRecorder(const Humanoid& robot, const Scenario& scenario, const std::string& out_dir, RunFiles& files);
    /// Throws the WriteError of a row that could not be written (which ends the run).
    bool onTick(const TickSample& sample) override;

    long rows() const { return rows_; }

    /// scene.json's content (docs/replay.md).
    static nlohmann::json sceneJson(const Humanoid& robot, const Scenario& scenario,
                                    const std::vector<BodyShapes>& bodies);
    /// poses.csv's header for these bodies and pushes.
    static std::vector<std::string> header(const std::vector<BodyShapes>& bodies, std::size_t pushes);
    /// The header's columns with their units and meanings (trajectory.h5's group `poses`).
    static std::vector<ColumnInfo> columns(const std::vector<BodyShapes>& bodies, std::size_t pushes);

private:
    const Humanoid& robot_;
    std::vector<BodyShapes> bodies_;
    std::vector<const SimTK::MobilizedBody*> mobilized_;
    RowSink* poses_;  ///< owned by the run's files
    double hz_;
    long rows_ = 0;
    std::vector<double> row_;
};

}  // namespace hydroleg
