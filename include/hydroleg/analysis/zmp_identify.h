// `hydroleg zmp-identify`: the pendulum of the ZMP controller identified from the simulated
// robot. A pelvis_step scenario moves the standing robot's pelvis sideways by a small smooth
// step; the ZMP's response as the sole sensors read it (sensed_zmp_y: the robot's own
// measurement, never the simulator's truth) is fitted by the flexible-joint pendulum (zmp_pendulum.h)
// with the robot's mass and its mass centre's height from Simbody, giving the spring K, the
// damper c and the share α of the mass that moves with the pelvis.
#pragma once

#include "hydroleg/analysis/ringdown.h"
#include "hydroleg/model/control_config.h"
#include "hydroleg/model/robot_model.h"
#include "hydroleg/sim/scenario.h"
#include "hydroleg/control/zmp_pendulum.h"

#include <string>

namespace hydroleg {

struct ZmpIdentification {
    PendulumFit fit;
    double natural_frequency_hz = 0, damping_ratio = 0;
    int samples = 0;
    RingDown ringing;     ///< the measured ZMP's ringing 0–0.5 s and 1.0–1.5 s after the step ends
    std::string out_dir;  ///< where the step run's CSV is
};

/// Runs the pelvis_step scenario (writing its CSV into out_dir) and fits the pendulum. A
/// scenario with a plant: block is refused (InputError naming its line): the fit is the nominal
/// model's.
ZmpIdentification identifyZmpPendulum(const Scenario& scenario, const ModelFile& model,
                                      const std::string& out_dir);

/// Writes (or replaces) the model YAML's top-level zmp_pendulum block, keeping the rest of the
/// file as it is.
void writeZmpPendulum(const std::string& model_file, const PendulumParams& p, const std::string& source);

}  // namespace hydroleg
