// The identified standing pendulum of section IV.D, as the model file's zmp_pendulum block holds
// it (hydroleg zmp-identify writes it) and the ZMP controller reads it (control/zmp_pendulum.h).
#pragma once

namespace hydroleg {

struct PendulumParams {
    double mass_kg = 80, com_height_m = 0.8;
    double stiffness_Nm_per_rad = 3e4, damping_Nms_per_rad = 100;
    double pelvis_share = 1.0;  ///< α: COM shift per pelvis shift
    double gravity_mps2 = 9.81;
};

}  // namespace hydroleg
