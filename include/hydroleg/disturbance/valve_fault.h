// A timed fault of one servo valve (scenario `disturbances:`, type valve_fault), applied between
// the controller's command and the actuator: the controller does not know of it and reads only
// what the joint then does.
//   stuck:  the spool stays where it was at the fault's start (the last command applied before
//           it), or at `command` if one is given;
//   offset: every command is shifted by `offset` (a null shift of the valve), then saturated.
#pragma once

#include <array>
#include <limits>
#include <optional>
#include <vector>

namespace hydroleg {

enum class ValveFaultMode { Stuck, Offset };

struct ValveFault {
    int joint = 0;  ///< index into jointNames()
    ValveFaultMode mode = ValveFaultMode::Stuck;
    double start_s = 0;  ///< run time the fault begins [s]
    double duration_s = std::numeric_limits<double>::infinity();  ///< how long it lasts [s]
    std::optional<double> command;  ///< stuck: the spool's position [D/A units] (default: where it was)
    double offset = 0;              ///< offset: the shift [D/A units]
};

/// Throws std::invalid_argument naming the field when a fault is not well formed.
void validate(const ValveFault& f, int num_joints);

/// The faults of a run, applied tick by tick. Each joint's last applied command is remembered,
/// which a stuck valve without a `command` holds.
class ValveFaults {
public:
    ValveFaults() = default;
    explicit ValveFaults(std::vector<ValveFault> faults);
    bool empty() const { return faults_.empty(); }
    /// The command joint `joint` receives at run time t when the controller asks for `commanded`
    /// (both before saturation). Call once per joint per tick, in time order.
    double apply(int joint, double t, double commanded);

private:
    std::vector<ValveFault> faults_;
    std::vector<std::optional<double>> held_;  ///< per fault: the stuck spool, once it stuck
    std::array<double, 32> last_{};            ///< per joint: the command applied at the last tick
};

}  // namespace hydroleg
