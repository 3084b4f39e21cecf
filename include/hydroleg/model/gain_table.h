// The gain table's data: a joint's three modes of eq. (5)'s gains, as the model file holds them
// (models/hydroleg_humanoid.yaml) and the controller reads them (control/joint_controller.h).
#pragma once

#include <string>

namespace hydroleg {

/// One gain mode of one joint: {k1 [DA/rad], k2 [DA·s/rad], k3 [DA/(N·m)], k4 [DA/rad]}.
struct GainRow {
    double k1 = 0, k2 = 0, k3 = 0, k4 = 0;
};

enum class GainMode { Low, Middle, High };

/// "low" | "middle" | "high" → GainMode; throws std::invalid_argument otherwise.
GainMode parseGainMode(const std::string& name);
const char* gainModeName(GainMode mode);
/// Blend value of a fixed mode: low −1, middle 0, high +1.
double blendOf(GainMode mode);

/// The three modes of one joint.
struct GainTable {
    GainRow low, middle, high;
    const GainRow& row(GainMode mode) const;
    GainRow& row(GainMode mode);
};

}  // namespace hydroleg
